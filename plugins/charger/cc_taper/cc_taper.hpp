#pragma once
// charger.cc_taper: VertiSim's charger curve (after EV charging data). The battery takes the
// charger's power × efficiency (350 kW × 0.9 = 315 kW) up to the elbow SoC (20 %), then a power
// that falls linearly to 0 at 100 % SoC. In general the power into the battery is
// P · f(SoC), with P = power × efficiency and f a piecewise-linear power fraction given by
// breakpoints; the default curve is [{soc: 0, 1}, {soc: elbow_soc, 1}, {soc: 100 %, 0}].
//
// Analytic solution per segment [s_a, s_b] of the curve, E the battery capacity: with
// f(s) = f_a + k (s − s_a),
//   k = 0:  t(s1 → s2) = E (s2 − s1) / (P f_a)
//   k ≠ 0:  t(s1 → s2) = E / (P k) · ln(f(s2) / f(s1)),  s(t) = s1 + f(s1) (exp(P k t / E) − 1) / k
// so above the default elbow s_e: 1 − s(t) = (1 − s_e) exp(−P t / (E (1 − s_e))). With 160 kWh,
// 0 → 20 % takes 365.714 s and 20 → 80 % takes (E (1 − s_e) / P) ln 4 = 2027.9 s.
//
// "Full": where the power tends to 0 at 100 %, 100 % is reached only asymptotically. The battery
// counts as full at SoC s_full = 1 − full_tolerance:
//   - time_to_charge_s(a, b) for b ≥ s_full is the time from a to s_full (0 when a ≥ s_full);
//     with full_tolerance 0 and zero power at 100 %, the time to 100 % is +inf;
//   - soc_after(a, t) is exactly 1 once t ≥ time_to_charge_s(a, 1) (and for any t > 0 when
//     a ≥ s_full), and the SoC of the curve, below s_full, before that.
// So soc_after(a, time_to_charge_s(a, b)) == b for b < s_full, and == 1 for b ≥ s_full.
//
// Parameters:
//   power:          350 kW   what the charger draws (plain numbers in kW), > 0
//   efficiency:     0.9      share that reaches the battery (0.9 or "90 %"), in (0, 1]
//   elbow_soc:      20 %     end of the constant-power part, strictly between 0 and 100 %
//   full_tolerance: 0.1 %    the battery counts as full at 100 % − full_tolerance, in [0, 50 %]
//   curve:                   instead of elbow_soc, breakpoints of the power fraction f:
//     [{soc: 20 %, power_fraction: 1.0}, {soc: 80 %, power_fraction: 0.4},
//      {soc: 100 %, power_fraction: 0}]
//                            at least 2, soc strictly increasing in [0, 100 %], power_fraction in
//                            (0, 1] (0 allowed only at soc 100 %); f is held constant below the
//                            first and above the last breakpoint.
//
// SoC inputs are clamped to [0, 1]; a NaN SoC or duration, or a capacity that is not positive
// and finite, throws std::invalid_argument. The power at SoC ≥ 1 is 0.

#include <cstddef>
#include <vector>

#include "vertisim/sdk/charger_model.hpp"

namespace vertisim::plugins {

class CcTaperCharger final : public sdk::ChargerModel {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  struct Breakpoint {
    double soc = 0.0;
    double power_fraction = 0.0;
  };

  void configure(const sdk::PluginContext& context) override;
  // P · f(soc) for soc < 1, 0 at soc ≥ 1.
  double battery_power_w(double soc, double capacity_j) const override;
  // See "Full" above; 0 when soc_to <= soc_from.
  double time_to_charge_s(double soc_from, double soc_to, double capacity_j) const override;
  // See "Full" above; soc_from for duration <= 0.
  double soc_after(double soc_from, double duration_s, double capacity_j) const override;

  // P = power × efficiency, the battery power of the constant part.
  double max_battery_power_w() const { return max_power_w_; }
  // 1 − full_tolerance.
  double full_soc() const { return full_soc_; }
  // The curve over [0, 1]: the configured breakpoints, extended to SoC 0 and 1.
  const std::vector<Breakpoint>& curve() const { return points_; }

 private:
  // Index of the segment [points_[i], points_[i + 1]] that holds `soc` (the upper one at a
  // breakpoint).
  std::size_t segment_of(double soc) const;
  double fraction_at(std::size_t segment, double soc) const;
  double slope(std::size_t segment) const;
  // Seconds from s1 to s2 (s1 <= s2) inside one segment; +inf if the power reaches 0 first.
  double segment_time(std::size_t segment, double s1, double s2, double capacity_j) const;
  // SoC after t seconds from s1 inside one segment, assuming the segment does not end first.
  double segment_advance(std::size_t segment, double s1, double t, double capacity_j) const;
  // Seconds from a to b (a <= b <= 1), summed segment by segment.
  double charge_time(double a, double b, double capacity_j) const;

  std::vector<Breakpoint> points_;  // points_.front().soc == 0, points_.back().soc == 1
  double max_power_w_ = 0.0;
  double full_soc_ = 1.0;
};

}  // namespace vertisim::plugins
