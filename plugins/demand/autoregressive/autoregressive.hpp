#pragma once
// demand.autoregressive: the demand model of the optimizer's earlier paper. Passengers arrive
// per direction (ordered pair of vertiports) in hourly Poisson counts whose means follow an
// hourly base profile, with an autoregressive term that carries one hour's surprise into the
// next:
//
//   λ_h  = passengers_per_day · w_{h mod 24}             base mean of hour h (w sums to 1)
//   λ'_h = max(0, λ_h + α (x_{h−1} − λ_{h−1}) λ_h / λ_{h−1})
//   x_h  ~ Poisson(λ'_h)                                  the passengers of hour h
//
// Hour h is the h-th hour after the scenario start (the profile repeats every 24 h; start the
// scenario at local midnight for a clock-hour profile). The first simulated hour, and an hour
// after one with λ_{h−1} = 0, has no AR term (λ'_h = λ_h). With α = 0 (the paper) every hour is
// an independent Poisson count; with 0 < α < 1 the residuals x_h − λ_h of consecutive hours are
// positively correlated (lag-1 correlation α for a flat profile), and the mean stays λ_h
// (except for the rare clamp at 0). The x_h arrival times are independent uniform draws within
// the hour, i.e. the order statistics of the hour; a last, partial hour keeps the draws before
// the horizon, so a shorter horizon gives a prefix of a longer one's arrivals.
//
// Parameters:
//   passengers_per_direction_per_day: 500   ADD, expected arrivals per direction per day, >= 0
//   alpha: 0                                 the AR coefficient α, in (−1, 1)
//   hourly_profile: airport_banks            24 weights >= 0 (hour 0 first, normalised to sum
//                                            1), or a built-in name: airport_banks, flat
//   directions:                              per-direction overrides, by vertiport id:
//     - {from: A, to: B, passengers_per_day: 400, hourly_profile: [...]}
//                                            passengers_per_day and hourly_profile default to
//                                            the values above; directions not listed keep them
//
// The built-in airport_banks profile (percent of the day, hours 0..23; kAirportBanks below):
//   00–05: 0.4 0.3 0.2 0.2 0.4 1.2    06–11: 3.5 7.0 8.5 7.5 6.0 5.0
//   12–17: 4.8 4.8 5.0 5.5 6.2 7.8    18–23: 8.3 6.8 4.8 3.0 1.9 0.9
// low at night (0.2–0.4 % per hour 00–05, 2.7 % of the day in those 6 h), a morning bank
// peaking at 08–09 (8.5 %), a midday plateau (≈ 5 %), an evening bank peaking at 18–19
// (8.3 %), then a decline to midnight.
//
// Determinism: each direction draws from its own std::mt19937_64 seeded from the plugin's seed
// and the two vertiport indices; Poisson counts and uniforms are computed here, not by <random>
// distributions (whose algorithms differ between standard libraries). Same seed, same passengers.

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "vertisim/sdk/demand_model.hpp"

namespace vertisim::plugins {

class AutoregressiveDemand final : public sdk::DemandModel {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  using Profile = std::array<double, 24>;  // weights of hours 0..23, summing to 1

  // The built-in airport-bank profile in percent of the day (sums to 100).
  static constexpr Profile kAirportBanks = {0.4, 0.3, 0.2, 0.2, 0.4, 1.2, 3.5, 7.0,
                                            8.5, 7.5, 6.0, 5.0, 4.8, 4.8, 5.0, 5.5,
                                            6.2, 7.8, 8.3, 6.8, 4.8, 3.0, 1.9, 0.9};

  void configure(const sdk::PluginContext& context) override;
  // Every arrival in [0, horizon_s), sorted by time, then origin, then destination. Throws
  // sdk::ParamError, located on the `directions` entry, for a vertiport id the network lacks.
  std::vector<sdk::PassengerRequest> generate(const sdk::NetworkInfo& network,
                                              double horizon_s) override;

  double alpha() const { return alpha_; }
  double passengers_per_day() const { return per_day_; }
  // The normalised default profile.
  const Profile& profile() const { return profile_; }

  // A Poisson(mean) count from `engine` by inversion (in chunks of mean <= 500, which add up),
  // the same on every platform. Exposed for tests.
  static std::int64_t poisson(std::mt19937_64& engine, double mean);

 private:
  struct IdRef {
    std::string id;
    sdk::SourceMark mark;
    std::string path;
  };
  struct Override {
    IdRef from;
    IdRef to;
    double per_day = 0.0;
    Profile profile{};
  };

  int resolve(const sdk::NetworkInfo& network, const IdRef& ref) const;
  // Arrivals of one direction, appended to `out`.
  void generate_direction(int origin, int destination, double per_day, const Profile& profile,
                          double horizon_s, std::vector<sdk::PassengerRequest>& out) const;

  double per_day_ = 0.0;
  double alpha_ = 0.0;
  Profile profile_{};
  std::uint64_t seed_ = 0;
  std::vector<Override> overrides_;
};

}  // namespace vertisim::plugins
