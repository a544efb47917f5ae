#include "grib2_wind.hpp"

#include <eccodes.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "test_support.hpp"

namespace vertisim::plugins {
namespace {

using test::map;
using test::scalar;
using test::seq;

void check(int err, const char* what) {
  ASSERT_EQ(err, CODES_SUCCESS) << what << ": " << codes_get_error_message(err);
}

struct Message {
  int parameter_number = 2;  // 2 UGRD, 3 VGRD
  long date = 20190101;
  long time = 0;  // HHMM
  long level = 80;
  std::vector<double> values;
};

// A regular lat/lon GRIB2 message from ecCodes' GRIB2 sample, appended to `path`.
void write_ll(const std::string& path, const Message& m, int ni, int nj, double lat0, double lon0,
              double step) {
  codes_handle* h = codes_grib_handle_new_from_samples(nullptr, "GRIB2");
  ASSERT_NE(h, nullptr);
  std::size_t len = 0;
  check(codes_set_long(h, "discipline", 0), "discipline");
  check(codes_set_long(h, "parameterCategory", 2), "category");
  check(codes_set_long(h, "parameterNumber", m.parameter_number), "number");
  len = std::strlen("heightAboveGround");
  check(codes_set_string(h, "typeOfLevel", "heightAboveGround", &len), "typeOfLevel");
  check(codes_set_long(h, "level", m.level), "level");
  check(codes_set_long(h, "dataDate", m.date), "dataDate");
  check(codes_set_long(h, "dataTime", m.time), "dataTime");
  check(codes_set_long(h, "Ni", ni), "Ni");
  check(codes_set_long(h, "Nj", nj), "Nj");
  check(codes_set_long(h, "jScansPositively", 1), "jScansPositively");
  check(codes_set_double(h, "latitudeOfFirstGridPointInDegrees", lat0), "lat0");
  check(codes_set_double(h, "longitudeOfFirstGridPointInDegrees", lon0), "lon0");
  check(codes_set_double(h, "latitudeOfLastGridPointInDegrees", lat0 + step * (nj - 1)), "lat1");
  check(codes_set_double(h, "longitudeOfLastGridPointInDegrees", lon0 + step * (ni - 1)), "lon1");
  check(codes_set_double(h, "iDirectionIncrementInDegrees", step), "di");
  check(codes_set_double(h, "jDirectionIncrementInDegrees", step), "dj");
  check(codes_set_long(h, "bitsPerValue", 24), "bits");
  check(codes_set_double_array(h, "values", m.values.data(), m.values.size()), "values");
  check(codes_write_message(h, path.c_str(), "a"), "write");
  codes_handle_delete(h);
}

// u = 1 + i + 10 j + hour, v = −2 − hour at point (i east, j north).
std::vector<double> field_values(int ni, int nj, int component, int hour) {
  std::vector<double> v;
  for (int j = 0; j < nj; ++j) {
    for (int i = 0; i < ni; ++i)
      v.push_back(component == 2 ? 1.0 + i + 10.0 * j + hour : -2.0 - hour);
  }
  return v;
}

sdk::WindVector query(const sdk::WindModel& w, double lat, double lon, double t) {
  sdk::WindQuery q;
  q.position = {lat, lon};
  q.altitude_m = 80;
  q.time_s = t;
  return w.wind(q);
}

TEST(WindGrib2, RegularLatLonRoundTrip) {
  test::TempFile f(".grib2");
  // 4 × 3 points from 36 N, 238 E (−122) in 0.25° steps; two hours; VGRD first, and a
  // 10 m message that must be skipped.
  for (int hour : {1, 0}) {
    Message v{3, 20190101, hour * 100, 80, field_values(4, 3, 3, hour)};
    write_ll(f.path(), v, 4, 3, 36.0, 238.0, 0.25);
    Message u{2, 20190101, hour * 100, 80, field_values(4, 3, 2, hour)};
    write_ll(f.path(), u, 4, 3, 36.0, 238.0, 0.25);
    Message other{2, 20190101, hour * 100, 10, field_values(4, 3, 2, 99)};
    write_ll(f.path(), other, 4, 3, 36.0, 238.0, 0.25);
  }
  Grib2Wind w;
  test::configure(w, map({{"file", scalar(f.path())}, {"level", scalar("80")}}), 1, 1546300800);
  ASSERT_TRUE(w.field().is_rectilinear());
  EXPECT_EQ(w.field().records(), 2u);
  EXPECT_EQ(w.field().lats().size(), 3u);
  ASSERT_EQ(w.field().lons().size(), 4u);
  EXPECT_NEAR(w.field().lons().front(), -122.0, 1e-9);
  EXPECT_NEAR(w.field().times().front(), 1546300800.0, 1e-9);
  // At grid points and hours.
  for (int hour : {0, 1}) {
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 4; ++i) {
        const auto v = query(w, 36.0 + 0.25 * j, -122.0 + 0.25 * i, 3600.0 * hour);
        EXPECT_NEAR(v.east, 1.0 + i + 10.0 * j + hour, 1e-3);
        EXPECT_NEAR(v.north, -2.0 - hour, 1e-3);
      }
    }
  }
  // Between points and hours: bilinear + linear (the test field is linear: exact).
  const auto mid = query(w, 36.125, -121.625, 1800.0);
  EXPECT_NEAR(mid.east, 1.0 + 1.5 + 5.0 + 0.5, 1e-3);
  EXPECT_NEAR(mid.north, -2.5, 1e-3);
}

TEST(WindGrib2, CropMissingComponentAndNoMessages) {
  test::TempFile f(".grib2");
  write_ll(f.path(), Message{2, 20190101, 0, 80, field_values(4, 3, 2, 0)}, 4, 3, 36.0, 238.0,
           0.25);
  write_ll(f.path(), Message{3, 20190101, 0, 80, field_values(4, 3, 3, 0)}, 4, 3, 36.0, 238.0,
           0.25);
  Grib2Wind cropped;
  test::configure(cropped, map({{"files", seq({scalar(f.path())})},
                                {"level", scalar("80")},
                                {"time_origin", scalar("data")},
                                {"bounds", map({{"south", scalar("36.2")},
                                                {"north", scalar("36.6")},
                                                {"west", scalar("-121.8")},
                                                {"east", scalar("-121.2")}})}}));
  EXPECT_EQ(cropped.field().lats().size(), 2u);
  EXPECT_EQ(cropped.field().lons().size(), 3u);
  EXPECT_NEAR(query(cropped, 36.25, -121.75, 0).east, 1.0 + 1 + 10, 1e-3);

  // Bad GRIB2 data is bad input: a ParamError (exit 2) on the `file` key, with the GRIB2 file
  // and message number in its text.
  Grib2Wind none;
  try {
    test::configure(none, map({{"file", scalar(f.path())}, {"level", scalar("10")}}));
    FAIL();
  } catch (const sdk::ParamError& e) {
    EXPECT_EQ(e.key_path(), "plugins.test.params.file") << e.what();
    EXPECT_NE(std::string(e.what()).find("no UGRD/VGRD messages at heightAboveGround 10"),
              std::string::npos)
        << e.what();
  }
  test::TempFile g(".grib2");
  write_ll(g.path(), Message{2, 20190101, 0, 80, field_values(4, 3, 2, 0)}, 4, 3, 36.0, 238.0,
           0.25);
  write_ll(g.path(), Message{2, 20190101, 0, 80, field_values(4, 3, 2, 0)}, 4, 3, 36.0, 238.0,
           0.25);
  try {
    test::configure(none, map({{"file", scalar(g.path())}, {"level", scalar("80")}}));
    FAIL();
  } catch (const sdk::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find(g.path() + ": message 2: a second UGRD"),
              std::string::npos)
        << e.what();
  }
  test::TempFile h(".grib2");
  write_ll(h.path(), Message{2, 20190101, 0, 80, field_values(4, 3, 2, 0)}, 4, 3, 36.0, 238.0,
           0.25);
  try {
    test::configure(none, map({{"file", scalar(h.path())}, {"level", scalar("80")}}));
    FAIL();
  } catch (const sdk::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("UGRD but no VGRD"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
      test::configure(none, map({{"file", scalar("/nonexistent.grib2")}, {"level", scalar("80")}})),
      sdk::ParamError);
  EXPECT_THROW(test::configure(none, map({{"file", scalar("/dev/zero")}, {"level", scalar("80")}})),
               sdk::ParamError);
  EXPECT_THROW(test::configure(none, map({{"file", scalar(f.path())}})), sdk::ParamError);
}

// A Lambert conformal grid with grid-relative winds, as RAP/HRRR write them.
void write_lambert(const std::string& path, int number, double ug, double vg) {
  codes_handle* h = codes_grib_handle_new_from_samples(nullptr, "GRIB2");
  ASSERT_NE(h, nullptr);
  check(codes_set_long(h, "gridDefinitionTemplateNumber", 30), "template 3.30");
  check(codes_set_long(h, "discipline", 0), "discipline");
  check(codes_set_long(h, "parameterCategory", 2), "category");
  check(codes_set_long(h, "parameterNumber", number), "number");
  std::size_t len = std::strlen("heightAboveGround");
  check(codes_set_string(h, "typeOfLevel", "heightAboveGround", &len), "typeOfLevel");
  check(codes_set_long(h, "level", 80), "level");
  check(codes_set_long(h, "dataDate", 20190101), "dataDate");
  check(codes_set_long(h, "dataTime", 0), "dataTime");
  check(codes_set_long(h, "Nx", 4), "Nx");
  check(codes_set_long(h, "Ny", 4), "Ny");
  check(codes_set_double(h, "latitudeOfFirstGridPointInDegrees", 36.0), "La1");
  check(codes_set_double(h, "longitudeOfFirstGridPointInDegrees", 238.0), "Lo1");
  check(codes_set_double(h, "LaDInDegrees", 25.0), "LaD");
  check(codes_set_double(h, "LoVInDegrees", 265.0), "LoV");
  check(codes_set_double(h, "Latin1InDegrees", 25.0), "Latin1");
  check(codes_set_double(h, "Latin2InDegrees", 25.0), "Latin2");
  check(codes_set_long(h, "DxInMetres", 13545), "Dx");
  check(codes_set_long(h, "DyInMetres", 13545), "Dy");
  check(codes_set_long(h, "uvRelativeToGrid", 1), "uvRelativeToGrid");
  check(codes_set_long(h, "bitsPerValue", 24), "bits");
  const std::vector<double> values(16, number == 2 ? ug : vg);
  check(codes_set_double_array(h, "values", values.data(), values.size()), "values");
  check(codes_write_message(h, path.c_str(), "a"), "write");
  codes_handle_delete(h);
}

TEST(WindGrib2, LambertGridRelativeWindsAreRotatedToEarth) {
  test::TempFile f(".grib2");
  write_lambert(f.path(), 2, 10.0, 0.0);
  write_lambert(f.path(), 3, 10.0, 0.0);
  if (HasFatalFailure()) return;
  Grib2Wind w;
  test::configure(
      w,
      map({{"file", scalar(f.path())}, {"level", scalar("80")}, {"time_origin", scalar("data")}}));
  ASSERT_FALSE(w.field().is_rectilinear());
  ASSERT_EQ(w.field().locations(), 16u);
  const double cone = std::sin(25.0 * test::kDeg);
  for (std::size_t i = 0; i < 16; ++i) {
    const sdk::GeoPoint p = w.field().points()[i];
    const double alpha = cone * (p.lon_deg - (265.0 - 360.0)) * test::kDeg;
    const auto v = w.field().at(0, 0, i);
    // West of the central meridian (95 W) true north lies clockwise of grid north: a wind along
    // grid x gains a northward earth component.
    EXPECT_NEAR(v.east, 10.0 * std::cos(alpha), 1e-3) << i;
    EXPECT_NEAR(v.north, -10.0 * std::sin(alpha), 1e-3) << i;
    EXPECT_GT(v.north, 1.0);
    EXPECT_NEAR(std::hypot(v.east, v.north), 10.0, 1e-3);
  }
  // A query on a grid point returns it; between points, inverse-distance weighting.
  const sdk::GeoPoint p0 = w.field().points()[5];
  EXPECT_NEAR(query(w, p0.lat_deg, p0.lon_deg, 0).east, w.field().at(0, 0, 5).east, 1e-6);
}

}  // namespace
}  // namespace vertisim::plugins
