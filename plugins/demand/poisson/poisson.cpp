#include "poisson.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

namespace vertisim::plugins {
namespace {

constexpr double kDay = 86400.0;
constexpr double kHour = 3600.0;

// A uniform draw in (0, 1] from the top 53 bits of the engine.
double uniform_open_zero(std::mt19937_64& engine) {
  return static_cast<double>((engine() >> 11) + 1) * 0x1.0p-53;
}

// The engine of one direction: the plugin's seed mixed with the two vertiport indices.
std::mt19937_64 direction_engine(std::uint64_t seed, int origin, int destination) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(origin),
                         static_cast<std::uint32_t>(destination)};
  return std::mt19937_64(sequence);
}

}  // namespace

sdk::ParamSpecList PoissonDemand::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"passengers_per_day", K::number, "", "500", "[0, 1e9]",
       "expected arrivals per direction per day"},
      {"passengers_per_hour", K::number, "", "", "[0, 1e9]",
       "instead of `passengers_per_day`: arrivals per direction per hour"},
      {"pairs", K::list, "[origin, destination]", "", "",
       "the directions with demand; default every ordered pair"},
  };
  return sdk::param_list(specs);
}

void PoissonDemand::configure(const sdk::PluginContext& context) {
  const sdk::Params& params = context.params;
  seed_ = context.seed;

  const sdk::Range non_negative{0.0, 1e9};
  const bool per_hour = params.has("passengers_per_hour");
  if (per_hour && params.has("passengers_per_day"))
    params.fail("passengers_per_hour", "give passengers_per_day or passengers_per_hour, not both");
  rate_per_s_ = per_hour ? params.number("passengers_per_hour", 0.0, non_negative) / kHour
                         : params.number("passengers_per_day", 500.0, non_negative) / kDay;

  // `pairs` is a list of two-item lists, which no Params getter reads: has() records the key as
  // known, and the nodes are read directly.
  restricted_ = params.has("pairs");
  pairs_.clear();
  if (!restricted_) return;
  const sdk::ParamNode& list = *params.node().find("pairs");
  const std::string path = params.path_of("pairs");
  if (list.type != sdk::ParamNode::Type::sequence || list.items.empty())
    params.fail("pairs", "expected a non-empty list of [origin, destination] pairs",
                "e.g. pairs: [[A, B], [B, A]]; leave it out for every direction");
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    const sdk::ParamNode& pair = list.items[i];
    const std::string pair_path = path + "." + std::to_string(i);
    const bool ok = pair.type == sdk::ParamNode::Type::sequence && pair.items.size() == 2 &&
                    pair.items[0].type == sdk::ParamNode::Type::scalar &&
                    pair.items[1].type == sdk::ParamNode::Type::scalar;
    if (!ok)
      throw sdk::ParamError(pair.mark, pair_path, "expected a pair of vertiport ids",
                            "e.g. [A, B] for passengers from A to B");
    Direction d{{pair.items[0].scalar, pair.items[0].mark, pair_path + ".0"},
                {pair.items[1].scalar, pair.items[1].mark, pair_path + ".1"}};
    if (d.origin.id == d.destination.id)
      throw sdk::ParamError(pair.mark, pair_path,
                            "origin and destination are both '" + d.origin.id + "'");
    for (const Direction& earlier : pairs_) {
      if (earlier.origin.id == d.origin.id && earlier.destination.id == d.destination.id)
        throw sdk::ParamError(
            pair.mark, pair_path,
            "direction " + d.origin.id + " -> " + d.destination.id + " is listed twice");
    }
    pairs_.push_back(std::move(d));
  }
}

int PoissonDemand::resolve(const sdk::NetworkInfo& network, const IdRef& ref) const {
  return sdk::require_vertiport(network, ref.id, ref.mark, ref.path);
}

std::vector<sdk::PassengerRequest> PoissonDemand::generate(const sdk::NetworkInfo& network,
                                                           double horizon_s) {
  std::vector<std::pair<int, int>> directions;
  if (restricted_) {
    for (const Direction& d : pairs_)
      directions.emplace_back(resolve(network, d.origin), resolve(network, d.destination));
  } else {
    const int n = static_cast<int>(network.vertiports.size());
    for (int o = 0; o < n; ++o)
      for (int d = 0; d < n; ++d)
        if (o != d) directions.emplace_back(o, d);
  }

  std::vector<sdk::PassengerRequest> out;
  if (rate_per_s_ <= 0.0 || !(horizon_s > 0.0)) return out;
  out.reserve(static_cast<std::size_t>(rate_per_s_ * horizon_s * directions.size() * 1.1) + 16);
  for (const auto& [origin, destination] : directions) {
    std::mt19937_64 engine = direction_engine(seed_, origin, destination);
    // Inverse transform: -ln(U) / rate is exponential for U uniform in (0, 1].
    for (double t = -std::log(uniform_open_zero(engine)) / rate_per_s_; t < horizon_s;
         t += -std::log(uniform_open_zero(engine)) / rate_per_s_) {
      out.push_back({t, origin, destination});
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    if (a.arrival_time_s != b.arrival_time_s) return a.arrival_time_s < b.arrival_time_s;
    if (a.origin != b.origin) return a.origin < b.origin;
    return a.destination < b.destination;
  });
  return out;
}

}  // namespace vertisim::plugins
