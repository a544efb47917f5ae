#include "basic_wind.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace vertisim::plugins {
namespace {

using test::kDeg;
using test::kFoot;
using test::kMph;
using test::map;
using test::scalar;
using test::seq;

sdk::WindQuery at(double altitude_m, double time_s = 0.0) {
  sdk::WindQuery q;
  q.position = test::kMonterey;
  q.altitude_m = altitude_m;
  q.time_s = time_s;
  return q;
}

TEST(WindBasic, CalmIsZero) {
  CalmWind calm;
  test::configure(calm, sdk::ParamNode::make_map());
  const sdk::WindVector w = calm.wind(at(457.0, 1e6));
  EXPECT_EQ(w.east, 0.0);
  EXPECT_EQ(w.north, 0.0);
}

TEST(WindBasic, ConstantUsesTheMeteorologicalConvention) {
  ConstantWind w;
  test::configure(w, map({{"speed", scalar("25 mph")}, {"from", scalar("226 deg")}}));
  const sdk::WindVector v = w.wind(at(457.0, 12345.0));
  // From the south-west: the air moves to the north-east.
  EXPECT_NEAR(std::hypot(v.east, v.north), 25 * kMph, 1e-12);
  EXPECT_NEAR(v.east, 25 * kMph * std::sin(46 * kDeg), 1e-12);
  EXPECT_NEAR(v.north, 25 * kMph * std::cos(46 * kDeg), 1e-12);
  // Same everywhere, always.
  sdk::WindQuery far = at(3000.0, 9e8);
  far.position = {10.0, 20.0};
  EXPECT_EQ(w.wind(far).east, v.east);

  ConstantWind north;
  test::configure(north, map({{"speed", scalar("10")}, {"from", scalar("0")}}));  // m/s, deg
  EXPECT_NEAR(north.wind(at(0)).north, -10.0, 1e-12);
  EXPECT_NEAR(north.wind(at(0)).east, 0.0, 1e-12);
}

TEST(WindBasic, PowerLawProfile) {
  ConstantWind w;
  test::configure(w, map({{"speed", scalar("20 m/s")},
                          {"from", scalar("270 deg")},
                          {"power_law", map({{"exponent", scalar("0.2")},
                                             {"reference_altitude", scalar("1000 ft")}})}}));
  EXPECT_NEAR(w.wind(at(1000 * kFoot)).east, 20.0, 1e-9);
  EXPECT_NEAR(w.wind(at(250 * kFoot)).east, 20.0 * std::pow(0.25, 0.2), 1e-9);
  EXPECT_EQ(w.wind(at(-5.0)).east, 0.0);
}

TEST(WindBasic, LevelTableInterpolatesComponents) {
  ConstantWind w;
  test::configure(w, map({{"levels", seq({map({{"altitude", scalar("0 ft")},
                                               {"speed", scalar("10 m/s")},
                                               {"from", scalar("270 deg")}}),
                                          map({{"altitude", scalar("1000 ft")},
                                               {"speed", scalar("20 m/s")},
                                               {"from", scalar("180 deg")}})})}}));
  EXPECT_NEAR(w.wind(at(0)).east, 10.0, 1e-12);
  EXPECT_NEAR(w.wind(at(-50)).east, 10.0, 1e-12);  // constant below
  EXPECT_NEAR(w.wind(at(1000 * kFoot)).north, 20.0, 1e-12);
  EXPECT_NEAR(w.wind(at(5000)).north, 20.0, 1e-12);  // and above
  const sdk::WindVector mid = w.wind(at(500 * kFoot));
  EXPECT_NEAR(mid.east, 5.0, 1e-12);
  EXPECT_NEAR(mid.north, 10.0, 1e-12);
}

TEST(WindBasic, ConstantErrors) {
  ConstantWind w;
  EXPECT_THROW(test::configure(w, map({{"speed", scalar("25 mph")}})), sdk::ParamError);
  EXPECT_THROW(test::configure(w, map({{"speed", scalar("25 ft")}, {"from", scalar("1 deg")}})),
               sdk::ParamError);
  EXPECT_THROW(test::configure(w, map({{"speed", scalar("25 mph")}, {"form", scalar("1 deg")}})),
               sdk::ParamError);
  EXPECT_THROW(test::configure(w, map({{"speed", scalar("1")},
                                       {"levels", seq({map({{"altitude", scalar("0")},
                                                            {"speed", scalar("1")},
                                                            {"from", scalar("0")}})})}})),
               sdk::ParamError);
  EXPECT_THROW(test::configure(w, map({{"levels", seq({map({{"altitude", scalar("100")},
                                                            {"speed", scalar("1")},
                                                            {"from", scalar("0")}}),
                                                       map({{"altitude", scalar("50")},
                                                            {"speed", scalar("1")},
                                                            {"from", scalar("0")}})})}})),
               sdk::ParamError);
  // Issue 14: directions and altitudes of 1e300 were accepted.
  EXPECT_THROW(
      test::configure(w, map({{"speed", scalar("25 mph")}, {"from", scalar("1e300 deg")}})),
      sdk::ParamError);
  EXPECT_THROW(test::configure(w, map({{"levels", seq({map({{"altitude", scalar("1e300 ft")},
                                                            {"speed", scalar("1")},
                                                            {"from", scalar("0")}})})}})),
               sdk::ParamError);
  EXPECT_NO_THROW(
      test::configure(w, map({{"speed", scalar("25 mph")}, {"from", scalar("-360 deg")}})));
}

}  // namespace
}  // namespace vertisim::plugins
