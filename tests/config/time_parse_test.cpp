#include "config/time_parse.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace vertisim::config {
namespace {

// Expected values computed independently with `date -u -d <text> +%s`.
TEST(TimeParse, KnownUnixSeconds) {
  EXPECT_EQ(parse_utc_time("1970-01-01"), 0);
  EXPECT_EQ(parse_utc_time("2019-01-01"), 1546300800);
  EXPECT_EQ(parse_utc_time("2019-07-01"), 1561939200);
  EXPECT_EQ(parse_utc_time("2019-07-01T00:00:00Z"), 1561939200);
  EXPECT_EQ(parse_utc_time("2019-07-01T06:30:00Z"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01 06:30"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01T06:30Z"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01t06:30:00z"), 1561962600);
  EXPECT_EQ(parse_utc_time("2000-02-29"), 951782400);
  EXPECT_EQ(parse_utc_time("2024-02-29T12:00:00Z"), 1709208000);
  EXPECT_EQ(parse_utc_time("1969-12-31T23:59:59Z"), -1);
  EXPECT_EQ(parse_utc_time("1900-03-01"), -2203891200);
  EXPECT_EQ(parse_utc_time("2038-01-19T03:14:08Z"), 2147483648);
  EXPECT_EQ(parse_utc_time("0001-01-01"), -62135596800);
  EXPECT_EQ(parse_utc_time("9999-12-31T23:59:59Z"), 253402300799);
}

TEST(TimeParse, OffsetsConvertToUtc) {
  EXPECT_EQ(parse_utc_time("2019-07-01T08:30:00+02:00"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01T08:30:00+0200"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-06-30T23:30:00-07:00"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01T06:30:00+00:00"), 1561962600);
}

TEST(TimeParse, IndependentOfTheTzEnvironment) {
  const char* old = std::getenv("TZ");
  const std::string saved = old != nullptr ? old : "";
  ::setenv("TZ", "America/Los_Angeles", 1);
  EXPECT_EQ(parse_utc_time("2019-07-01T06:30:00Z"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01"), 1561939200);
  if (old != nullptr) {
    ::setenv("TZ", saved.c_str(), 1);
  } else {
    ::unsetenv("TZ");
  }
}

TEST(TimeParse, DaysFromCivil) {
  EXPECT_EQ(days_from_civil(1970, 1, 1), 0);
  EXPECT_EQ(days_from_civil(1970, 1, 2), 1);
  EXPECT_EQ(days_from_civil(1969, 12, 31), -1);
  EXPECT_EQ(days_from_civil(2000, 3, 1), 11017);
  EXPECT_EQ(days_from_civil(2019, 7, 1), 18078);
  // Consecutive days across a century of month ends.
  std::int64_t previous = days_from_civil(1899, 12, 31);
  for (int year = 1900; year <= 2100; ++year) {
    for (int month = 1; month <= 12; ++month) {
      const std::int64_t first = days_from_civil(year, month, 1);
      EXPECT_EQ(first, previous + 1) << year << "-" << month;
      const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
      const int length = month == 2 ? (leap ? 29 : 28)
                         : (month == 4 || month == 6 || month == 9 || month == 11) ? 30
                                                                                   : 31;
      previous = days_from_civil(year, month, length);
      EXPECT_EQ(previous, first + length - 1);
    }
  }
}

TEST(TimeParse, RejectsMalformedAndImpossibleDates) {
  std::string why;
  EXPECT_FALSE(parse_utc_time("2019-02-29", &why).has_value());
  EXPECT_EQ(why, "day 29 in '2019-02-29' does not exist in 2019-02");
  EXPECT_FALSE(parse_utc_time("1900-02-29", &why).has_value());
  EXPECT_EQ(why, "day 29 in '1900-02-29' does not exist in 1900-02");
  EXPECT_FALSE(parse_utc_time("2019-13-01", &why).has_value());
  EXPECT_EQ(why, "month 13 in '2019-13-01' is not in 1..12");
  EXPECT_FALSE(parse_utc_time("2019-04-31", &why).has_value());
  EXPECT_FALSE(parse_utc_time("2019-07-01T24:00:00Z", &why).has_value());
  EXPECT_EQ(why, "time of day in '2019-07-01T24:00:00Z' is out of range (00:00:00 to 23:59:59)");
  EXPECT_FALSE(parse_utc_time("2019-07-01T06:30:00.5Z", &why).has_value());
  EXPECT_EQ(why, "fractional seconds are not supported in '2019-07-01T06:30:00.5Z'");
  EXPECT_FALSE(parse_utc_time("2019-07-01T06:30:00+25:00", &why).has_value());
  EXPECT_EQ(why, "UTC offset in '2019-07-01T06:30:00+25:00' is out of range");
  for (const char* bad : {"", "2019", "2019-7-1", "19-07-01", "2019/07/01", "July 1, 2019",
                          "2019-07-01T", "2019-07-01T6:30", "2019-07-01T06", "2019-07-01T06:30:00X",
                          "2019-07-01T06:30:00Z ", " 2019-07-01", "2019-07-01T06:30:00+02"}) {
    EXPECT_FALSE(parse_utc_time(bad, &why).has_value()) << bad;
    EXPECT_EQ(why,
              "expected a UTC date or date-time such as 2019-07-01 or 2019-07-01T06:30:00Z, "
              "found '" +
                  std::string(bad) + "'")
        << bad;
  }
  // `why` may be null.
  EXPECT_FALSE(parse_utc_time("nope").has_value());
}

}  // namespace
}  // namespace vertisim::config
