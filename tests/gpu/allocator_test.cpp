// The block allocator (gpu/allocator.h) on lavapipe: small resources share one block per lifetime at
// aligned, non-overlapping offsets; large ones get their own block, freed with them; an impossible
// request is a clear error; everything is returned; the best-practices layer has nothing to say.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "gpu/context.h"
#include "gpu/resources.h"

namespace {

using namespace qs;

constexpr VkMemoryPropertyFlags kHost =
    VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

TEST(Allocator, SmallBuffersShareOneBlockAtAlignedDisjointOffsets) {
  gpu::Context ctx({.validate = true, .best_practices = true});
  const gpu::AllocatorStats before = ctx.allocator().stats();
  std::vector<gpu::Buffer> buffers;
  for (int i = 0; i < 20; ++i)
    buffers.push_back(gpu::create_buffer(ctx, 1000 + 100 * i, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, kHost));
  const gpu::AllocatorStats s = ctx.allocator().stats();
  EXPECT_EQ(s.blocks - before.blocks, 1u);
  EXPECT_EQ(s.allocations - before.allocations, 20u);
  const VkDeviceSize align = ctx.properties().limits.minUniformBufferOffsetAlignment;
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    const gpu::Allocation& a = buffers[i].memory;
    EXPECT_EQ(a.memory(), buffers[0].memory.memory());
    EXPECT_EQ(a.offset() % align, 0u);
    EXPECT_EQ(buffers[i].mapped, static_cast<void*>(static_cast<std::byte*>(buffers[0].mapped) +
                                                    (a.offset() - buffers[0].memory.offset())));
    for (std::size_t j = 0; j < i; ++j) {
      const gpu::Allocation& b = buffers[j].memory;
      EXPECT_TRUE(a.offset() >= b.offset() + b.size() || b.offset() >= a.offset() + a.size())
          << i << " " << j;
    }
  }
  buffers.clear();
  EXPECT_EQ(ctx.allocator().stats().allocations, before.allocations);
  EXPECT_EQ(ctx.allocator().stats().blocks, s.blocks);  // a shared block stays for reuse
  EXPECT_EQ(ctx.validation_messages(), 0u);
}

TEST(Allocator, LargeImageGetsItsOwnBlockWhichGoesWithIt) {
  gpu::Context ctx({.validate = true, .best_practices = true});
  const gpu::AllocatorStats before = ctx.allocator().stats();
  {
    const gpu::Image big = gpu::create_image(
        ctx, {.extent = {4096, 4096}, .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT});  // 64 MiB
    const gpu::AllocatorStats s = ctx.allocator().stats();
    EXPECT_EQ(s.dedicated_blocks - before.dedicated_blocks, 1u);
    EXPECT_EQ(big.memory.offset(), 0u);
  }
  const gpu::AllocatorStats after = ctx.allocator().stats();
  EXPECT_EQ(after.blocks, before.blocks);
  EXPECT_EQ(after.block_bytes, before.block_bytes);
  EXPECT_EQ(ctx.validation_messages(), 0u);
}

TEST(Allocator, ImagesAndBuffersInOneBlockKeepTheGranularity) {
  gpu::Context ctx({.validate = true, .best_practices = true});
  const VkDeviceSize g = std::max<VkDeviceSize>(ctx.properties().limits.bufferImageGranularity, 1);
  // Static lifetime for both: a buffer (linear) between two textures (optimal) in one block.
  const std::uint8_t texel[4 * 16] = {};
  const gpu::Image t1 = gpu::create_texture(ctx, 4, 4, texel);
  const gpu::Buffer buf =
      gpu::create_static_buffer(ctx, texel, sizeof texel, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  const gpu::Image t2 = gpu::create_texture(ctx, 4, 4, texel);
  ASSERT_EQ(t1.memory.memory(), buf.memory.memory());
  ASSERT_EQ(t2.memory.memory(), buf.memory.memory());
  const auto page = [&](VkDeviceSize at) { return at / g; };
  for (const gpu::Image* t : {&t1, &t2}) {
    const gpu::Allocation& a = t->memory;
    const gpu::Allocation& b = buf.memory;
    if (a.offset() < b.offset())
      EXPECT_LT(page(a.offset() + a.size() - 1), page(b.offset()));
    else
      EXPECT_LT(page(b.offset() + b.size() - 1), page(a.offset()));
  }
  EXPECT_EQ(ctx.validation_messages(), 0u);
}

TEST(Allocator, ImpossibleRequestIsAClearError) {
  gpu::Context ctx({});
  VkPhysicalDeviceMemoryProperties mp{};
  vkGetPhysicalDeviceMemoryProperties(ctx.physical(), &mp);
  const VkDeviceSize heap = mp.memoryHeaps[mp.memoryTypes[0].heapIndex].size;
  const gpu::MemoryRequest r{.requirements = {.size = heap + 1, .alignment = 256, .memoryTypeBits = 1u},
                             .lifetime = gpu::Lifetime::kTarget};
  try {
    (void)ctx.allocator().allocate(r);
    FAIL() << "no error";
  } catch (const gpu::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("out of GPU memory: a " + std::to_string(heap + 1) + "-byte block for target"),
              std::string::npos)
        << what;
  }
  const gpu::MemoryRequest none{.requirements = {.size = 64, .alignment = 1, .memoryTypeBits = 0u}};
  EXPECT_THROW((void)ctx.allocator().allocate(none), gpu::Error);
  EXPECT_EQ(ctx.allocator().stats().allocations, 0u);
}

}  // namespace
