#pragma once
// PolicyPort: the dispatch policy's whole boundary with the day (sdk::NetworkView and
// sdk::CommandSink). It answers the policy's questions from the DayState, validates each command
// (rules in day_simulation.hpp) and hands an accepted fly or charge to the day's processes; it
// calls the policy (notify) and runs its wakeups.

#include <set>
#include <string>
#include <vector>

#include "kernel/time.hpp"
#include "network/day_recorder.hpp"
#include "network/day_state.hpp"
#include "vertisim/sdk/dispatch_policy.hpp"

namespace vertisim::network {

class PolicyPort final : public sdk::NetworkView, public sdk::CommandSink {
 public:
  // What an accepted command starts (DaySimulation implements it).
  class Operations {
   public:
    // The aircraft's passengers are on board and its origin and destination set.
    virtual void start_flight(int aircraft) = 0;
    // The aircraft's charge target and request time are set.
    virtual void start_charge(int aircraft) = 0;

   protected:
    ~Operations() = default;
  };

  PolicyPort(DayState& day, DayRecorder& recorder, sdk::DispatchPolicy& policy,
             Operations& operations)
      : day_(day), recorder_(recorder), policy_(policy), operations_(operations) {}

  // Calls the policy (synchronously) with this port as its view and command sink.
  void notify(const sdk::NetworkEvent& event) { policy_.on_event(event, *this, *this); }
  std::vector<sdk::Metric> policy_metrics() { return policy_.metrics(); }

  // NetworkView
  double now_s() const override { return day_.now_s(); }
  const sdk::NetworkInfo& network() const override { return day_.inputs.network; }
  const sdk::AircraftSpec& aircraft_spec() const override { return day_.inputs.aircraft; }
  int aircraft_count() const override { return day_.aircraft_count(); }
  sdk::AircraftStatus aircraft(int id) const override;
  int waiting_passengers(int origin, int destination) const override;
  double longest_waiting_since_s(int origin, int destination) const override;
  sdk::FlightEstimate estimate_flight(int origin, int destination, int passengers,
                                      double departure_s) const override;
  int free_chargers(int vertiport) const override;
  double charge_time_s(double soc_from, double soc_to) const override {
    return day_.session_s(soc_from, soc_to);
  }
  const std::vector<sdk::PassengerRequest>& demand() const override {
    return day_.inputs.passengers;
  }
  const sdk::RunPlan* plan() const override { return day_.inputs.plan.get(); }

  // CommandSink
  sdk::CommandResult fly(const sdk::FlyCommand& command) override;
  sdk::CommandResult charge(const sdk::ChargeCommand& command) override;
  sdk::WakeupResult wake_at(double time_s) override;

 private:
  sdk::CommandResult reject(int aircraft, std::string reason);

  DayState& day_;
  DayRecorder& recorder_;
  sdk::DispatchPolicy& policy_;
  Operations& operations_;
  std::set<kernel::Tick> pending_wakeups_;
  bool in_wakeup_ = false;
};

}  // namespace vertisim::network
