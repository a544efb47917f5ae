// Fuzz target: the GRIB2 reader of wind.grib2 (plugins/wind/grib2/grib2_wind.hpp, through
// ecCodes), on one file holding the input, 80 m above ground, uncropped. ecCodes itself is not
// instrumented for coverage; the target exercises what the project does with what ecCodes
// returns (message selection, grids, times, rotation, the assembled field).
//
// It also checks that the reader deletes every handle it gets, accepted input or not: the
// executable is linked with --wrap for codes_handle_new_from_message and codes_handle_delete
// (tests/fuzz/CMakeLists.txt), which count them. That is what LeakSanitizer cannot tell here,
// because ecCodes' own leaks on malformed messages are suppressed (tests/sanitizers/lsan.supp).

#include <eccodes.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "fuzz_support.hpp"
#include "grib2_wind.hpp"

namespace {
long live_handles = 0;
}  // namespace

extern "C" {
codes_handle* __real_codes_handle_new_from_message(codes_context* c, const void* data,
                                                   size_t data_len);
int __real_codes_handle_delete(codes_handle* h);

codes_handle* __wrap_codes_handle_new_from_message(codes_context* c, const void* data,
                                                   size_t data_len) {
  codes_handle* h = __real_codes_handle_new_from_message(c, data, data_len);
  if (h != nullptr) ++live_handles;
  return h;
}
int __wrap_codes_handle_delete(codes_handle* h) {
  if (h != nullptr) --live_handles;
  return __real_codes_handle_delete(h);
}
}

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
  fuzz::check(live_handles == 0, "read_grib2_wind deleted every ecCodes handle it created");
  return 0;
}
