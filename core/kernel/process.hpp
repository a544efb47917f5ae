#pragma once

// Processes written as C++20 coroutines, for model logic that reads better as a sequence of steps
// than as a chain of callbacks:
//
//   Process landing(Simulator& sim, Resource& fato, Tick touchdown) {
//     co_await fato.acquire();          // wait for the pad (FIFO or priority, per the resource)
//     co_await sim.delay(touchdown);    // occupy it
//     fato.release();
//   }
//   ...
//   spawn(sim, landing(sim, fato, to_ticks(45.0)));   // runs as an event at sim.now()
//   start(landing(sim, fato, to_ticks(45.0)));        // runs now, inside the caller
//
// Every suspension is an ordinary kernel event (a CoroutineResumer callable), so processes obey
// the kernel's (time, priority, sequence) ordering and mix freely with plain callbacks.

#include <coroutine>
#include <cstdint>
#include <utility>

#include "kernel/resource.hpp"
#include "kernel/simulator.hpp"

namespace vertisim::kernel {

/// Return type of a coroutine process. A process is created suspended and does nothing until
/// spawn() hands it to a simulator. Its frame is allocated once, when the coroutine is called;
/// its suspensions and resumptions do not allocate.
///
/// Lifetime: a running process owns itself; its frame is freed when it returns, or destroyed
/// (running the destructors of its locals) if the event that would resume it is cancelled or
/// dropped (Simulator::clear(), destruction of the simulator or of the resource it waits on). The
/// objects a process refers to (passed by pointer or reference) must outlive it; do not pass
/// temporaries by reference.
///
/// Exceptions: an exception leaving the process body propagates out of the step()/run() that
/// resumed it, and the process is destroyed.
///
/// A Process is a top-level task: it cannot itself be co_awaited.
class Process {
 public:
  struct promise_type {
    Process get_return_object() noexcept {
      return Process(std::coroutine_handle<promise_type>::from_promise(*this));
    }
    std::suspend_always initial_suspend() const noexcept { return {}; }
    std::suspend_never final_suspend() const noexcept { return {}; }  // frees itself on return
    void return_void() const noexcept {}
    void unhandled_exception() const { throw; }  // to the resumer: see CoroutineResumer
  };

  Process(Process&& other) noexcept : handle_(std::exchange(other.handle_, nullptr)) {}
  Process& operator=(Process&&) = delete;
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  /// A process never spawned is destroyed without having run.
  ~Process() {
    if (handle_) handle_.destroy();
  }

  /// Transfers ownership of the suspended coroutine to the caller (spawn uses this).
  std::coroutine_handle<> release() noexcept { return std::exchange(handle_, nullptr); }

 private:
  explicit Process(std::coroutine_handle<promise_type> handle) noexcept : handle_(handle) {}
  std::coroutine_handle<promise_type> handle_;
};

/// Starts process in sim: its body runs up to its first co_await as an event at sim.now() with the
/// given priority. Returns that event's id (cancelling it destroys the process unstarted).
template <class Sim>
EventId spawn(Sim& sim, Process process, std::int32_t priority = 0) {
  return sim.schedule_in(0, CoroutineResumer(process.release()), priority);
}

/// Starts process inside the caller: its body runs now, up to its first co_await, before start()
/// returns; no event is scheduled for it. For a process whose first steps the caller must see at
/// once (a command that changes an aircraft's state within the policy's call), or that continues
/// another process in the same event. An exception from that first part propagates to the caller
/// and destroys the process.
inline void start(Process process) {
  CoroutineResumer(process.release())();
}

}  // namespace vertisim::kernel
