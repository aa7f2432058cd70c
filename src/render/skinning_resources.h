// The GPU side of a Scene's skinned mesh (issue 22): its joints + weights vertex buffer (binding 1 beside
// the scene's Vertex buffer at binding 0), the joint palette (one host-visible buffer with one region per
// frame in flight, each bound as a uniform texel buffer at set 2 through its own view and set) and the
// skinning pipelines, LBS and DQS (shaders/scene_skinned.vert, its specialization constants). The Renderer
// owns one when its scene has a skin; the palette itself comes from the app (anim's jobs), matrices only.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gpu/pipeline.h"
#include "gpu/resources.h"
#include "render/config.h"
#include "render/gpu_types.h"
#include "render/scene.h"

namespace qs::render {

class SkinningResources {
 public:
  // Uploads skin.influences (one per vertex of the mesh, joints below skin.joints: the loaders' contract;
  // checked again here) and makes kFramesInFlight palette regions of skin.joints joints each.
  // Throws gpu::Error when the counts disagree or skin.joints is 0 or above kMaxSkinJoints.
  SkinningResources(const gpu::Context& ctx, const SceneSkin& skin, std::size_t mesh_vertices);

  std::uint32_t mesh() const { return mesh_; }

  // The pipelines from the scene pipeline's description `scene` (its formats, samples, culling and
  // write mask), with set 2 (the palette) added to `sets` (the renderer's set 0 and 1 layouts) and
  // `push` the renderer's push constant range, so sets 0 and 1 stay bound across the switch.
  void create_pipelines(const gpu::PipelineDesc& scene, const std::filesystem::path& shader_dir,
                        std::span<const VkDescriptorSetLayout, 2> sets, const VkPushConstantRange& push);

  // Writes frame slot `slot`'s palette region: `palette` (skin.joints matrices; empty: the bind pose,
  // every joint the identity) and, with `dqs` (some view of the frame is DQS-skinned), each joint's unit
  // dual quaternion and rigid flag (anim::dqs_joints) beside it, so one region serves both pipelines.
  // The slot's previous frame must be complete (the renderer waits for its fence). Throws gpu::Error
  // when palette has another size.
  void update(std::uint32_t slot, std::span<const glm::mat4> palette, bool dqs);

  // Binds `mode`'s pipeline (DQS only after an update with dqs), the vertex buffers (binding 0:
  // `vertices` from the mesh's first vertex, so the draw's vertexOffset is 0; binding 1: the
  // influences) and set 2 at the last updated slot's region.
  void bind(VkCommandBuffer cmd, VkBuffer vertices, VkDeviceSize first_vertex_byte, SkinMode mode) const;

 private:
  VkDevice dev_ = VK_NULL_HANDLE;
  std::uint32_t mesh_ = 0, joints_ = 0;
  std::int32_t influences_used_ = 4;  // the shader's kInfluences: the mesh's most per vertex
  VkDeviceSize region_ = 0;           // bytes per frame slot, aligned for a texel buffer view's offset
  std::uint32_t slot_ = 0;
  // The vertex shader's variants (its constant kSkinMode): DQS without the per-vertex rigidity test for
  // a palette whose joints are all rigid (the common case; the test costs a branch per vertex).
  enum Variant : std::uint32_t { kLbsVariant, kDqsVariant, kDqsFallbackVariant, kVariants };
  std::uint32_t dqs_variant_ = kDqsVariant;  // the last update's DQS variant (with or without fallback)
  gpu::Buffer influences_;                   // SkinVertex per mesh vertex
  gpu::Buffer palette_;                      // kFramesInFlight regions of joints_ GpuJoint
  gpu::UniqueDescriptorSetLayout layout_;
  gpu::UniqueDescriptorPool pool_;
  std::array<gpu::UniqueBufferView, kFramesInFlight> views_;  // one texel view per frame slot
  std::array<VkDescriptorSet, kFramesInFlight> sets_{};       // freed with pool_
  gpu::UniquePipelineLayout pipeline_layout_;
  std::array<gpu::UniquePipeline, kVariants> pipelines_;
  std::vector<glm::mat4> identity_;  // the bind pose's palette
};

}  // namespace qs::render
