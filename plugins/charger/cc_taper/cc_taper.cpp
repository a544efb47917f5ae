#include "cc_taper.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace vertisim::plugins {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr sdk::Range kAnyValue{-kInfinity, kInfinity};

std::string percent(double fraction) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, fraction * 100.0);
  return (ec == std::errc() ? std::string(buffer, end) : std::to_string(fraction * 100.0)) + " %";
}

double clamp_soc(double soc) {
  if (std::isnan(soc)) throw std::invalid_argument("charger.cc_taper: SoC is NaN");
  return std::clamp(soc, 0.0, 1.0);
}

void check_capacity(double capacity_j) {
  if (!(capacity_j > 0.0) || !std::isfinite(capacity_j))
    throw std::invalid_argument("charger.cc_taper: battery capacity must be positive, got " +
                                std::to_string(capacity_j) + " J");
}

}  // namespace

sdk::ParamSpecList CcTaperCharger::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"power", K::quantity, "kW", "350 kW", "> 0", "what the charger draws"},
      {"efficiency", K::fraction, "", "0.9", "(0, 1]", "share that reaches the battery"},
      {"elbow_soc", K::fraction, "", "20 %", "(0, 1)",
       "end of the constant-power part (not with `curve`)"},
      {"full_tolerance", K::fraction, "", "0.1 %", "[0, 50 %]",
       "the battery counts as full at 100 % − tolerance"},
      {"curve", K::list, "{soc, power_fraction}", "", "",
       "instead of `elbow_soc`: the general curve, at least 2 breakpoints"},
  };
  return sdk::param_list(specs);
}

void CcTaperCharger::configure(const sdk::PluginContext& context) {
  const sdk::Params& params = context.params;

  const double power_w = params.quantity("power", "350 kW", {0.0, kInfinity});
  if (power_w <= 0.0) params.fail("power", "must be greater than zero");
  const double efficiency = params.fraction("efficiency", 0.9, kAnyValue);
  if (!(efficiency > 0.0 && efficiency <= 1.0))
    params.fail("efficiency", "must lie in (0, 1], found " + percent(efficiency),
                "the share of the charger's power that reaches the battery");
  const double tolerance = params.fraction("full_tolerance", 0.001, kAnyValue);
  if (!(tolerance >= 0.0 && tolerance <= 0.5))
    params.fail("full_tolerance", "must lie between 0 and 50 %, found " + percent(tolerance),
                "the battery counts as full at 100 % minus this");

  std::vector<Breakpoint> points;
  if (params.has("curve")) {
    if (params.has("elbow_soc"))
      params.fail("elbow_soc", "give elbow_soc or curve, not both",
                  "the curve's breakpoints include the elbow");
    const std::vector<sdk::Params> items = params.list("curve");
    if (items.size() < 2)
      params.fail("curve", "expected at least 2 breakpoints",
                  "e.g. [{soc: 20 %, power_fraction: 1}, {soc: 100 %, power_fraction: 0}]");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const sdk::Params& item = items[i];
      if (!item.has("soc")) item.fail("soc", "missing required key 'soc'", "e.g. soc: 20 %");
      if (!item.has("power_fraction"))
        item.fail("power_fraction", "missing required key 'power_fraction'",
                  "the battery power there as a share of power x efficiency, e.g. 1.0");
      Breakpoint p;
      p.soc = item.fraction("soc", 0.0);
      p.power_fraction = item.fraction("power_fraction", 0.0);
      if (!points.empty() && p.soc <= points.back().soc)
        item.fail("soc",
                  "breakpoint SoC " + percent(p.soc) + " is not above the previous one (" +
                      percent(points.back().soc) + ")",
                  "list the breakpoints in increasing SoC");
      if (p.power_fraction <= 0.0 && p.soc < 1.0)
        item.fail("power_fraction", "must be greater than 0 below 100 % SoC",
                  "with zero power the SoC above " + percent(p.soc) + " could never be reached");
      points.push_back(p);
    }
  } else {
    const double elbow = params.fraction("elbow_soc", 0.2, kAnyValue);
    if (!(elbow > 0.0 && elbow < 1.0))
      params.fail("elbow_soc", "must lie strictly between 0 and 100 %, found " + percent(elbow),
                  "the SoC where constant power ends and the taper begins");
    points = {{elbow, 1.0}, {1.0, 0.0}};
  }
  // Constant below the first and above the last breakpoint.
  if (points.front().soc > 0.0) points.insert(points.begin(), {0.0, points.front().power_fraction});
  if (points.back().soc < 1.0) points.push_back({1.0, points.back().power_fraction});

  points_ = std::move(points);
  max_power_w_ = power_w * efficiency;
  full_soc_ = 1.0 - tolerance;
}

std::size_t CcTaperCharger::segment_of(double soc) const {
  std::size_t i = 0;
  while (i + 2 < points_.size() && points_[i + 1].soc <= soc) ++i;
  return i;
}

double CcTaperCharger::slope(std::size_t segment) const {
  const Breakpoint& a = points_[segment];
  const Breakpoint& b = points_[segment + 1];
  return (b.power_fraction - a.power_fraction) / (b.soc - a.soc);
}

double CcTaperCharger::fraction_at(std::size_t segment, double soc) const {
  const Breakpoint& a = points_[segment];
  const Breakpoint& b = points_[segment + 1];
  if (soc >= b.soc) return b.power_fraction;  // exact at the breakpoint
  // Interpolate from the nearer end: no cancellation where f is small near a zero end.
  const double f = soc - a.soc <= b.soc - soc ? a.power_fraction + slope(segment) * (soc - a.soc)
                                              : b.power_fraction + slope(segment) * (soc - b.soc);
  return std::max(0.0, f);
}

double CcTaperCharger::segment_time(std::size_t segment, double s1, double s2,
                                    double capacity_j) const {
  if (s2 <= s1) return 0.0;
  const double f1 = fraction_at(segment, s1);
  if (f1 <= 0.0 || fraction_at(segment, s2) <= 0.0) return kInfinity;
  const double k = slope(segment);
  if (k == 0.0) return capacity_j * (s2 - s1) / (max_power_w_ * f1);
  // ln(f(s2) / f(s1)) = ln(1 + k (s2 − s1) / f1), accurate for small changes too.
  const double x = k * (s2 - s1) / f1;
  if (x <= -1.0) return kInfinity;  // the power reaches 0 at s2
  return capacity_j / (max_power_w_ * k) * std::log1p(x);
}

double CcTaperCharger::segment_advance(std::size_t segment, double s1, double t,
                                       double capacity_j) const {
  const double f1 = fraction_at(segment, s1);
  const double k = slope(segment);
  if (k == 0.0) return s1 + max_power_w_ * f1 * t / capacity_j;
  return s1 + f1 * std::expm1(max_power_w_ * k * t / capacity_j) / k;
}

double CcTaperCharger::charge_time(double a, double b, double capacity_j) const {
  double total = 0.0;
  double s = a;
  for (std::size_t i = segment_of(a); s < b && i + 1 < points_.size(); ++i) {
    const double end = std::min(points_[i + 1].soc, b);
    total += segment_time(i, s, end, capacity_j);
    s = end;
  }
  return total;
}

double CcTaperCharger::battery_power_w(double soc, double capacity_j) const {
  check_capacity(capacity_j);
  const double s = clamp_soc(soc);
  if (s >= 1.0) return 0.0;
  return max_power_w_ * fraction_at(segment_of(s), s);
}

double CcTaperCharger::time_to_charge_s(double soc_from, double soc_to, double capacity_j) const {
  check_capacity(capacity_j);
  const double a = clamp_soc(soc_from);
  const double b = std::min(clamp_soc(soc_to), full_soc_);
  if (b <= a) return 0.0;
  return charge_time(a, b, capacity_j);
}

double CcTaperCharger::soc_after(double soc_from, double duration_s, double capacity_j) const {
  check_capacity(capacity_j);
  const double a = clamp_soc(soc_from);
  if (std::isnan(duration_s)) throw std::invalid_argument("charger.cc_taper: duration is NaN");
  if (duration_s <= 0.0) return a;
  if (a >= full_soc_) return 1.0;
  // The same sum time_to_charge_s(a, 1) returns, so its result gives exactly 1 here.
  if (duration_s >= charge_time(a, full_soc_, capacity_j)) return 1.0;
  double s = a;
  double remaining = duration_s;
  for (std::size_t i = segment_of(a); i + 1 < points_.size(); ++i) {
    const double end = std::min(points_[i + 1].soc, full_soc_);
    const double t = segment_time(i, s, end, capacity_j);
    if (t < remaining) {
      remaining -= t;
      s = end;
      continue;
    }
    return std::clamp(segment_advance(i, s, remaining, capacity_j), s, end);
  }
  return s;  // not reached: the time to full_soc_ exceeds duration_s
}

}  // namespace vertisim::plugins
