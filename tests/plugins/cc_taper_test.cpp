#include "cc_taper.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "plugin_test_support.hpp"

namespace vertisim::plugins {
namespace {

using test::configure;
using test::maps_list;
using test::params_map;

constexpr double kCapacity = 160.0 * 3.6e6;  // 160 kWh = 576 MJ
constexpr double kPower = 315e3;             // 350 kW x 0.9
constexpr double kInf = std::numeric_limits<double>::infinity();

CcTaperCharger make(const sdk::ParamNode& params = params_map()) {
  CcTaperCharger charger;
  configure(charger, params);
  return charger;
}

sdk::ParamNode breakpoint(const std::string& soc, const std::string& fraction) {
  return params_map({{"soc", soc}, {"power_fraction", fraction}});
}

sdk::ParamNode with_curve(sdk::ParamNode curve, sdk::ParamNode params = params_map()) {
  params.set("curve", std::move(curve));
  return params;
}

// The ParamError `configure` throws for `params`, or a failure.
std::string config_error(const sdk::ParamNode& params) {
  try {
    make(params);
  } catch (const sdk::ParamError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ParamError";
  return {};
}

TEST(CcTaperCharger, DefaultCurvePower) {
  const CcTaperCharger charger = make();
  EXPECT_DOUBLE_EQ(charger.max_battery_power_w(), kPower);
  EXPECT_DOUBLE_EQ(charger.full_soc(), 0.999);
  EXPECT_DOUBLE_EQ(charger.battery_power_w(0.0, kCapacity), kPower);
  EXPECT_DOUBLE_EQ(charger.battery_power_w(0.1, kCapacity), kPower);
  EXPECT_DOUBLE_EQ(charger.battery_power_w(0.2, kCapacity), kPower);
  // Linear from 315 kW at 20 % to 0 at 100 %.
  EXPECT_NEAR(charger.battery_power_w(0.6, kCapacity), kPower * 0.5, 1e-6);
  EXPECT_NEAR(charger.battery_power_w(0.8, kCapacity), kPower * 0.25, 1e-6);
  EXPECT_NEAR(charger.battery_power_w(0.999, kCapacity), kPower * 0.00125, 1e-6);
  EXPECT_EQ(charger.battery_power_w(1.0, kCapacity), 0.0);
  ASSERT_EQ(charger.curve().size(), 3u);
  EXPECT_EQ(charger.curve()[0].soc, 0.0);
  EXPECT_EQ(charger.curve()[1].soc, 0.2);
  EXPECT_EQ(charger.curve()[2].soc, 1.0);
}

TEST(CcTaperCharger, PaperChargeTimes) {
  const CcTaperCharger charger = make();
  // Constant part: E * 0.2 / 315 kW.
  const double constant = charger.time_to_charge_s(0.0, 0.2, kCapacity);
  EXPECT_NEAR(constant, kCapacity * 0.2 / kPower, 1e-9);
  EXPECT_NEAR(constant, 365.7142857142857, 1e-9);
  EXPECT_NEAR(constant, 365.7, 0.05);
  // Taper: (E (1 - s_e) / P) ln((1 - 0.2) / (1 - 0.8)) = (576e6 * 0.8 / 315e3) ln 4.
  const double taper = charger.time_to_charge_s(0.2, 0.8, kCapacity);
  EXPECT_NEAR(taper, 576e6 * 0.8 / 315e3 * std::log(4.0), 1e-9);
  EXPECT_NEAR(taper, 2027.950608266812, 1e-9);
  EXPECT_NEAR(taper, 2028.0, 0.1);  // the figure of docs/architecture.md §5.3
  EXPECT_NEAR(charger.time_to_charge_s(0.0, 0.8, kCapacity), constant + taper, 1e-9);
  // Halfway into the taper: ln(0.8 / 0.4).
  EXPECT_NEAR(charger.time_to_charge_s(0.2, 0.6, kCapacity),
              kCapacity * 0.8 / kPower * std::log(2.0), 1e-9);
}

TEST(CcTaperCharger, SocFollowsTheExponentialAboveTheElbow) {
  const CcTaperCharger charger = make();
  for (double t : {1.0, 100.0, 1000.0, 5000.0, 9000.0}) {
    const double expected = 1.0 - 0.8 * std::exp(-kPower * t / (kCapacity * 0.8));
    EXPECT_NEAR(charger.soc_after(0.2, t, kCapacity), expected, 1e-12) << t;
  }
  // Below the elbow the SoC rises linearly, then follows the exponential.
  EXPECT_NEAR(charger.soc_after(0.0, 100.0, kCapacity), kPower * 100.0 / kCapacity, 1e-12);
  const double t_elbow = kCapacity * 0.2 / kPower;
  EXPECT_NEAR(charger.soc_after(0.0, t_elbow + 500.0, kCapacity),
              1.0 - 0.8 * std::exp(-kPower * 500.0 / (kCapacity * 0.8)), 1e-12);
}

TEST(CcTaperCharger, FullMeansWithinTheTolerance) {
  const CcTaperCharger charger = make();
  // 1 - s(t) = 0.8 exp(...) reaches the tolerance 0.001 after (E 0.8 / P) ln(800).
  const double to_full = charger.time_to_charge_s(0.2, 1.0, kCapacity);
  EXPECT_NEAR(to_full, kCapacity * 0.8 / kPower * std::log(800.0), 1e-9);
  // Every target at or above 1 - tolerance is "full": the same time.
  EXPECT_EQ(charger.time_to_charge_s(0.2, 0.999, kCapacity), to_full);
  EXPECT_EQ(charger.time_to_charge_s(0.2, 0.9995, kCapacity), to_full);
  EXPECT_EQ(charger.time_to_charge_s(0.2, 1.5, kCapacity), to_full);
  // soc_after is exactly 1 from that time on, and below 1 - tolerance before it.
  EXPECT_EQ(charger.soc_after(0.2, to_full, kCapacity), 1.0);
  EXPECT_EQ(charger.soc_after(0.2, to_full + 1.0, kCapacity), 1.0);
  EXPECT_EQ(charger.soc_after(0.2, kInf, kCapacity), 1.0);
  EXPECT_LT(charger.soc_after(0.2, to_full - 1e-6, kCapacity), 0.999);
  EXPECT_GT(charger.soc_after(0.2, to_full - 1e-6, kCapacity), 0.999 - 1e-9);
  for (double a : {0.0, 0.1, 0.5, 0.9, 0.998})
    EXPECT_EQ(charger.soc_after(a, charger.time_to_charge_s(a, 1.0, kCapacity), kCapacity), 1.0);
  // A battery already within the tolerance is full: no time, and it reads 1 once charged.
  EXPECT_EQ(charger.time_to_charge_s(0.9995, 1.0, kCapacity), 0.0);
  EXPECT_EQ(charger.soc_after(0.9995, 1.0, kCapacity), 1.0);
  EXPECT_EQ(charger.soc_after(0.9995, 0.0, kCapacity), 0.9995);
}

TEST(CcTaperCharger, ZeroToleranceNeverReachesFullInFiniteTime) {
  const CcTaperCharger charger = make(params_map({{"full_tolerance", "0"}}));
  EXPECT_EQ(charger.time_to_charge_s(0.5, 1.0, kCapacity), kInf);
  // 1 - s = 0.5 exp(-P t / (0.8 E)) stays positive: 6e-7 after 20000 s.
  const double after = charger.soc_after(0.5, 2e4, kCapacity);
  EXPECT_LT(after, 1.0);
  EXPECT_NEAR(1.0 - after, 0.5 * std::exp(-kPower * 2e4 / (0.8 * kCapacity)), 1e-12);
  EXPECT_EQ(charger.soc_after(0.5, kInf, kCapacity), 1.0);
  EXPECT_TRUE(std::isfinite(charger.time_to_charge_s(0.5, 0.99999, kCapacity)));
}

TEST(CcTaperCharger, TimeAndSocAreInverseOverARandomSweep) {
  sdk::ParamNode curve =
      maps_list({breakpoint("10 %", "0.9"), breakpoint("30 %", "1"), breakpoint("60 %", "1"),
                 breakpoint("85 %", "0.3"), breakpoint("100 %", "0")});
  const CcTaperCharger chargers[] = {make(), make(with_curve(curve)),
                                     make(params_map({{"elbow_soc", "55 %"}}))};
  std::mt19937_64 engine(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const CcTaperCharger& charger : chargers) {
    for (int i = 0; i < 20000; ++i) {
      double a = unit(engine) * charger.full_soc();
      double b = unit(engine) * charger.full_soc();
      if (b < a) std::swap(a, b);
      const double t = charger.time_to_charge_s(a, b, kCapacity);
      ASSERT_TRUE(std::isfinite(t));
      ASSERT_NEAR(charger.soc_after(a, t, kCapacity), b, 1e-9) << a << " -> " << b;
      // Going part of the way and then the rest takes the same time.
      const double m = a + (b - a) * unit(engine);
      ASSERT_NEAR(
          charger.time_to_charge_s(a, m, kCapacity) + charger.time_to_charge_s(m, b, kCapacity), t,
          1e-9 * std::max(1.0, t));
    }
  }
}

TEST(CcTaperCharger, TimeIsTheIntegralOfEnergyOverPower) {
  sdk::ParamNode curve =
      maps_list({breakpoint("20 %", "1"), breakpoint("80 %", "0.4"), breakpoint("100 %", "0")});
  for (const CcTaperCharger& charger : {make(), make(with_curve(curve))}) {
    for (auto [a, b] : {std::pair{0.0, 0.5}, {0.15, 0.95}, {0.3, 0.7}, {0.05, 0.99}}) {
      // Midpoint rule for the integral of E / P(s) ds.
      constexpr int kSteps = 200000;
      double numeric = 0.0;
      const double h = (b - a) / kSteps;
      for (int i = 0; i < kSteps; ++i)
        numeric += kCapacity * h / charger.battery_power_w(a + (i + 0.5) * h, kCapacity);
      EXPECT_NEAR(charger.time_to_charge_s(a, b, kCapacity), numeric, 1e-6 * numeric)
          << a << " -> " << b;
    }
  }
}

TEST(CcTaperCharger, Monotone) {
  const CcTaperCharger charger = make();
  double previous_time = 0.0;
  double previous_power = kInf;
  for (int i = 1; i <= 998; ++i) {
    const double s = i / 1000.0;
    const double t = charger.time_to_charge_s(0.05, s, kCapacity);
    if (s > 0.05) {
      EXPECT_GT(t, previous_time) << s;
    }
    previous_time = t;
    EXPECT_GE(charger.time_to_charge_s(s - 0.001, 0.9, kCapacity),
              charger.time_to_charge_s(s, 0.9, kCapacity));
    const double p = charger.battery_power_w(s, kCapacity);
    EXPECT_LE(p, previous_power) << s;
    previous_power = p;
  }
  double previous_soc = 0.0;
  for (double t = 0.0; t < 12000.0; t += 7.0) {
    const double s = charger.soc_after(0.0, t, kCapacity);
    EXPECT_GE(s, previous_soc) << t;
    previous_soc = s;
  }
}

TEST(CcTaperCharger, ExplicitCurveEqualsTheDefault) {
  const CcTaperCharger standard = make();
  const CcTaperCharger explicit_curve =
      make(with_curve(maps_list({breakpoint("20 %", "1.0"), breakpoint("100 %", "0")})));
  for (double a : {0.0, 0.1, 0.2, 0.35, 0.8, 0.99}) {
    EXPECT_EQ(standard.battery_power_w(a, kCapacity), explicit_curve.battery_power_w(a, kCapacity));
    for (double b : {0.2, 0.5, 0.8, 0.999, 1.0}) {
      EXPECT_EQ(standard.time_to_charge_s(a, b, kCapacity),
                explicit_curve.time_to_charge_s(a, b, kCapacity));
    }
    EXPECT_EQ(standard.soc_after(a, 600.0, kCapacity),
              explicit_curve.soc_after(a, 600.0, kCapacity));
  }
}

TEST(CcTaperCharger, PiecewiseCurve) {
  const CcTaperCharger charger = make(with_curve(
      maps_list({breakpoint("20 %", "1"), breakpoint("80 %", "0.4"), breakpoint("100 %", "0")})));
  EXPECT_NEAR(charger.battery_power_w(0.5, kCapacity), kPower * 0.7, 1e-6);
  EXPECT_NEAR(charger.battery_power_w(0.9, kCapacity), kPower * 0.2, 1e-6);
  // 20 -> 80 %: f falls from 1 to 0.4 with slope -1: t = (E / P) ln(1 / 0.4).
  EXPECT_NEAR(charger.time_to_charge_s(0.2, 0.8, kCapacity), kCapacity / kPower * std::log(2.5),
              1e-9);
  // 80 -> 90 %: f from 0.4 to 0.2, slope -2: t = (E / (2 P)) ln 2.
  EXPECT_NEAR(charger.time_to_charge_s(0.8, 0.9, kCapacity),
              kCapacity / (2.0 * kPower) * std::log(2.0), 1e-9);
}

TEST(CcTaperCharger, CurveIsHeldConstantOutsideItsBreakpoints) {
  const CcTaperCharger charger =
      make(with_curve(maps_list({breakpoint("10 %", "0.5"), breakpoint("50 %", "1")})));
  EXPECT_DOUBLE_EQ(charger.battery_power_w(0.0, kCapacity), kPower * 0.5);
  EXPECT_DOUBLE_EQ(charger.battery_power_w(0.05, kCapacity), kPower * 0.5);
  EXPECT_DOUBLE_EQ(charger.battery_power_w(0.7, kCapacity), kPower);
  EXPECT_EQ(charger.battery_power_w(1.0, kCapacity), 0.0);
  EXPECT_NEAR(charger.time_to_charge_s(0.5, 1.0, kCapacity), kCapacity * 0.499 / kPower, 1e-9);
  EXPECT_NEAR(charger.time_to_charge_s(0.0, 0.1, kCapacity), kCapacity * 0.1 / (0.5 * kPower),
              1e-9);
}

TEST(CcTaperCharger, ParametersWithUnits) {
  const CcTaperCharger charger = make(params_map({{"power", "150"},  // plain numbers: kW
                                                  {"efficiency", "80 %"},
                                                  {"elbow_soc", "0.5"},
                                                  {"full_tolerance", "1 %"}}));
  EXPECT_DOUBLE_EQ(charger.max_battery_power_w(), 120e3);
  EXPECT_DOUBLE_EQ(charger.full_soc(), 0.99);
  EXPECT_DOUBLE_EQ(charger.battery_power_w(0.45, kCapacity), 120e3);
  EXPECT_NEAR(charger.battery_power_w(0.75, kCapacity), 60e3, 1e-6);
  EXPECT_DOUBLE_EQ(
      make(params_map({{"power", "0.5 MW"}, {"efficiency", "1"}})).max_battery_power_w(), 500e3);
}

TEST(CcTaperCharger, RejectsBadParameters) {
  for (const char* elbow : {"0", "100 %", "1.5", "-10 %"}) {
    const std::string e = config_error(params_map({{"elbow_soc", elbow}}));
    EXPECT_NE(e.find("plugins.test.params.elbow_soc"), std::string::npos) << e;
    EXPECT_NE(e.find("strictly between 0 and 100 %"), std::string::npos) << e;
  }
  for (const char* efficiency : {"1.2", "120 %", "0", "-0.5"}) {
    const std::string e = config_error(params_map({{"efficiency", efficiency}}));
    EXPECT_NE(e.find("plugins.test.params.efficiency: must lie in (0, 1]"), std::string::npos) << e;
  }
  EXPECT_NE(config_error(params_map({{"power", "0 kW"}})).find("greater than zero"),
            std::string::npos);
  EXPECT_NE(config_error(params_map({{"power", "350 kWh"}})).find("power"), std::string::npos);
  EXPECT_NE(config_error(params_map({{"full_tolerance", "60 %"}})).find("full_tolerance"),
            std::string::npos);
  EXPECT_NE(config_error(params_map({{"elbw_soc", "20 %"}})).find("did you mean 'elbow_soc'?"),
            std::string::npos);
}

TEST(CcTaperCharger, RejectsBadCurves) {
  const auto curve_error = [](sdk::ParamNode curve, sdk::ParamNode params = params_map()) {
    return config_error(with_curve(std::move(curve), std::move(params)));
  };
  EXPECT_NE(curve_error(maps_list({breakpoint("20 %", "1")})).find("at least 2 breakpoints"),
            std::string::npos);
  EXPECT_NE(curve_error(maps_list({breakpoint("50 %", "1"), breakpoint("40 %", "0.5")}))
                .find("curve.1.soc: breakpoint SoC 40 % is not above the previous one (50 %)"),
            std::string::npos);
  EXPECT_NE(curve_error(maps_list({breakpoint("20 %", "1"), breakpoint("20 %", "0.5")}))
                .find("not above"),
            std::string::npos);
  EXPECT_NE(curve_error(maps_list({breakpoint("20 %", "1"), breakpoint("60 %", "0"),
                                   breakpoint("100 %", "0")}))
                .find("curve.1.power_fraction: must be greater than 0 below 100 %"),
            std::string::npos);
  EXPECT_NE(curve_error(maps_list({breakpoint("20 %", "1.5"), breakpoint("100 %", "0")}))
                .find("curve.0.power_fraction"),
            std::string::npos);
  EXPECT_NE(
      curve_error(maps_list({params_map({{"power_fraction", "1"}}), breakpoint("100 %", "0")}))
          .find("missing required key 'soc'"),
      std::string::npos);
  EXPECT_NE(curve_error(maps_list({params_map({{"soc", "20 %"}, {"power_fracton", "1"}}),
                                   breakpoint("100 %", "0")}))
                .find("missing required key 'power_fraction'"),
            std::string::npos);
  EXPECT_NE(curve_error(maps_list({breakpoint("20 %", "1"), breakpoint("100 %", "0")}),
                        params_map({{"elbow_soc", "20 %"}}))
                .find("give elbow_soc or curve, not both"),
            std::string::npos);
  sdk::ParamNode typo = breakpoint("100 %", "0");
  typo.set("sco", sdk::ParamNode::make_scalar("1"));
  EXPECT_NE(curve_error(maps_list({breakpoint("20 %", "1"), typo})).find("curve.1.sco"),
            std::string::npos);
}

TEST(CcTaperCharger, ClampsAndRejectsNonsenseInputs) {
  const CcTaperCharger charger = make();
  EXPECT_EQ(charger.time_to_charge_s(0.8, 0.3, kCapacity), 0.0);
  EXPECT_EQ(charger.time_to_charge_s(0.5, 0.5, kCapacity), 0.0);
  EXPECT_EQ(charger.time_to_charge_s(-1.0, 0.2, kCapacity),
            charger.time_to_charge_s(0.0, 0.2, kCapacity));
  EXPECT_EQ(charger.soc_after(-0.2, 0.0, kCapacity), 0.0);
  EXPECT_EQ(charger.soc_after(0.4, -10.0, kCapacity), 0.4);
  EXPECT_EQ(charger.soc_after(1.3, 10.0, kCapacity), 1.0);
  EXPECT_EQ(charger.battery_power_w(1.5, kCapacity), 0.0);
  EXPECT_THROW(charger.time_to_charge_s(0.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(charger.time_to_charge_s(NAN, 1.0, kCapacity), std::invalid_argument);
  EXPECT_THROW(charger.soc_after(0.2, NAN, kCapacity), std::invalid_argument);
  EXPECT_THROW(charger.battery_power_w(0.2, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace vertisim::plugins
