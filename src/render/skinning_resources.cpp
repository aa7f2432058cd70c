#include "render/skinning_resources.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "anim/skinning.h"

namespace qs::render {
namespace {

// The most influences a vertex uses: 1 + the index of the last weighted one, over the mesh (at least 1).
std::int32_t influences_used(const std::vector<SkinVertex>& vertices) {
  std::int32_t most = 1;
  for (const SkinVertex& v : vertices)
    for (std::int32_t i = most; i < 4; ++i)
      if (v.weights[i] != 0.0f) most = i + 1;
  return most;
}

std::vector<SkinVertex> skin_vertices(const SceneSkin& skin, std::size_t mesh_vertices) {
  const assets::Influences& in = skin.influences;
  if (in.joints.size() != mesh_vertices || in.weights.size() != mesh_vertices)
    throw gpu::Error("skinned mesh: " + std::to_string(in.joints.size()) + " joint and " +
                     std::to_string(in.weights.size()) + " weight sets for " + std::to_string(mesh_vertices) +
                     " vertices (expected one each per vertex)");
  if (skin.joints == 0 || skin.joints > kMaxSkinJoints)
    throw gpu::Error("skinned mesh: " + std::to_string(skin.joints) + " joints (expected 1 to " +
                     std::to_string(kMaxSkinJoints) + ")");
  std::vector<SkinVertex> out(mesh_vertices);
  for (std::size_t v = 0; v < mesh_vertices; ++v) {
    for (const std::uint16_t j : in.joints[v])
      if (j >= skin.joints)
        throw gpu::Error("skinned mesh: vertex " + std::to_string(v) + " names joint " + std::to_string(j) +
                         " of " + std::to_string(skin.joints));
    out[v] = {in.joints[v], in.weights[v]};
  }
  return out;
}

// The matrix's top three rows (glm is column-major: row r is m[0][r], m[1][r], m[2][r], m[3][r]).
void put_rows(const glm::mat4& m, GpuJoint& j) {
  for (int r = 0; r < 3; ++r) j.rows[r] = glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]);
}

VkDeviceSize align_up(VkDeviceSize n, VkDeviceSize alignment) {
  return alignment > 1 ? (n + alignment - 1) / alignment * alignment : n;
}

}  // namespace

SkinningResources::SkinningResources(const gpu::Context& ctx, const SceneSkin& skin,
                                     std::size_t mesh_vertices)
    : dev_(ctx.device()), mesh_(skin.mesh), joints_(skin.joints), identity_(skin.joints, glm::mat4(1.0f)) {
  const std::vector<SkinVertex> vertices = skin_vertices(skin, mesh_vertices);
  influences_used_ = influences_used(vertices);
  influences_ = gpu::create_static_buffer(ctx, vertices.data(), vertices.size() * sizeof(SkinVertex),
                                          VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  region_ = align_up(VkDeviceSize{joints_} * sizeof(GpuJoint),
                     ctx.properties().limits.minTexelBufferOffsetAlignment);
  palette_ = gpu::create_buffer(ctx, region_ * kFramesInFlight, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                                VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  std::memset(palette_.mapped, 0, palette_.size);

  const VkDevice dev = dev_;
  const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 1,
                                             VK_SHADER_STAGE_VERTEX_BIT, nullptr};
  const VkDescriptorSetLayoutCreateInfo li{
      .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO, .bindingCount = 1, .pBindings = &binding};
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(dev, &li, nullptr, &layout));
  layout_ = {dev, layout};
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, kFramesInFlight};
  const VkDescriptorPoolCreateInfo pi{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                      .maxSets = kFramesInFlight,
                                      .poolSizeCount = 1,
                                      .pPoolSizes = &size};
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(dev, &pi, nullptr, &pool));
  pool_ = {dev, pool};
  std::array<VkDescriptorSetLayout, kFramesInFlight> layouts;
  layouts.fill(layout_);
  const VkDescriptorSetAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                       .descriptorPool = pool_,
                                       .descriptorSetCount = kFramesInFlight,
                                       .pSetLayouts = layouts.data()};
  VK_CHECK(vkAllocateDescriptorSets(dev, &ai, sets_.data()));
  // Every device holds this many texels in a view (the minimum of maxTexelBufferElements).
  static_assert(kMaxSkinJoints * (sizeof(GpuJoint) / sizeof(glm::vec4)) <= 65536);
  for (std::uint32_t slot = 0; slot < kFramesInFlight; ++slot) {
    const VkBufferViewCreateInfo vi{.sType = VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO,
                                    .buffer = palette_.buffer,
                                    .format = VK_FORMAT_R32G32B32A32_SFLOAT,
                                    .offset = region_ * slot,
                                    .range = VkDeviceSize{joints_} * sizeof(GpuJoint)};
    VkBufferView view = VK_NULL_HANDLE;
    VK_CHECK(vkCreateBufferView(dev, &vi, nullptr, &view));
    views_[slot] = {dev, view};
    const VkWriteDescriptorSet w{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                 .dstSet = sets_[slot],
                                 .dstBinding = 0,
                                 .descriptorCount = 1,
                                 .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,
                                 .pTexelBufferView = views_[slot].address()};
    vkUpdateDescriptorSets(dev, 1, &w, 0, nullptr);
  }
}

void SkinningResources::create_pipelines(const gpu::PipelineDesc& scene,
                                         const std::filesystem::path& shader_dir,
                                         std::span<const VkDescriptorSetLayout, 2> sets,
                                         const VkPushConstantRange& push) {
  const VkDevice dev = dev_;
  const VkDescriptorSetLayout layouts[] = {sets[0], sets[1], layout_};
  const VkPipelineLayoutCreateInfo li{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                      .setLayoutCount = 3,
                                      .pSetLayouts = layouts,
                                      .pushConstantRangeCount = 1,
                                      .pPushConstantRanges = &push};
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(dev, &li, nullptr, &layout));
  pipeline_layout_ = {dev, layout};
  const gpu::UniqueShaderModule vertex = gpu::load_shader(dev, shader_dir / "scene_skinned.vert.spv");
  gpu::PipelineDesc d = scene;
  d.vertex = vertex;
  d.layout = pipeline_layout_;
  d.bindings.push_back({1, sizeof(SkinVertex), VK_VERTEX_INPUT_RATE_VERTEX});
  d.attributes.push_back({3, 1, VK_FORMAT_R16G16B16A16_UINT, offsetof(SkinVertex, joints)});
  d.attributes.push_back({4, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(SkinVertex, weights)});
  // scene_skinned.vert's constants: 0 the variant, 1 the influences read per vertex.
  const std::array<VkSpecializationMapEntry, 2> entries{
      {{0, 0, sizeof(std::uint32_t)}, {1, sizeof(std::uint32_t), sizeof(std::int32_t)}}};
  for (std::uint32_t value = 0; value < kVariants; ++value) {
    const std::array<std::int32_t, 2> data{static_cast<std::int32_t>(value), influences_used_};
    const VkSpecializationInfo si{2, entries.data(), sizeof data, data.data()};
    d.vertex_constants = &si;
    pipelines_[value] = gpu::create_graphics_pipeline(dev, d);
  }
}

void SkinningResources::update(std::uint32_t slot, std::span<const glm::mat4> palette, bool dqs) {
  if (palette.empty()) palette = identity_;
  if (palette.size() != joints_)
    throw gpu::Error("skinned mesh: a palette of " + std::to_string(palette.size()) + " matrices for " +
                     std::to_string(joints_) + " joints");
  auto* out = reinterpret_cast<GpuJoint*>(static_cast<std::uint8_t*>(palette_.mapped) + region_ * slot);
  bool all_rigid = true;
  if (dqs) {
    // The dual quaternions once per joint here rather than per vertex in the shader.
    std::array<anim::DqsJoint, 64> chunk;
    for (std::size_t first = 0; first < palette.size(); first += chunk.size()) {
      const std::span<const glm::mat4> part =
          palette.subspan(first, std::min(chunk.size(), palette.size() - first));
      anim::dqs_joints(part, std::span(chunk).first(part.size()));
      for (std::size_t k = 0; k < part.size(); ++k) {
        const math::DualQuat& q = chunk[k].dq;
        put_rows(part[k], out[first + k]);
        out[first + k].real = glm::vec4(q.real.x, q.real.y, q.real.z, q.real.w);
        out[first + k].dual = glm::vec4(q.dual.x, q.dual.y, q.dual.z, q.dual.w);
        out[first + k].rigid = glm::vec4(chunk[k].rigid ? 1.0f : 0.0f, 0.0f, 0.0f, 0.0f);
        all_rigid = all_rigid && chunk[k].rigid;
      }
    }
  } else {
    for (std::size_t k = 0; k < palette.size(); ++k) put_rows(palette[k], out[k]);
  }
  slot_ = slot;
  dqs_variant_ = all_rigid ? kDqsVariant : kDqsFallbackVariant;
}

void SkinningResources::bind(VkCommandBuffer cmd, VkBuffer vertices, VkDeviceSize first_vertex_byte,
                             SkinMode mode) const {
  const std::uint32_t variant = mode == SkinMode::kDqs ? dqs_variant_ : kLbsVariant;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_[variant]);
  const VkBuffer buffers[] = {vertices, influences_.buffer};
  const VkDeviceSize offsets[] = {first_vertex_byte, 0};
  vkCmdBindVertexBuffers(cmd, 0, 2, buffers, offsets);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout_, 2, 1, &sets_[slot_], 0,
                          nullptr);
}

}  // namespace qs::render
