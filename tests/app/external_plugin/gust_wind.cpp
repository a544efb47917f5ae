// A wind model written outside the VertiSim++ tree: a steady wind plus a sinusoidal gust.
#include <cmath>
#include <numbers>

#include "vertisim/sdk/wind_model.hpp"

namespace {

class GustWind final : public vertisim::sdk::WindModel {
 public:
  void configure(const vertisim::sdk::PluginContext& context) override {
    const auto& p = context.params;
    mean_ = p.quantity("speed", "20 mph");
    gust_ = p.quantity("gust", "5 mph");
    period_ = p.quantity("period", "30 min", {1.0});
    from_ = p.quantity("from", "226 deg");
  }
  vertisim::sdk::WindVector wind(const vertisim::sdk::WindQuery& q) const override {
    const double speed = mean_ + gust_ * std::sin(2.0 * std::numbers::pi * q.time_s / period_);
    return vertisim::sdk::wind_from(speed, from_);
  }

 private:
  double mean_ = 0, gust_ = 0, period_ = 1, from_ = 0;
};

}  // namespace

VERTISIM_PLUGINS(vertisim::sdk::entry<GustWind>("wind.external_gust", "0.1.0",
                                                "steady wind with a sinusoidal gust"))
