#include "gpu/allocator.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>

#include "gpu/vk.h"

namespace qs::gpu {
namespace {

const char* lifetime_name(Lifetime l) {
  switch (l) {
    case Lifetime::kStatic:
      return "static";
    case Lifetime::kTarget:
      return "target";
    case Lifetime::kFrame:
      return "per-frame";
    case Lifetime::kStaging:
      return "staging";
  }
  return "?";
}

}  // namespace

Allocation& Allocation::operator=(Allocation&& o) noexcept {
  if (this != &o) {
    reset();
    owner_ = std::exchange(o.owner_, nullptr);
    block_ = o.block_;
    memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
    offset_ = o.offset_;
    size_ = o.size_;
    mapped_ = std::exchange(o.mapped_, nullptr);
  }
  return *this;
}

void Allocation::reset() noexcept {
  if (owner_) owner_->release(block_, offset_);
  owner_ = nullptr;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
}

Allocator::Allocator(VkPhysicalDevice physical, VkDevice device, bool memory_priority)
    : device_(device), memory_priority_(memory_priority) {
  vkGetPhysicalDeviceMemoryProperties(physical, &props_);
  VkPhysicalDeviceProperties p{};
  vkGetPhysicalDeviceProperties(physical, &p);
  granularity_ = std::max<VkDeviceSize>(p.limits.bufferImageGranularity, 1);
  heap_used_.assign(props_.memoryHeapCount, 0);
}

// The first type allowed by the resource that has required + preferred, else required alone.
std::uint32_t Allocator::memory_type(const MemoryRequest& r) const {
  for (const VkMemoryPropertyFlags want : {r.required | r.preferred, r.required})
    for (std::uint32_t i = 0; i < props_.memoryTypeCount; ++i)
      if ((r.requirements.memoryTypeBits & (1u << i)) && (props_.memoryTypes[i].propertyFlags & want) == want)
        return i;
  throw Error("no Vulkan memory type with the required properties for a " +
              std::to_string(r.requirements.size) + "-byte " + lifetime_name(r.lifetime) + " resource");
}

std::uint32_t Allocator::add_block(std::uint32_t type, Lifetime lifetime, VkDeviceSize size, bool dedicated) {
  const std::uint32_t heap = props_.memoryTypes[type].heapIndex;
  const VkDeviceSize heap_size = props_.memoryHeaps[heap].size;
  if (size > heap_size || heap_used_[heap] > heap_size - size)
    throw Error("out of GPU memory: a " + std::to_string(size) + "-byte block for " +
                lifetime_name(lifetime) + " resources does not fit in memory heap " + std::to_string(heap) +
                " (" + std::to_string(heap_used_[heap]) + " of " + std::to_string(heap_size) +
                " bytes in use)");
  const VkMemoryPriorityAllocateInfoEXT priority{.sType = VK_STRUCTURE_TYPE_MEMORY_PRIORITY_ALLOCATE_INFO_EXT,
                                                 .priority = kPriority[static_cast<std::size_t>(lifetime)]};
  const VkMemoryAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                                .pNext = memory_priority_ ? &priority : nullptr,
                                .allocationSize = size,
                                .memoryTypeIndex = type};
  VkDeviceMemory mem = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateMemory(device_, &ai, nullptr, &mem));
  heap_used_[heap] += size;
  Block b{.memory = {device_, mem}, .type = type, .lifetime = lifetime, .dedicated = dedicated};
  b.ranges.capacity = size;
  const auto empty = std::find_if(blocks_.begin(), blocks_.end(),
                                  [](const Block& x) { return x.memory.get() == VK_NULL_HANDLE; });
  if (empty != blocks_.end()) {
    *empty = std::move(b);
    return static_cast<std::uint32_t>(empty - blocks_.begin());
  }
  blocks_.push_back(std::move(b));
  return static_cast<std::uint32_t>(blocks_.size() - 1);
}

Allocation Allocator::place(std::uint32_t block, VkDeviceSize offset, const MemoryRequest& r) {
  Block& b = blocks_[block];
  insert_range(b.ranges, {offset, r.requirements.size, r.kind});
  const bool host = (r.required & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) != 0;
  if (host && !b.mapped) VK_CHECK(vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
  Allocation a;
  a.owner_ = this;
  a.block_ = block;
  a.memory_ = b.memory;
  a.offset_ = offset;
  a.size_ = r.requirements.size;
  a.mapped_ = host ? static_cast<std::byte*>(b.mapped) + offset : nullptr;
  return a;
}

Allocation Allocator::allocate(const MemoryRequest& r) {
  if (r.requirements.size == 0) throw Error("a zero-byte memory allocation was asked for");
  const std::lock_guard lock(mutex_);
  const std::uint32_t type = memory_type(r);
  const PlaceRequest pr{r.requirements.size, r.requirements.alignment, r.kind, granularity_};
  const std::size_t life = static_cast<std::size_t>(r.lifetime);
  const VkDeviceSize heap_size = props_.memoryHeaps[props_.memoryTypes[type].heapIndex].size;
  const VkDeviceSize block_size = std::min(kBlockBytes[life], heap_size / kMaxBlockHeapFraction);
  if (r.requirements.size > block_size / 2) {
    const std::uint32_t block = add_block(type, r.lifetime, r.requirements.size, true);
    return place(block, 0, r);
  }
  for (std::uint32_t i = 0; i < blocks_.size(); ++i) {
    const Block& b = blocks_[i];
    if (b.memory.get() == VK_NULL_HANDLE || b.dedicated || b.type != type || b.lifetime != r.lifetime)
      continue;
    if (const std::optional<VkDeviceSize> at = find_place(b.ranges, pr)) return place(i, *at, r);
  }
  const std::uint32_t block = add_block(type, r.lifetime, block_size, false);
  return place(block, *find_place(blocks_[block].ranges, pr), r);
}

void Allocator::release(std::uint32_t block, VkDeviceSize offset) noexcept {
  const std::lock_guard lock(mutex_);
  Block& b = blocks_[block];
  erase_range(b.ranges, offset);
  // Shared blocks stay for the next resource of their lifetime (freeing and re-allocating the same
  // size is what NVIDIA's ReuseAllocations check warns about); a dedicated one goes with its resource.
  if (b.dedicated && b.ranges.used.empty()) {
    heap_used_[props_.memoryTypes[b.type].heapIndex] -= b.ranges.capacity;
    b = Block{};
  }
}

AllocatorStats Allocator::stats() const {
  const std::lock_guard lock(mutex_);
  AllocatorStats s;
  for (const Block& b : blocks_) {
    if (b.memory.get() == VK_NULL_HANDLE) continue;
    ++s.blocks;
    s.dedicated_blocks += b.dedicated ? 1 : 0;
    s.block_bytes += b.ranges.capacity;
    s.allocations += static_cast<std::uint32_t>(b.ranges.used.size());
    s.allocated_bytes += used_bytes(b.ranges);
  }
  return s;
}

}  // namespace qs::gpu
