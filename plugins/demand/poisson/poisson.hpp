#pragma once
// demand.poisson: passengers arrive at a constant rate, independently per direction (ordered
// pair of vertiports): exponential inter-arrival times, so the count in a period is Poisson.
//
// Parameters:
//   passengers_per_day: 500      expected arrivals per direction per day (plain number, >= 0)
//   passengers_per_hour:         the same rate per hour instead (give one of the two)
//   pairs: [[A, B], [B, A]]      only these directions, by vertiport id (default: every one)
//
// Determinism: each direction draws from its own std::mt19937_64, seeded from the plugin's
// seed and the two vertiport indices, and the exponential draws are computed here rather than
// by std::exponential_distribution (whose algorithm differs between standard libraries). So the
// same seed gives the same passengers everywhere, and restricting `pairs` does not change the
// arrivals of the directions that remain.

#include <cstdint>
#include <string>
#include <vector>

#include "vertisim/sdk/demand_model.hpp"

namespace vertisim::plugins {

class PoissonDemand final : public sdk::DemandModel {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  void configure(const sdk::PluginContext& context) override;
  // Every arrival in [0, horizon_s), sorted by time, then origin, then destination. Throws
  // sdk::ParamError, located on the `pairs` entry, for a vertiport id the network lacks.
  std::vector<sdk::PassengerRequest> generate(const sdk::NetworkInfo& network,
                                              double horizon_s) override;

  double rate_per_s() const { return rate_per_s_; }

 private:
  // A vertiport id written in `pairs`, with where it was written for error messages.
  struct IdRef {
    std::string id;
    sdk::SourceMark mark;
    std::string path;
  };
  struct Direction {
    IdRef origin;
    IdRef destination;
  };

  int resolve(const sdk::NetworkInfo& network, const IdRef& ref) const;

  double rate_per_s_ = 0.0;
  std::uint64_t seed_ = 0;
  bool restricted_ = false;       // `pairs` was given
  std::vector<Direction> pairs_;  // the directions of `pairs`, in file order
};

}  // namespace vertisim::plugins
