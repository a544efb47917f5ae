#pragma once

// Resource: a capacity-limited server with a waiting queue, the primitive behind FATO pads,
// parking pads, chargers and airspace waypoints.

#include <coroutine>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "kernel/simulator.hpp"
#include "kernel/time.hpp"

namespace vertisim::kernel {

/// Order in which waiting requests are served.
enum class QueueDiscipline {
  fifo,      ///< first come, first served; request priorities are ignored
  priority,  ///< smaller priority value first, first come first served among equal values
};

/// Handle of one request, accepted by Resource::withdraw(). Default-constructed: no request.
struct RequestId {
  std::uint64_t value = 0;  ///< 0 is never issued

  constexpr bool valid() const noexcept { return value != 0; }
  friend constexpr bool operator==(const RequestId&, const RequestId&) = default;
};

/// A server with `capacity` identical units. A request is granted a unit at once if one is free
/// (and nobody waits), otherwise it waits in the queue until release() frees a unit for it.
///
/// Grant semantics: the on_granted callback never runs inside request() or release(); the unit is
/// assigned to the requester at that moment (it counts in in_use()) and on_granted is scheduled as
/// a kernel event at the current time with kernel priority 0, so it is ordered by the kernel's
/// (time, priority, sequence) rules like every other event. The holder must call release() once
/// per granted unit.
///
/// Statistics cover the time since construction: waits are measured from request() to the grant
/// decision (so an immediate grant waits 0 and counts in the mean); withdrawn requests are not
/// counted.
///
/// Complexity: request/release O(1) amortised under FIFO, O(queue length) for priority insertion
/// and for withdraw() (queues at a vertiport are short). No heap allocation once the queue has
/// reached its peak length.
///
/// The resource must outlive its waiting requests only; callbacks already granted are ordinary
/// kernel events and do not refer to it.
class Resource {
 public:
  /// Throws std::invalid_argument if capacity < 1. The statistics start at sim.now().
  Resource(Simulator& sim, std::string name, int capacity,
           QueueDiscipline discipline = QueueDiscipline::fifo);

  Resource(const Resource&) = delete;
  Resource& operator=(const Resource&) = delete;
  /// Destroys the waiting requests' callbacks (and so any process waiting in acquire()).
  ~Resource();

  /// Asks for one unit; on_granted is scheduled (see class comment) when a unit is assigned.
  /// priority orders the queue under QueueDiscipline::priority (smaller first). Throws
  /// std::invalid_argument if on_granted is empty.
  RequestId request(Callback on_granted, std::int32_t priority = 0);

  /// Returns one held unit; if requests wait, the unit goes to the first of them at once.
  /// Throws std::logic_error if no unit is held.
  void release();

  /// Removes a still-waiting request from the queue and destroys its callback. Returns false if
  /// the request was already granted (the unit is then held and must be released), withdrawn, or
  /// is unknown.
  bool withdraw(RequestId id);

  /// Moves a still-waiting request to `priority` (QueueDiscipline::priority: behind every waiter
  /// with a priority value <= the new one; its wait still counts from its request). Returns false
  /// if the request is not waiting (granted, withdrawn or unknown). Under FIFO only the stored
  /// priority changes.
  bool reprioritize(RequestId id, std::int32_t priority);

  /// Awaitable returned by acquire().
  class AcquireAwaiter {
   public:
    bool await_ready() const noexcept { return false; }
    // noexcept: see Simulator::DelayAwaiter.
    void await_suspend(std::coroutine_handle<> handle) const noexcept {
      const RequestId id = resource_->request(CoroutineResumer(handle), priority_);
      if (id_) *id_ = id;
    }
    void await_resume() const noexcept {}

   private:
    friend class Resource;
    AcquireAwaiter(Resource* resource, std::int32_t priority, RequestId* id) noexcept
        : resource_(resource), priority_(priority), id_(id) {}
    Resource* resource_;
    std::int32_t priority_;
    RequestId* id_;
  };

  /// For coroutine processes (kernel/process.hpp): `co_await resource.acquire()` requests a unit
  /// and resumes the process in the grant event, holding the unit; call release() when done.
  /// While queued the process is owned by this resource and is destroyed with it; once granted
  /// it is owned by the grant event (Simulator::clear() destroys it, and the unit stays held).
  /// With `id`: the request's handle is stored there when the process suspends (for withdraw()
  /// and reprioritize(); withdrawing it destroys the waiting process).
  AcquireAwaiter acquire(std::int32_t priority = 0, RequestId* id = nullptr) noexcept {
    return AcquireAwaiter(this, priority, id);
  }

  int capacity() const noexcept { return capacity_; }
  int in_use() const noexcept { return in_use_; }
  std::size_t queue_length() const noexcept { return queue_.size() - head_; }
  const std::string& name() const noexcept { return name_; }
  QueueDiscipline discipline() const noexcept { return discipline_; }

  /// Time average of in_use()/capacity() over [construction time, now], in [0, 1]; 0 for an empty
  /// interval. Pass the simulator's current time. Throws std::invalid_argument if now is before
  /// the last change of in_use().
  double utilization(Tick now) const;

  /// Mean wait of granted requests, in seconds; 0 if none was granted.
  double mean_wait_s() const noexcept;

  /// Longest wait of a granted request, in ticks; 0 if none was granted.
  Tick max_wait() const noexcept { return max_wait_; }

  /// Longest queue seen (not counting requests granted at once).
  std::size_t max_queue_length() const noexcept { return max_queue_length_; }

  /// Number of granted requests.
  std::uint64_t grants() const noexcept { return grants_; }

 private:
  struct Waiter {
    RequestId id;
    std::int32_t priority;
    Tick since;
    Callback on_granted;
  };

  void grant(Callback&& on_granted, Tick since);
  void account_busy_time() noexcept;

  Simulator& sim_;
  std::string name_;
  int capacity_;
  QueueDiscipline discipline_;
  // Waiters in service order are queue_[head_, end): popping the front only advances head_, so
  // FIFO service does not shift the vector.
  std::vector<Waiter> queue_;
  std::size_t head_ = 0;
  int in_use_ = 0;
  std::uint64_t next_request_ = 1;

  Tick created_at_;
  Tick last_change_;
  std::int64_t busy_unit_ticks_ = 0;  // integral of in_use over time up to last_change_
  std::uint64_t grants_ = 0;
  std::int64_t total_wait_ = 0;  // ticks
  Tick max_wait_ = 0;
  std::size_t max_queue_length_ = 0;
};

}  // namespace vertisim::kernel
