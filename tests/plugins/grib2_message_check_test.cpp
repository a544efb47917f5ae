// wind.grib2's structural check of GRIB2 messages (grib2_message_check.hpp): messages ecCodes
// writes pass it with every packing the reader takes, and each inconsistency a hostile file can
// hold is refused with a message saying where and what.
#include "grib2_message_check.hpp"

#include <eccodes.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "grib2_wind.hpp"

namespace vertisim::plugins {
namespace {

using Bytes = std::vector<std::uint8_t>;
using ::testing::HasSubstr;

constexpr int kNi = 12, kNj = 10;

std::uint64_t get(const Bytes& m, std::size_t at, int octets) {
  std::uint64_t v = 0;
  for (int i = 0; i < octets; ++i) v = (v << 8) | m[at + static_cast<std::size_t>(i)];
  return v;
}
void put(Bytes& m, std::size_t at, int octets, std::uint64_t v) {
  for (int i = octets - 1; i >= 0; --i, v >>= 8) m[at + static_cast<std::size_t>(i)] = v & 0xff;
}

// Offset of the first section `number` of a well-formed message.
std::size_t section(const Bytes& m, int number) {
  for (std::size_t pos = 16; pos + 5 <= m.size() - 4; pos += get(m, pos, 4))
    if (m[pos + 4] == number) return pos;
  ADD_FAILURE() << "no section " << number;
  return 0;
}

// Takes `octets` bytes off the end of section `number`, keeping the lengths consistent.
void shrink(Bytes& m, int number, std::size_t octets) {
  const std::size_t at = section(m, number);
  const std::size_t length = get(m, at, 4);
  m.erase(m.begin() + static_cast<std::ptrdiff_t>(at + length - octets),
          m.begin() + static_cast<std::ptrdiff_t>(at + length));
  put(m, at, 4, length - octets);
  put(m, 8, 8, m.size());
}

// One UGRD (2) or VGRD (3) message at 80 m on a kNi x kNj latitude/longitude grid, with
// ecCodes' packing `packing`; values[i] == missing marks a missing point (bitmap).
Bytes encode(const char* packing, int parameter = 2, bool with_missing = false, int hour = 0) {
  codes_handle* h = codes_grib_handle_new_from_samples(nullptr, "GRIB2");
  EXPECT_NE(h, nullptr);
  if (h == nullptr) return {};
  const auto ok = [](int err) { EXPECT_EQ(err, CODES_SUCCESS) << codes_get_error_message(err); };
  std::size_t len = std::strlen("heightAboveGround");
  ok(codes_set_long(h, "discipline", 0));
  ok(codes_set_long(h, "parameterCategory", 2));
  ok(codes_set_long(h, "parameterNumber", parameter));
  ok(codes_set_string(h, "typeOfLevel", "heightAboveGround", &len));
  ok(codes_set_long(h, "level", 80));
  ok(codes_set_long(h, "dataDate", 20190101));
  ok(codes_set_long(h, "dataTime", hour * 100));
  ok(codes_set_long(h, "Ni", kNi));
  ok(codes_set_long(h, "Nj", kNj));
  ok(codes_set_long(h, "jScansPositively", 1));
  ok(codes_set_double(h, "latitudeOfFirstGridPointInDegrees", 36.0));
  ok(codes_set_double(h, "longitudeOfFirstGridPointInDegrees", -123.0));
  ok(codes_set_double(h, "latitudeOfLastGridPointInDegrees", 36.0 + 0.25 * (kNj - 1)));
  ok(codes_set_double(h, "longitudeOfLastGridPointInDegrees", -123.0 + 0.25 * (kNi - 1)));
  ok(codes_set_double(h, "iDirectionIncrementInDegrees", 0.25));
  ok(codes_set_double(h, "jDirectionIncrementInDegrees", 0.25));
  ok(codes_set_long(h, "bitsPerValue", 16));
  std::vector<double> values;
  for (int j = 0; j < kNj; ++j) {
    for (int i = 0; i < kNi; ++i) values.push_back(std::sin(0.3 * i) * 8.0 + 0.5 * j + parameter);
  }
  if (with_missing) {
    ok(codes_set_long(h, "bitmapPresent", 1));
    ok(codes_set_double(h, "missingValue", 9999.0));
    values[5] = values[17] = 9999.0;
  }
  ok(codes_set_double_array(h, "values", values.data(), values.size()));
  len = std::strlen(packing);
  ok(codes_set_string(h, "packingType", packing, &len));
  const void* message = nullptr;
  std::size_t size = 0;
  ok(codes_get_message(h, &message, &size));
  const auto* bytes = static_cast<const std::uint8_t*>(message);
  Bytes out(bytes, bytes + size);
  codes_handle_delete(h);
  return out;
}

std::string refusal(const Bytes& m) {
  try {
    check_grib2_message(m, "f.grib2: message 1");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "accepted";
}

class Grib2MessageFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("vertisim_grib2_check_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  std::string write(const std::vector<Bytes>& parts) const {
    const std::string path = (dir_ / "wind.grib2").string();
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    for (const Bytes& p : parts)
      out.write(reinterpret_cast<const char*>(p.data()), static_cast<std::streamsize>(p.size()));
    return path;
  }
  static std::string read_refusal(const std::string& path) {
    Grib2Options options;
    options.files = {path};
    try {
      (void)read_grib2_wind(options);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "accepted";
  }

 private:
  std::filesystem::path dir_;
};

TEST(Grib2MessageCheck, AcceptsWhatEcCodesWritesWithEveryPackingTheReaderTakes) {
  for (const char* packing : {"grid_simple", "grid_complex", "grid_complex_spatial_differencing"}) {
    const Bytes m = encode(packing);
    ASSERT_FALSE(m.empty()) << packing;
    EXPECT_EQ(refusal(m), "accepted") << packing;
  }
  EXPECT_EQ(refusal(encode("grid_simple", 2, true)), "accepted");
  EXPECT_EQ(refusal(encode("grid_complex_spatial_differencing", 2, true)), "accepted");
}

TEST_F(Grib2MessageFile, ComplexPackedMessagesDecodeThroughTheReader) {
  const std::string path = write({encode("grid_complex_spatial_differencing", 2),
                                  encode("grid_complex_spatial_differencing", 3)});
  Grib2Options options;
  options.files = {path};
  const auto field = read_grib2_wind(options);
  EXPECT_EQ(field.locations(), static_cast<std::size_t>(kNi * kNj));
  EXPECT_EQ(field.records(), 1U);
}

// The fuzz finding: ecCodes copies the 16-byte indicator section into a buffer of the claimed
// total length, here 12 bytes.
TEST_F(Grib2MessageFile, RefusesATotalLengthShorterThanTheIndicatorSection) {
  const Bytes first = encode("grid_simple");
  Bytes second = {'G', 'R', 'I', 'B', 0xff, 0xff, 0, 2, 0, 0,   0,   0,   0,  0,
                  0,   12,  0,   0,   0,    21,   1, 5, 7, '7', '7', '7', '7'};
  const std::string path = write({first, second});
  EXPECT_THAT(read_refusal(path),
              HasSubstr(path + ": message 2: the message at byte " + std::to_string(first.size()) +
                        " claims 12 bytes, at least 20"));
}

TEST_F(Grib2MessageFile, RefusesATotalLengthPastTheEndOfTheFile) {
  Bytes m = encode("grid_simple");
  put(m, 8, 8, 10'000'000'000ULL);
  const std::string path = write({m});
  EXPECT_THAT(read_refusal(path),
              HasSubstr("message 1: the message at byte 0 claims 10000000000 bytes, at least 20 "
                        "and at most the " +
                        std::to_string(m.size()) + " the file holds"));
}

TEST_F(Grib2MessageFile, SkipsBytesBetweenMessagesAndRefusesAnotherEdition) {
  const Bytes junk = {'x', 'y', '\n'};
  EXPECT_EQ(read_refusal(write({junk, encode("grid_simple", 2), junk, encode("grid_simple", 3)})),
            "accepted");
  Bytes m = encode("grid_simple");
  m[7] = 3;
  EXPECT_THAT(read_refusal(write({m})),
              HasSubstr("message 1: GRIB edition 3 at byte 0, edition 2 expected"));
}

TEST(Grib2MessageCheck, RefusesSectionLengthsThatDoNotAddUpToTheEnd) {
  Bytes m = encode("grid_simple");
  const std::size_t s4 = section(m, 4), s5 = s4 + get(m, s4, 4);
  put(m, s4, 4, get(m, s4, 4) + 1);  // section 5's header read one byte late
  EXPECT_THAT(refusal(m),
              HasSubstr("the section at byte " + std::to_string(s5 + 1) + " (number 0) claims"));

  m = encode("grid_simple");
  m[section(m, 4) + 4] = 6;  // section 4 numbered 6
  EXPECT_THAT(refusal(m), HasSubstr("section 6 at byte " + std::to_string(s4) +
                                    " after section 3, section 4 expected"));

  m = encode("grid_simple");
  const std::size_t s7 = section(m, 7);
  put(m, s7, 4, get(m, s7, 4) + 4);
  EXPECT_THAT(refusal(m),
              HasSubstr("the section at byte " + std::to_string(s7) + " (number 7) claims"));

  m = encode("grid_simple");
  std::memcpy(&m[m.size() - 4], "7778", 4);
  EXPECT_THAT(refusal(m), HasSubstr("does not end with '7777'"));
}

TEST(Grib2MessageCheck, RefusesADataSectionShorterThanItsValues) {
  Bytes m = encode("grid_simple");
  shrink(m, 7, 3);
  const std::size_t data = get(m, section(m, 7), 4) - 5;
  EXPECT_THAT(refusal(m), HasSubstr("section 7 holds " + std::to_string(data) +
                                    " bytes of data, 120 values of 16 bits need 240"));
}

TEST(Grib2MessageCheck, RefusesABitmapShorterThanTheGridOrCountingOtherValues) {
  Bytes m = encode("grid_simple", 2, true);
  shrink(m, 6, 2);
  EXPECT_THAT(refusal(m), HasSubstr("the bitmap holds 13 bytes, the grid's 120 points need 15"));

  m = encode("grid_simple", 2, true);
  const std::size_t s5 = section(m, 5);
  EXPECT_EQ(get(m, s5 + 5, 4), 118U);  // two missing points
  put(m, s5 + 5, 4, 119);
  EXPECT_THAT(refusal(m), HasSubstr("section 5 counts 119 values, the bitmap marks 118 present"));
}

TEST(Grib2MessageCheck, RefusesUnsupportedTemplatesAndGrids) {
  EXPECT_THAT(refusal(encode("grid_jpeg")),
              HasSubstr("data representation template 5.40 is not supported (5.0, 5.2, 5.3 are"));
  Bytes m = encode("grid_simple");
  put(m, section(m, 5) + 9, 2, 41);
  EXPECT_THAT(refusal(m), HasSubstr("data representation template 5.41 is not supported"));

  m = encode("grid_simple");
  put(m, section(m, 3) + 12, 2, 90);
  EXPECT_THAT(refusal(m), HasSubstr("grid definition template 3.90 is not supported"));

  m = encode("grid_simple");
  put(m, section(m, 3) + 34, 4, 11);  // Nj
  EXPECT_THAT(refusal(m), HasSubstr("the grid's 12 x 11 points do not match its 120 data points"));
}

// ecCodes' Lambert iterator frees its coordinates twice when the inverse projection on an
// ellipsoid does not converge (a fuzz finding); its spherical one is what NOAA's grids use.
TEST(Grib2MessageCheck, RefusesLambertGridsOnAnEllipsoid) {
  codes_handle* h = codes_grib_handle_new_from_samples(nullptr, "GRIB2");
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(codes_set_long(h, "gridDefinitionTemplateNumber", 30), CODES_SUCCESS);
  EXPECT_EQ(codes_set_long(h, "shapeOfTheEarth", 6), CODES_SUCCESS);
  EXPECT_EQ(codes_set_long(h, "Nx", 3), CODES_SUCCESS);
  EXPECT_EQ(codes_set_long(h, "Ny", 3), CODES_SUCCESS);
  const std::vector<double> values(9, 4.0);
  EXPECT_EQ(codes_set_double_array(h, "values", values.data(), values.size()), CODES_SUCCESS);
  const void* message = nullptr;
  std::size_t size = 0;
  EXPECT_EQ(codes_get_message(h, &message, &size), CODES_SUCCESS);
  Bytes m(static_cast<const std::uint8_t*>(message),
          static_cast<const std::uint8_t*>(message) + size);
  codes_handle_delete(h);
  EXPECT_EQ(refusal(m), "accepted");
  m[section(m, 3) + 14] = 5;  // WGS 84
  EXPECT_THAT(refusal(m),
              HasSubstr("a Lambert conformal grid on an ellipsoidal earth (shape of "
                        "the earth 5) is not supported, a sphere (0, 1, 6, 8) expected"));
}

TEST(Grib2MessageCheck, RefusesComplexPackingWhoseGroupsDoNotHoldTheValues) {
  Bytes m = encode("grid_complex_spatial_differencing");
  const std::size_t s5 = section(m, 5);
  put(m, s5 + 42, 4, get(m, s5 + 42, 4) + 1);  // true length of the last group
  EXPECT_THAT(refusal(m), HasSubstr("complex packing (template 5.3): the group lengths add up"));

  m = encode("grid_complex_spatial_differencing");
  shrink(m, 7, 1);
  EXPECT_THAT(refusal(m), HasSubstr("complex packing (template 5.3): section 7 ends before the"));
}

}  // namespace
}  // namespace vertisim::plugins
