#pragma once
// A clock the planner tests move by hand, for MilpOptions::clock: the deadline passes when the
// test says so (jump), or after a given number of readings (tick), whatever the machine's load.
// The solver reads the clock at every simplex iteration and every branch-and-cut node.

#include <functional>
#include <memory>

namespace vertisim::test {

class FakeClock {
 public:
  // The function to put into MilpOptions::clock; every copy reads this clock.
  std::function<double()> function() const {
    return [s = state_] {
      s->now += s->tick;
      return s->now;
    };
  }
  void jump(double seconds) { state_->now += seconds; }  // that much time passes at once
  void tick(double seconds) { state_->tick = seconds; }  // and this much at every reading
  double now() const { return state_->now; }

 private:
  struct State {
    double now = 0.0;
    double tick = 0.0;
  };
  std::shared_ptr<State> state_ = std::make_shared<State>();
};

}  // namespace vertisim::test
