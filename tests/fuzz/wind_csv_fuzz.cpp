// Fuzz target: the long-format wind CSV reader of wind.gridded (plugins/wind/gridded/
// wind_csv.hpp). A file it accepts becomes a field, which is then sampled inside, at the edges
// of and outside its data, in space and time.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_support.hpp"
#include "wind_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vertisim::plugins::windfield;
  vertisim::fuzz::expect_accept_or_reject([&] {
    std::istringstream in(std::string(vertisim::fuzz::as_text(data, size)));
    const WindField field = read_wind_csv(in, "fuzz.csv");
    if (field.locations() == 0 || field.records() == 0 || field.levels() == 0) return;
    const double t0 = field.times().front(), t1 = field.times().back();
    const double z0 = field.altitudes().front(), z1 = field.altitudes().back();
    const vertisim::sdk::GeoPoint first = field.location(0);
    const vertisim::sdk::GeoPoint last = field.location(field.locations() - 1);
    for (const auto& p : {first, last,
                          vertisim::sdk::GeoPoint{(first.lat_deg + last.lat_deg) / 2,
                                                  (first.lon_deg + last.lon_deg) / 2},
                          vertisim::sdk::GeoPoint{first.lat_deg / 2, first.lon_deg / 2}})
      for (const double z : {z0, (z0 + z1) / 2, z1 + 100.0})
        for (const double t : {t0, (t0 + t1) / 2, t1 + 3600.0}) (void)field.sample(p, z, t);
  });
  return 0;
}
