// Fuzz target: the SDK's unit parser (vertisim/sdk/units.hpp) and UTC time parser
// (vertisim/sdk/utc_time.hpp), which read every quantity and time in scenarios and CSV files.
// The input text is parsed as a quantity of every dimension and as a UTC time; a time that
// parses must format.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "vertisim/sdk/units.hpp"
#include "vertisim/sdk/utc_time.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vertisim::sdk;
  const std::string_view text = vertisim::fuzz::as_text(data, size);
  (void)find_unit(text);
  for (const Dimension d :
       {Dimension::length, Dimension::speed, Dimension::time, Dimension::energy, Dimension::power,
        Dimension::mass, Dimension::angle, Dimension::area, Dimension::areal_density,
        Dimension::fraction, Dimension::dimensionless}) {
    const auto units = units_of(d);
    const std::string_view plain = units.empty() ? std::string_view() : units.front();
    std::string why;
    const auto q = parse_quantity(text, d, plain, &why);
    vertisim::fuzz::check(q.has_value() || !why.empty(), "a refused quantity has a reason");
  }
  std::string why;
  const auto t = parse_utc_time(text, &why, UtcReason::with_text);
  vertisim::fuzz::check(t.has_value() || !why.empty(), "a refused time has a reason");
  if (t) (void)format_utc_time(*t);
  (void)parse_utc_time(text, &why, UtcReason::without_text);
  return 0;
}
