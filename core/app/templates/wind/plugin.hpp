#pragma once
// @NAME@: a wind model. A steady wind of `speed` from `from` (meteorological: the direction it
// blows from, clockwise from true north) everywhere, at every altitude and time.
//
// Parameters:
//   speed: 20 mph    plain numbers read in mph; >= 0
//   from:  226 deg   plain numbers read in degrees

#include "vertisim/sdk/wind_model.hpp"

namespace @MODEL@_plugin {

class @CLASS@ final : public vertisim::sdk::WindModel {
 public:
  // Every key configure() reads, declared once (`vertisim plugins --describe <name>`).
  static vertisim::sdk::ParamSpecList parameters();
  void configure(const vertisim::sdk::PluginContext& context) override;
  // Const and free of shared mutable state: flight tables call it from several threads.
  vertisim::sdk::WindVector wind(const vertisim::sdk::WindQuery& query) const override;

 private:
  double speed_mps_ = 0.0;
  double from_rad_ = 0.0;
};

}  // namespace @MODEL@_plugin
