#include "kernel/inline_function.hpp"

#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <memory>
#include <type_traits>
#include <utility>

namespace vertisim::kernel {
namespace {

using VoidFn = InlineFunction<void()>;

static_assert(sizeof(VoidFn) == 64, "one cache line per stored event callable");
static_assert(std::is_nothrow_move_constructible_v<VoidFn>);
static_assert(std::is_nothrow_move_assignable_v<VoidFn>);
static_assert(!std::is_copy_constructible_v<VoidFn>);
static_assert(!std::is_copy_assignable_v<VoidFn>);

int add(int a, int b) {
  return a + b;
}

TEST(KernelInlineFunction, CallsLambdasAndFunctionPointers) {
  int calls = 0;
  VoidFn f = [&calls] { ++calls; };
  ASSERT_TRUE(f);
  f();
  f();
  EXPECT_EQ(calls, 2);

  InlineFunction<int(int, int)> g = &add;
  EXPECT_EQ(g(2, 3), 5);
  InlineFunction<int(int, int)> h = [](int a, int b) { return a * b; };
  EXPECT_EQ(h(2, 3), 6);
}

TEST(KernelInlineFunction, EmptyStatesAndCallingEmptyThrows) {
  VoidFn empty;
  EXPECT_FALSE(empty);
  EXPECT_THROW(empty(), std::bad_function_call);
  VoidFn from_null = nullptr;
  EXPECT_FALSE(from_null);
  void (*null_ptr)() = nullptr;
  VoidFn from_null_ptr = null_ptr;
  EXPECT_FALSE(from_null_ptr);
}

TEST(KernelInlineFunction, MutableStateAndMoveOnlyCaptures) {
  InlineFunction<int()> counter = [n = 0]() mutable { return ++n; };
  EXPECT_EQ(counter(), 1);
  EXPECT_EQ(counter(), 2);

  auto owned = std::make_unique<int>(41);
  InlineFunction<int()> f = [p = std::move(owned)] { return *p + 1; };
  EXPECT_EQ(f(), 42);
  InlineFunction<int()> g = std::move(f);
  EXPECT_FALSE(f);  // NOLINT(bugprone-use-after-move): moved-from is documented to be empty
  EXPECT_EQ(g(), 42);
}

TEST(KernelInlineFunction, FillsTheWholeBuffer) {
  std::array<unsigned char, 48> bytes{};
  bytes.back() = 7;
  InlineFunction<int()> f = [bytes] { return static_cast<int>(bytes.back()); };
  InlineFunction<int()> g = std::move(f);
  EXPECT_EQ(g(), 7);
}

struct Tracker {
  int* live;
  explicit Tracker(int* l) : live(l) { ++*live; }
  Tracker(Tracker&& o) noexcept : live(o.live) { ++*live; }
  Tracker(const Tracker&) = delete;
  ~Tracker() { --*live; }
  void operator()() const {}
};

TEST(KernelInlineFunction, DestroysNonTrivialTargetsExactlyOnce) {
  int live = 0;
  {
    VoidFn f = Tracker(&live);
    EXPECT_EQ(live, 1);
    VoidFn g = std::move(f);
    EXPECT_EQ(live, 1);
    VoidFn h;
    h = std::move(g);
    EXPECT_EQ(live, 1);
    h = nullptr;
    EXPECT_EQ(live, 0);
    h = Tracker(&live);
    EXPECT_EQ(live, 1);
    h.reset();
    EXPECT_EQ(live, 0);
    h = Tracker(&live);
  }
  EXPECT_EQ(live, 0);
}

TEST(KernelInlineFunction, AssignConstructsInPlace) {
  int live = 0;
  VoidFn f = Tracker(&live);
  Tracker tracker(&live);
  EXPECT_EQ(live, 2);
  f.assign(std::move(tracker));  // old target destroyed, new one move-constructed in place
  EXPECT_EQ(live, 2);
  int calls = 0;
  f.assign([&calls] { ++calls; });
  EXPECT_EQ(live, 1);  // only `tracker` (moved-from) is left
  f();
  EXPECT_EQ(calls, 1);
  VoidFn g;
  g.assign(std::move(f));
  EXPECT_FALSE(f);  // NOLINT(bugprone-use-after-move)
  g();
  EXPECT_EQ(calls, 2);
}

TEST(KernelInlineFunction, MoveAssignReplacesTheTarget) {
  int live = 0;
  VoidFn a = Tracker(&live);
  VoidFn b = Tracker(&live);
  EXPECT_EQ(live, 2);
  a = std::move(b);
  EXPECT_EQ(live, 1);
  VoidFn& alias = a;
  a = std::move(alias);  // self-move keeps the target
  EXPECT_TRUE(a);
  EXPECT_EQ(live, 1);
}

}  // namespace
}  // namespace vertisim::kernel
