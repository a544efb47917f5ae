#include "autoregressive.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace vertisim::plugins {
namespace {

constexpr double kHour = 3600.0;
constexpr int kHoursPerDay = 24;
constexpr double kMaxHorizonS = 3660.0 * 86400.0;  // 10 years

// A uniform draw in [0, 1) from the top 53 bits of the engine.
double uniform(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

// The engine of one direction: the plugin's seed mixed with the two vertiport indices.
std::mt19937_64 direction_engine(std::uint64_t seed, int origin, int destination) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(origin),
                         static_cast<std::uint32_t>(destination)};
  return std::mt19937_64(sequence);
}

// Poisson(mean) by inversion of the CDF, for mean <= 500 (exp(-mean) stays a normal double).
std::int64_t poisson_inversion(std::mt19937_64& engine, double mean) {
  const double u = uniform(engine);
  std::int64_t k = 0;
  double p = std::exp(-mean);
  double cdf = p;
  while (u >= cdf) {
    ++k;
    p *= mean / static_cast<double>(k);
    cdf += p;
    // Past the mean, once the terms no longer move the sum, the rest of the tail is negligible.
    if (static_cast<double>(k) > mean && p < 1e-17) break;
  }
  return k;
}

// A profile read from `key` of `params`: a built-in name or 24 weights, normalised to sum 1.
AutoregressiveDemand::Profile read_profile(const sdk::Params& params, std::string_view key,
                                           const AutoregressiveDemand::Profile& fallback) {
  AutoregressiveDemand::Profile out{};
  if (!params.has(key)) return fallback;
  const sdk::ParamNode& node = *params.node().find(key);
  if (node.type == sdk::ParamNode::Type::scalar) {
    const std::string name = params.choice(key, {"airport_banks", "flat"}, "airport_banks");
    if (name == "flat") {
      out.fill(1.0);
    } else {
      out = AutoregressiveDemand::kAirportBanks;
    }
  } else {
    const std::vector<double> weights = params.numbers(key);
    if (weights.size() != out.size())
      params.fail(key, "expected 24 hourly weights, found " + std::to_string(weights.size()),
                  "one weight per hour, hour 0 first; or a built-in name: airport_banks, flat");
    for (std::size_t h = 0; h < weights.size(); ++h) {
      if (weights[h] < 0.0)
        throw sdk::ParamError(node.items[h].mark, params.path_of(key) + "." + std::to_string(h),
                              "hourly weight must not be negative");
      out[h] = weights[h];
    }
  }
  const double sum = std::accumulate(out.begin(), out.end(), 0.0);
  if (!(sum > 0.0))
    params.fail(key, "the hourly weights add up to 0", "at least one hour needs demand");
  for (double& w : out) w /= sum;
  return out;
}

}  // namespace

std::int64_t AutoregressiveDemand::poisson(std::mt19937_64& engine, double mean) {
  if (!(mean > 0.0)) return 0;
  constexpr double kChunk = 500.0;
  std::int64_t count = 0;
  // Independent Poisson counts add up: Poisson(a + b) = Poisson(a) + Poisson(b).
  while (mean > 0.0) {
    const double part = std::min(mean, kChunk);
    count += poisson_inversion(engine, part);
    mean -= part;
  }
  return count;
}

sdk::ParamSpecList AutoregressiveDemand::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"passengers_per_direction_per_day", K::number, "", "500", "[0, 1e9]",
       "ADD, expected arrivals per direction per day"},
      {"alpha", K::number, "", "0", "(−1, 1)", "the AR coefficient α (0: independent hours)"},
      {"hourly_profile", K::list, "24 numbers ≥ 0, or airport_banks, flat", "airport_banks", "",
       "hour 0 first; normalised to sum 1"},
      {"directions", K::list, "{from, to, passengers_per_day, hourly_profile}", "", "",
       "per-direction overrides"},
  };
  return sdk::param_list(specs);
}

void AutoregressiveDemand::configure(const sdk::PluginContext& context) {
  const sdk::Params& params = context.params;
  seed_ = context.seed;
  const sdk::Range non_negative{0.0, 1e9};
  per_day_ = params.number("passengers_per_direction_per_day", 500.0, non_negative);
  alpha_ = params.number("alpha", 0.0);
  if (!(alpha_ > -1.0 && alpha_ < 1.0))
    params.fail("alpha", "must lie strictly between -1 and 1",
                "0 gives independent hours (the paper); 0.5 carries half of an hour's surplus "
                "into the next");
  Profile builtin{};
  for (std::size_t h = 0; h < builtin.size(); ++h) builtin[h] = kAirportBanks[h] / 100.0;
  profile_ = read_profile(params, "hourly_profile", builtin);

  overrides_.clear();
  const std::vector<sdk::Params> items = params.list("directions");
  for (std::size_t i = 0; i < items.size(); ++i) {
    const sdk::Params& item = items[i];
    auto id_ref = [&item](std::string_view key) {
      const std::string id = item.require_string(key);
      return IdRef{id, item.node().find(key)->mark, item.path_of(key)};
    };
    Override o;
    o.from = id_ref("from");
    o.to = id_ref("to");
    if (o.from.id == o.to.id)
      item.fail("to", "origin and destination are both '" + o.from.id + "'");
    for (const Override& earlier : overrides_) {
      if (earlier.from.id == o.from.id && earlier.to.id == o.to.id)
        item.fail("", "direction " + o.from.id + " -> " + o.to.id + " is listed twice");
    }
    o.per_day = item.number("passengers_per_day", per_day_, non_negative);
    o.profile = read_profile(item, "hourly_profile", profile_);
    overrides_.push_back(std::move(o));
  }
}

int AutoregressiveDemand::resolve(const sdk::NetworkInfo& network, const IdRef& ref) const {
  return sdk::require_vertiport(network, ref.id, ref.mark, ref.path);
}

void AutoregressiveDemand::generate_direction(int origin, int destination, double per_day,
                                              const Profile& profile, double horizon_s,
                                              std::vector<sdk::PassengerRequest>& out) const {
  std::mt19937_64 engine = direction_engine(seed_, origin, destination);
  const auto hours = static_cast<std::int64_t>(std::ceil(horizon_s / kHour));
  double previous_mean = 0.0;  // λ_{h−1}
  std::int64_t previous = 0;   // x_{h−1}
  for (std::int64_t h = 0; h < hours; ++h) {
    const double mean = per_day * profile[static_cast<std::size_t>(h % kHoursPerDay)];
    double effective = mean;
    if (h > 0 && previous_mean > 0.0 && alpha_ != 0.0) {
      effective = std::max(0.0, mean + alpha_ * (static_cast<double>(previous) - previous_mean) *
                                           mean / previous_mean);
    }
    const std::int64_t count = poisson(engine, effective);
    const double hour_start = static_cast<double>(h) * kHour;
    for (std::int64_t i = 0; i < count; ++i) {
      const double t = hour_start + uniform(engine) * kHour;
      if (t < horizon_s) out.push_back({t, origin, destination});
    }
    previous_mean = mean;
    previous = count;
  }
}

std::vector<sdk::PassengerRequest> AutoregressiveDemand::generate(const sdk::NetworkInfo& network,
                                                                  double horizon_s) {
  struct Direction {
    int origin;
    int destination;
    double per_day;
    const Profile* profile;
  };
  const int n = static_cast<int>(network.vertiports.size());
  std::vector<Direction> directions;
  for (int o = 0; o < n; ++o)
    for (int d = 0; d < n; ++d)
      if (o != d) directions.push_back({o, d, per_day_, &profile_});
  for (const Override& o : overrides_) {
    const int origin = resolve(network, o.from);
    const int destination = resolve(network, o.to);
    for (Direction& d : directions) {
      if (d.origin == origin && d.destination == destination) {
        d.per_day = o.per_day;
        d.profile = &o.profile;
      }
    }
  }

  std::vector<sdk::PassengerRequest> out;
  if (!(horizon_s > 0.0)) return out;
  // The hour count and the reservation below are integer casts: a horizon beyond any run (the
  // scenario allows 366 days) is refused, not cast.
  if (!(horizon_s <= kMaxHorizonS))
    throw std::invalid_argument("demand.autoregressive: the horizon (" + std::to_string(horizon_s) +
                                " s) exceeds " + std::to_string(kMaxHorizonS) +
                                " s (10 years), the longest this model generates");
  double expected = 0.0;
  for (const Direction& d : directions) expected += d.per_day * horizon_s / 86400.0;
  out.reserve(static_cast<std::size_t>(std::min(expected * 1.1, 1e8)) + 16);
  for (const Direction& d : directions)
    generate_direction(d.origin, d.destination, d.per_day, *d.profile, horizon_s, out);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    if (a.arrival_time_s != b.arrival_time_s) return a.arrival_time_s < b.arrival_time_s;
    if (a.origin != b.origin) return a.origin < b.origin;
    return a.destination < b.destination;
  });
  return out;
}

}  // namespace vertisim::plugins
