// Where a resource goes inside one memory block: pure placement logic on plain structs (no Vulkan
// calls), so alignment, bufferImageGranularity and exhaustion are unit-tested without a device. The
// Vulkan side (blocks, vkAllocateMemory, binding) is gpu/allocator.h.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace qs::gpu {

// Buffers and linear images are "linear"; optimal-tiling images are "optimal". Two resources of
// different kinds must not share a page of bufferImageGranularity bytes (Vulkan spec, "Buffer-Image
// Granularity"); two of the same kind may.
enum class ResourceKind : std::uint8_t { kLinear, kOptimal };

struct SubRange {
  std::uint64_t offset = 0;
  std::uint64_t size = 0;
  ResourceKind kind = ResourceKind::kLinear;
};

// The used ranges of one block, sorted by offset and never overlapping.
struct BlockRanges {
  std::uint64_t capacity = 0;
  std::vector<SubRange> used;
};

// What a placement asks for. alignment and granularity are powers of two (Vulkan guarantees both);
// size > 0.
struct PlaceRequest {
  std::uint64_t size = 0;
  std::uint64_t alignment = 1;
  ResourceKind kind = ResourceKind::kLinear;
  std::uint64_t granularity = 1;  // VkPhysicalDeviceLimits::bufferImageGranularity
};

// The lowest offset where `r` fits in `b` (first fit: aligned, and a granularity page away from any
// neighbour of the other kind), or nullopt when no gap is large enough.
std::optional<std::uint64_t> find_place(const BlockRanges& b, const PlaceRequest& r);
// Records a range find_place returned (kept sorted).
void insert_range(BlockRanges& b, const SubRange& range);
// Forgets the range that starts at `offset`; false when there is none (a double free).
bool erase_range(BlockRanges& b, std::uint64_t offset);
// Bytes in use (the sum of the ranges' sizes, padding excluded).
std::uint64_t used_bytes(const BlockRanges& b);

}  // namespace qs::gpu
