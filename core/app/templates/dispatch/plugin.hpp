#pragma once
// @NAME@: a dispatch policy. On every network event, each idle aircraft takes the passengers
// waiting at its vertiport for the destination with the most of them, once they fill its seats
// or the first of them has waited `max_wait` (until then it asks for a wakeup at that time),
// when its charge covers the flight plus the reserve and a parking pad is left at the
// destination (counting the aircraft parked there and flying there); an idle aircraft that
// lacks the energy charges to `charge_to` where a charger is free. No repositioning.
//
// Parameters:
//   max_wait:  5 min   the host sets it to the scenario's planning.max_wait, the project's one
//                      trip-formation wait (vertisim/sdk/trip_formation.hpp)
//   charge_to: 100 %   target SoC of every charge (a fraction: 1.0 or "100 %")

#include <cstdint>
#include <vector>

#include "vertisim/sdk/dispatch_policy.hpp"

namespace @MODEL@_plugin {

class @CLASS@ final : public vertisim::sdk::DispatchPolicy {
 public:
  // Every key configure() reads, declared once (`vertisim plugins --describe <name>`).
  static vertisim::sdk::ParamSpecList parameters();
  void configure(const vertisim::sdk::PluginContext& context) override;
  void on_event(const vertisim::sdk::NetworkEvent& event, const vertisim::sdk::NetworkView& view,
                vertisim::sdk::CommandSink& commands) override;
  // Reported after the run with the other metrics (vertisim compare shows them too).
  std::vector<vertisim::sdk::Metric> metrics() const override;

 private:
  vertisim::sdk::Log log_;
  double max_wait_s_ = 300.0;
  double charge_to_ = 1.0;
  std::int64_t rejected_ = 0;
};

}  // namespace @MODEL@_plugin
