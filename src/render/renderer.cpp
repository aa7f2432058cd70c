#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <string>

#include "gpu/image_ops.h"
#include "gpu/pipeline.h"
#include "render/cell_cull.h"
#include "render/compare_grid.h"
#include "render/gpu_types.h"

namespace qs::render {

VkFormat pick_depth_format(const gpu::Context& ctx) {
  // Attachment, and copy source/destination for the static cache's depth copy.
  constexpr VkFormatFeatureFlags need = VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                        VK_FORMAT_FEATURE_TRANSFER_SRC_BIT |
                                        VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
  for (const VkFormat f : kDepthFormats) {
    VkFormatProperties fp{};
    vkGetPhysicalDeviceFormatProperties(ctx.physical(), f, &fp);
    if ((fp.optimalTilingFeatures & need) == need) return f;
  }
  throw gpu::Error("no depth format of render/config.h's kDepthFormats can be rendered and copied");
}

Renderer::Renderer(const gpu::Context& ctx, Scene scene, const std::vector<assets::Image>& textures,
                   const RendererOptions& o)
    : ctx_(ctx),
      scene_(std::move(scene)),
      extent_(o.extent),
      samples_(ctx.clamp_samples(o.msaa)),
      depth_format_(pick_depth_format(ctx)),
      static_cache_(o.static_cache),
      shader_dir_(o.shader_dir) {
  if (scene_.items.size() > kMaxObjects) throw gpu::Error("scene has more than kMaxObjects render items");
  if (textures.size() != scene_.textures.size()) throw gpu::Error("one image is needed per scene texture");
  dirty_.assign(scene_.items.size(), static_cast<int>(kFramesInFlight));
  order_.resize(scene_.items.size());
  for (std::uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
  std::stable_sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) {
    const RenderItem &ia = scene_.items[a], &ib = scene_.items[b];
    if (ia.animated != ib.animated) return ib.animated;
    return scene_.materials[ia.material].texture < scene_.materials[ib.material].texture;
  });
  const auto animated = [&](std::uint32_t i) { return scene_.items[i].animated; };
  first_animated_ =
      static_cast<std::size_t>(std::find_if(order_.begin(), order_.end(), animated) - order_.begin());
  create_targets();
  create_geometry();
  create_textures(textures);
  if (scene_.skin) skin_.emplace(ctx_, *scene_.skin, scene_.meshes.at(scene_.skin->mesh).positions.size());
  create_descriptors();
  create_pipeline(o.shader_dir);
  create_frames();
}

Renderer::~Renderer() {
  vkDeviceWaitIdle(ctx_.device());
}

void Renderer::create_targets() {
  // With the cache the multisampled colour and the depth are copied into; otherwise they only live
  // within a pass (transient).
  const VkImageUsageFlags filled = static_cache_ ? VkImageUsageFlags{VK_IMAGE_USAGE_TRANSFER_DST_BIT}
                                                 : VkImageUsageFlags{VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT};
  const VkImageUsageFlags copied = static_cache_ && samples_ == VK_SAMPLE_COUNT_1_BIT
                                       ? VkImageUsageFlags{VK_IMAGE_USAGE_TRANSFER_DST_BIT}
                                       : VkImageUsageFlags{0};
  color_ = gpu::create_image(
      ctx_, {.format = kColorFormat,
             .extent = extent_,
             .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | copied});
  if (samples_ != VK_SAMPLE_COUNT_1_BIT)
    color_msaa_ = gpu::create_image(ctx_, {.format = kColorFormat,
                                           .extent = extent_,
                                           .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | filled,
                                           .samples = samples_});
  depth_ = gpu::create_image(ctx_, {.format = depth_format_,
                                    .extent = extent_,
                                    .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | filled,
                                    .samples = samples_,
                                    .aspect = VK_IMAGE_ASPECT_DEPTH_BIT});
  static_.reset();
  if (static_cache_) static_.emplace(ctx_, extent_, samples_, depth_format_);
}

void Renderer::create_geometry() {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  for (const assets::Mesh& m : scene_.meshes) {
    if (m.normals.size() != m.positions.size()) throw gpu::Error("mesh without one normal per vertex");
    MeshRange r;
    r.first_index = static_cast<std::uint32_t>(indices.size());
    r.index_count = static_cast<std::uint32_t>(m.indices.size());
    r.vertex_offset = static_cast<std::int32_t>(vertices.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i)
      vertices.push_back({m.positions[i], m.normals[i], i < m.uvs.size() ? m.uvs[i] : glm::vec2(0.0f)});
    indices.insert(indices.end(), m.indices.begin(), m.indices.end());
    ranges_.push_back(r);
  }
  vertices_ = gpu::create_static_buffer(ctx_, vertices.data(), vertices.size() * sizeof(Vertex),
                                        VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  indices_ = gpu::create_static_buffer(ctx_, indices.data(), indices.size() * sizeof(std::uint32_t),
                                       VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  std::vector<GpuMaterial> mats;
  for (const Material& m : scene_.materials)
    mats.push_back({m.albedo, glm::vec4(m.fresnel_r0, m.roughness), m.transform});
  materials_ = gpu::create_static_buffer(ctx_, mats.data(), mats.size() * sizeof(GpuMaterial),
                                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
}

std::size_t Renderer::last_cells() const {
  return views_.empty() || views_.front().cell == kWholeImage ? 0 : views_.size();
}

std::uint64_t Renderer::triangles_per_frame() const {
  std::uint64_t n = 0;
  for (const RenderItem& it : scene_.items) n += ranges_[it.mesh].index_count / 3;
  return n;
}

void Renderer::choose_views(std::size_t cells, const CellRect& area) {
  views_.clear();
  if (cells > kMaxCells || scene_.items.size() + cells * (order_.size() - first_animated_) > kMaxObjects)
    throw gpu::Error("compare mode: more cells than kMaxCells, or than the object buffer has slots for");
  const CellRect whole{0, 0, extent_.width, extent_.height};
  const bool inside =
      area.width > 0 && area.x + area.width <= extent_.width && area.y + area.height <= extent_.height;
  const GridLayout grid = cells > 0 ? grid_layout(inside ? area : whole, cells) : GridLayout{};
  if (grid.cells.empty()) {
    views_.push_back({{{0, 0}, extent_}, kWholeImage});
    return;
  }
  for (std::uint32_t i = 0; i < grid.cells.size(); ++i) {
    const CellRect& c = grid.cells[i];
    views_.push_back({{{std::int32_t(c.x), std::int32_t(c.y)}, {c.width, c.height}}, i});
  }
}

// After the scene's own items: each cell's copies of the animated items, cell by cell.
std::uint32_t Renderer::cell_slot(std::uint32_t cell, std::size_t animated_index) const {
  const std::size_t animated = order_.size() - first_animated_;
  return static_cast<std::uint32_t>(scene_.items.size() + cell * animated + animated_index);
}

StaticKey Renderer::update(Frame& f, const FrameInput& in) {
  // Every view has the same size: the projection's aspect is a cell's, or the image's.
  const VkExtent2D view = views_.front().rect.extent;
  const float aspect = float(view.width) / float(view.height);
  const Camera& cam = in.camera ? *in.camera : scene_.camera;
  GpuPass p{};
  p.view = view_matrix(cam);
  p.proj = projection_matrix(cam, aspect);
  p.view_proj = p.proj * p.view;
  p.eye = glm::vec4(cam.eye, 1.0f);
  p.ambient = scene_.ambient;
  for (std::size_t i = 0; i < 3; ++i)
    p.lights[i] = {glm::vec4(scene_.lights[i].strength, 0.0f), glm::vec4(scene_.lights[i].direction, 0.0f)};
  const bool grid = views_.front().cell != kWholeImage;
  const CellRect a = grid ? in.grid_area : CellRect{};
  const StaticKey key{
      p, in.trilinear, grid ? static_cast<std::uint32_t>(views_.size()) : 0u, {a.x, a.y, a.width, a.height}};
  p.time = glm::vec4(in.time, 0.0f, 0.0f, 0.0f);
  std::memcpy(f.pass.mapped, &p, sizeof p);

  auto* objects = static_cast<GpuObject*>(f.objects.mapped);
  for (std::size_t i = 0; i < scene_.items.size(); ++i) {
    const RenderItem& it = scene_.items[i];
    if (!it.animated && dirty_[i] <= 0) continue;  // this frame's copy is already up to date
    objects[i] = {it.animated ? in.skull_world * it.world : it.world, it.tex_transform,
                  glm::uvec4(it.material, 0, 0, 0)};
    if (!it.animated) --dirty_[i];
  }
  culled_.clear();
  if (!grid) return key;
  for (const View& v : views_)
    for (std::size_t k = first_animated_; k < order_.size(); ++k) {
      const RenderItem& it = scene_.items[order_[k]];
      objects[cell_slot(v.cell, k - first_animated_)] = {in.cells[v.cell] * it.world, it.tex_transform,
                                                         glm::uvec4(it.material, 0, 0, 0)};
    }
  cull_cells(f, in, p.view_proj);
  return key;
}

void Renderer::cull_cells(Frame& f, const FrameInput& in, const glm::mat4& view_proj) {
  const VkExtent2D cell = views_.front().rect.extent;
  const CullViewport vp{.width = float(cell.width),
                        .height = float(cell.height),
                        .front_clockwise = true,  // the pipeline's (renderer_setup.cpp)
                        .single_sample = samples_ == VK_SAMPLE_COUNT_1_BIT};
  culled_indices_.clear();
  std::size_t worst = 0;  // every triangle kept in every cell
  for (const View& v : views_)
    for (std::size_t k = first_animated_; k < order_.size(); ++k) {
      const RenderItem& it = scene_.items[order_[k]];
      const assets::Mesh& m = scene_.meshes[it.mesh];
      const std::size_t first = culled_indices_.size();
      if (skin_ && it.mesh == skin_->mesh())  // skinned on the GPU: the bind pose says nothing of where
        culled_indices_.insert(culled_indices_.end(), m.indices.begin(), m.indices.end());
      else
        cull_triangles(m.positions, m.indices, view_proj * in.cells[v.cell] * it.world, vp, culled_indices_,
                       cull_scratch_);
      culled_.push_back(
          {static_cast<std::uint32_t>(first), static_cast<std::uint32_t>(culled_indices_.size() - first)});
      worst += m.indices.size();
    }
  // Sized once for the worst case of the largest grid; the slot's previous frame is complete here.
  const VkDeviceSize need = worst * sizeof(std::uint32_t) * kMaxCells / views_.size();
  if (f.cell_indices.size < need)
    f.cell_indices =
        gpu::create_buffer(ctx_, need, VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  std::memcpy(f.cell_indices.mapped, culled_indices_.data(), culled_indices_.size() * sizeof(std::uint32_t));
  culled_buffer_ = f.cell_indices.buffer;
}

void Renderer::record(Frame& f, std::uint32_t slot, Target& target, FramePath path, bool trilinear) {
  VkCommandBuffer cmd = f.cmd;
  VK_CHECK(vkResetCommandPool(ctx_.device(), f.pool, 0));
  const VkCommandBufferBeginInfo bi{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                    .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
  VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
  bind_scene(cmd, f);
  if (path == FramePath::kDirect) {
    begin_images(cmd);
    begin_rendering(cmd, frame_pass(false));
    clear_cells(cmd);
    draw_items(cmd, 0, order_.size(), trilinear);
  } else {
    if (path == FramePath::kRebuilt) draw_static_layer(cmd, trilinear);
    load_static_layer(cmd);
    begin_rendering(cmd, frame_pass(true));
    draw_items(cmd, first_animated_, order_.size(), trilinear);
  }
  vkCmdEndRendering(cmd);
  target.record_output(cmd, slot, color_);
  VK_CHECK(vkEndCommandBuffer(cmd));
}

void Renderer::begin_images(VkCommandBuffer cmd) {
  // The previous frame's writes to our images and the target's reads of color_ (copy or blit) must be
  // done before this frame clears them; the old contents are discarded (UNDEFINED).
  const gpu::ImageBarrier resolve =
      gpu::image_barrier(color_.image, kFrameColorWrites, gpu::use::kColorAttachment);
  const gpu::ImageBarrier depth = gpu::image_barrier(depth_.image, kFrameDepthWrites,
                                                     gpu::use::kDepthAttachment, VK_IMAGE_ASPECT_DEPTH_BIT);
  if (samples_ != VK_SAMPLE_COUNT_1_BIT)
    gpu::barrier(
        cmd, {resolve, gpu::image_barrier(color_msaa_.image, kFrameColorWrites, gpu::use::kColorAttachment),
              depth});
  else
    gpu::barrier(cmd, {resolve, depth});
}

void Renderer::draw_static_layer(VkCommandBuffer cmd, bool trilinear) {
  static_->begin_draw(cmd);
  begin_rendering(cmd, {.color = static_->color().view,
                        .depth = static_->depth().view,
                        .store_color = true,
                        .store_depth = true});
  clear_cells(cmd);
  draw_items(cmd, 0, first_animated_, trilinear);
  vkCmdEndRendering(cmd);
  static_->end_draw(cmd);
}

void Renderer::load_static_layer(VkCommandBuffer cmd) {
  // With MSAA the saved samples go into the multisampled attachment and the resolve target only has to
  // wait for the previous frame, as in a one-pass frame.
  if (samples_ != VK_SAMPLE_COUNT_1_BIT)
    gpu::transition_image(cmd, color_.image, kFrameColorWrites, gpu::use::kColorAttachment);
  static_->copy_into(cmd, samples_ != VK_SAMPLE_COUNT_1_BIT ? color_msaa_.image : color_.image, depth_.image);
}

Renderer::PassImages Renderer::frame_pass(bool load) const {
  const bool msaa = samples_ != VK_SAMPLE_COUNT_1_BIT;
  return {.color = msaa ? color_msaa_.view : color_.view,
          .resolve = msaa ? color_.view.get() : VK_NULL_HANDLE,
          .depth = depth_.view,
          .load = load,
          .store_color = !msaa};
}

void Renderer::clear_cells(VkCommandBuffer cmd) const {
  if (views_.front().cell == kWholeImage) return;
  const glm::vec4& c = scene_.clear_color;
  const VkClearAttachment clear{.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT,
                                .colorAttachment = 0,
                                .clearValue = {.color = {{c.r, c.g, c.b, c.a}}}};
  std::vector<VkClearRect> rects;
  for (const View& v : views_) rects.push_back({v.rect, 0, 1});
  vkCmdClearAttachments(cmd, 1, &clear, static_cast<std::uint32_t>(rects.size()), rects.data());
}

void Renderer::begin_rendering(VkCommandBuffer cmd, const PassImages& p) {
  // A compare grid clears to the gap colour; clear_cells then gives each cell the scene's background.
  const bool grid = views_.front().cell != kWholeImage;
  const glm::vec4 c = grid ? glm::vec4(kGapColour[0], kGapColour[1], kGapColour[2], kGapColour[3]) / 255.0f
                           : scene_.clear_color;
  const VkAttachmentLoadOp load = p.load ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
  const auto store = [](bool keep) {
    return keep ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
  };
  const VkRenderingAttachmentInfo color_att{
      .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
      .imageView = p.color,
      .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
      .resolveMode = p.resolve ? VK_RESOLVE_MODE_AVERAGE_BIT : VK_RESOLVE_MODE_NONE,
      .resolveImageView = p.resolve,
      .resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
      .loadOp = load,
      .storeOp = store(p.store_color),
      .clearValue = {.color = {{c.r, c.g, c.b, c.a}}}};
  const VkRenderingAttachmentInfo depth_att{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                            .imageView = p.depth,
                                            .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                            .loadOp = load,
                                            .storeOp = store(p.store_depth),
                                            .clearValue = {.depthStencil = {1.0f, 0}}};
  const VkRenderingInfo ri{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                           .renderArea = {{0, 0}, extent_},
                           .layerCount = 1,
                           .colorAttachmentCount = 1,
                           .pColorAttachments = &color_att,
                           .pDepthAttachment = &depth_att};
  vkCmdBeginRendering(cmd, &ri);
}

// Once per command buffer: bound state outlives render pass instances, so the static layer's pass and
// the frame's pass share one bind of the one pipeline (the layer's Pipeline-SortAndBind check).
void Renderer::bind_scene(VkCommandBuffer cmd, const Frame& f) {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  const VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, vertices_.buffer.address(), &zero);
  vkCmdBindIndexBuffer(cmd, indices_.buffer, 0, VK_INDEX_TYPE_UINT32);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout_, 0, 1, &f.set, 0, nullptr);
  bound_ = Bound::kScene;
}

SkinMode Renderer::view_skin(const View& v) const {
  return v.cell != kWholeImage && v.cell < cell_skins_.size() ? cell_skins_[v.cell] : skin_mode_;
}

std::int32_t Renderer::bind_for(VkCommandBuffer cmd, const RenderItem& it, SkinMode mode) {
  const MeshRange& r = ranges_[it.mesh];
  const bool skinned = skin_ && it.mesh == skin_->mesh();
  const Bound want = !skinned ? Bound::kScene : mode == SkinMode::kDqs ? Bound::kDqs : Bound::kLbs;
  if (want != bound_) {
    bound_ = want;
    if (skinned) {
      skin_->bind(cmd, vertices_.buffer, VkDeviceSize(r.vertex_offset) * sizeof(Vertex), mode);
    } else {
      // Back to the scene's pipeline: its layout is compatible for sets 0 and 1, which stay bound.
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
      const VkDeviceSize zero = 0;
      vkCmdBindVertexBuffers(cmd, 0, 1, vertices_.buffer.address(), &zero);
    }
  }
  return skinned ? 0 : r.vertex_offset;
}

void Renderer::draw_items(VkCommandBuffer cmd, std::size_t first, std::size_t last, bool trilinear) {
  const std::vector<VkDescriptorSet>& sets = trilinear ? trilinear_texture_sets_ : texture_sets_;
  std::uint32_t bound_texture = ~0u;
  VkBuffer bound_indices = indices_.buffer;  // bind_scene's
  const auto bind_indices = [&](VkBuffer b) {
    if (b != bound_indices) vkCmdBindIndexBuffer(cmd, b, 0, VK_INDEX_TYPE_UINT32);
    bound_indices = b;
  };
  for (const View& v : views_) {
    const VkViewport vp{float(v.rect.offset.x),
                        float(v.rect.offset.y),
                        float(v.rect.extent.width),
                        float(v.rect.extent.height),
                        0.0f,
                        1.0f};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &v.rect);
    const SkinMode mode = view_skin(v);
    for (std::size_t k = first; k < last; ++k) {
      const RenderItem& it = scene_.items[order_[k]];
      const std::uint32_t tex = scene_.materials[it.material].texture;
      if (tex != bound_texture) {
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout_, 1, 1, &sets[tex], 0,
                                nullptr);
        bound_texture = tex;
      }
      // The object slot the shaders read: the item's own, or a compare cell's copy of an animated item.
      const std::uint32_t slot =
          it.animated && v.cell != kWholeImage ? cell_slot(v.cell, k - first_animated_) : order_[k];
      vkCmdPushConstants(cmd, pipeline_layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                         sizeof(std::uint32_t), &slot);
      const std::int32_t vertex_offset = bind_for(cmd, it, mode);
      const MeshRange& r = ranges_[it.mesh];
      if (it.animated && !culled_.empty()) {  // a compare cell: its culled triangles
        const IndexRange& c = culled_[slot - scene_.items.size()];
        bind_indices(culled_buffer_);
        if (c.count > 0) vkCmdDrawIndexed(cmd, c.count, 1, c.first, vertex_offset, 0);
        continue;
      }
      bind_indices(indices_.buffer);
      vkCmdDrawIndexed(cmd, r.index_count, 1, r.first_index, vertex_offset, 0);
    }
  }
  bind_indices(indices_.buffer);  // the next pass of this command buffer starts from bind_scene's
}

void Renderer::complete(Frame& f, std::uint32_t slot, Target& target) {
  if (!f.pending) return;
  VK_CHECK(vkWaitForFences(ctx_.device(), 1, f.fence.address(), VK_TRUE, UINT64_MAX));
  f.pending = false;
  target.completed(slot, f.tag);
}

bool Renderer::render_frame(Target& target, const FrameInput& in) {
  if (!in.cell_skins.empty() && in.cell_skins.size() != in.cells.size())  // before anything is acquired
    throw gpu::Error("compare mode: " + std::to_string(in.cell_skins.size()) + " cell skinnings for " +
                     std::to_string(in.cells.size()) + " cells");
  const std::uint32_t slot = static_cast<std::uint32_t>(frame_number_ % kFramesInFlight);
  Frame& f = frames_[slot];
  complete(f, slot, target);
  if (!target.begin(slot)) return false;  // a window target acquires here, which can block
  const auto t0 = std::chrono::steady_clock::now();
  choose_views(in.cells.size(), in.grid_area);
  const StaticKey key = update(f, in);
  skin_mode_ = in.skin;
  cell_skins_.assign(in.cell_skins.begin(), in.cell_skins.end());
  const bool dqs = in.skin == SkinMode::kDqs ||
                   std::find(cell_skins_.begin(), cell_skins_.end(), SkinMode::kDqs) != cell_skins_.end();
  if (skin_) skin_->update(slot, in.palette, dqs);
  const FramePath path = static_ ? static_->choose(key) : FramePath::kDirect;
  record(f, slot, target, path, in.trilinear);
  submit(f, slot, target);
  if (static_) static_->submitted(key, path);
  last_path_ = path;
  f.tag = in.tag;
  ++frame_number_;
  last_cpu_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  target.end(slot);  // a window target presents here, which can block too
  return true;
}

void Renderer::submit(Frame& f, std::uint32_t slot, Target& target) {
  std::vector<VkSemaphoreSubmitInfo> wait, signal;
  target.semaphores(slot, wait, signal);
  const VkCommandBufferSubmitInfo cbi{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO,
                                      .commandBuffer = f.cmd};
  const VkSubmitInfo2 si{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
                         .waitSemaphoreInfoCount = static_cast<std::uint32_t>(wait.size()),
                         .pWaitSemaphoreInfos = wait.data(),
                         .commandBufferInfoCount = 1,
                         .pCommandBufferInfos = &cbi,
                         .signalSemaphoreInfoCount = static_cast<std::uint32_t>(signal.size()),
                         .pSignalSemaphoreInfos = signal.data()};
  // A fence is only waited on while its slot is pending, so a failed submission (fence reset, never
  // signalled) cannot make finish() or the next frame in this slot wait forever.
  VK_CHECK(vkResetFences(ctx_.device(), 1, f.fence.address()));
  VK_CHECK(vkQueueSubmit2(ctx_.queue(), 1, &si, f.fence));
  f.pending = true;
}

void Renderer::finish(Target& target) {
  for (std::uint32_t k = 0; k < kFramesInFlight; ++k) {
    const std::uint32_t slot = static_cast<std::uint32_t>((frame_number_ + k) % kFramesInFlight);
    complete(frames_[slot], slot, target);
  }
}

void Renderer::discard_in_flight() noexcept {
  vkDeviceWaitIdle(ctx_.device());
  for (Frame& f : frames_) f.pending = false;
}

void Renderer::reconfigure(Target& target, VkExtent2D extent, std::uint32_t msaa) {
  finish(target);
  VK_CHECK(vkDeviceWaitIdle(ctx_.device()));
  const VkSampleCountFlagBits samples = ctx_.clamp_samples(msaa);
  color_ = {};
  color_msaa_ = {};
  depth_ = {};
  static_.reset();
  extent_ = extent;
  const bool new_pipeline = samples != samples_;
  samples_ = samples;
  create_targets();
  if (new_pipeline) {
    pipeline_ = {};
    pipeline_layout_ = {};
    create_pipeline(shader_dir_);
  }
}

}  // namespace qs::render
