#include "gridded_wind.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <sstream>
#include <utility>
#include <vector>

#include "test_support.hpp"
#include "vertisim/sdk/params.hpp"
#include "wind_csv.hpp"
#include "wind_time.hpp"

namespace vertisim::plugins {
namespace {

using test::kDeg;
using test::kMph;
using test::map;
using test::scalar;
using windfield::parse_time;

// A 2 × 2 grid (lat 36, 37 × lon −122, −121) at one level, 3 hours, u/v in m/s: u = lat + lon/10
// + hour, v = 2·hour.
std::string grid_csv() {
  std::string s = "# test grid\ntime,lat,lon,u,v\n";
  for (int h = 0; h < 3; ++h) {
    for (double lat : {36.0, 37.0}) {
      for (double lon : {-122.0, -121.0}) {
        std::ostringstream row;
        row << "2019-01-01T0" << h << ":00:00Z," << lat << "," << lon << ","
            << (lat - 36.0) + (lon + 122.0) / 10.0 + h << "," << 2.0 * h << "\n";
        s += row.str();
      }
    }
  }
  return s;
}

sdk::WindVector query(const GriddedWind& w, double lat, double lon, double t, double alt = 0.0) {
  sdk::WindQuery q;
  q.position = {lat, lon};
  q.altitude_m = alt;
  q.time_s = t;
  return w.wind(q);
}

TEST(WindTime, Iso8601AndUnixSeconds) {
  EXPECT_EQ(*parse_time("1970-01-01T00:00:00Z"), 0.0);
  EXPECT_EQ(*parse_time("2019-01-01T00:00:00Z"), 1546300800.0);
  EXPECT_EQ(*parse_time("2019-01-01 01:30"), 1546300800.0 + 5400.0);
  EXPECT_EQ(*parse_time("2019-01-01"), 1546300800.0);
  EXPECT_EQ(*parse_time("2019-01-01T02:00:00+02:00"), 1546300800.0);
  EXPECT_EQ(*parse_time("1546300800"), 1546300800.0);
  EXPECT_EQ(*parse_time("2016-02-29T12:00:00Z"), 1456747200.0);
  EXPECT_FALSE(parse_time("2019-13-01T00:00:00Z"));
  EXPECT_FALSE(parse_time("yesterday"));
  EXPECT_FALSE(parse_time("2019-01-01T00:00:00Q"));
}

TEST(WindGridded, AtGridPointsAndHours) {
  test::TempFile f(".csv", grid_csv());
  GriddedWind w;
  test::configure(w, map({{"file", scalar(f.path())}, {"time_origin", scalar("data")}}));
  ASSERT_TRUE(w.field().is_rectilinear());
  EXPECT_EQ(w.field().records(), 3u);
  EXPECT_EQ(w.field().locations(), 4u);
  for (int h = 0; h < 3; ++h) {
    for (double lat : {36.0, 37.0}) {
      for (double lon : {-122.0, -121.0}) {
        const sdk::WindVector v = query(w, lat, lon, 3600.0 * h);
        EXPECT_NEAR(v.east, (lat - 36.0) + (lon + 122.0) / 10.0 + h, 1e-6);
        EXPECT_NEAR(v.north, 2.0 * h, 1e-6);
      }
    }
  }
}

TEST(WindGridded, BetweenGridPointsAndHours) {
  test::TempFile f(".csv", grid_csv());
  GriddedWind w;
  // Scenario start 2019-01-01T00:00Z: query time 0 = the first record.
  test::configure(w, map({{"file", scalar(f.path())}}), 1, 1546300800);
  // Bilinear in space (the field is linear, so exact), linear in time.
  const sdk::WindVector v = query(w, 36.25, -121.5, 1800.0);
  EXPECT_NEAR(v.east, 0.25 + 0.05 + 0.5, 1e-6);
  EXPECT_NEAR(v.north, 1.0, 1e-6);
  const sdk::WindVector v2 = query(w, 36.75, -121.9, 1.5 * 3600.0);
  EXPECT_NEAR(v2.east, 0.75 + 0.01 + 1.5, 1e-6);
  EXPECT_NEAR(v2.north, 3.0, 1e-6);
  // Outside the grid the edge holds; outside the period the last record holds (clamp).
  EXPECT_NEAR(query(w, 40.0, -121.0, 0.0).east, 1.1, 1e-6);
  EXPECT_NEAR(query(w, 36.0, -122.0, 1e6).east, 2.0, 1e-6);
}

TEST(WindGridded, NearestMode) {
  test::TempFile f(".csv", grid_csv());
  GriddedWind w;
  test::configure(w, map({{"file", scalar(f.path())},
                          {"time_origin", scalar("data")},
                          {"interpolation", scalar("nearest")}}));
  const sdk::WindVector v = query(w, 36.4, -121.2, 3600.0 * 1.6);
  EXPECT_NEAR(v.east, 0.0 + 0.1 + 2.0, 1e-6);  // (36, −121) at hour 2
  EXPECT_NEAR(v.north, 4.0, 1e-6);
}

TEST(WindGridded, OutsideTimeErrorAndWrap) {
  test::TempFile f(".csv", grid_csv());
  GriddedWind strict;
  test::configure(strict, map({{"file", scalar(f.path())},
                               {"time_origin", scalar("data")},
                               {"outside_time", scalar("error")}}));
  EXPECT_THROW(query(strict, 36.0, -122.0, 3.0 * 3600.0), std::out_of_range);
  EXPECT_NO_THROW(query(strict, 36.0, -122.0, 2.0 * 3600.0));
  GriddedWind wrap;
  test::configure(wrap, map({{"file", scalar(f.path())},
                             {"time_origin", scalar("data")},
                             {"outside_time", scalar("wrap")}}));
  // Period 3 h: hour 3 is hour 0 again, hour 2.5 blends hour 2 into hour 0.
  EXPECT_NEAR(query(wrap, 36.0, -122.0, 3.0 * 3600.0).east, 0.0, 1e-6);
  EXPECT_NEAR(query(wrap, 36.0, -122.0, 4.0 * 3600.0).east, 1.0, 1e-6);
  EXPECT_NEAR(query(wrap, 36.0, -122.0, 2.5 * 3600.0).east, 1.0, 1e-6);
}

TEST(WindGridded, SpeedDirectionUnitsAndAltitudeLevels) {
  // Two levels (units in brackets), speed in mph, direction from; rows shuffled within a time.
  const std::string csv =
      "# units: speed=mph\n"
      "time,lat,lon,altitude[ft],speed,direction[deg],note\n"
      "1546300800,36.5,-121.8,1500,30,270,a\n"
      "1546300800,36.5,-121.8,500,10,270,b\n"
      "1546304400,36.5,-121.8,500,20,180,c\n"
      "1546304400,36.5,-121.8,1500,40,180,d\n";
  test::TempFile f(".csv", csv);
  GriddedWind w;
  test::configure(w, map({{"file", scalar(f.path())}}), 1, 1546300800);
  EXPECT_EQ(w.field().levels(), 2u);
  EXPECT_NEAR(query(w, 36.5, -121.8, 0.0, 1500 * 0.3048).east, 30 * kMph, 1e-5);
  EXPECT_NEAR(query(w, 36.5, -121.8, 0.0, 500 * 0.3048).east, 10 * kMph, 1e-5);
  EXPECT_NEAR(query(w, 36.5, -121.8, 0.0, 1000 * 0.3048).east, 20 * kMph, 1e-5);
  EXPECT_NEAR(query(w, 36.5, -121.8, 3600.0, 1000 * 0.3048).north, 30 * kMph, 1e-5);
  EXPECT_NEAR(query(w, 36.5, -121.8, 1800.0, 500 * 0.3048).east, 5 * kMph, 1e-5);
  EXPECT_NEAR(query(w, 36.5, -121.8, 1800.0, 500 * 0.3048).north, 10 * kMph, 1e-5);
}

TEST(WindGridded, ScatteredPointsUseInverseDistance) {
  // Three points along a route (not a full grid).
  const std::string csv =
      "time,lat,lon,u,v\n"
      "2019-01-01T00:00Z,36.0,-122.0,1,0\n"
      "2019-01-01T00:00Z,36.1,-121.9,2,0\n"
      "2019-01-01T00:00Z,36.2,-121.8,3,0\n";
  test::TempFile f(".csv", csv);
  GriddedWind w;
  test::configure(w, map({{"file", scalar(f.path())},
                          {"time_origin", scalar("data")},
                          {"neighbors", scalar("2")}}));
  EXPECT_FALSE(w.field().is_rectilinear());
  EXPECT_NEAR(query(w, 36.1, -121.9, 0.0).east, 2.0, 1e-6);    // on a point
  EXPECT_NEAR(query(w, 36.05, -121.95, 0.0).east, 1.5, 1e-3);  // midway: equal weights
  const double near_first = query(w, 36.01, -121.99, 0.0).east;
  EXPECT_GT(near_first, 1.0);
  EXPECT_LT(near_first, 1.1);
}

TEST(WindGridded, RelativePathResolvesAgainstTheScenarioFile) {
  test::TempFile f(".csv", grid_csv());
  const std::filesystem::path p(f.path());
  GriddedWind w;
  test::configure(w,
                  map({{"file", scalar(p.filename().string())}, {"time_origin", scalar("data")}}),
                  1, 0, (p.parent_path() / "scenario.yaml").string());
  EXPECT_EQ(w.field().records(), 3u);
}

// Bad files: one clear error naming the file and the line.
void expect_error(const std::string& csv, const std::string& line, const std::string& words) {
  test::TempFile f(".csv", csv);
  GriddedWind w;
  try {
    test::configure(w, map({{"file", scalar(f.path())}}));
    FAIL() << "expected an error for:\n" << csv;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(f.path() + ":" + line + ":"), std::string::npos) << what;
    EXPECT_NE(what.find(words), std::string::npos) << what;
  }
}

TEST(WindGridded, BadFilesGiveFileAndLine) {
  expect_error("time,lat,speed,direction\n2019-01-01T00:00Z,36,3,4\n", "1", "missing column 'lon'");
  expect_error("time,lat,lon,speed\n", "1", "missing column 'direction'");
  expect_error("time,lat,lon\n", "1", "speed,direction or u,v");
  expect_error("time,lat,lon,u,v\n2019-01-01T01:00Z,36,-122,1,1\n2019-01-01T00:00Z,36,-122,1,1\n",
               "3", "time goes backwards");
  expect_error("time,lat,lon,u,v\n2019-01-01T00:00Z,36,-122,1,1\n2019-01-01T01:00Z,36,-122,nan,1\n",
               "3", "not a finite number");
  expect_error("time,lat,lon,u,v\n2019-01-01T00:00Z,36,-122,1,\n", "2", "missing value");
  expect_error("time,lat,lon,speed[knots],direction\n2019-01-01T00:00Z,36,-122,1,1\n", "1",
               "unknown unit 'knots'");
  expect_error("# units: speed=furlongs\ntime,lat,lon,speed,direction\n", "1",
               "unknown unit 'furlongs'");
  expect_error("time,lat,lon,altitude[mph],u,v\n", "1", "unknown unit 'mph' for column 'altitude'");
  expect_error("time,lat,lon,u,v\nsoon,36,-122,1,1\n", "2", "not an ISO-8601 time");
  expect_error("time,lat,lon,u,v\n2019-01-01T00:00Z,36,-122,1\n", "2", "expected 5 fields");
  expect_error(
      "time,lat,lon,u,v\n2019-01-01T00:00Z,36,-122,1,1\n2019-01-01T00:00Z,37,-122,1,1\n"
      "2019-01-01T01:00Z,36,-122,1,1\n2019-01-01T01:00Z,38,-122,1,1\n",
      "5", "not among the points");
  expect_error(
      "time,lat,lon,u,v\n2019-01-01T00:00Z,36,-122,1,1\n2019-01-01T00:00Z,37,-122,1,1\n"
      "2019-01-01T01:00Z,36,-122,1,1\n2019-01-01T02:00Z,36,-122,1,1\n2019-01-01T02:00Z,37,-122,1,"
      "1\n",
      "5", "lacks point");
  expect_error("time,lat,lon,u,v\n2019-01-01T00:00Z,36,-122,1,1\n2019-01-01T00:00Z,36,-122,2,2\n",
               "3", "repeated");
  expect_error("time,lat,lon,speed,direction\n2019-01-01T00:00Z,36,-122,-3,10\n", "2",
               "negative speed");
}

TEST(WindGridded, MissingFileAndParams) {
  GriddedWind w;
  try {
    test::configure(w, map({{"file", scalar("/nonexistent/wind.csv")}}));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/wind.csv: cannot open"), std::string::npos);
  }
  EXPECT_THROW(test::configure(w, sdk::ParamNode::make_map()), sdk::ParamError);
  test::TempFile f(".csv", grid_csv());
  EXPECT_THROW(
      test::configure(w, map({{"file", scalar(f.path())}, {"interpolation", scalar("cubic")}})),
      sdk::ParamError);
}

// The cell index of scattered points finds exactly the neighbours a full scan finds (ties to
// the lower index), for queries inside, between and far outside the points, near the poles and
// across the date line.
TEST(WindGridded, ScatteredIndexMatchesAFullScan) {
  std::uint64_t state = 12345;
  const auto uniform = [&] {  // splitmix64 -> [0, 1)
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  struct Patch {
    double lat0, lat1, lon0, lon1;
  };
  for (const Patch& patch :
       {Patch{36.0, 38.0, -123.0, -121.0}, Patch{85.0, 90.0, -180.0, 180.0},
        Patch{-10.0, 10.0, 170.0, 190.0}, Patch{36.0, 36.001, -122.0, -120.0}}) {
    std::vector<sdk::GeoPoint> points;
    for (int h = 0; h < 3000; ++h)
      points.push_back({patch.lat0 + (patch.lat1 - patch.lat0) * uniform(),
                        patch.lon0 + (patch.lon1 - patch.lon0) * uniform()});
    points.push_back(points[17]);  // an exact tie at distance 0 from a query on it
    const std::vector<sdk::GeoPoint> kept = points;
    windfield::WindField f = windfield::WindField::scattered(points, {0.0}, {0.0});
    for (std::size_t h = 0; h < kept.size(); ++h)
      f.set(0, 0, h, sdk::WindVector{static_cast<double>(h), 0.0});
    for (int k : {1, 4, 16}) {
      f.set_neighbors(k);
      for (int q = 0; q < 400; ++q) {
        sdk::GeoPoint p{};
        if (q == 0) {
          p = kept[17];
        } else if (q % 10 == 0) {  // far away
          p = {-60.0 + 120.0 * uniform(), -180.0 + 360.0 * uniform()};
        } else {
          p = {patch.lat0 + (patch.lat1 - patch.lat0) * (1.2 * uniform() - 0.1),
               patch.lon0 + (patch.lon1 - patch.lon0) * (1.2 * uniform() - 0.1)};
          p.lat_deg = std::clamp(p.lat_deg, -90.0, 90.0);
        }
        // The full scan.
        const double d2r = std::numbers::pi / 180.0;
        const auto unit = [&](sdk::GeoPoint g) {
          return std::array<double, 3>{std::cos(g.lat_deg * d2r) * std::cos(g.lon_deg * d2r),
                                       std::cos(g.lat_deg * d2r) * std::sin(g.lon_deg * d2r),
                                       std::sin(g.lat_deg * d2r)};
        };
        const auto u = unit(p);
        std::vector<std::pair<double, std::size_t>> all;
        for (std::size_t h = 0; h < kept.size(); ++h) {
          const auto v = unit(kept[h]);
          const double dx = v[0] - u[0], dy = v[1] - u[1], dz = v[2] - u[2];
          all.push_back({dx * dx + dy * dy + dz * dz, h});
        }
        std::sort(all.begin(), all.end());
        double expected = 0.0;
        if (k == 1 || all[0].first < 2.5e-14) {
          expected = static_cast<double>(all[0].second);
        } else {
          double sum = 0.0;
          for (int i = 0; i < k; ++i) {
            expected += static_cast<double>(all[static_cast<std::size_t>(i)].second) /
                        all[static_cast<std::size_t>(i)].first;
            sum += 1.0 / all[static_cast<std::size_t>(i)].first;
          }
          expected /= sum;
        }
        EXPECT_NEAR(f.sample(p, 0.0, 0.0).east, expected, 1e-6 * std::max(1.0, expected))
            << "k " << k << ", query " << q << " at " << p.lat_deg << ", " << p.lon_deg;
      }
    }
  }
}

// A point that is not a finite latitude and longitude is refused before it reaches the index
// (NaN extents would never size its cells).
TEST(WindGridded, ScatteredPointsMustBeFinite) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const sdk::GeoPoint& bad :
       {sdk::GeoPoint{nan, 0.0}, sdk::GeoPoint{0.0, nan}, sdk::GeoPoint{91.0, 0.0},
        sdk::GeoPoint{0.0, std::numeric_limits<double>::infinity()}})
    EXPECT_THROW(windfield::WindField::scattered({{36.0, -122.0}, bad}, {0.0}, {0.0}),
                 std::invalid_argument);
}

// Out-of-range values in a wind CSV are bad input: a ParamError naming file, line, column and
// the column's name, with the range and its unit.
TEST(WindGridded, OutOfRangeValuesAreRefusedWithTheirRange) {
  const std::string head = "time,lat,lon,altitude[ft],speed[mph],direction\n";
  const std::string row = "2019-01-01T00:00Z,36,-122,1500,20,226\n";
  struct Case {
    std::string body, line_col, words;
  };
  const Case cases[] = {
      {"2019-01-01T00:00Z,36,999,1500,20,226\n",
       ":2:22: column 'lon': ", "value 999 is out of range; expected [-180, 360] deg"},
      {"2019-01-01T00:00Z,36,-122,1e300,20,226\n",
       ":2:27: column 'altitude': ", "expected [-500, 50000] m"},
      {"2019-01-01T00:00Z,36,-122,1500,20,1e300\n",
       ":2:35: column 'direction': ", "expected [-360, 360] deg"},
      {"2019-01-01T00:00Z,36,-122,1500,1e300,226\n",
       ":2:32: column 'speed': ", "expected [0, 200] m/s"},
      {"1e300,36,-122,1500,20,226\n", ":2:1: column 'time': ", "expected a time from 1900-01-01"},
      {"2019-01-01T00:00Z,91,-122,1500,20,226\n",
       ":2:19: column 'lat': ", "expected [-90, 90] deg"},
  };
  for (const Case& c : cases) {
    test::TempFile f(".csv", head + c.body);
    GriddedWind w;
    try {
      test::configure(w, map({{"file", scalar(f.path())}}));
      ADD_FAILURE() << "accepted: " << c.body;
    } catch (const sdk::ParamError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(f.path() + c.line_col), std::string::npos) << what;
      EXPECT_NE(what.find(c.words), std::string::npos) << what;
    }
  }
  test::TempFile ok(".csv", head + row);
  GriddedWind w;
  EXPECT_NO_THROW(test::configure(w, map({{"file", scalar(ok.path())}})));
}

// Limits on the input: a line beyond 4096 characters stops the reader at once (a binary file
// such as /dev/zero has no line end at all), and quoted values are clipped in messages.
TEST(WindGridded, LongLinesAndHugeFieldsGiveShortMessages) {
  {
    test::TempFile f(".csv", "time,lat,lon,u,v\n" + std::string(100000, 'x') + "\n");
    GriddedWind w;
    try {
      test::configure(w, map({{"file", scalar(f.path())}}));
      ADD_FAILURE();
    } catch (const sdk::ParamError& e) {
      EXPECT_NE(std::string(e.what()).find(":2:1: line longer than 4096 characters"),
                std::string::npos)
          << e.what();
    }
  }
  {
    test::TempFile f(
        ".csv", "time,lat,lon,u,v\n2019-01-01T00:00Z,36,-122," + std::string(4000, '7') + "x,1\n");
    GriddedWind w;
    try {
      test::configure(w, map({{"file", scalar(f.path())}}));
      ADD_FAILURE();
    } catch (const sdk::ParamError& e) {
      const std::string what = e.what();
      EXPECT_LT(what.size(), 400u) << what;
      EXPECT_NE(what.find("(4001 characters)"), std::string::npos) << what;
    }
  }
  GriddedWind w;
  try {
    test::configure(w, map({{"file", scalar("/dev/zero")}}));
    ADD_FAILURE();
  } catch (const sdk::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero:1:1: line longer than"), std::string::npos)
        << e.what();
  }
}

TEST(WindGridded, SeveralYearsOfHourlyData) {
  // 3 years × 8760 h at 4 points, written as unix seconds.
  std::ostringstream csv;
  csv << "time,lat,lon,u,v\n";
  const double t0 = 1420070400;  // 2015-01-01
  const int hours = 3 * 8760;
  for (int h = 0; h < hours; ++h) {
    for (double lat : {36.0, 37.0}) {
      for (double lon : {-122.0, -121.0}) {
        csv << static_cast<long long>(t0 + 3600.0 * h) << ',' << lat << ',' << lon << ','
            << (h % 24) << ",0\n";
      }
    }
  }
  test::TempFile f(".csv", csv.str());
  GriddedWind w;
  test::configure(w, map({{"file", scalar(f.path())}}), 1, 1420070400);
  EXPECT_EQ(w.field().records(), static_cast<std::size_t>(hours));
  EXPECT_NEAR(query(w, 36.5, -121.5, 3600.0 * (2 * 8760 + 5) + 1800).east, 5.5, 1e-5);
}

}  // namespace
}  // namespace vertisim::plugins
