#pragma once
// dispatch.first_available: the simplest sensible DispatchPolicy, and the tutorial's example.
//
// On every network event, in this order:
//   1. Serve. For each origin and destination with waiting passengers, the idle aircraft at the
//      origin with the most charge flies up to `seats` of them if its SoC covers the flight
//      (NetworkView::estimate_flight) plus the reserve; otherwise it charges to `charge_to`.
//   2. Reposition. Where passengers wait and no aircraft is at or bound for their origin, the
//      idle aircraft with the most charge at the vertiport with the most idle aircraft flies
//      there empty (or charges first when it lacks the energy).
//   3. Top up. Every other idle aircraft below `top_up_below` charges to `charge_to`.
// Charging is only commanded where a charger is free. Each aircraft gets at most one command
// per event; a rejected command is logged at debug level and not retried before the next event.
//
// Parameters:
//   charge_to:    100 %   target SoC of every charge (a fraction: 1.0 or "100 %")
//   top_up_below: 60 %    idle aircraft below this SoC charge opportunistically

#include <cstdint>
#include <optional>

#include "vertisim/sdk/dispatch_policy.hpp"

namespace vertisim::plugins {

class FirstAvailableDispatch final : public sdk::DispatchPolicy {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  void configure(const sdk::PluginContext& context) override;
  void on_event(const sdk::NetworkEvent& event, const sdk::NetworkView& view,
                sdk::CommandSink& commands) override;

  // Commands the host rejected so far.
  std::int64_t rejected_commands() const { return rejected_; }

 private:
  struct Round;  // what one on_event call knows and has commanded so far
  std::optional<sdk::AircraftStatus> fullest_idle_at(const Round& round, int vertiport) const;
  void fly_or_charge(Round& round, const sdk::AircraftStatus& aircraft, int destination,
                     int passengers);
  void charge(Round& round, const sdk::AircraftStatus& aircraft);
  bool check(Round& round, const sdk::AircraftStatus& aircraft, const sdk::CommandResult& result,
             const char* what, int destination);

  sdk::Log log_;
  double charge_to_ = 1.0;
  double top_up_below_ = 0.6;
  std::int64_t rejected_ = 0;
};

}  // namespace vertisim::plugins
