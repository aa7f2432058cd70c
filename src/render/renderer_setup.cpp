// The Renderer's one-time setup (see renderer.h): textures and samplers, descriptor set layouts, pool
// and sets, the graphics pipeline, and each frame slot's command buffer, fence and buffers.
#include <algorithm>
#include <cstring>

#include "gpu/pipeline.h"
#include "render/gpu_types.h"
#include "render/renderer.h"

namespace qs::render {

void Renderer::create_textures(const std::vector<assets::Image>& textures) {
  for (const assets::Image& img : textures) {
    if (img.rgba.size() != std::size_t(img.width) * img.height * 4 || img.width == 0)
      throw gpu::Error("texture image is empty or not RGBA8");
    textures_.push_back(gpu::create_texture(ctx_, img.width, img.height, img.rgba.data()));
  }
  create_sampler(ctx_.features().samplerAnisotropy, sampler_);
  create_sampler(false, trilinear_sampler_);
}

void Renderer::create_sampler(bool aniso, gpu::UniqueSampler& out) {
  const VkSamplerCreateInfo si{
      .sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
      .magFilter = VK_FILTER_LINEAR,
      .minFilter = VK_FILTER_LINEAR,
      .mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR,
      .addressModeU = VK_SAMPLER_ADDRESS_MODE_REPEAT,
      .addressModeV = VK_SAMPLER_ADDRESS_MODE_REPEAT,
      .addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT,
      .anisotropyEnable = aniso ? VK_TRUE : VK_FALSE,
      .maxAnisotropy = aniso ? std::min(kMaxAnisotropy, ctx_.properties().limits.maxSamplerAnisotropy) : 1.0f,
      .maxLod = VK_LOD_CLAMP_NONE};
  VkSampler sampler = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSampler(ctx_.device(), &si, nullptr, &sampler));
  out = {ctx_.device(), sampler};
}

namespace {
gpu::UniqueDescriptorSetLayout create_set_layout(VkDevice dev, const VkDescriptorSetLayoutBinding* bindings,
                                                 std::uint32_t count) {
  const VkDescriptorSetLayoutCreateInfo li{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                           .bindingCount = count,
                                           .pBindings = bindings};
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(dev, &li, nullptr, &layout));
  return {dev, layout};
}

VkDescriptorSet allocate_set(VkDevice dev, VkDescriptorPool pool, VkDescriptorSetLayout layout) {
  const VkDescriptorSetAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                       .descriptorPool = pool,
                                       .descriptorSetCount = 1,
                                       .pSetLayouts = &layout};
  VkDescriptorSet set = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateDescriptorSets(dev, &ai, &set));
  return set;
}

VkDescriptorSet texture_set(VkDevice dev, VkDescriptorPool pool, VkDescriptorSetLayout layout,
                            VkSampler sampler, VkImageView view) {
  const VkDescriptorSet set = allocate_set(dev, pool, layout);
  const VkDescriptorImageInfo ii{sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  const VkWriteDescriptorSet w{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                               .dstSet = set,
                               .descriptorCount = 1,
                               .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                               .pImageInfo = &ii};
  vkUpdateDescriptorSets(dev, 1, &w, 0, nullptr);
  return set;
}
}  // namespace

void Renderer::create_descriptors() {
  const VkDevice dev = ctx_.device();
  const VkShaderStageFlags vf = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  const VkDescriptorSetLayoutBinding frame_bindings[] = {
      {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, vf, nullptr},
      {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, vf, nullptr},
      {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, vf, nullptr}};
  frame_layout_ = create_set_layout(dev, frame_bindings, 3);
  const VkDescriptorSetLayoutBinding tex_binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                                 VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  texture_layout_ = create_set_layout(dev, &tex_binding, 1);

  const std::uint32_t ntex = static_cast<std::uint32_t>(textures_.size());
  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFramesInFlight},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 * kFramesInFlight},
                                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * ntex}};
  const VkDescriptorPoolCreateInfo pi{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                      .maxSets = kFramesInFlight + 2 * ntex,
                                      .poolSizeCount = 3,
                                      .pPoolSizes = sizes};
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(dev, &pi, nullptr, &pool));
  pool_ = {dev, pool};
  for (const gpu::Image& t : textures_) {
    // A 1x1 texture is a constant: every filter returns its texel, and the anisotropic one costs most.
    const bool constant = t.extent.width == 1 && t.extent.height == 1;
    texture_sets_.push_back(
        texture_set(dev, pool_, texture_layout_, constant ? trilinear_sampler_ : sampler_, t.view));
    trilinear_texture_sets_.push_back(texture_set(dev, pool_, texture_layout_, trilinear_sampler_, t.view));
  }
}

void Renderer::create_pipeline(const std::filesystem::path& shader_dir) {
  const VkDevice dev = ctx_.device();
  const VkDescriptorSetLayout layouts[] = {frame_layout_, texture_layout_};
  const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                 sizeof(std::uint32_t)};
  const VkPipelineLayoutCreateInfo li{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                      .setLayoutCount = 2,
                                      .pSetLayouts = layouts,
                                      .pushConstantRangeCount = 1,
                                      .pPushConstantRanges = &push};
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(dev, &li, nullptr, &layout));
  pipeline_layout_ = {dev, layout};
  const gpu::UniqueShaderModule vertex = gpu::load_shader(dev, shader_dir / "scene.vert.spv");
  const gpu::UniqueShaderModule fragment = gpu::load_shader(dev, shader_dir / "scene.frag.spv");
  gpu::PipelineDesc d;
  d.vertex = vertex;
  d.fragment = fragment;
  d.layout = pipeline_layout_;
  d.bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
                  {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
                  {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)}};
  d.color_format = kColorFormat;
  d.depth_format = depth_format_;
  d.samples = samples_;
  d.cull = VK_CULL_MODE_BACK_BIT;
  d.front_face = VK_FRONT_FACE_CLOCKWISE;  // see projection_matrix in scene.h
  // The shader writes alpha 1; with an opaque clear colour every pixel's alpha is 1 without writing it.
  if (scene_.clear_color.a == 1.0f)
    d.color_write_mask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT;
  pipeline_ = gpu::create_graphics_pipeline(dev, d);
  if (skin_) skin_->create_pipelines(d, shader_dir, std::span<const VkDescriptorSetLayout, 2>(layouts), push);
}

void Renderer::create_frames() {
  const VkDevice dev = ctx_.device();
  const VkMemoryPropertyFlags host =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  for (Frame& f : frames_) {
    f.pool = gpu::create_command_pool(dev, ctx_.queue_family(), VK_COMMAND_POOL_CREATE_TRANSIENT_BIT);
    const VkCommandBufferAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                         .commandPool = f.pool,
                                         .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                         .commandBufferCount = 1};
    VK_CHECK(vkAllocateCommandBuffers(dev, &ai, &f.cmd));
    f.fence = gpu::create_fence(dev, false);
    f.pass = gpu::create_buffer(ctx_, sizeof(GpuPass), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, host);
    f.objects =
        gpu::create_buffer(ctx_, sizeof(GpuObject) * kMaxObjects, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, host);
    std::memset(f.objects.mapped, 0, f.objects.size);
    f.set = allocate_set(dev, pool_, frame_layout_);
    const VkDescriptorBufferInfo bi[] = {{f.pass.buffer, 0, VK_WHOLE_SIZE},
                                         {f.objects.buffer, 0, VK_WHOLE_SIZE},
                                         {materials_.buffer, 0, VK_WHOLE_SIZE}};
    VkWriteDescriptorSet w[3];
    for (std::uint32_t i = 0; i < 3; ++i)
      w[i] = {
          .sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
          .dstSet = f.set,
          .dstBinding = i,
          .descriptorCount = 1,
          .descriptorType = i == 0 ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
          .pBufferInfo = &bi[i]};
    vkUpdateDescriptorSets(dev, 3, w, 0, nullptr);
  }
}

}  // namespace qs::render
