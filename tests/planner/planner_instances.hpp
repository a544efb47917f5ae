#pragma once
// Planning instances for the planner tests and benchmark: hand-sized ones, small random ones,
// and a deterministic synthetic version of the paper's instance (two vertiports 80 miles apart,
// 288 five-minute steps, 2.5 % SoC levels, ADD 500, wind-dependent τ and κ by hour).
//
// Everything here is deterministic across platforms: a splitmix64 generator and inverse-CDF
// sampling, no <random> distributions (their output is implementation-defined).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "vertisim/sdk/fleet_planner.hpp"

namespace vertisim::test {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in (0, 1).
  double uniform() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }

 private:
  std::uint64_t state_;
};

// An instance with every array sized and zero demand; τ = tau and κ = kappa on every route.
inline sdk::PlanningInputs blank_instance(int vertiports, int steps, int levels, int tau, int kappa,
                                          double step_s = 300.0) {
  sdk::PlanningInputs in;
  in.vertiports = vertiports;
  in.steps = steps;
  in.step_s = step_s;
  in.soc_levels = levels;
  in.reserve_soc = 0.2;
  in.level_soc = 0.8 / levels;
  const std::size_t n = static_cast<std::size_t>(vertiports * vertiports * steps);
  in.flight_demand.assign(n, 0);
  in.flight_steps.assign(n, tau);
  in.flight_levels.assign(n, kappa);
  for (int i = 0; i < vertiports; ++i)
    for (int t = 0; t < steps; ++t) {
      in.flight_steps[in.index(i, i, t)] = 0;
      in.flight_levels[in.index(i, i, t)] = 0;
    }
  in.charge_time_s.assign(static_cast<std::size_t>(levels), step_s);
  in.chargers.assign(static_cast<std::size_t>(vertiports), -1);
  return in;
}

// The cc_taper charger curve (docs/architecture.md §5.3): `power` × `efficiency` into the battery,
// constant up to the elbow SoC, then a linear taper to zero at 100 %. Seconds from SoC a to b (a <
// b < 1).
inline double taper_charge_time_s(double a, double b, double capacity_j = 160.0 * 3.6e6,
                                  double power_w = 350e3, double efficiency = 0.9,
                                  double elbow = 0.2) {
  const double p = power_w * efficiency;
  double t = 0.0;
  if (a < elbow) {
    const double top = std::min(b, elbow);
    t += (top - a) * capacity_j / p;
    a = top;
  }
  // Above the elbow ds/dt = p (1 - s) / ((1 - elbow) E): dt = E (1 - elbow) / p · ds / (1 - s).
  if (b > a) t += capacity_j * (1.0 - elbow) / p * std::log((1.0 - a) / (1.0 - b));
  return t;
}

// γ_k for K levels of (1 - reserve) / K above the reserve; "full" means within `full_tolerance`
// of 100 % SoC (the taper only reaches 100 % asymptotically).
inline std::vector<double> taper_gammas(int levels, double reserve = 0.2,
                                        double full_tolerance = 0.005) {
  std::vector<double> g;
  const double step = (1.0 - reserve) / levels;
  for (int k = 1; k <= levels; ++k) {
    const double a = reserve + (k - 1) * step;
    const double b = std::min(reserve + k * step, 1.0 - full_tolerance);
    g.push_back(taper_charge_time_s(a, b));
  }
  return g;
}

// A small random instance for cross-checks: 2..V vertiports, few steps, random τ/κ per
// departure step, sparse demand, increasing γ, optionally charger limits.
inline sdk::PlanningInputs random_instance(std::uint64_t seed, int vertiports, int steps,
                                           int levels, bool charger_limits = false) {
  SplitMix64 rng(seed);
  sdk::PlanningInputs in = blank_instance(vertiports, steps, levels, 1, 1);
  for (int i = 0; i < vertiports; ++i)
    for (int j = 0; j < vertiports; ++j) {
      if (i == j) continue;
      for (int t = 0; t < steps; ++t) {
        const std::size_t ix = in.index(i, j, t);
        in.flight_steps[ix] = 1 + rng.below(3);
        in.flight_levels[ix] = 1 + rng.below(std::max(1, levels / 2));
        in.flight_demand[ix] = rng.uniform() < 0.3 ? 1 + rng.below(2) : 0;
      }
    }
  for (int k = 0; k < levels; ++k)
    in.charge_time_s[static_cast<std::size_t>(k)] = 100.0 + 60.0 * k + 80.0 * rng.uniform();
  if (charger_limits)
    for (int i = 0; i < vertiports; ++i)
      in.chargers[static_cast<std::size_t>(i)] = 1 + rng.below(3);
  return in;
}

// Hourly shares of the day's passengers: an airport flight-bank shape (quiet night, morning
// and evening banks, a midday shoulder). Sums to 1.
inline std::vector<double> airport_bank_profile() {
  std::vector<double> w = {0.2, 0.1, 0.1, 0.1, 0.3, 0.8, 1.6, 2.4, 2.6, 2.0, 1.5, 1.4,
                           1.5, 1.6, 1.7, 2.0, 2.4, 2.6, 2.3, 1.8, 1.3, 0.9, 0.6, 0.4};
  double sum = 0.0;
  for (double v : w) sum += v;
  for (double& v : w) v /= sum;
  return w;
}

struct PaperInstanceOptions {
  int vertiports = 2;
  int levels = 32;            // K; 32 levels of 2.5 % from 20 to 100 %
  double add = 500.0;         // passengers per vertiport per day (split over destinations)
  int seats = 4;              // a flight leaves when this many wait ...
  double max_wait_s = 300.0;  // ... or when the first has waited this long
  int chargers = -1;          // per vertiport; -1 = no limit
  std::uint64_t seed = 20240501;
};

// The synthetic paper-size instance. Route i->j of length D_ij (80 miles for 2 vertiports,
// 48..80 miles otherwise): flight time (34 ± 9.5) · D/80 minutes (24.5..43.5 min at 80 miles)
// and SoC use (33.5 ± 8.5) % · D/80 by departure step, the sign flipping with direction (a tailwind
// one way is a headwind the other way) and the amplitude following a diurnal wind cycle; τ and κ
// are rounded up to whole steps and levels. Demand: Poisson arrivals per hour with the airport-bank
// profile, aggregated into flights by the 4-passengers-or-5-minutes rule.
inline sdk::PlanningInputs paper_instance(const PaperInstanceOptions& o = {}) {
  constexpr int S = 288;
  constexpr double step_s = 300.0;
  const int V = o.vertiports;
  const int K = o.levels;
  sdk::PlanningInputs in = blank_instance(V, S, K, 1, 1, step_s);
  in.charge_time_s = taper_gammas(K);
  in.chargers.assign(static_cast<std::size_t>(V), o.chargers);
  const double level_soc = 0.8 / K;
  const double pi = 3.14159265358979323846;
  const std::vector<double> profile = airport_bank_profile();
  SplitMix64 rng(o.seed);
  for (int i = 0; i < V; ++i)
    for (int j = 0; j < V; ++j) {
      if (i == j) continue;
      const int lo = std::min(i, j), hi = std::max(i, j);
      const double miles =
          V == 2 ? 80.0 : 48.0 + 32.0 * static_cast<double>((lo * 7 + hi * 3) % 5) / 4.0;
      const double scale = miles / 80.0;
      const double sign = i < j ? 1.0 : -1.0;
      // Diurnal wind: strongest in the afternoon, a second harmonic for a less regular day;
      // scaled to [-1, 1] over the day.
      std::vector<double> wind(static_cast<std::size_t>(S));
      double peak = 0.0;
      for (int t = 0; t < S; ++t) {
        const double h = t * step_s / 3600.0;
        wind[static_cast<std::size_t>(t)] = 0.75 * std::cos(2.0 * pi * (h - 15.0) / 24.0) +
                                            0.25 * std::cos(4.0 * pi * (h - 3.0 + lo + hi) / 24.0);
        peak = std::max(peak, std::fabs(wind[static_cast<std::size_t>(t)]));
      }
      for (int t = 0; t < S; ++t) {
        const double w = wind[static_cast<std::size_t>(t)] / peak;
        const double minutes = scale * (34.0 + 9.5 * sign * w);
        const double soc = scale * (0.335 + 0.085 * sign * w);
        const std::size_t ix = in.index(i, j, t);
        in.flight_steps[ix] =
            std::max(1, static_cast<int>(std::ceil(minutes * 60.0 / step_s - 1e-9)));
        in.flight_levels[ix] = std::max(1, static_cast<int>(std::ceil(soc / level_soc - 1e-9)));
      }
      // Passengers i -> j.
      const double add = o.add / (V - 1);
      std::vector<double> arrivals;
      for (int hour = 0; hour < 24; ++hour) {
        const double rate = add * profile[static_cast<std::size_t>(hour)] / 3600.0;
        double clock = hour * 3600.0;
        while (true) {
          clock += -std::log(rng.uniform()) / rate;
          if (clock >= (hour + 1) * 3600.0) break;
          arrivals.push_back(clock);
        }
      }
      // 4 passengers or 5 minutes.
      std::size_t q = 0;
      while (q < arrivals.size()) {
        const double first = arrivals[q];
        std::size_t last = q;
        while (last + 1 < arrivals.size() && last + 1 - q < static_cast<std::size_t>(o.seats) &&
               arrivals[last + 1] <= first + o.max_wait_s)
          ++last;
        const double depart = (last - q + 1 == static_cast<std::size_t>(o.seats))
                                  ? arrivals[last]
                                  : first + o.max_wait_s;
        const int step = static_cast<int>(std::floor(depart / step_s)) % S;
        ++in.flight_demand[in.index(i, j, step)];
        q = last + 1;
      }
    }
  return in;
}

}  // namespace vertisim::test
