// Device memory in a few large blocks: one vkAllocateMemory per block (per memory type and lifetime),
// resources bound to aligned sub-ranges of it, instead of one allocation per buffer and image (the
// best-practices layer's small-allocation / small-dedicated-allocation warnings; drivers cap the
// number of allocations, e.g. 4096). Debian bookworm has no Vulkan Memory Allocator package, hence
// this small one. Placement is gpu/suballoc.h (pure logic, unit-tested on plain structs).
#pragma once

#include <array>
#include <cstdint>
#include <mutex>
#include <vector>

#include "gpu/handle.h"
#include "gpu/suballoc.h"

namespace qs::gpu {

// How long a resource lives, which decides its block: resources that come and go together share
// blocks, so a resize (targets) never fragments the blocks holding the scene.
enum class Lifetime : std::uint8_t {
  kStatic,   // made once at start-up and kept: geometry, materials, textures
  kTarget,   // attachments and their copies: remade on resize and MSAA changes
  kFrame,    // per-frame host-visible buffers: uniforms, object data, readback
  kStaging,  // start-up uploads, freed as soon as the copy is done
};
inline constexpr std::size_t kLifetimeCount = 4;

// Block size per lifetime, before the heap-size cap below. Resources larger than half a block get
// a block of their own (a "dedicated" one), which is freed with them.
inline constexpr std::array<VkDeviceSize, kLifetimeCount> kBlockBytes = {
    16u << 20,  // static: geometry, materials and textures of the skull scene share one
    32u << 20,  // targets: an 800x600 frame's attachments with 4x MSAA and the static cache
    8u << 20,   // per-frame: kFramesInFlight frames of uniforms, objects and readback
    16u << 20,  // staging: kept after start-up for reuse rather than freed and re-allocated
};
// A block never takes more than this share of its heap (1/8), so small heaps are not exhausted by
// the block sizes above.
inline constexpr VkDeviceSize kMaxBlockHeapFraction = 8;
// VK_EXT_memory_priority values: GPU-written attachments stay in video memory longest, uploads go first.
inline constexpr std::array<float, kLifetimeCount> kPriority = {0.75f, 1.0f, 0.5f, 0.0f};

struct MemoryRequest {
  VkMemoryRequirements requirements{};
  VkMemoryPropertyFlags required = 0;
  VkMemoryPropertyFlags preferred = 0;  // added when a memory type also has these (e.g. HOST_CACHED)
  Lifetime lifetime = Lifetime::kStatic;
  ResourceKind kind = ResourceKind::kLinear;
};

// Live blocks and sub-allocations (for --report and bench --json).
struct AllocatorStats {
  std::uint32_t blocks = 0;  // vkAllocateMemory calls alive
  std::uint32_t dedicated_blocks = 0;
  std::uint64_t block_bytes = 0;
  std::uint32_t allocations = 0;  // sub-ranges bound to resources
  std::uint64_t allocated_bytes = 0;
};

class Allocator;

// One sub-range of a block, returned to its allocator on destruction (move-only). Must not outlive
// the Allocator (resources are destroyed before the Context that owns it).
class Allocation {
 public:
  Allocation() = default;
  Allocation(Allocation&& o) noexcept { *this = std::move(o); }
  Allocation& operator=(Allocation&& o) noexcept;
  Allocation(const Allocation&) = delete;
  Allocation& operator=(const Allocation&) = delete;
  ~Allocation() { reset(); }
  void reset() noexcept;

  VkDeviceMemory memory() const { return memory_; }
  VkDeviceSize offset() const { return offset_; }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; }  // nullptr unless the request required HOST_VISIBLE

 private:
  friend class Allocator;
  Allocator* owner_ = nullptr;
  std::uint32_t block_ = 0;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize offset_ = 0;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

class Allocator {
 public:
  // memory_priority: VK_EXT_memory_priority is enabled on `device` (each block then carries kPriority).
  Allocator(VkPhysicalDevice physical, VkDevice device, bool memory_priority);
  Allocator(const Allocator&) = delete;
  Allocator& operator=(const Allocator&) = delete;
  ~Allocator() = default;

  // A sub-range that satisfies r (size, alignment, memory type bits, flags). Throws Error naming the
  // size, lifetime and heap when no memory type fits or the heap is exhausted (its size, not a
  // driver's overcommit, is the limit). Thread-safe.
  Allocation allocate(const MemoryRequest& r);
  AllocatorStats stats() const;

 private:
  struct Block {
    UniqueMemory memory;
    std::uint32_t type = 0;
    Lifetime lifetime = Lifetime::kStatic;
    bool dedicated = false;
    void* mapped = nullptr;  // the whole block, mapped on first host access; unmapped by vkFreeMemory
    BlockRanges ranges;
  };
  friend class Allocation;
  void release(std::uint32_t block, VkDeviceSize offset) noexcept;
  std::uint32_t memory_type(const MemoryRequest& r) const;
  std::uint32_t add_block(std::uint32_t type, Lifetime lifetime, VkDeviceSize size, bool dedicated);
  Allocation place(std::uint32_t block, VkDeviceSize offset, const MemoryRequest& r);

  VkDevice device_ = VK_NULL_HANDLE;
  VkPhysicalDeviceMemoryProperties props_{};
  VkDeviceSize granularity_ = 1;
  bool memory_priority_ = false;
  mutable std::mutex mutex_;
  std::vector<Block> blocks_;  // a freed dedicated block leaves an empty slot (capacity 0) for reuse
  std::vector<VkDeviceSize> heap_used_;
};

}  // namespace qs::gpu
