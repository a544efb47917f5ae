#include "constant_rate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace vertisim::plugins {
namespace {

double clamp_soc(double soc) {
  if (std::isnan(soc)) throw std::invalid_argument("charger.constant_rate: SoC is NaN");
  return std::clamp(soc, 0.0, 1.0);
}

void check_capacity(double capacity_j) {
  if (!(capacity_j > 0.0) || !std::isfinite(capacity_j))
    throw std::invalid_argument("charger.constant_rate: battery capacity must be positive, got " +
                                std::to_string(capacity_j) + " J");
}

}  // namespace

sdk::ParamSpecList ConstantRateCharger::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"power", K::quantity, "kW", "350 kW", "> 0", "what the charger draws"},
      {"efficiency", K::fraction, "", "0.9", "(0, 1]",
       "share of the power that reaches the battery"},
  };
  return sdk::param_list(specs);
}

void ConstantRateCharger::configure(const sdk::PluginContext& context) {
  const sdk::Params& params = context.params;
  const double power_w =
      params.quantity("power", "350 kW", {0.0, std::numeric_limits<double>::infinity()});
  if (power_w <= 0.0) params.fail("power", "must be greater than zero");
  const double efficiency = params.fraction("efficiency", 0.9);
  if (efficiency <= 0.0) params.fail("efficiency", "must be greater than zero");
  battery_power_w_ = power_w * efficiency;
}

double ConstantRateCharger::battery_power_w(double soc, double capacity_j) const {
  check_capacity(capacity_j);
  return clamp_soc(soc) < 1.0 ? battery_power_w_ : 0.0;
}

double ConstantRateCharger::time_to_charge_s(double soc_from, double soc_to,
                                             double capacity_j) const {
  check_capacity(capacity_j);
  const double from = clamp_soc(soc_from);
  const double to = clamp_soc(soc_to);
  if (to <= from) return 0.0;
  return (to - from) * capacity_j / battery_power_w_;
}

double ConstantRateCharger::soc_after(double soc_from, double duration_s, double capacity_j) const {
  check_capacity(capacity_j);
  const double from = clamp_soc(soc_from);
  if (std::isnan(duration_s)) throw std::invalid_argument("charger.constant_rate: duration is NaN");
  if (duration_s <= 0.0) return from;
  return std::min(1.0, from + battery_power_w_ * duration_s / capacity_j);
}

}  // namespace vertisim::plugins
