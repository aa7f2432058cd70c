#include "gpu/pipeline.h"

#include <fstream>
#include <iterator>

namespace qs::gpu {

UniqueShaderModule load_shader(VkDevice device, const std::filesystem::path& spv) {
  std::ifstream in(spv, std::ios::binary);
  if (!in) throw Error(spv.string() + ": cannot open shader (was the build's qs_shaders target run?)");
  const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (bytes.size() < 20 || bytes.size() % 4 != 0) throw Error(spv.string() + ": not a SPIR-V module");
  std::vector<std::uint32_t> words(bytes.size() / 4);
  std::copy(bytes.begin(), bytes.end(), reinterpret_cast<char*>(words.data()));
  if (words[0] != 0x07230203u) throw Error(spv.string() + ": not a SPIR-V module (bad magic number)");
  VkShaderModuleCreateInfo ci{
      .sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO, .codeSize = bytes.size(), .pCode = words.data()};
  VkShaderModule m = VK_NULL_HANDLE;
  VK_CHECK(vkCreateShaderModule(device, &ci, nullptr, &m));
  return {device, m};
}

namespace {
// The pipeline states that point to nothing else.
struct FixedStates {
  VkPipelineInputAssemblyStateCreateInfo ia;
  VkPipelineViewportStateCreateInfo vp;
  VkPipelineRasterizationStateCreateInfo rs;
  VkPipelineMultisampleStateCreateInfo ms;
  VkPipelineDepthStencilStateCreateInfo ds;
};

FixedStates fixed_states(const PipelineDesc& d) {
  FixedStates f;
  f.ia = {.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
          .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST};
  f.vp = {
      .sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO, .viewportCount = 1, .scissorCount = 1};
  f.rs = {.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
          .polygonMode = VK_POLYGON_MODE_FILL,
          .cullMode = d.cull,
          .frontFace = d.front_face,
          .lineWidth = 1.0f};
  f.ms = {.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
          .rasterizationSamples = d.samples};
  f.ds = {.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
          .depthTestEnable = VK_TRUE,
          .depthWriteEnable = VK_TRUE,
          .depthCompareOp = VK_COMPARE_OP_LESS};
  return f;
}
}  // namespace

UniquePipeline create_graphics_pipeline(VkDevice device, const PipelineDesc& d) {
  const VkPipelineShaderStageCreateInfo stages[] = {
      {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
       .stage = VK_SHADER_STAGE_VERTEX_BIT,
       .module = d.vertex,
       .pName = "main",
       .pSpecializationInfo = d.vertex_constants},
      {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
       .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
       .module = d.fragment,
       .pName = "main"}};
  VkPipelineVertexInputStateCreateInfo vi{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
      .vertexBindingDescriptionCount = static_cast<std::uint32_t>(d.bindings.size()),
      .pVertexBindingDescriptions = d.bindings.data(),
      .vertexAttributeDescriptionCount = static_cast<std::uint32_t>(d.attributes.size()),
      .pVertexAttributeDescriptions = d.attributes.data()};
  const FixedStates fixed = fixed_states(d);
  VkPipelineColorBlendAttachmentState att{.blendEnable = VK_FALSE, .colorWriteMask = d.color_write_mask};
  VkPipelineColorBlendStateCreateInfo cb{.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
                                         .attachmentCount = 1,
                                         .pAttachments = &att};
  const VkDynamicState dyn[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dy{.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
                                      .dynamicStateCount = 2,
                                      .pDynamicStates = dyn};
  VkPipelineRenderingCreateInfo ri{.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
                                   .colorAttachmentCount = 1,
                                   .pColorAttachmentFormats = &d.color_format,
                                   .depthAttachmentFormat = d.depth_format};
  VkGraphicsPipelineCreateInfo ci{.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                  .pNext = &ri,
                                  .stageCount = 2,
                                  .pStages = stages,
                                  .pVertexInputState = &vi,
                                  .pInputAssemblyState = &fixed.ia,
                                  .pViewportState = &fixed.vp,
                                  .pRasterizationState = &fixed.rs,
                                  .pMultisampleState = &fixed.ms,
                                  .pDepthStencilState = &fixed.ds,
                                  .pColorBlendState = &cb,
                                  .pDynamicState = &dy,
                                  .layout = d.layout};
  VkPipeline p = VK_NULL_HANDLE;
  VK_CHECK(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &ci, nullptr, &p));
  return {device, p};
}

}  // namespace qs::gpu
