#include "vertisim/sdk/units.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

namespace vertisim::sdk {
namespace {

struct Expected {
  const char* symbol;
  Dimension dimension;
  double si;  // SI value of one unit, written out
};

// Every unit of sdk/src/units.cpp with its SI value computed by hand from the definitions
// (international foot 0.3048 m, statute mile 1609.344 m, nautical mile 1852 m, pound
// 0.45359237 kg, mechanical horsepower 550 ft·lbf/s).
const std::vector<Expected> kExpected = {
    {"m", Dimension::length, 1.0},
    {"km", Dimension::length, 1000.0},
    {"ft", Dimension::length, 0.3048},
    {"mi", Dimension::length, 1609.344},
    {"nmi", Dimension::length, 1852.0},
    {"NM", Dimension::length, 1852.0},

    {"m/s", Dimension::speed, 1.0},
    {"km/h", Dimension::speed, 0.27777777777777778},
    {"kph", Dimension::speed, 0.27777777777777778},
    {"mph", Dimension::speed, 0.44704},
    {"kt", Dimension::speed, 0.51444444444444444},
    {"kn", Dimension::speed, 0.51444444444444444},
    {"ft/s", Dimension::speed, 0.3048},
    {"ft/min", Dimension::speed, 0.00508},
    {"fpm", Dimension::speed, 0.00508},
    {"m/min", Dimension::speed, 0.016666666666666667},

    {"ms", Dimension::time, 0.001},
    {"s", Dimension::time, 1.0},
    {"min", Dimension::time, 60.0},
    {"h", Dimension::time, 3600.0},
    {"d", Dimension::time, 86400.0},
    {"day", Dimension::time, 86400.0},
    {"days", Dimension::time, 86400.0},

    {"J", Dimension::energy, 1.0},
    {"kJ", Dimension::energy, 1000.0},
    {"MJ", Dimension::energy, 1.0e6},
    {"Wh", Dimension::energy, 3600.0},
    {"kWh", Dimension::energy, 3.6e6},
    {"MWh", Dimension::energy, 3.6e9},

    {"W", Dimension::power, 1.0},
    {"kW", Dimension::power, 1000.0},
    {"MW", Dimension::power, 1.0e6},
    {"hp", Dimension::power, 745.69987158227022},

    {"kg", Dimension::mass, 1.0},
    {"g", Dimension::mass, 0.001},
    {"t", Dimension::mass, 1000.0},
    {"lb", Dimension::mass, 0.45359237},

    {"rad", Dimension::angle, 1.0},
    {"deg", Dimension::angle, 0.017453292519943295},
    {"°", Dimension::angle, 0.017453292519943295},

    {"m2", Dimension::area, 1.0},
    {"m^2", Dimension::area, 1.0},
    {"ft2", Dimension::area, 0.09290304},
    {"ft^2", Dimension::area, 0.09290304},

    {"kg/m2", Dimension::areal_density, 1.0},
    {"kg/m^2", Dimension::areal_density, 1.0},
    {"lb/ft2", Dimension::areal_density, 4.8824276363830509},
    {"lb/ft^2", Dimension::areal_density, 4.8824276363830509},

    {"%", Dimension::fraction, 0.01},
};

const std::vector<Dimension> kAllDimensions = {
    Dimension::length,        Dimension::speed,    Dimension::time,         Dimension::energy,
    Dimension::power,         Dimension::mass,     Dimension::angle,        Dimension::area,
    Dimension::areal_density, Dimension::fraction, Dimension::dimensionless};

std::optional<Quantity> parse(std::string_view text, Dimension d, std::string_view plain,
                              std::string* why = nullptr) {
  return parse_quantity(text, d, plain, why);
}

TEST(Units, EveryUnitConvertsToItsSiValue) {
  for (const auto& e : kExpected) {
    SCOPED_TRACE(e.symbol);
    const auto info = find_unit(e.symbol);
    ASSERT_TRUE(info.has_value());
    EXPECT_EQ(info->symbol, e.symbol);
    EXPECT_EQ(info->dimension, e.dimension);
    EXPECT_DOUBLE_EQ(info->to_si, e.si);

    // "2.5 <unit>" and "2.5<unit>" both parse, with the unit applied.
    for (const std::string& text :
         {"2.5 " + std::string(e.symbol), "2.5" + std::string(e.symbol)}) {
      std::string why;
      const auto q = parse(text, e.dimension, "", &why);
      ASSERT_TRUE(q.has_value()) << text << ": " << why;
      EXPECT_TRUE(q->had_unit);
      EXPECT_DOUBLE_EQ(q->value_si, 2.5 * e.si) << text;
    }
  }
}

TEST(Units, TheTableAboveListsEveryKnownUnit) {
  std::size_t known = 0;
  for (Dimension d : kAllDimensions) {
    for (std::string_view symbol : units_of(d)) {
      ++known;
      bool listed = false;
      for (const auto& e : kExpected) listed = listed || (e.symbol == symbol && e.dimension == d);
      EXPECT_TRUE(listed) << "unit '" << symbol << "' has no expected value in this test";
    }
  }
  EXPECT_EQ(known, kExpected.size());
}

TEST(Units, UnitsOfListsEachDimensionInTableOrder) {
  EXPECT_EQ(units_of(Dimension::length),
            (std::vector<std::string_view>{"m", "km", "ft", "mi", "nmi", "NM"}));
  EXPECT_EQ(units_of(Dimension::fraction), (std::vector<std::string_view>{"%"}));
  EXPECT_TRUE(units_of(Dimension::dimensionless).empty());
}

TEST(Units, SymbolsAreCaseSensitive) {
  EXPECT_FALSE(find_unit("MI").has_value());
  EXPECT_FALSE(find_unit("kwh").has_value());
  EXPECT_FALSE(find_unit("").has_value());
  EXPECT_TRUE(find_unit("kWh").has_value());
}

TEST(Units, DimensionNames) {
  EXPECT_STREQ(to_string(Dimension::length), "length");
  EXPECT_STREQ(to_string(Dimension::speed), "speed");
  EXPECT_STREQ(to_string(Dimension::time), "time");
  EXPECT_STREQ(to_string(Dimension::energy), "energy");
  EXPECT_STREQ(to_string(Dimension::power), "power");
  EXPECT_STREQ(to_string(Dimension::mass), "mass");
  EXPECT_STREQ(to_string(Dimension::angle), "angle");
  EXPECT_STREQ(to_string(Dimension::area), "area");
  EXPECT_STREQ(to_string(Dimension::areal_density), "areal density");
  EXPECT_STREQ(to_string(Dimension::fraction), "fraction");
  EXPECT_STREQ(to_string(Dimension::dimensionless), "number");
}

TEST(Units, PaperValues) {
  EXPECT_DOUBLE_EQ(parse("80 mi", Dimension::length, "m")->value_si, 128747.52);
  EXPECT_DOUBLE_EQ(parse("150 mph", Dimension::speed, "m/s")->value_si, 67.056);
  EXPECT_DOUBLE_EQ(parse("5 min", Dimension::time, "s")->value_si, 300.0);
  EXPECT_DOUBLE_EQ(parse("160 kWh", Dimension::energy, "J")->value_si, 5.76e8);
  EXPECT_DOUBLE_EQ(parse("550 ft/min", Dimension::speed, "m/s")->value_si, 2.794);
  EXPECT_DOUBLE_EQ(parse("226 deg", Dimension::angle, "deg")->value_si,
                   226.0 * std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(parse("20 %", Dimension::fraction, "%")->value_si, 0.2);
  EXPECT_DOUBLE_EQ(parse("350 kW", Dimension::power, "W")->value_si, 350000.0);
  EXPECT_DOUBLE_EQ(parse("2182 kg", Dimension::mass, "kg")->value_si, 2182.0);
  EXPECT_DOUBLE_EQ(parse("45.9 kg/m^2", Dimension::areal_density, "kg/m2")->value_si, 45.9);
  EXPECT_DOUBLE_EQ(parse("13 m2", Dimension::area, "m2")->value_si, 13.0);
}

TEST(Units, PlainNumberIsReadInThePlainUnit) {
  const auto miles = parse("80", Dimension::length, "mi");
  ASSERT_TRUE(miles.has_value());
  EXPECT_FALSE(miles->had_unit);
  EXPECT_DOUBLE_EQ(miles->value_si, 128747.52);
  EXPECT_DOUBLE_EQ(parse("24", Dimension::time, "h")->value_si, 86400.0);
  EXPECT_DOUBLE_EQ(parse("90", Dimension::angle, "deg")->value_si, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(parse("20", Dimension::fraction, "%")->value_si, 0.2);
}

TEST(Units, PlainNumberOfADimensionlessQuantityIsItself) {
  const auto q = parse("1.03", Dimension::dimensionless, "");
  ASSERT_TRUE(q.has_value());
  EXPECT_FALSE(q->had_unit);
  EXPECT_DOUBLE_EQ(q->value_si, 1.03);
  std::string why;
  EXPECT_FALSE(parse("1.03 m", Dimension::dimensionless, "", &why).has_value());
  EXPECT_EQ(why, "'m' is a unit of length, expected a number ()");
}

TEST(Units, SpacesAreOptionalAndTrimmed) {
  for (const char* text : {"80mi", "80 mi", "  80   mi  ", "\t80\tmi\n"}) {
    const auto q = parse(text, Dimension::length, "m");
    ASSERT_TRUE(q.has_value()) << text;
    EXPECT_DOUBLE_EQ(q->value_si, 128747.52) << text;
  }
  EXPECT_DOUBLE_EQ(parse("226°", Dimension::angle, "deg")->value_si,
                   226.0 * std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(parse("20%", Dimension::fraction, "%")->value_si, 0.2);
}

TEST(Units, NumberForms) {
  EXPECT_DOUBLE_EQ(parse("-5 deg", Dimension::angle, "deg")->value_si,
                   -5.0 * std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(parse("+5 deg", Dimension::angle, "deg")->value_si,
                   5.0 * std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(parse("1e3 m", Dimension::length, "m")->value_si, 1000.0);
  EXPECT_DOUBLE_EQ(parse("1.5e-3 km", Dimension::length, "m")->value_si, 1.5);
  EXPECT_DOUBLE_EQ(parse(".5 h", Dimension::time, "s")->value_si, 1800.0);
  EXPECT_DOUBLE_EQ(parse("0", Dimension::speed, "mph")->value_si, 0.0);
}

TEST(Units, BadUnitNamesTheKnownUnits) {
  std::string why;
  EXPECT_FALSE(parse("80 furlongs", Dimension::length, "m", &why).has_value());
  EXPECT_EQ(why, "unknown unit 'furlongs' for a length (known: m, km, ft, mi, nmi, NM)");
  EXPECT_FALSE(parse("5 MIN", Dimension::time, "s", &why).has_value());
  EXPECT_EQ(why, "unknown unit 'MIN' for a time (known: ms, s, min, h, d, day, days)");
  EXPECT_FALSE(parse("160 kwh", Dimension::energy, "J", &why).has_value());
  EXPECT_EQ(why, "unknown unit 'kwh' for an energy (known: J, kJ, MJ, Wh, kWh, MWh)");
}

TEST(Units, WrongDimension) {
  std::string why;
  EXPECT_FALSE(parse("80 mph", Dimension::length, "m", &why).has_value());
  EXPECT_EQ(why, "'mph' is a unit of speed, expected a length (m, km, ft, mi, nmi, NM)");
  EXPECT_FALSE(parse("5 kg", Dimension::angle, "deg", &why).has_value());
  EXPECT_EQ(why, "'kg' is a unit of mass, expected an angle (rad, deg, °)");
  EXPECT_FALSE(parse("5 min", Dimension::fraction, "%", &why).has_value());
  EXPECT_EQ(why, "'min' is a unit of time, expected a fraction (%)");
}

TEST(Units, NotANumber) {
  std::string why;
  EXPECT_FALSE(parse("fast", Dimension::speed, "mph", &why).has_value());
  EXPECT_EQ(why, "'fast' does not start with a number");
  EXPECT_FALSE(parse("mi 80", Dimension::length, "m", &why).has_value());
  EXPECT_EQ(why, "'mi 80' does not start with a number");
  EXPECT_FALSE(parse("   ", Dimension::length, "m", &why).has_value());
  EXPECT_EQ(why, "empty value");
  EXPECT_FALSE(parse("", Dimension::length, "m", &why).has_value());
  EXPECT_EQ(why, "empty value");
  EXPECT_FALSE(parse("+-5 m", Dimension::length, "m", &why).has_value());
  EXPECT_EQ(why, "'+-5 m' does not start with a number");
  EXPECT_FALSE(parse("--5 m", Dimension::length, "m", &why).has_value());
  EXPECT_FALSE(parse("inf m", Dimension::length, "m", &why).has_value());
  EXPECT_EQ(why, "'inf m' is not a finite number");
  EXPECT_FALSE(parse("nan", Dimension::length, "m", &why).has_value());
  EXPECT_EQ(why, "'nan' is not a finite number");
  EXPECT_FALSE(parse("1.5.3 m", Dimension::length, "m", &why).has_value());
  EXPECT_EQ(why, "unknown unit '.3 m' for a length (known: m, km, ft, mi, nmi, NM)");
  // A null `why` is allowed.
  EXPECT_FALSE(parse("fast", Dimension::speed, "mph").has_value());
}

TEST(Units, PlainNumberNeedsAPlainUnitOfTheRightDimension) {
  std::string why;
  EXPECT_FALSE(parse("80", Dimension::length, "", &why).has_value());
  EXPECT_EQ(why, "no unit given and no default unit for a length");
  EXPECT_FALSE(parse("80", Dimension::length, "mph", &why).has_value());
  EXPECT_EQ(why, "no unit given and no default unit for a length");
  EXPECT_FALSE(parse("80", Dimension::energy, "", &why).has_value());
  EXPECT_EQ(why, "no unit given and no default unit for an energy");
  // With a unit written, the plain unit does not matter.
  EXPECT_DOUBLE_EQ(parse("80 m", Dimension::length, "")->value_si, 80.0);
}

}  // namespace
}  // namespace vertisim::sdk
