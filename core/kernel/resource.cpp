#include "kernel/resource.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace vertisim::kernel {

Resource::Resource(Simulator& sim, std::string name, int capacity, QueueDiscipline discipline)
    : sim_(sim),
      name_(std::move(name)),
      capacity_(capacity),
      discipline_(discipline),
      created_at_(sim.now()),
      last_change_(sim.now()) {
  if (capacity < 1) {
    throw std::invalid_argument("Resource '" + name_ + "': capacity must be at least 1, got " +
                                std::to_string(capacity));
  }
}

Resource::~Resource() {
  // Destroy the waiting callbacks while the resource is still whole: their destructors are user
  // code (a waiting process's locals) and may call into it.
  std::vector<Waiter> doomed;
  doomed.swap(queue_);
  head_ = 0;
}

RequestId Resource::request(Callback on_granted, std::int32_t priority) {
  if (!on_granted) throw std::invalid_argument("Resource '" + name_ + "': empty callback");
  const RequestId id{next_request_++};
  if (in_use_ < capacity_ && queue_length() == 0) {
    grant(std::move(on_granted), sim_.now());
    return id;
  }
  Waiter waiter{id, priority, sim_.now(), std::move(on_granted)};
  if (discipline_ == QueueDiscipline::fifo) {
    queue_.push_back(std::move(waiter));
  } else {
    // After every waiter with a priority value <= ours: smaller first, FIFO among equals.
    const auto at =
        std::upper_bound(queue_.begin() + static_cast<std::ptrdiff_t>(head_), queue_.end(),
                         priority, [](std::int32_t p, const Waiter& w) { return p < w.priority; });
    queue_.insert(at, std::move(waiter));
  }
  max_queue_length_ = std::max(max_queue_length_, queue_length());
  return id;
}

void Resource::release() {
  if (in_use_ == 0) {
    throw std::logic_error("Resource '" + name_ + "': release() called but no unit is held");
  }
  account_busy_time();
  --in_use_;
  if (queue_length() == 0) return;
  Waiter& first = queue_[head_];
  Callback on_granted = std::move(first.on_granted);
  const Tick since = first.since;
  ++head_;
  if (head_ == queue_.size()) {
    queue_.clear();  // keeps the capacity
    head_ = 0;
  } else if (head_ >= 32 && 2 * head_ >= queue_.size()) {
    // Reclaim the consumed front once it is at least half of the vector: amortised O(1).
    queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
  grant(std::move(on_granted), since);
}

bool Resource::withdraw(RequestId id) {
  const auto it = std::find_if(queue_.begin() + static_cast<std::ptrdiff_t>(head_), queue_.end(),
                               [id](const Waiter& w) { return w.id == id; });
  if (it == queue_.end()) return false;
  // Destroy the callback after the queue is consistent: its destructor is user code.
  Callback doomed = std::move(it->on_granted);
  queue_.erase(it);
  if (head_ == queue_.size()) {
    queue_.clear();
    head_ = 0;
  }
  return true;
}

bool Resource::reprioritize(RequestId id, std::int32_t priority) {
  const auto begin = queue_.begin() + static_cast<std::ptrdiff_t>(head_);
  const auto it = std::find_if(begin, queue_.end(), [id](const Waiter& w) { return w.id == id; });
  if (it == queue_.end()) return false;
  Waiter moved = std::move(*it);
  moved.priority = priority;
  queue_.erase(it);
  if (discipline_ == QueueDiscipline::fifo) {
    // Order is arrival order: put it back where it was.
    const auto at = std::lower_bound(
        queue_.begin() + static_cast<std::ptrdiff_t>(head_), queue_.end(), moved.id.value,
        [](const Waiter& w, std::uint64_t v) { return w.id.value < v; });
    queue_.insert(at, std::move(moved));
    return true;
  }
  const auto at =
      std::upper_bound(queue_.begin() + static_cast<std::ptrdiff_t>(head_), queue_.end(), priority,
                       [](std::int32_t p, const Waiter& w) { return p < w.priority; });
  queue_.insert(at, std::move(moved));
  return true;
}

double Resource::utilization(Tick now) const {
  if (now < last_change_) {
    throw std::invalid_argument("Resource '" + name_ + "': utilization(" + std::to_string(now) +
                                ") asked for a time before the last change at " +
                                std::to_string(last_change_));
  }
  const Tick elapsed = now - created_at_;
  if (elapsed <= 0) return 0.0;
  const double busy = static_cast<double>(busy_unit_ticks_) +
                      static_cast<double>(in_use_) * static_cast<double>(now - last_change_);
  return busy / (static_cast<double>(capacity_) * static_cast<double>(elapsed));
}

double Resource::mean_wait_s() const noexcept {
  if (grants_ == 0) return 0.0;
  return static_cast<double>(total_wait_) / static_cast<double>(grants_) /
         static_cast<double>(kTicksPerSecond);
}

void Resource::grant(Callback&& on_granted, Tick since) {
  const Tick now = sim_.now();
  sim_.schedule_at(now, std::move(on_granted));
  account_busy_time();
  ++in_use_;
  ++grants_;
  const Tick wait = now - since;
  total_wait_ += wait;
  max_wait_ = std::max(max_wait_, wait);
}

void Resource::account_busy_time() noexcept {
  const Tick now = sim_.now();
  busy_unit_ticks_ += static_cast<std::int64_t>(in_use_) * (now - last_change_);
  last_change_ = now;
}

}  // namespace vertisim::kernel
