#pragma once

// The discrete-event simulator: a clock, a future event set and a pool of event callables.

#include <coroutine>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "kernel/event_set.hpp"
#include "kernel/inline_function.hpp"
#include "kernel/time.hpp"

namespace vertisim::kernel {

/// What an event runs. At most 48 bytes of captures; capture a pointer or an index to larger
/// state.
using Callback = InlineFunction<void()>;

/// Handle of a scheduled event, returned by schedule_at()/schedule_in() and accepted by cancel().
/// It names a pool slot and the event's unique sequence number; because slots are reused, the
/// sequence acts as a generation and a stale handle never matches a later event in the same slot.
/// A default-constructed EventId names no event.
struct EventId {
  static constexpr std::uint32_t kNoSlot = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t slot = kNoSlot;
  std::uint64_t sequence = 0;  ///< 0 is never issued

  constexpr bool valid() const noexcept { return sequence != 0; }
  friend constexpr bool operator==(const EventId&, const EventId&) = default;
};

/// An event callable that owns a suspended coroutine and resumes it when the event runs. If it is
/// destroyed without having run (the event was cancelled, or dropped by clear() or by the
/// simulator's destruction) it destroys the coroutine frame, so suspended processes never leak.
/// Used by the awaitables of process.hpp; move-only.
class CoroutineResumer {
 public:
  explicit CoroutineResumer(std::coroutine_handle<> handle) noexcept : handle_(handle) {}
  CoroutineResumer(CoroutineResumer&& other) noexcept
      : handle_(std::exchange(other.handle_, nullptr)) {}
  CoroutineResumer& operator=(CoroutineResumer&&) = delete;
  CoroutineResumer(const CoroutineResumer&) = delete;
  CoroutineResumer& operator=(const CoroutineResumer&) = delete;
  ~CoroutineResumer() {
    if (handle_) handle_.destroy();
  }

  void operator()() {
    const std::coroutine_handle<> handle = std::exchange(handle_, nullptr);
    try {
      handle.resume();
    } catch (...) {
      // The coroutine let an exception escape: it is now suspended at its final point and nobody
      // else owns it.
      if (handle.done()) handle.destroy();
      throw;
    }
  }

 private:
  std::coroutine_handle<> handle_;
};

/// A discrete-event simulator instance (there is no global one; every model object is handed the
/// simulator it belongs to).
///
/// Ordering: events fire in order of (time, priority, insertion sequence): at equal time a smaller
/// priority value first, then first scheduled first. Runs are therefore deterministic and do not
/// depend on the EventSet used.
///
/// Memory: callables live in a pool of slots (vector + free list) reused across events; once the
/// pool and the event set have grown to the peak number of pending events, scheduling, cancelling
/// and running events do no heap allocation (reserve() can pre-size them).
///
/// Re-entrancy: callbacks may schedule, cancel, stop() and clear(); they must not call step(),
/// run() or run_until() (std::logic_error). An exception thrown by a callback propagates out of
/// step()/run()/run_until(); that event counts as executed and the simulator stays usable.
///
/// Not thread-safe: one simulator belongs to one thread at a time.
template <class EventSet = QuaternaryHeapEventSet>
requires FutureEventSet<EventSet>
class BasicSimulator {
 public:
  using Callback = kernel::Callback;

  BasicSimulator() = default;
  // Model objects hold references to their simulator, so it neither copies nor moves.
  BasicSimulator(const BasicSimulator&) = delete;
  BasicSimulator& operator=(const BasicSimulator&) = delete;
  // Drops pending events while the simulator is still whole: their callables' destructors (e.g.
  // of suspended processes) may call into it.
  ~BasicSimulator() { clear(); }

  /// Current simulation time in ticks: the time of the event running or last run, or the t of
  /// the last run_until(t). Starts at 0 and never decreases.
  Tick now() const noexcept { return now_; }

  /// Schedules fn to run at absolute time `time` (ticks). Throws std::invalid_argument if
  /// time < now() or fn is empty. An event scheduled for now() from inside a callback runs in
  /// this same tick, after every already queued event at now() of lower or equal priority value.
  EventId schedule_at(Tick time, Callback fn, std::int32_t priority = 0) {
    check_time(time);
    return insert(time, std::move(fn), priority);
  }

  /// Same as above for any callable (lambda, function object) that fits a Callback; the callable
  /// is constructed directly in its pool slot, skipping the intermediate Callback.
  template <class F, std::enable_if_t<Callback::kAccepts<F>, int> = 0>
  EventId schedule_at(Tick time, F&& fn, std::int32_t priority = 0) {
    check_time(time);
    return insert(time, std::forward<F>(fn), priority);
  }

  /// Schedules fn to run `delay` ticks from now(). Throws std::invalid_argument if delay < 0,
  /// if now() + delay overflows Tick, or if fn is empty.
  EventId schedule_in(Tick delay, Callback fn, std::int32_t priority = 0) {
    check_delay(delay);
    return insert(now_ + delay, std::move(fn), priority);
  }

  /// Same as above for any callable that fits a Callback, constructed in place.
  template <class F, std::enable_if_t<Callback::kAccepts<F>, int> = 0>
  EventId schedule_in(Tick delay, F&& fn, std::int32_t priority = 0) {
    check_delay(delay);
    return insert(now_ + delay, std::forward<F>(fn), priority);
  }

  /// Awaitable returned by delay().
  class DelayAwaiter {
   public:
    bool await_ready() const noexcept { return false; }
    // noexcept: scheduling can fail only by running out of memory, and a coroutine cannot be
    // handed back half-suspended; that is fatal.
    void await_suspend(std::coroutine_handle<> handle) const noexcept {
      sim_->schedule_at(time_, CoroutineResumer(handle), priority_);
    }
    void await_resume() const noexcept {}

   private:
    friend class BasicSimulator;
    DelayAwaiter(BasicSimulator* sim, Tick time, std::int32_t priority) noexcept
        : sim_(sim), time_(time), priority_(priority) {}
    BasicSimulator* sim_;
    Tick time_;
    std::int32_t priority_;
  };

  /// For coroutine processes (kernel/process.hpp): `co_await sim.delay(ticks)` suspends the
  /// process and resumes it `ticks` from now as an ordinary event of the given priority; a delay
  /// of 0 lets the events already queued for now() run first. Throws std::invalid_argument (from
  /// delay(), inside the process, before suspending) like schedule_in().
  DelayAwaiter delay(Tick ticks, std::int32_t priority = 0) {
    check_delay(ticks);
    return DelayAwaiter(this, now_ + ticks, priority);
  }

  /// Cancels a pending event and destroys its callable. Returns true if the event was pending and
  /// is now cancelled; false if it already ran (or is running), was already cancelled, was
  /// dropped by clear(), or id is unknown/stale.
  bool cancel(EventId id) {
    if (!is_pending(id)) return false;
    // Destroy the callable only after the simulator is consistent again: its destructor is user
    // code and may call back into the simulator.
    Callback doomed = std::move(cells_[id.slot].fn);
    free_slot(id.slot);
    // Lazy deletion leaves the key in the event set; bound the number of such dead keys.
    const std::size_t dead = events_.size() - live_;
    if (dead > kCompactionThreshold && dead > live_) compact();
    return true;
  }

  /// True if id names an event that is scheduled and has neither run nor been cancelled.
  bool is_pending(EventId id) const noexcept {
    return id.slot < states_.size() && id.sequence != 0 && states_[id.slot].sequence == id.sequence;
  }

  /// Runs exactly one pending event (the first in order), advancing now() to its time. Returns
  /// false, doing nothing, if no event is pending.
  bool step() {
    if (in_callback_) throw std::logic_error("Simulator::step: called from inside a callback");
    if (!drop_dead_top()) return false;
    run_top();
    return true;
  }

  /// Runs events until none is pending or stop() is called from a callback. Returns the number of
  /// events this call executed.
  std::uint64_t run() {
    if (in_callback_) throw std::logic_error("Simulator::run: called from inside a callback");
    stop_requested_ = false;
    std::uint64_t count = 0;
    while (!stop_requested_ && drop_dead_top()) {
      run_top();
      ++count;
    }
    return count;
  }

  /// Runs every event with time <= t (events at exactly t do run, including ones they schedule
  /// for t), then sets now() = t if t > now(). Returns the number of events this call executed.
  /// If stop() is called from a callback, returns right after that event and leaves now() at its
  /// time. A t < now() runs nothing and leaves now() unchanged.
  std::uint64_t run_until(Tick t) {
    if (in_callback_) throw std::logic_error("Simulator::run_until: called from inside a callback");
    stop_requested_ = false;
    std::uint64_t count = 0;
    while (!stop_requested_ && drop_dead_top() && events_.top().time <= t) {
      run_top();
      ++count;
    }
    if (!stop_requested_ && t > now_) now_ = t;
    return count;
  }

  /// Asks the run()/run_until() in progress to return after the current event. Meant to be called
  /// from a callback; without a run in progress it has no effect (the next run clears it).
  void stop() noexcept { stop_requested_ = true; }

  /// Number of events scheduled and neither run nor cancelled.
  std::size_t pending() const noexcept { return live_; }

  /// Number of events executed since construction.
  std::uint64_t executed() const noexcept { return executed_; }

  /// Drops every pending event and destroys its callable (the host does this before unloading
  /// plugin libraries, whose code the callables may point into). now() and executed() are kept;
  /// ids of dropped events become stale.
  void clear() {
    // Detach everything first so that callable destructors, which are user code, see an empty and
    // consistent simulator.
    std::vector<Cell> doomed;
    doomed.swap(cells_);
    states_.clear();
    events_.clear();
    free_head_ = EventId::kNoSlot;
    live_ = 0;
    doomed.clear();                           // runs the destructors
    if (cells_.empty()) cells_.swap(doomed);  // keep the pool's capacity for reuse
  }

  /// Pre-sizes the slot pool and the event set for n pending events, so that even the warm-up
  /// does not allocate.
  void reserve(std::size_t n) {
    cells_.reserve(n);
    states_.reserve(n);
    events_.reserve(n);
    compaction_buffer_.reserve(n);
  }

 private:
  // A pool slot is split in two parallel arrays: the callables, one cache line each, touched once
  // per event; and the small bookkeeping that liveness checks and the free list touch, kept dense
  // so that it stays in L1.
  struct alignas(64) Cell {
    Callback fn;  // empty while the slot is free
  };
  struct SlotState {
    std::uint64_t sequence = 0;                  // sequence of the pending event here, 0 if free
    std::uint32_t next_free = EventId::kNoSlot;  // free-list link, meaningful while free
  };

  // Dead keys tolerated before a compaction is considered (compaction is O(n log n); doing it only
  // once dead keys outnumber live ones makes it amortised O(log n) per cancel).
  static constexpr std::size_t kCompactionThreshold = 1024;

  void check_time(Tick time) const {
    if (time < now_) {
      throw std::invalid_argument("Simulator::schedule_at: time " + std::to_string(time) +
                                  " ticks is before now() = " + std::to_string(now_) + " ticks");
    }
  }

  void check_delay(Tick delay) const {
    if (delay < 0) {
      throw std::invalid_argument("Simulator::schedule_in: negative delay " +
                                  std::to_string(delay) + " ticks");
    }
    if (delay > std::numeric_limits<Tick>::max() - now_) {
      throw std::invalid_argument("Simulator::schedule_in: now() + delay overflows Tick");
    }
  }

  template <class F>
  EventId insert(Tick time, F&& fn, std::int32_t priority) {
    if (free_head_ == EventId::kNoSlot) grow_pool();
    const std::uint32_t slot = free_head_;
    Callback& callable = cells_[slot].fn;
    // Until the commit below the slot stays on the free list, so a throw leaves nothing to undo
    // beyond emptying its callable.
    callable.assign(std::forward<F>(fn));  // in place, straight into the pool
    if (!callable) throw std::invalid_argument("Simulator: cannot schedule an empty callback");
    const std::uint64_t sequence = next_sequence_;
    try {
      events_.push(EventKey{time, priority, sequence, slot});
    } catch (...) {
      callable.reset();
      throw;
    }
    SlotState& state = states_[slot];
    free_head_ = state.next_free;
    state.sequence = sequence;
    ++next_sequence_;
    ++live_;
    return EventId{slot, sequence};
  }

  void grow_pool() {
    if (cells_.size() >= EventId::kNoSlot) throw std::length_error("Simulator: too many events");
    cells_.emplace_back();
    try {
      states_.emplace_back();
    } catch (...) {
      cells_.pop_back();
      throw;
    }
    free_head_ = static_cast<std::uint32_t>(cells_.size() - 1);
  }

  void free_slot(std::uint32_t slot) noexcept {
    SlotState& state = states_[slot];
    state.sequence = 0;
    state.next_free = free_head_;
    free_head_ = slot;
    --live_;
  }

  bool is_live(const EventKey& key) const noexcept {
    return states_[key.slot].sequence == key.sequence;
  }

  // Pops keys of cancelled events off the top. Returns true if a live event is on top.
  bool drop_dead_top() noexcept {
    while (!events_.empty()) {
      if (is_live(events_.top())) return true;
      events_.pop();
    }
    return false;
  }

  // Precondition: drop_dead_top() returned true.
  void run_top() {
    const EventKey key = events_.top();
    events_.pop();
    // Move the callable out before running it: the callback may schedule events, which can reuse
    // this slot or grow (and so relocate) the pool.
    Callback fn = std::move(cells_[key.slot].fn);
    free_slot(key.slot);
    now_ = key.time;
    ++executed_;
    CallbackScope scope(in_callback_);
    fn();
  }

  // Rebuilds the event set without the keys of cancelled events.
  void compact() {
    compaction_buffer_.clear();
    compaction_buffer_.reserve(events_.size());  // the only allocation; before anything changes
    while (!events_.empty()) {
      const EventKey key = events_.top();
      events_.pop();
      if (is_live(key)) compaction_buffer_.push_back(key);
    }
    // Keys come out in firing order, so each push is O(1) and fits the capacity just freed.
    for (const EventKey& key : compaction_buffer_) events_.push(key);
  }

  // Marks "inside a callback" for the lifetime of one event, also when the callback throws.
  class CallbackScope {
   public:
    explicit CallbackScope(bool& flag) noexcept : flag_(flag) { flag_ = true; }
    ~CallbackScope() { flag_ = false; }
    CallbackScope(const CallbackScope&) = delete;
    CallbackScope& operator=(const CallbackScope&) = delete;

   private:
    bool& flag_;
  };

  EventSet events_;
  std::vector<Cell> cells_;
  std::vector<SlotState> states_;
  std::vector<EventKey> compaction_buffer_;
  Tick now_ = 0;
  std::uint64_t next_sequence_ = 1;
  std::uint64_t executed_ = 0;
  std::size_t live_ = 0;
  std::uint32_t free_head_ = EventId::kNoSlot;
  bool stop_requested_ = false;
  bool in_callback_ = false;
};

/// The simulator with the default event set.
using Simulator = BasicSimulator<>;

// Instantiated once in simulator.cpp (which also checks the whole template compiles for both).
extern template class BasicSimulator<QuaternaryHeapEventSet>;
extern template class BasicSimulator<BinaryHeapEventSet>;

}  // namespace vertisim::kernel
