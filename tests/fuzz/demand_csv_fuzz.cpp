// Fuzz target: the arrivals file of demand.csv (plugins/demand/csv/csv_demand.hpp), read in
// configure() and checked against a network of vertiports A, B and C and a one-day horizon in
// generate(), as the host calls them.

#include <cstddef>
#include <cstdint>

#include "csv_demand.hpp"
#include "fuzz_support.hpp"
#include "vertisim/sdk/testing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vertisim;
  static const fuzz::InputFile file("arrivals.csv");
  const auto& path = file.write(fuzz::as_text(data, size));
  fuzz::expect_accept_or_reject([&] {
    plugins::CsvDemand demand;
    const sdk::ScenarioInfo info{"fuzz", "", 7, 1561939200, 86400.0};  // 2019-07-01T00:00Z
    sdk::testing::configure(demand, sdk::testing::params({{"file", path.string()}}), 1, info);
    const auto passengers = demand.generate(sdk::testing::network({"A", "B", "C"}), 86400.0);
    for (std::size_t i = 0; i < passengers.size(); ++i) {
      const auto& p = passengers[i];
      fuzz::check(p.arrival_time_s >= 0 && p.arrival_time_s < 86400.0, "arrival in [0, horizon)");
      fuzz::check(p.origin >= 0 && p.origin < 3 && p.destination >= 0 && p.destination < 3 &&
                      p.origin != p.destination,
                  "known vertiports, origin != destination");
      if (i > 0)
        fuzz::check(passengers[i - 1].arrival_time_s <= p.arrival_time_s, "sorted by time");
    }
  });
  return 0;
}
