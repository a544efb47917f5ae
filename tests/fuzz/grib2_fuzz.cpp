// Fuzz target: the GRIB2 reader of wind.grib2 (plugins/wind/grib2/grib2_wind.hpp, through
// ecCodes), on one file holding the input, 80 m above ground, uncropped. ecCodes itself is not
// instrumented for coverage; the target exercises what the project does with what ecCodes
// returns (message selection, grids, times, rotation, the assembled field).

#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "grib2_wind.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vertisim;
  static const fuzz::InputFile file("fuzz.grib2");
  const auto& path = file.write(fuzz::as_text(data, size));
  fuzz::expect_accept_or_reject([&] {
    plugins::Grib2Options options;
    options.files = {path.string()};
    const auto field = plugins::read_grib2_wind(options);
    if (field.locations() > 0 && field.records() > 0 && field.levels() > 0)
      (void)field.sample(field.location(0), field.altitudes().front(), field.times().front());
  });
  return 0;
}
