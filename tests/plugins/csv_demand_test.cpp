#include "csv_demand.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "plugin_test_support.hpp"

namespace vertisim::plugins {
namespace {

namespace fs = std::filesystem;
using test::configure;
using test::network;
using test::params_map;

constexpr std::int64_t kStart = 1561939200;  // 2019-07-01T00:00:00Z

// A fresh folder per test, removed afterwards.
class CsvDemandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("vertisim_csv_demand_test_" + std::string(info->name()) +
                                        "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  sdk::ScenarioInfo scenario(const std::string& source_file = "") const {
    return sdk::ScenarioInfo{"test", source_file, 7, kStart, 86400.0};
  }

  std::vector<sdk::PassengerRequest> load(const std::string& text, double horizon = 86400.0) {
    const fs::path path = write("arrivals.csv", text);
    CsvDemand demand;
    configure(demand, params_map({{"file", path.string()}}), 1, scenario());
    return demand.generate(network({"A", "B", "C"}), horizon);
  }

  // The what() of the ParamError that reading `text` (configure, then generate) throws.
  std::string error(const std::string& text, double horizon = 86400.0) {
    try {
      load(text, horizon);
    } catch (const sdk::ParamError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected a ParamError for:\n" << text;
    return {};
  }

  std::string file() const { return (dir_ / "arrivals.csv").string(); }

  fs::path dir_;
};

TEST_F(CsvDemandTest, ReadsSecondsAndUtcTimes) {
  const auto out = load(
      "# a comment\n"
      "time,origin,destination\n"
      "0,A,B\n"
      "\n"
      "75.5,B,A\n"
      "   # an indented comment\n"
      "2019-07-01T06:30:00Z,A,C\n"
      "2019-07-01 06:30:00.25,C,A\n"
      "2019-07-01T08:31+02:00,B,C\n"
      "2019-07-02,C,B\n",
      2 * 86400.0);
  ASSERT_EQ(out.size(), 6u);
  EXPECT_EQ(out[0].arrival_time_s, 0.0);
  EXPECT_EQ(out[0].origin, 0);
  EXPECT_EQ(out[0].destination, 1);
  EXPECT_EQ(out[1].arrival_time_s, 75.5);
  EXPECT_EQ(out[1].origin, 1);
  EXPECT_EQ(out[1].destination, 0);
  EXPECT_EQ(out[2].arrival_time_s, 6.5 * 3600);
  EXPECT_EQ(out[2].destination, 2);
  EXPECT_EQ(out[3].arrival_time_s, 6.5 * 3600 + 0.25);
  EXPECT_EQ(out[4].arrival_time_s, 6.5 * 3600 + 60);  // 08:31 at +02:00 is 06:31 UTC
  EXPECT_EQ(out[4].origin, 1);
  EXPECT_EQ(out.back().arrival_time_s, 86400.0);  // a date alone is midnight
}

TEST_F(CsvDemandTest, FormatVariants) {
  // BOM, CRLF, quoted fields, spaces, columns in another order, an extra column.
  const auto out = load(
      "\xEF\xBB\xBF"
      "id, destination ,origin,time\r\n"
      "p1,\"B\",A, 10\r\n"
      "\"p \"\"2\"\"\", C , B ,20\r\n");
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].arrival_time_s, 10.0);
  EXPECT_EQ(out[0].origin, 0);
  EXPECT_EQ(out[0].destination, 1);
  EXPECT_EQ(out[1].origin, 1);
  EXPECT_EQ(out[1].destination, 2);
}

TEST_F(CsvDemandTest, EqualTimesAreOrderedByOriginThenDestination) {
  const auto out = load("time,origin,destination\n5,C,A\n5,A,C\n5,A,B\n6,B,A\n");
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(std::pair(out[0].origin, out[0].destination), std::pair(0, 1));
  EXPECT_EQ(std::pair(out[1].origin, out[1].destination), std::pair(0, 2));
  EXPECT_EQ(std::pair(out[2].origin, out[2].destination), std::pair(2, 0));
  EXPECT_EQ(out[3].arrival_time_s, 6.0);
  EXPECT_TRUE(load("time,origin,destination\n# nobody\n").empty());
}

TEST_F(CsvDemandTest, RelativePathsFollowTheScenarioFile) {
  write("scenarios/data/arrivals.csv", "time,origin,destination\n1,A,B\n");
  CsvDemand demand;
  configure(demand, params_map({{"file", "data/arrivals.csv"}}), 1,
            scenario((dir_ / "scenarios" / "day.yaml").string()));
  EXPECT_EQ(demand.file(), (dir_ / "scenarios" / "data" / "arrivals.csv").string());
  EXPECT_EQ(demand.generate(network({"A", "B"}), 86400.0).size(), 1u);
}

TEST_F(CsvDemandTest, MissingFileIsAnErrorOnTheFileKey) {
  CsvDemand demand;
  try {
    configure(demand, params_map({{"file", "nope.csv"}}), 1,
              scenario((dir_ / "day.yaml").string()));
    FAIL() << "expected a ParamError";
  } catch (const sdk::ParamError& e) {
    EXPECT_EQ(e.key_path(), "plugins.test.params.file");
    EXPECT_NE(e.problem().find((dir_ / "nope.csv").string()), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("No such file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(configure(demand, params_map()), sdk::ParamError);  // `file` is required
}

TEST_F(CsvDemandTest, BadRowsAreOneLocatedError) {
  const std::string h = "time,origin,destination\n";
  const std::string f = file();
  EXPECT_EQ(error(h + "1,A,B\n2,A\n"),
            f + ":3:4: the row has 2 fields, the header has 3; a column is missing");
  EXPECT_EQ(error(h + "1,A,B,x\n"),
            f + ":2:7: the row has 4 fields, the header has 3; remove the extra field");
  EXPECT_EQ(error(h + "1,A,B\n2,B,MRX\n"),
            f + ":3:5: unknown vertiport 'MRX'; (vertiports: A, B, C)");
  EXPECT_EQ(error(h + "1,A,B\n2,D,A\n"),
            f + ":3:3: unknown vertiport 'D'; did you mean 'A'? (vertiports: A, B, C)");
  EXPECT_EQ(error(h + "1,B,B\n"), f + ":2:5: origin and destination are both 'B'");
  EXPECT_EQ(error(h + "10,A,B\n# comment\n9.5,B,A\n"),
            f + ":4:1: the time 9.5 s is earlier than the 10 s of line 2; rows must be sorted "
                "by time");
  EXPECT_EQ(error(h + "nan,A,B\n"), f + ":2:1: the time 'nan' is not a finite number");
  EXPECT_EQ(error(h + "inf,A,B\n"), f + ":2:1: the time 'inf' is not a finite number");
  EXPECT_EQ(error(h + "-1,A,B\n"), f + ":2:1: the time -1 s is before the scenario start");
  EXPECT_EQ(error(h + "86400,A,B\n"),
            f + ":2:1: the time 86400 s is not before the horizon (86400 s)");
  EXPECT_EQ(error(h + "100,A,B\n", 50.0),
            f + ":2:1: the time 100 s is not before the horizon (50 s)");
  EXPECT_NE(error(h + "12:30,A,B\n").find(f + ":2:1: cannot read the time '12:30'"),
            std::string::npos);
  EXPECT_EQ(error(h + "2019-02-29T00:00:00Z,A,B\n"),
            f + ":2:1: cannot read the date-time '2019-02-29T00:00:00Z'; day 29 does not exist "
                "in 2019-02");
  EXPECT_NE(error(h + "2019-07-01T25:00:00Z,A,B\n").find("hour 25 is not 0..23"),
            std::string::npos);
  EXPECT_NE(error(h + "2019-07-01T06:00:00 UTC,A,B\n").find("after the time"), std::string::npos);
  EXPECT_NE(error(h + "2019-06-30T23:59:59Z,A,B\n")
                .find(f + ":2:1: the time -1 s is before the scenario start"),
            std::string::npos);
  EXPECT_EQ(error(h + ",A,B\n"), f + ":2:1: the time is missing");
  EXPECT_EQ(error(h + "1,,B\n"), f + ":2:3: the origin is missing");
  EXPECT_EQ(error(h + "1,\"A,B\n"), f + ":2:3: unterminated quote or text after a closing quote");
  EXPECT_EQ(error("time,origin\n1,A\n"),
            f + ":1:1: the header lacks the column 'destination'; expected a header line such "
                "as time,origin,destination");
  EXPECT_EQ(error("time,origin,time,destination\n"), f + ":1:13: column 'time' appears twice");
  EXPECT_EQ(error("# only a comment\n"),
            f + ":2:1: the file has no header line; expected a header line such as "
                "time,origin,destination");
}

// A 20 MB field gives a one-line message of a few dozen characters, found after reading 4 KB of
// it; a long field within the line limit is clipped where the message quotes it.
TEST_F(CsvDemandTest, HugeFieldsGiveShortMessages) {
  const std::string h = "time,origin,destination\n";
  const std::string f = file();
  EXPECT_EQ(error(h + "1,A," + std::string(20'000'000, 'B') + "\n"),
            f + ":2:1: the line is longer than 4096 characters, the reader's limit; expected rows "
                "such as 75.5,A,B");
  const std::string message = error(h + std::string(3000, '7') + "x,A,B\n");
  EXPECT_LT(message.size(), 400u) << message;
  EXPECT_NE(message.find(":2:1: cannot read the time '7777"), std::string::npos) << message;
  EXPECT_NE(message.find("... (3001 characters)'"), std::string::npos) << message;
  const std::string same =
      error(h + "1," + std::string(3000, 'A') + "," + std::string(3000, 'A') + "\n");
  EXPECT_LT(same.size(), 300u) << same;
  // A folder or a device is refused on the `file` key / at its first line.
  EXPECT_NE(error("").find("the file has no header line"), std::string::npos);
  CsvDemand demand;
  try {
    configure(demand, params_map({{"file", dir_.string()}}), 1, scenario());
    ADD_FAILURE();
  } catch (const sdk::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder, not an arrivals file"), std::string::npos)
        << e.what();
  }
  try {
    configure(demand, params_map({{"file", "/dev/zero"}}), 1, scenario());
    ADD_FAILURE();
  } catch (const sdk::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero:1:1: the line is longer than 4096"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(CsvDemandTest, ErrorMarkNamesFileRowAndColumn) {
  try {
    load("time,origin,destination\n1,A,B\n2, A ,  Bx\n");
    FAIL() << "expected a ParamError";
  } catch (const sdk::ParamError& e) {
    EXPECT_EQ(e.mark().file, file());
    EXPECT_EQ(e.mark().line, 3);
    EXPECT_EQ(e.mark().column, 9);
    EXPECT_EQ(e.problem(), "unknown vertiport 'Bx'");
    EXPECT_NE(e.hint().find("did you mean 'B'?"), std::string::npos);
  }
}

}  // namespace
}  // namespace vertisim::plugins
