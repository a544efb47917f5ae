#include "@MODEL@.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace @MODEL@_plugin {

namespace sdk = vertisim::sdk;

vertisim::sdk::ParamSpecList @CLASS@::parameters() {
  using K = vertisim::sdk::ParamKind;
  // name, kind, unit of a plain number, default, range, doc
  static constexpr vertisim::sdk::ParamSpec specs[] = {
      {"passengers_per_direction_per_day", K::integer, "", "100", "[0, 1e7]", "passengers per direction per day"},
  };
  return vertisim::sdk::param_list(specs);
}

void @CLASS@::configure(const sdk::PluginContext& context) {
  per_day_ = context.params.integer("passengers_per_direction_per_day", 100, {0, 1e7});
  seed_ = context.seed;
}

std::vector<sdk::PassengerRequest> @CLASS@::generate(const sdk::NetworkInfo& network,
                                                     double horizon_s) {
  std::mt19937_64 random(seed_);
  std::uniform_real_distribution<double> time(0.0, horizon_s);
  const auto count = static_cast<std::int64_t>(std::llround(per_day_ * horizon_s / 86400.0));
  const int n = static_cast<int>(network.vertiports.size());
  std::vector<sdk::PassengerRequest> requests;
  for (int origin = 0; origin < n; ++origin)
    for (int destination = 0; destination < n; ++destination)
      if (origin != destination)
        for (std::int64_t k = 0; k < count; ++k)
          requests.push_back({time(random), origin, destination});
  std::sort(requests.begin(), requests.end(), [](const auto& a, const auto& b) {
    return a.arrival_time_s < b.arrival_time_s;
  });
  return requests;
}

}  // namespace @MODEL@_plugin
