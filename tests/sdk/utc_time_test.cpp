#include "vertisim/sdk/utc_time.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace vertisim::sdk {
namespace {

// Expected values computed independently with `date -u -d <text> +%s`.
TEST(UtcTime, KnownUnixSeconds) {
  EXPECT_EQ(parse_utc_time("1970-01-01"), 0);
  EXPECT_EQ(parse_utc_time("2019-01-01"), 1546300800);
  EXPECT_EQ(parse_utc_time("2019-07-01"), 1561939200);
  EXPECT_EQ(parse_utc_time("2019-07-01T00:00:00Z"), 1561939200);
  EXPECT_EQ(parse_utc_time("2019-07-01T06:30:00Z"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01 06:30"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01T06:30Z"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01t06:30:00z"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01t06:30z"), 1561962600);
  EXPECT_EQ(parse_utc_time("2000-02-29"), 951782400);
  EXPECT_EQ(parse_utc_time("2016-02-29T12:00:00Z"), 1456747200);
  EXPECT_EQ(parse_utc_time("2024-02-29T12:00:00Z"), 1709208000);
  EXPECT_EQ(parse_utc_time("1969-12-31T23:59:59Z"), -1);
  EXPECT_EQ(parse_utc_time("1900-03-01"), -2203891200);
  EXPECT_EQ(parse_utc_time("2038-01-19T03:14:08Z"), 2147483648);
  EXPECT_EQ(parse_utc_time("0001-01-01"), -62135596800);
  EXPECT_EQ(parse_utc_time("9999-12-31T23:59:59Z"), 253402300799);
}

TEST(UtcTime, OffsetsConvertToUtc) {
  EXPECT_EQ(parse_utc_time("2019-07-01T08:30:00+02:00"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01T08:30:00+0200"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01T08:30:00+02"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01T08:30+02:00"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-06-30T23:30:00-07:00"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01T01:30:00-05:00"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01T12:00:00+05:30"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01T06:30:00+00:00"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01T06:30:00-00:00"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01T00:00:00+23:59"), 1561939200 - 23 * 3600 - 59 * 60);
}

TEST(UtcTime, FractionalSeconds) {
  EXPECT_EQ(parse_utc_time("2019-07-01T06:30:00.5Z"), 1561962600.5);
  EXPECT_EQ(parse_utc_time("2019-07-01T06:30:00,25Z"), 1561962600.25);
  EXPECT_EQ(parse_utc_time("2019-07-01 06:30:00.25"), 1561962600.25);
  EXPECT_EQ(parse_utc_time("2019-07-01T08:30:00.75+02:00"), 1561962600.75);
  EXPECT_EQ(parse_utc_time("2019-07-01T06:30:00.000Z"), 1561962600);
  EXPECT_EQ(parse_utc_time("2024-02-29T23:59:59.5Z"), days_from_civil(2024, 3, 1) * 86400.0 - 0.5);
  EXPECT_EQ(parse_utc_time("1969-12-31T23:59:59.5Z"), -0.5);
  const auto fine = parse_utc_time("2019-07-01T06:30:00.123456789Z");
  ASSERT_TRUE(fine.has_value());
  EXPECT_NEAR(*fine - 1561962600.0, 0.123456789, 1e-6);
}

TEST(UtcTime, IndependentOfTheTzEnvironment) {
  const char* old = std::getenv("TZ");
  const std::string saved = old != nullptr ? old : "";
  ::setenv("TZ", "America/Los_Angeles", 1);
  EXPECT_EQ(parse_utc_time("2019-07-01T06:30:00Z"), 1561962600);
  EXPECT_EQ(parse_utc_time("2019-07-01"), 1561939200);
  EXPECT_EQ(format_utc_time(1561962600), "2019-07-01T06:30:00Z");
  if (old != nullptr) {
    ::setenv("TZ", saved.c_str(), 1);
  } else {
    ::unsetenv("TZ");
  }
}

TEST(UtcTime, DaysFromCivil) {
  EXPECT_EQ(days_from_civil(1970, 1, 1), 0);
  EXPECT_EQ(days_from_civil(1970, 1, 2), 1);
  EXPECT_EQ(days_from_civil(1969, 12, 31), -1);
  EXPECT_EQ(days_from_civil(2000, 3, 1), 11017);
  EXPECT_EQ(days_from_civil(2019, 7, 1), 18078);
  EXPECT_EQ(days_from_civil(2024, 2, 29), 19782);
  EXPECT_EQ(days_from_civil(1600, 1, 1), -135140);
  EXPECT_EQ(days_from_civil(2100, 3, 1), 47541);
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

TEST(UtcTime, RejectsImpossibleFields) {
  std::string why;
  EXPECT_FALSE(parse_utc_time("2019-02-29", &why).has_value());
  EXPECT_EQ(why, "day 29 in '2019-02-29' does not exist in 2019-02");
  EXPECT_FALSE(parse_utc_time("1900-02-29", &why).has_value());
  EXPECT_EQ(why, "day 29 in '1900-02-29' does not exist in 1900-02");
  EXPECT_FALSE(parse_utc_time("2019-04-31", &why).has_value());
  EXPECT_EQ(why, "day 31 in '2019-04-31' does not exist in 2019-04");
  EXPECT_FALSE(parse_utc_time("2019-07-00", &why).has_value());
  EXPECT_EQ(why, "day 0 in '2019-07-00' does not exist in 2019-07");
  EXPECT_FALSE(parse_utc_time("2019-13-01", &why).has_value());
  EXPECT_EQ(why, "month 13 in '2019-13-01' is not 1..12");
  EXPECT_FALSE(parse_utc_time("2019-00-01", &why).has_value());
  EXPECT_EQ(why, "month 0 in '2019-00-01' is not 1..12");
  EXPECT_FALSE(parse_utc_time("2019-07-01T24:00:00Z", &why).has_value());
  EXPECT_EQ(why, "hour 24 in '2019-07-01T24:00:00Z' is not 0..23");
  EXPECT_FALSE(parse_utc_time("2019-07-01T06:60", &why).has_value());
  EXPECT_EQ(why, "minute 60 in '2019-07-01T06:60' is not 0..59");
  EXPECT_FALSE(parse_utc_time("2019-07-01T23:59:60Z", &why).has_value());
  EXPECT_EQ(why, "second 60 in '2019-07-01T23:59:60Z' is not 0..59");
  EXPECT_FALSE(parse_utc_time("2019-07-01T06:30:00+25:00", &why).has_value());
  EXPECT_EQ(why, "UTC offset in '2019-07-01T06:30:00+25:00' is out of range");
  EXPECT_FALSE(parse_utc_time("2019-07-01T06:30:00+02:60", &why).has_value());
  EXPECT_EQ(why, "UTC offset in '2019-07-01T06:30:00+02:60' is out of range");
}

TEST(UtcTime, RejectsMalformedText) {
  const std::string date_form =
      "expected a UTC date or date-time such as 2019-07-01 or 2019-07-01T06:30:00Z, found ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", date_form + "''"},
      {"2019", date_form + "'2019'"},
      {"2019-7-1", date_form + "'2019-7-1'"},
      {"19-07-01", date_form + "'19-07-01'"},
      {"2019/07/01", date_form + "'2019/07/01'"},
      {"July 1, 2019", date_form + "'July 1, 2019'"},
      {" 2019-07-01", date_form + "' 2019-07-01'"},
      {"1546300800", date_form + "'1546300800'"},  // plain unix seconds are not a UTC time
      {"2019-07-01X06:30",
       "expected 'T' or a space between the date and the time in '2019-07-01X06:30'"},
      {"2019-07-01 ", "expected a time hh:mm or hh:mm:ss after the date in '2019-07-01 '"},
      {"2019-07-01T", "expected a time hh:mm or hh:mm:ss after the date in '2019-07-01T'"},
      {"2019-07-01T6:30", "expected a time hh:mm or hh:mm:ss after the date in '2019-07-01T6:30'"},
      {"2019-07-01T06", "expected a time hh:mm or hh:mm:ss after the date in '2019-07-01T06'"},
      {"2019-07-01T06:30:5", "expected two digits of seconds in '2019-07-01T06:30:5'"},
      {"2019-07-01T06:30:00.Z",
       "expected digits after the decimal point in '2019-07-01T06:30:00.Z'"},
      {"2019-07-01T06:30.5",
       "a fraction of a second needs the seconds (hh:mm:ss.sss) in '2019-07-01T06:30.5'"},
      {"2019-07-01T06:30:00X",
       "expected 'Z' or a UTC offset such as +02:00 after the time in '2019-07-01T06:30:00X'"},
      {"2019-07-01T06:00:00 UTC",
       "expected 'Z' or a UTC offset such as +02:00 after the time in '2019-07-01T06:00:00 UTC'"},
      {"2019-07-01T06:30:00Z ", "unexpected text after the time zone in '2019-07-01T06:30:00Z '"},
      {"2019-07-01T06:30:00+02:00x",
       "unexpected text after the time zone in '2019-07-01T06:30:00+02:00x'"},
      {"2019-07-01T06:30:00+2:00",
       "expected a UTC offset such as +02:00, -0700 or +02 in '2019-07-01T06:30:00+2:00'"},
      {"2019-07-01T06:30:00+02:0",
       "expected a UTC offset such as +02:00, -0700 or +02 in '2019-07-01T06:30:00+02:0'"},
      {"2019-07-01T06:30:00+",
       "expected a UTC offset such as +02:00, -0700 or +02 in "
       "'2019-07-01T06:30:00+'"},
  };
  for (const auto& [text, expected] : cases) {
    std::string why;
    EXPECT_FALSE(parse_utc_time(text, &why).has_value()) << text;
    EXPECT_EQ(why, expected) << text;
  }
  // `why` may be null.
  EXPECT_FALSE(parse_utc_time("nope").has_value());
}

TEST(UtcTime, ReasonWithoutTheText) {
  const auto reason = [](std::string_view text) {
    std::string why;
    EXPECT_FALSE(parse_utc_time(text, &why, UtcReason::without_text).has_value()) << text;
    return why;
  };
  EXPECT_EQ(reason("2023-02-29"), "day 29 does not exist in 2023-02");
  EXPECT_EQ(reason("2019-13-01"), "month 13 is not 1..12");
  EXPECT_EQ(reason("2019-07-01T25:00:00Z"), "hour 25 is not 0..23");
  EXPECT_EQ(reason("2019-07-01T06:00:00+24:00"), "UTC offset is out of range");
  EXPECT_EQ(reason("July 1st"),
            "expected a UTC date or date-time such as 2019-07-01 or 2019-07-01T06:30:00Z");
  EXPECT_EQ(reason("2019-07-01T06:00:00 UTC"),
            "expected 'Z' or a UTC offset such as +02:00 after the time");
  EXPECT_EQ(reason("2019-07-01T06:30:00.Z"), "expected digits after the decimal point");
  EXPECT_EQ(reason("2019-07-01T06"), "expected a time hh:mm or hh:mm:ss after the date");
  EXPECT_EQ(parse_utc_time("2019-07-01T06:30:00Z", nullptr, UtcReason::without_text), 1561962600);
}

TEST(UtcTime, FormatsWholeSecondsFloored) {
  EXPECT_EQ(format_utc_time(0), "1970-01-01T00:00:00Z");
  EXPECT_EQ(format_utc_time(1546300800.0 + 3661), "2019-01-01T01:01:01Z");
  EXPECT_EQ(format_utc_time(1561962600), "2019-07-01T06:30:00Z");
  EXPECT_EQ(format_utc_time(1561962600.999), "2019-07-01T06:30:00Z");
  EXPECT_EQ(format_utc_time(951782400), "2000-02-29T00:00:00Z");
  EXPECT_EQ(format_utc_time(1709251199), "2024-02-29T23:59:59Z");
  EXPECT_EQ(format_utc_time(-1), "1969-12-31T23:59:59Z");
  EXPECT_EQ(format_utc_time(-0.5), "1969-12-31T23:59:59Z");
  EXPECT_EQ(format_utc_time(-86400), "1969-12-31T00:00:00Z");
  EXPECT_EQ(format_utc_time(-2203891200), "1900-03-01T00:00:00Z");
  EXPECT_EQ(format_utc_time(-62135596800), "0001-01-01T00:00:00Z");
  EXPECT_EQ(format_utc_time(days_from_civil(0, 1, 1) * 86400.0), "0000-01-01T00:00:00Z");
  EXPECT_EQ(format_utc_time(days_from_civil(0, 1, 1) * 86400.0 - 1), "-0001-12-31T23:59:59Z");
  EXPECT_EQ(format_utc_time(253402300799), "9999-12-31T23:59:59Z");
  EXPECT_EQ(format_utc_time(253402300800), "10000-01-01T00:00:00Z");
  EXPECT_EQ(format_utc_time(std::numeric_limits<double>::quiet_NaN()), "invalid time");
  EXPECT_EQ(format_utc_time(std::numeric_limits<double>::infinity()), "invalid time");
  EXPECT_EQ(format_utc_time(-std::numeric_limits<double>::infinity()), "invalid time");
  EXPECT_EQ(format_utc_time(1e19), "invalid time");
}

TEST(UtcTime, FormatAndParseRoundTrip) {
  // Every ~4.2 days and a few hours from 1600 to 2400, hitting all times of day and month ends.
  for (double t = -11676096000.0; t < 13569465600.0; t += 363'437.0) {
    const std::string text = format_utc_time(t);
    EXPECT_EQ(parse_utc_time(text), t) << text;
  }
}

}  // namespace
}  // namespace vertisim::sdk
