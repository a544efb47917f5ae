#pragma once
// Physical quantities written with units ("80 mi", "150 mph", "5 min", "160 kWh",
// "550 ft/min", "226 deg", "20 %") and their conversion to SI.
//
// SI units returned: length m, speed m/s, time s, energy J, power W, mass kg, angle rad,
// area m², areal density kg/m², fraction 1 (so "20 %" is 0.2), dimensionless 1.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vertisim/sdk/abi.hpp"

namespace vertisim::sdk {

enum class Dimension {
  length,
  speed,
  time,
  energy,
  power,
  mass,
  angle,
  area,
  areal_density,
  fraction,
  dimensionless
};

VERTISIM_SDK_EXPORT const char* to_string(Dimension dimension);

struct UnitInfo {
  std::string_view symbol;  // as written: "mph"
  Dimension dimension;
  double to_si;  // SI value of one unit
};

// The unit called `symbol` (case-sensitive, e.g. "mi", "kWh", "ft/min"), if known.
VERTISIM_SDK_EXPORT std::optional<UnitInfo> find_unit(std::string_view symbol);

// Every known unit of `dimension`, for error messages ("expected one of: m, km, ft, mi, nmi").
VERTISIM_SDK_EXPORT std::vector<std::string_view> units_of(Dimension dimension);

struct Quantity {
  double value_si = 0.0;
  bool had_unit = false;  // false when the text was a plain number
};

// Parses "<number> <unit>" or "<number><unit>" (spaces optional). A plain number is read in
// `plain_unit` (which must be of `dimension`). On failure returns std::nullopt and sets `why`.
VERTISIM_SDK_EXPORT std::optional<Quantity> parse_quantity(std::string_view text,
                                                           Dimension dimension,
                                                           std::string_view plain_unit,
                                                           std::string* why);

}  // namespace vertisim::sdk
