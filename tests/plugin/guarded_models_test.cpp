// Values a plugin returns are checked where the host receives them (core/plugin/guarded_models):
// a NaN wind, an impossible aircraft or a charger that un-charges is an error naming the plugin,
// its scenario key, the call and the value, never a number the model silently flies with.
#include "plugin/guarded_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace vertisim::plugin {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const PluginError& e) {
    return e.what();
  }
  return "no error";
}

struct FixedWind final : sdk::WindModel {
  sdk::WindVector value;
  explicit FixedWind(sdk::WindVector v) : value(v) {}
  sdk::WindVector wind(const sdk::WindQuery&) const override { return value; }
};

TEST(GuardedModels, AWindThatIsNotFiniteOrFasterThanAnyOnRecordIsRefused) {
  const sdk::WindQuery q{{36.6, -121.9}, 450.0, 3600.0};
  const FixedWind fine({3.0, -4.0});
  EXPECT_EQ(GuardedWind(fine, "wind.test", "plugins.wind").wind(q).east, 3.0);
  const FixedWind nan({kNaN, 0.0});
  EXPECT_EQ(error_of([&] { GuardedWind(nan, "wind.test", "plugins.wind").wind(q); }),
            "plugin 'wind.test' (plugins.wind) returned from wind the wind (east nan, north 0) "
            "m/s at lat 36.6 deg, lon -121.9 deg, 450 m, t = 3600 s; expected finite components "
            "and a speed up to 150 m/s");
  const FixedWind storm({120.0, 120.0});
  EXPECT_NE(error_of([&] {
              GuardedWind(storm, "wind.test", "plugins.wind").wind(q);
            }).find("returned from wind the wind (east 120, north 120)"),
            std::string::npos);
}

struct FixedAircraft final : sdk::AircraftModel {
  sdk::AircraftSpec value;
  double power = 1000.0;
  sdk::AircraftSpec spec() const override { return value; }
  double power_w(const sdk::PowerQuery&) const override { return power; }
};

TEST(GuardedModels, AnAircraftOutsideItsPhysicalRangesIsRefused) {
  FixedAircraft a;
  a.value = {2000.0, 100.0, 4, 5.76e8, 0.2, 67.0};
  EXPECT_EQ(GuardedAircraft(a, "aircraft.test", "plugins.aircraft").spec().seats, 4);
  a.value.reserve_soc = 1.0;
  EXPECT_EQ(error_of([&] { GuardedAircraft(a, "aircraft.test", "plugins.aircraft").spec(); }),
            "plugin 'aircraft.test' (plugins.aircraft) returned from spec reserve_soc = 1; "
            "expected a share in [0, 1)");
  a.value.reserve_soc = 0.2;
  a.value.battery_capacity_j = kNaN;
  EXPECT_NE(error_of([&] {
              GuardedAircraft(a, "aircraft.test", "plugins.aircraft").spec();
            }).find("battery_capacity_j = nan"),
            std::string::npos);
  a.power = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of([&] {
              GuardedAircraft(a, "aircraft.test", "plugins.aircraft").power_w({});
            }).find("returned from power_w the power inf W"),
            std::string::npos);
}

struct OddCharger final : sdk::ChargerModel {
  double power = 1e5, after = 0.9;
  double battery_power_w(double, double) const override { return power; }
  double time_to_charge_s(double, double, double) const override { return 60.0; }
  double soc_after(double, double, double) const override { return after; }
};

TEST(GuardedModels, AChargerThatUnchargesOrGivesNegativePowerIsRefused) {
  OddCharger c;
  const GuardedCharger g(c, "charger.test", "plugins.charger");
  EXPECT_EQ(g.soc_after(0.5, 600.0, 1e8), 0.9);
  c.after = 0.4;  // below the SoC it charged from
  EXPECT_EQ(error_of([&] { g.soc_after(0.5, 600.0, 1e8); }),
            "plugin 'charger.test' (plugins.charger) returned from soc_after SoC 0.4 after "
            "charging 600 s from SoC 0.5; expected a SoC from 0.5 to 1");
  c.after = 1.2;
  EXPECT_NE(error_of([&] { g.soc_after(0.5, 600.0, 1e8); }).find("SoC 1.2"), std::string::npos);
  c.power = -5.0;
  EXPECT_NE(error_of([&] { g.battery_power_w(0.5, 1e8); }).find("the power -5 W at SoC 0.5"),
            std::string::npos);
}

}  // namespace
}  // namespace vertisim::plugin
