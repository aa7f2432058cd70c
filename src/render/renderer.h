// Draws a Scene with kFramesInFlight frames in flight into its own colour + depth images and hands
// each frame to a Target. Frame resources follow Luna's FrameResource: each frame owns its command
// pool + buffer, fence, per-pass uniform buffer and per-object buffer; static objects are written
// only while their dirty count (initially kFramesInFlight) is above zero, the skull every frame.
// With the static-layer cache (render/static_layer.h) the static objects are drawn once per camera and
// each frame draws only the animated ones onto a copy of them.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "assets/image.h"
#include "gpu/resources.h"
#include "render/cell_cull.h"
#include "render/compare_grid.h"
#include "render/config.h"
#include "render/scene.h"
#include "render/skinning_resources.h"
#include "render/static_layer.h"
#include "render/target.h"

namespace qs::render {

struct RendererOptions {
  VkExtent2D extent{};     // the image size: every caller sets it (the CLI default is in app)
  std::uint32_t msaa = 1;  // clamped to what the device supports (1 or 4 on lavapipe)
  std::filesystem::path shader_dir;
  // false (--no-static-cache): every object is drawn every frame, the renderer before the cache, for
  // comparison. Both give the same bytes.
  bool static_cache = true;
};

// What changes per frame.
struct FrameInput {
  float time = 0.0f;               // animation time (pass data)
  glm::mat4 skull_world{1.0f};     // world matrix of every animated item
  std::uint64_t tag = 0;           // handed back to Target::completed for this frame
  const Camera* camera = nullptr;  // the window's moving camera; nullptr: the scene's fixed camera
  // Trilinear instead of anisotropic filtering: about half the frame time on lavapipe, a blurrier floor
  // far away. Only for the window while its camera moves; headless output never sets it.
  bool trilinear = false;
  // Compare mode (the interpolation lab, render/compare_grid.h): one grid cell per matrix, each cell the
  // whole scene from the same camera with the animated items placed by that matrix (skull_world is
  // unused). At most kMaxCells. Empty, or an image too small for the grid: one view of the whole image.
  std::span<const glm::mat4> cells{};
  // Where in the image the grid goes (grid_layout(area, n)); width 0: the whole image. The rest of the
  // image is the gap colour (the window's panels sit there).
  CellRect grid_area{};
  // With a skinned mesh (Scene::skin): its joint palette this frame, Scene::skin->joints matrices (world
  // x inverse bind, the mesh's space; empty: the bind pose), and how the vertex shader blends it. Every
  // compare cell shows the same pose.
  std::span<const glm::mat4> palette{};
  SkinMode skin = SkinMode::kLbs;
  // Compare mode's skinning per cell (cell_skins[i] for cells[i], --compare-skin's LBS | DQS); empty:
  // every cell in `skin`. Otherwise as many as cells.
  std::span<const SkinMode> cell_skins{};
};

// The first format of config.h's kDepthFormats that the device can render depth to and copy.
VkFormat pick_depth_format(const gpu::Context& ctx);

class Renderer {
 public:
  // `textures` are RGBA8 images in the order of scene.textures.
  Renderer(const gpu::Context& ctx, Scene scene, const std::vector<assets::Image>& textures,
           const RendererOptions& o);
  ~Renderer();  // waits for the device: frames may still be in flight
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Waits for the next frame slot (UINT64_MAX), reports its previous frame to target.completed, then
  // updates, records and submits this frame. Returns false if the target skipped the frame. Throws
  // gpu::Error, before anything is acquired, when in.cell_skins is neither empty nor one per cell.
  bool render_frame(Target& target, const FrameInput& in);
  // Waits for every frame still in flight, oldest first, and reports each to target.completed.
  void finish(Target& target);
  // Waits for the device and forgets the frames in flight without reporting them: for a caller whose
  // target goes away after an error. Never throws.
  void discard_in_flight() noexcept;
  // Window resize / MSAA toggle: finishes the frames in flight, then recreates the colour and depth
  // images at `extent` and, when the (clamped) sample count changes, the pipeline.
  void reconfigure(Target& target, VkExtent2D extent, std::uint32_t msaa);

  // CPU seconds of the last render_frame spent updating + recording + submitting (no waits).
  double last_cpu_seconds() const { return last_cpu_seconds_; }
  VkExtent2D extent() const { return extent_; }
  VkSampleCountFlagBits samples() const { return samples_; }
  std::uint64_t triangles_per_frame() const;
  // How the last render_frame drew (the static-layer cache's decision).
  FramePath last_path() const { return last_path_; }
  // Compare cells the last render_frame drew (0: one view of the whole image).
  std::size_t last_cells() const;
  const gpu::Image& color() const { return color_; }

 private:
  struct MeshRange {
    std::uint32_t first_index = 0, index_count = 0;
    std::int32_t vertex_offset = 0;
  };
  struct Frame {
    gpu::UniqueCommandPool pool;
    VkCommandBuffer cmd = VK_NULL_HANDLE;  // freed with the pool
    gpu::UniqueFence fence;                // signals when the last submission of this slot is done
    gpu::Buffer pass;                      // GpuPass, host visible
    gpu::Buffer objects;                   // GpuObject[kMaxObjects], host visible
    VkDescriptorSet set = VK_NULL_HANDLE;  // freed with the descriptor pool
    gpu::Buffer cell_indices;              // the compare cells' culled skull triangles, host visible
    bool pending = false;  // submitted and not yet reported as completed: only then is the fence waited on
    std::uint64_t tag = 0;
  };

  void create_targets();
  void create_geometry();
  void create_textures(const std::vector<assets::Image>& textures);
  void create_descriptors();
  void create_pipeline(const std::filesystem::path& shader_dir);
  void create_frames();
  // One dynamic-rendering pass: where it draws and whether it starts from the images' contents.
  // Where a frame draws its items: the whole image (cell == kWholeImage) or one compare cell, whose
  // animated items use their own object slots (cell_slot).
  static constexpr std::uint32_t kWholeImage = ~0u;
  struct View {
    VkRect2D rect{};
    std::uint32_t cell = kWholeImage;
  };
  // The views of the frame being recorded, from FrameInput::cells and grid_area (the whole image when
  // the area is empty or does not fit in it).
  void choose_views(std::size_t cells, const CellRect& area);
  std::uint32_t cell_slot(std::uint32_t cell, std::size_t animated_index) const;
  // Each cell's animated items culled for that cell (render/cell_cull.h) into f.cell_indices.
  void cull_cells(Frame& f, const FrameInput& in, const glm::mat4& view_proj);
  // Inside a pass that clears to kGapColour: each cell's background to the scene's clear colour.
  void clear_cells(VkCommandBuffer cmd) const;
  struct PassImages {
    VkImageView color = VK_NULL_HANDLE, resolve = VK_NULL_HANDLE, depth = VK_NULL_HANDLE;
    bool load = false;         // LOAD (a cached frame) or CLEAR
    bool store_color = false;  // colour and depth are kept only where they are read afterwards
    bool store_depth = false;
  };
  void create_sampler(bool anisotropic, gpu::UniqueSampler& out);
  // Writes the frame's pass and object data; returns what the static pixels depend on.
  StaticKey update(Frame& f, const FrameInput& in);
  void record(Frame& f, std::uint32_t slot, Target& target, FramePath path, bool trilinear);
  void begin_images(VkCommandBuffer cmd);
  PassImages frame_pass(bool load) const;
  void begin_rendering(VkCommandBuffer cmd, const PassImages& p);
  // The pipeline, geometry and frame set, bound once per command buffer.
  void bind_scene(VkCommandBuffer cmd, const Frame& f);
  // order_[first, last) in every view of the frame: static objects first, then the animated ones.
  void draw_items(VkCommandBuffer cmd, std::size_t first, std::size_t last, bool trilinear);
  // Before item `it`'s draw in a view skinned by `mode`: the skinned pipeline of that mode or the scene
  // pipeline, and their vertex buffers, when it needs another one than bound_ says is bound. Returns the
  // draw's vertexOffset.
  std::int32_t bind_for(VkCommandBuffer cmd, const RenderItem& it, SkinMode mode);
  // The skinning of view `v` this frame (FrameInput::cell_skins, else skin).
  SkinMode view_skin(const View& v) const;
  void draw_static_layer(VkCommandBuffer cmd, bool trilinear);
  void load_static_layer(VkCommandBuffer cmd);
  void submit(Frame& f, std::uint32_t slot, Target& target);
  // Waits for the slot's submission, if any, and hands it to target.completed.
  void complete(Frame& f, std::uint32_t slot, Target& target);

  const gpu::Context& ctx_;
  Scene scene_;
  std::vector<int> dirty_;  // per item: frames whose object data still has to be written
  // Items static first, animated last (so the cached and the one-pass frame draw in the same order),
  // each group sorted by texture (fewer descriptor binds); order_[first_animated_..] are animated.
  std::vector<std::uint32_t> order_;
  std::size_t first_animated_ = 0;
  VkExtent2D extent_{};
  VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
  VkFormat depth_format_ = VK_FORMAT_UNDEFINED;  // pick_depth_format
  bool static_cache_ = true;
  FramePath last_path_ = FramePath::kDirect;
  std::vector<View> views_;  // this frame's (choose_views)
  // This frame's culled triangles of animated item k in cell c: culled_[cell_slot(c, k) - items], in
  // culled_buffer_ (its slot's cell_indices); empty outside compare mode.
  struct IndexRange {
    std::uint32_t first = 0, count = 0;
  };
  std::vector<IndexRange> culled_;
  VkBuffer culled_buffer_ = VK_NULL_HANDLE;
  std::vector<std::uint32_t> culled_indices_;  // scratch, kept for its capacity
  CullScratch cull_scratch_;                   // the cull's per-vertex arrays, likewise

  // Members are destroyed in reverse order: frames first, the images last (after ~Renderer idled the
  // device).
  gpu::Image color_;       // single-sampled result the target reads
  gpu::Image color_msaa_;  // only when samples_ > 1; resolved into color_
  gpu::Image depth_;
  std::optional<StaticLayer> static_;  // with the static-layer cache
  gpu::Buffer vertices_, indices_, materials_;
  std::vector<MeshRange> ranges_;
  std::vector<gpu::Image> textures_;
  gpu::UniqueSampler sampler_;            // anisotropic where the device has it (Luna's diffuse sampler)
  gpu::UniqueSampler trilinear_sampler_;  // FrameInput::trilinear, and every 1x1 texture
  gpu::UniqueDescriptorSetLayout frame_layout_, texture_layout_;
  gpu::UniqueDescriptorPool pool_;
  std::vector<VkDescriptorSet> texture_sets_;            // per texture, with sampler_
  std::vector<VkDescriptorSet> trilinear_texture_sets_;  // per texture, with trilinear_sampler_
  gpu::UniquePipelineLayout pipeline_layout_;
  gpu::UniquePipeline pipeline_;
  std::array<Frame, kFramesInFlight> frames_{};
  std::optional<SkinningResources> skin_;  // with Scene::skin
  // What bind_for last bound: the scene pipeline, or the skinned one of a mode.
  enum class Bound { kScene, kLbs, kDqs };
  Bound bound_ = Bound::kScene;
  SkinMode skin_mode_ = SkinMode::kLbs;  // this frame's FrameInput::skin
  std::vector<SkinMode> cell_skins_;     // this frame's FrameInput::cell_skins
  std::filesystem::path shader_dir_;     // kept for reconfigure()
  std::uint64_t frame_number_ = 0;       // frames submitted so far; slot = frame_number_ % kFramesInFlight
  double last_cpu_seconds_ = 0.0;
};

}  // namespace qs::render
