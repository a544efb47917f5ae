#pragma once
// @NAME@: a dispatch policy. On every network event, each idle aircraft flies the passengers
// waiting at its vertiport (up to its seats, the destination with the most waiting first) when
// its charge covers the flight plus the reserve; an idle aircraft that cannot fly them charges
// to `charge_to` where a charger is free. No repositioning.
//
// Parameters:
//   charge_to: 100 %   target SoC of every charge (a fraction: 1.0 or "100 %")

#include <cstdint>
#include <vector>

#include "vertisim/sdk/dispatch_policy.hpp"

namespace @MODEL@_plugin {

class @CLASS@ final : public vertisim::sdk::DispatchPolicy {
 public:
  void configure(const vertisim::sdk::PluginContext& context) override;
  void on_event(const vertisim::sdk::NetworkEvent& event, const vertisim::sdk::NetworkView& view,
                vertisim::sdk::CommandSink& commands) override;
  // Reported after the run with the other metrics (vertisim compare shows them too).
  std::vector<vertisim::sdk::Metric> metrics() const override;

 private:
  vertisim::sdk::Log log_;
  double charge_to_ = 1.0;
  std::int64_t rejected_ = 0;
};

}  // namespace @MODEL@_plugin
