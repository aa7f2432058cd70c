// gpu::Unique: destroys exactly once, through the parent it was given, on scope exit, reset and
// move-assignment over it; moving transfers ownership; release() gives it up. Fake destroy functions
// record the calls, so no Vulkan device is needed.
#include <gtest/gtest.h>

#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "gpu/handle.h"

namespace {

using qs::gpu::Unique;

struct Call {
  VkDevice parent;
  VkFence handle;
  bool operator==(const Call&) const = default;
};
std::vector<Call> calls;
std::vector<VkInstance> root_calls;

void fake_destroy(VkDevice parent, VkFence handle, const VkAllocationCallbacks*) {
  calls.push_back({parent, handle});
}
void fake_destroy_root(VkInstance handle, const VkAllocationCallbacks*) {
  root_calls.push_back(handle);
}

using Fence = Unique<VkFence, fake_destroy>;
using Root = Unique<VkInstance, fake_destroy_root>;

// Distinct non-null fake handles (never dereferenced).
template <typename H>
H fake(std::uintptr_t n) {
  return reinterpret_cast<H>(n * 16);
}

class UniqueTest : public ::testing::Test {
 protected:
  void SetUp() override {
    calls.clear();
    root_calls.clear();
  }
  VkDevice dev = fake<VkDevice>(1), other = fake<VkDevice>(2);
  VkFence a = fake<VkFence>(3), b = fake<VkFence>(4);
};

TEST_F(UniqueTest, DestroysOnceWithItsParentAtScopeExit) {
  {
    Fence f(dev, a);
    EXPECT_EQ(f.get(), a);
    EXPECT_EQ(static_cast<VkFence>(f), a);
    EXPECT_EQ(*f.address(), a);
    EXPECT_TRUE(calls.empty());
  }
  EXPECT_EQ(calls, (std::vector<Call>{{dev, a}}));
}

TEST_F(UniqueTest, EmptyDestroysNothing) {
  { Fence f; }
  { Fence f(dev, VK_NULL_HANDLE); }
  EXPECT_TRUE(calls.empty());
}

TEST_F(UniqueTest, MoveTransfersOwnership) {
  Fence f(dev, a);
  Fence g(std::move(f));
  EXPECT_EQ(f.get(), VK_NULL_HANDLE);
  EXPECT_EQ(g.get(), a);
  f.reset();
  EXPECT_TRUE(calls.empty());
  g.reset();
  EXPECT_EQ(calls, (std::vector<Call>{{dev, a}}));
  g.reset();  // twice: nothing more
  EXPECT_EQ(calls.size(), 1u);
}

TEST_F(UniqueTest, MoveAssignDestroysTheOldHandleFirst) {
  Fence f(dev, a);
  Fence g(other, b);
  f = std::move(g);
  EXPECT_EQ(calls, (std::vector<Call>{{dev, a}}));
  EXPECT_EQ(f.get(), b);
  f = {};
  EXPECT_EQ(calls, (std::vector<Call>{{dev, a}, {other, b}}));  // b went with the parent it came with
}

TEST_F(UniqueTest, SelfMoveAssignKeepsTheHandle) {
  Fence f(dev, a);
  Fence& alias = f;
  f = std::move(alias);
  EXPECT_EQ(f.get(), a);
  EXPECT_TRUE(calls.empty());
}

TEST_F(UniqueTest, ReleaseGivesUpOwnership) {
  Fence f(dev, a);
  EXPECT_EQ(f.release(), a);
  EXPECT_EQ(f.get(), VK_NULL_HANDLE);
  f.reset();
  EXPECT_TRUE(calls.empty());
}

TEST_F(UniqueTest, MembersGoInReverseOrderOfDeclaration) {
  struct Holder {
    Fence first, second;
  };
  { Holder h{Fence(dev, a), Fence(dev, b)}; }
  EXPECT_EQ(calls, (std::vector<Call>{{dev, b}, {dev, a}}));
}

TEST_F(UniqueTest, HandlesWithoutParentAreDestroyedAlone) {
  const VkInstance i = fake<VkInstance>(5);
  { Root r(i); }
  EXPECT_EQ(root_calls, (std::vector<VkInstance>{i}));
}

static_assert(!std::is_copy_constructible_v<Fence> && !std::is_copy_assignable_v<Fence>);
static_assert(std::is_nothrow_move_constructible_v<Fence> && std::is_nothrow_move_assignable_v<Fence>);

}  // namespace
