#include "basic_wind.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace vertisim::plugins {

ConstantWind::ConstantWind(double speed_mps, double from_rad)
    : base_(sdk::wind_from(speed_mps, from_rad)) {}

sdk::ParamSpecList ConstantWind::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"speed", K::quantity, "m/s", "", "[0, 300 m/s]", "wind speed (required unless `levels`)"},
      {"from", K::quantity, "deg", "", "[-360, 360] deg",
       "where the wind blows from, clockwise from true north (required unless `levels`)"},
      {"power_law", K::map, "exponent, reference_altitude, ground_elevation", "", "",
       "optional altitude profile of the speed"},
      {"levels", K::list, "{altitude, speed, from}", "", "",
       "instead of speed/from/power_law: wind by altitude"},
  };
  return sdk::param_list(specs);
}

void ConstantWind::configure(const sdk::PluginContext& context) {
  const sdk::Params& p = context.params;
  const sdk::Range speed_range{0.0, 300.0};
  constexpr double kTurn = 2.0 * 3.14159265358979323846;  // 360 deg in rad
  const sdk::Range from_range{-kTurn, kTurn};
  const sdk::Range altitude_range{-500.0, 50000.0};
  if (p.has("levels")) {
    for (const char* key : {"speed", "from", "power_law"}) {
      if (p.has(key))
        p.fail(key, std::string("'") + key + "' cannot be combined with 'levels'",
               "give the wind of every level in the table");
    }
    const std::vector<sdk::Params> rows = p.list("levels");
    if (rows.empty()) p.fail("levels", "needs at least one level");
    levels_.clear();
    for (const sdk::Params& row : rows) {
      Level l;
      l.altitude_m = row.require_quantity("altitude", sdk::Dimension::length, "m", altitude_range);
      const double speed = row.require_quantity("speed", sdk::Dimension::speed, "m/s", speed_range);
      const double from = row.require_quantity("from", sdk::Dimension::angle, "deg", from_range);
      l.wind = sdk::wind_from(speed, from);
      if (!levels_.empty() && !(l.altitude_m > levels_.back().altitude_m))
        row.fail("altitude", "levels must be listed by strictly increasing altitude");
      levels_.push_back(l);
    }
    return;
  }
  const double speed = p.require_quantity("speed", sdk::Dimension::speed, "m/s", speed_range);
  const double from = p.require_quantity("from", sdk::Dimension::angle, "deg", from_range);
  base_ = sdk::wind_from(speed, from);
  levels_.clear();
  power_law_ = false;
  if (const auto law = p.optional_child("power_law")) {
    power_law_ = true;
    exponent_ = law->number("exponent", 0.143, {0.0, 1.0});
    reference_altitude_m_ = law->has("reference_altitude")
                                ? law->quantity("reference_altitude", "1 m", {1e-3, 1e5})
                                : 1500.0 * 0.3048;
    ground_elevation_m_ =
        law->has("ground_elevation") ? law->quantity("ground_elevation", "1 m", {-1e3, 1e4}) : 0.0;
  }
}

sdk::WindVector ConstantWind::wind(const sdk::WindQuery& q) const {
  if (!levels_.empty()) {
    const double z = q.altitude_m;
    if (z <= levels_.front().altitude_m) return levels_.front().wind;
    if (z >= levels_.back().altitude_m) return levels_.back().wind;
    const auto it = std::upper_bound(levels_.begin(), levels_.end(), z,
                                     [](double a, const Level& l) { return a < l.altitude_m; });
    const Level& hi = *it;
    const Level& lo = *(it - 1);
    const double w = (z - lo.altitude_m) / (hi.altitude_m - lo.altitude_m);
    return sdk::WindVector{lo.wind.east + w * (hi.wind.east - lo.wind.east),
                           lo.wind.north + w * (hi.wind.north - lo.wind.north)};
  }
  if (!power_law_) return base_;
  const double h = q.altitude_m - ground_elevation_m_;
  if (h <= 0.0) return {};
  const double f = std::pow(h / reference_altitude_m_, exponent_);
  return sdk::WindVector{base_.east * f, base_.north * f};
}

sdk::ParamSpecList CalmWind::parameters() {
  return {};
}

}  // namespace vertisim::plugins
