#include "vertisim/sdk/units.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

namespace vertisim::sdk {
namespace {

constexpr double kFoot = 0.3048;
constexpr double kMile = 1609.344;
constexpr double kNauticalMile = 1852.0;
constexpr double kPound = 0.45359237;

constexpr std::array kUnits = {
    UnitInfo{"m", Dimension::length, 1.0},
    UnitInfo{"km", Dimension::length, 1000.0},
    UnitInfo{"ft", Dimension::length, kFoot},
    UnitInfo{"mi", Dimension::length, kMile},
    UnitInfo{"nmi", Dimension::length, kNauticalMile},
    UnitInfo{"NM", Dimension::length, kNauticalMile},

    UnitInfo{"m/s", Dimension::speed, 1.0},
    UnitInfo{"km/h", Dimension::speed, 1000.0 / 3600.0},
    UnitInfo{"kph", Dimension::speed, 1000.0 / 3600.0},
    UnitInfo{"mph", Dimension::speed, kMile / 3600.0},
    UnitInfo{"kt", Dimension::speed, kNauticalMile / 3600.0},
    UnitInfo{"kn", Dimension::speed, kNauticalMile / 3600.0},
    UnitInfo{"ft/s", Dimension::speed, kFoot},
    UnitInfo{"ft/min", Dimension::speed, kFoot / 60.0},
    UnitInfo{"fpm", Dimension::speed, kFoot / 60.0},
    UnitInfo{"m/min", Dimension::speed, 1.0 / 60.0},

    UnitInfo{"ms", Dimension::time, 1e-3},
    UnitInfo{"s", Dimension::time, 1.0},
    UnitInfo{"min", Dimension::time, 60.0},
    UnitInfo{"h", Dimension::time, 3600.0},
    UnitInfo{"d", Dimension::time, 86400.0},
    UnitInfo{"day", Dimension::time, 86400.0},
    UnitInfo{"days", Dimension::time, 86400.0},

    UnitInfo{"J", Dimension::energy, 1.0},
    UnitInfo{"kJ", Dimension::energy, 1e3},
    UnitInfo{"MJ", Dimension::energy, 1e6},
    UnitInfo{"Wh", Dimension::energy, 3600.0},
    UnitInfo{"kWh", Dimension::energy, 3.6e6},
    UnitInfo{"MWh", Dimension::energy, 3.6e9},

    UnitInfo{"W", Dimension::power, 1.0},
    UnitInfo{"kW", Dimension::power, 1e3},
    UnitInfo{"MW", Dimension::power, 1e6},
    UnitInfo{"hp", Dimension::power, 745.69987158227022},

    UnitInfo{"kg", Dimension::mass, 1.0},
    UnitInfo{"g", Dimension::mass, 1e-3},
    UnitInfo{"t", Dimension::mass, 1000.0},
    UnitInfo{"lb", Dimension::mass, kPound},

    UnitInfo{"rad", Dimension::angle, 1.0},
    UnitInfo{"deg", Dimension::angle, std::numbers::pi / 180.0},
    UnitInfo{"°", Dimension::angle, std::numbers::pi / 180.0},

    UnitInfo{"m2", Dimension::area, 1.0},
    UnitInfo{"m^2", Dimension::area, 1.0},
    UnitInfo{"ft2", Dimension::area, kFoot* kFoot},
    UnitInfo{"ft^2", Dimension::area, kFoot* kFoot},

    UnitInfo{"kg/m2", Dimension::areal_density, 1.0},
    UnitInfo{"kg/m^2", Dimension::areal_density, 1.0},
    UnitInfo{"lb/ft2", Dimension::areal_density, kPound / (kFoot * kFoot)},
    UnitInfo{"lb/ft^2", Dimension::areal_density, kPound / (kFoot * kFoot)},

    UnitInfo{"%", Dimension::fraction, 0.01},
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// "a length", "an energy".
std::string with_article(Dimension dimension) {
  const std::string name = to_string(dimension);
  const bool vowel = std::string_view("aeiou").find(name.front()) != std::string_view::npos;
  return (vowel ? "an " : "a ") + name;
}

std::string join(const std::vector<std::string_view>& parts) {
  std::string out;
  for (auto p : parts) {
    if (!out.empty()) out += ", ";
    out += p;
  }
  return out;
}

}  // namespace

const char* to_string(Dimension dimension) {
  switch (dimension) {
    case Dimension::length:
      return "length";
    case Dimension::speed:
      return "speed";
    case Dimension::time:
      return "time";
    case Dimension::energy:
      return "energy";
    case Dimension::power:
      return "power";
    case Dimension::mass:
      return "mass";
    case Dimension::angle:
      return "angle";
    case Dimension::area:
      return "area";
    case Dimension::areal_density:
      return "areal density";
    case Dimension::fraction:
      return "fraction";
    case Dimension::dimensionless:
      return "number";
  }
  return "unknown";
}

std::optional<UnitInfo> find_unit(std::string_view symbol) {
  for (const auto& u : kUnits) {
    if (u.symbol == symbol) return u;
  }
  return std::nullopt;
}

std::vector<std::string_view> units_of(Dimension dimension) {
  std::vector<std::string_view> out;
  for (const auto& u : kUnits) {
    if (u.dimension == dimension) out.push_back(u.symbol);
  }
  return out;
}

std::optional<Quantity> parse_quantity(std::string_view text, Dimension dimension,
                                       std::string_view plain_unit, std::string* why) {
  auto fail = [&](std::string message) -> std::optional<Quantity> {
    if (why) *why = std::move(message);
    return std::nullopt;
  };
  const std::string_view body = trim(text);
  if (body.empty()) return fail("empty value");

  double number = 0.0;
  const char* first = body.data();
  const char* last = body.data() + body.size();
  // from_chars rejects a leading '+'; accept it as people write "+5 deg" (but not "+-5").
  if (*first == '+') {
    ++first;
    if (first != last && (*first == '-' || *first == '+'))
      return fail("'" + std::string(body) + "' does not start with a number");
  }
  const auto [end, ec] = std::from_chars(first, last, number);
  if (ec != std::errc() || end == first)
    return fail("'" + std::string(body) + "' does not start with a number");
  if (!std::isfinite(number)) return fail("'" + std::string(body) + "' is not a finite number");

  const std::string_view unit_text =
      trim(std::string_view(end, static_cast<std::size_t>(last - end)));
  if (unit_text.empty()) {
    // A pure number has no unit to name: the plain number is the value.
    if (dimension == Dimension::dimensionless) return Quantity{number, false};
    const auto plain = find_unit(plain_unit);
    if (!plain || plain->dimension != dimension) {
      return fail("no unit given and no default unit for " + with_article(dimension));
    }
    return Quantity{number * plain->to_si, false};
  }
  const auto unit = find_unit(unit_text);
  if (!unit) {
    return fail("unknown unit '" + std::string(unit_text) + "' for " + with_article(dimension) +
                " (known: " + join(units_of(dimension)) + ")");
  }
  if (unit->dimension != dimension) {
    return fail("'" + std::string(unit_text) + "' is a unit of " + to_string(unit->dimension) +
                ", expected " + with_article(dimension) + " (" + join(units_of(dimension)) + ")");
  }
  return Quantity{number * unit->to_si, true};
}

}  // namespace vertisim::sdk
