#pragma once

// The future event set (FES) of the kernel: a priority queue of small POD keys. The callables
// live elsewhere (the simulator's slot pool); keeping the queue to 32-byte keys keeps sifting
// cheap and cache friendly.

#include <algorithm>
#include <cassert>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernel/time.hpp"

namespace vertisim::kernel {

/// Key of one scheduled event. Plain data; ordering is by (time, priority, sequence).
struct EventKey {
  Tick time;               ///< when the event fires, in ticks
  std::int32_t priority;   ///< at equal time, a smaller value fires first
  std::uint64_t sequence;  ///< insertion order, unique per simulator: breaks all remaining ties
  std::uint32_t slot;      ///< index of the event's callable in the simulator's slot pool
};

/// Strict weak (in fact total, since sequences are unique) order of event keys: true if a fires
/// before b.
constexpr bool fires_before(const EventKey& a, const EventKey& b) noexcept {
  if (a.time != b.time) return a.time < b.time;
  if (a.priority != b.priority) return a.priority < b.priority;
  return a.sequence < b.sequence;
}

/// What BasicSimulator needs from an event set: a min-priority queue of EventKey under
/// fires_before().
///
/// - push(k): inserts k. May allocate only when size() exceeds every size reached before (or the
///   reserve()d capacity); push after pop/clear must not allocate, so a warmed-up simulator does
///   no heap allocation.
/// - top(): the key that fires first; precondition !empty().
/// - pop(): removes top(); precondition !empty(). Never allocates, never throws.
/// - size(), empty(), clear() (keeps the capacity), reserve(n).
///
/// Keys with unique sequences have a unique order, so every conforming event set pops the same
/// sequence of keys: swapping the event set never changes a simulation's trace.
template <class S>
concept FutureEventSet = std::default_initializable<S> &&
    requires(S set, const S& cset, const EventKey& key, std::size_t n) {
  set.push(key);
  { cset.top() } -> std::same_as<const EventKey&>;
  set.pop();
  { cset.size() } -> std::same_as<std::size_t>;
  { cset.empty() } -> std::same_as<bool>;
  set.clear();
  set.reserve(n);
};

/// 4-ary implicit min-heap in a std::vector: the default event set. Compared with a binary heap
/// it is half as deep, and the four children of a node are adjacent in memory, so a sift-down
/// touches fewer cache lines. push and pop are O(log n).
class QuaternaryHeapEventSet {
 public:
  void push(const EventKey& key) {
    heap_.push_back(key);
    // Sift up with a hole: move parents down until key's place is found, then write it once.
    std::size_t i = heap_.size() - 1;
    while (i > 0) {
      const std::size_t parent = (i - 1) / kArity;
      if (!fires_before(key, heap_[parent])) break;
      heap_[i] = heap_[parent];
      i = parent;
    }
    heap_[i] = key;
  }

  const EventKey& top() const noexcept {
    assert(!heap_.empty());
    return heap_.front();
  }

  void pop() noexcept {
    assert(!heap_.empty());
    const EventKey last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) sift_down_from_root(last);
  }

  std::size_t size() const noexcept { return heap_.size(); }
  bool empty() const noexcept { return heap_.empty(); }
  void clear() noexcept { heap_.clear(); }
  void reserve(std::size_t n) { heap_.reserve(n); }

 private:
  // Places key in the hole at the root, moving smaller children up until key's place is found.
  void sift_down_from_root(const EventKey& key) noexcept {
    EventKey* const h = heap_.data();
    const std::size_t n = heap_.size();
    std::size_t i = 0;
    for (;;) {
      const std::size_t first = kArity * i + 1;
      if (first >= n) break;
      std::size_t best = first;
      if (first + kArity <= n) {
        // All four children present (the common case): a fixed, unrolled scan.
        if (fires_before(h[first + 1], h[best])) best = first + 1;
        if (fires_before(h[first + 2], h[best])) best = first + 2;
        if (fires_before(h[first + 3], h[best])) best = first + 3;
      } else {
        for (std::size_t c = first + 1; c < n; ++c) {
          if (fires_before(h[c], h[best])) best = c;
        }
      }
      if (!fires_before(h[best], key)) break;
      h[i] = h[best];
      i = best;
    }
    h[i] = key;
  }

  static constexpr std::size_t kArity = 4;
  std::vector<EventKey> heap_;
};

/// Binary implicit min-heap on std::push_heap / std::pop_heap: the textbook reference event set,
/// kept to cross-check and benchmark the default. push and pop are O(log n).
class BinaryHeapEventSet {
 public:
  void push(const EventKey& key) {
    heap_.push_back(key);
    std::push_heap(heap_.begin(), heap_.end(), fires_later);
  }

  const EventKey& top() const noexcept {
    assert(!heap_.empty());
    return heap_.front();
  }

  void pop() noexcept {
    assert(!heap_.empty());
    std::pop_heap(heap_.begin(), heap_.end(), fires_later);
    heap_.pop_back();
  }

  std::size_t size() const noexcept { return heap_.size(); }
  bool empty() const noexcept { return heap_.empty(); }
  void clear() noexcept { heap_.clear(); }
  void reserve(std::size_t n) { heap_.reserve(n); }

 private:
  // The std heap algorithms build a max-heap; inverting the order puts the earliest key on top.
  static bool fires_later(const EventKey& a, const EventKey& b) noexcept {
    return fires_before(b, a);
  }
  std::vector<EventKey> heap_;
};

static_assert(FutureEventSet<QuaternaryHeapEventSet>);
static_assert(FutureEventSet<BinaryHeapEventSet>);

}  // namespace vertisim::kernel
