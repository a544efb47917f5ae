#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "csv_sink.hpp"
#include "json_sink.hpp"
#include "plugin_test_support.hpp"

namespace vertisim::plugins {
namespace {

namespace fs = std::filesystem;
using sdk::Value;
using test::configure;
using test::params_list;
using test::params_map;

// A fresh, empty folder per test, removed afterwards.
class OutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("vertisim_output_test_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  sdk::RunInfo run_info(const fs::path& dir) const {
    sdk::RunInfo run;
    run.scenario = {"two_ports", "scenarios/two_ports.yaml", 42, 1714521600, 86400.0};
    run.output_dir = dir.string();
    run.tables = {{"flights", {"aircraft", "origin", "duration_s"}},
                  {"passengers", {"id", "wait_s"}}};
    return run;
  }

  // The file names in `dir`, sorted.
  static std::vector<std::string> files(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }

  static std::string read(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }

  // Writes a small run through `sink` into `dir`, without finish().
  void feed(sdk::OutputSink& sink, const fs::path& dir) const {
    sink.begin(run_info(dir));
    const std::vector<Value> f1{std::int64_t{0}, std::string("A"), 1234.5};
    const std::vector<Value> f2{std::int64_t{1}, std::string("B, east"), 0.1};
    const std::vector<Value> p1{std::int64_t{7}, 1.0 / 3.0};
    sink.row(0, f1);
    sink.row(0, f2);
    sink.row(1, p1);
  }

  static sdk::RunSummary summary() {
    return {{{"flights.count", 2.0, "1"}, {"passengers.wait_s.p95", 312.25, "s"}}};
  }

  fs::path dir_;
};

// ---------------------------------------------------------------- output.csv

TEST_F(OutputTest, CsvFilesAppearOnlyAfterFinish) {
  CsvSink sink;
  configure(sink, params_map());
  feed(sink, dir_);
  EXPECT_FALSE(fs::exists(dir_ / "flights.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "passengers.csv"));
  sink.finish(summary());
  EXPECT_EQ(files(dir_), (std::vector<std::string>{"flights.csv", "passengers.csv"}));
  EXPECT_EQ(read(dir_ / "flights.csv"),
            "aircraft,origin,duration_s\n"
            "0,A,1234.5\n"
            "1,\"B, east\",0.1\n");
  EXPECT_EQ(read(dir_ / "passengers.csv"), "id,wait_s\n7,0.3333333333333333\n");
}

TEST_F(OutputTest, CsvAbortAndDestructionLeaveNothing) {
  {
    CsvSink sink;
    configure(sink, params_map());
    feed(sink, dir_);
    EXPECT_FALSE(files(dir_).empty());  // the temporaries
    sink.abort();
    EXPECT_TRUE(files(dir_).empty());
  }
  {
    CsvSink sink;
    configure(sink, params_map());
    feed(sink, dir_);
  }  // destroyed without finish()
  EXPECT_TRUE(files(dir_).empty());
}

TEST_F(OutputTest, CsvQuotesPerRfc4180) {
  CsvSink sink;
  configure(sink, params_map());
  sdk::RunInfo run = run_info(dir_);
  run.tables = {{"notes", {"plain", "with \"quote\"", "text"}}};
  sink.begin(run);
  const std::vector<Value> r1{std::string("a b"), std::string("say \"hi\""),
                              std::string("line\nbreak")};
  const std::vector<Value> r2{std::string(""), std::string("x,y"), std::string("cr\r")};
  sink.row(0, r1);
  sink.row(0, r2);
  sink.finish({});
  EXPECT_EQ(read(dir_ / "notes.csv"),
            "plain,\"with \"\"quote\"\"\",text\n"
            "a b,\"say \"\"hi\"\"\",\"line\nbreak\"\n"
            ",\"x,y\",\"cr\r\"\n");
}

TEST_F(OutputTest, CsvDoublesRoundTrip) {
  CsvSink sink;
  configure(sink, params_map());
  sdk::RunInfo run = run_info(dir_);
  run.tables = {{"numbers", {"x"}}};
  sink.begin(run);
  const std::vector<double> values{
      0.1, 1.0 / 3.0, 2.0 / 3.0, 1e300, 5e-324, -1234567.125, std::nextafter(1.0, 2.0)};
  for (double v : values) {
    const std::vector<Value> row{v};
    sink.row(0, row);
  }
  const std::vector<Value> big{std::numeric_limits<std::int64_t>::min()};
  sink.row(0, big);
  sink.finish({});
  std::istringstream in(read(dir_ / "numbers.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x");
  for (double v : values) {
    ASSERT_TRUE(std::getline(in, line));
    double back = 0.0;
    const auto [end, ec] = std::from_chars(line.data(), line.data() + line.size(), back);
    EXPECT_EQ(ec, std::errc());
    EXPECT_EQ(back, v) << line;
  }
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "-9223372036854775808");
}

TEST_F(OutputTest, CsvIsByteIdenticalForIdenticalInput) {
  for (const char* name : {"one", "two"}) {
    fs::create_directories(dir_ / name);
    CsvSink sink;
    configure(sink, params_map());
    feed(sink, dir_ / name);
    sink.finish(summary());
  }
  for (const char* table : {"flights.csv", "passengers.csv"})
    EXPECT_EQ(read(dir_ / "one" / table), read(dir_ / "two" / table)) << table;
}

TEST_F(OutputTest, CsvTablesAndPrefix) {
  sdk::ParamNode params = params_map({{"prefix", "run1_"}});
  params.set("tables", params_list({"passengers"}));
  CsvSink sink;
  configure(sink, params);
  feed(sink, dir_);
  sink.finish(summary());
  EXPECT_EQ(files(dir_), std::vector<std::string>{"run1_passengers.csv"});
}

TEST_F(OutputTest, CsvUnknownTableFailsInBeginListingTheTables) {
  sdk::ParamNode params = params_map();
  params.set("tables", params_list({"flights", "flihgts"}));
  CsvSink sink;
  configure(sink, params);
  try {
    sink.begin(run_info(dir_));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'flihgts'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("flights, passengers"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(files(dir_).empty());
}

TEST_F(OutputTest, CsvRowOfTheWrongWidthIsRefused) {
  CsvSink sink;
  configure(sink, params_map());
  sink.begin(run_info(dir_));
  const std::vector<Value> short_row{std::int64_t{1}};
  EXPECT_THROW(sink.row(1, short_row), std::invalid_argument);
  EXPECT_THROW(sink.row(5, short_row), std::out_of_range);
}

TEST_F(OutputTest, CsvUnwritableFolderIsAClearError) {
  std::ofstream(dir_ / "not_a_folder") << "x";
  CsvSink sink;
  configure(sink, params_map());
  try {
    sink.begin(run_info(dir_ / "not_a_folder"));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not_a_folder"), std::string::npos) << e.what();
  }
  EXPECT_THROW(sink.begin(run_info(dir_ / "missing" / "folder")), std::runtime_error);
  EXPECT_EQ(files(dir_), std::vector<std::string>{"not_a_folder"});
}

TEST_F(OutputTest, CsvBadParams) {
  CsvSink sink;
  EXPECT_THROW(configure(sink, params_map({{"prefix", "a/b"}})), sdk::ParamError);
  sdk::ParamNode empty = params_map();
  empty.set("tables", sdk::ParamNode::make_sequence());
  EXPECT_THROW(configure(sink, empty), sdk::ParamError);
  EXPECT_THROW(configure(sink, params_map({{"prefx", "x"}})), sdk::ParamError);
}

// ---------------------------------------------------------------- output.json

TEST_F(OutputTest, JsonSummaryAppearsOnlyAfterFinish) {
  JsonSink sink;
  configure(sink, params_map());
  feed(sink, dir_);
  EXPECT_FALSE(fs::exists(dir_ / "summary.json"));
  sink.finish(summary());
  EXPECT_EQ(files(dir_), std::vector<std::string>{"summary.json"});
  EXPECT_EQ(read(dir_ / "summary.json"),
            "{\n"
            "  \"scenario\": \"two_ports\",\n"
            "  \"scenario_file\": \"scenarios/two_ports.yaml\",\n"
            "  \"seed\": 42,\n"
            "  \"start_unix_s\": 1714521600,\n"
            "  \"start_utc\": \"2024-05-01T00:00:00Z\",\n"
            "  \"horizon_s\": 86400,\n"
            "  \"metrics\": [\n"
            "    {\"name\": \"flights.count\", \"value\": 2, \"unit\": \"1\"},\n"
            "    {\"name\": \"passengers.wait_s.p95\", \"value\": 312.25, \"unit\": \"s\"}\n"
            "  ]\n"
            "}\n");
}

TEST_F(OutputTest, JsonEscapesStringsAndNonFiniteNumbers) {
  JsonSink sink;
  configure(sink, params_map({{"file", "out.json"}}));
  sdk::RunInfo run = run_info(dir_);
  run.scenario.name = "say \"hi\"\\\n\t\x01 caf\xc3\xa9";
  run.scenario.start_unix_s = -1;
  sink.begin(run);
  sink.finish({{{"nan", std::nan(""), "1"}, {"inf", INFINITY, "s"}}});
  const std::string text = read(dir_ / "out.json");
  EXPECT_NE(text.find(R"("scenario": "say \"hi\"\\\n\t\u0001 caf)"
                      "\xc3\xa9\""),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"start_utc\": \"1969-12-31T23:59:59Z\""), std::string::npos) << text;
  EXPECT_NE(text.find("{\"name\": \"nan\", \"value\": null, \"unit\": \"1\"}"), std::string::npos);
  EXPECT_NE(text.find("{\"name\": \"inf\", \"value\": null, \"unit\": \"s\"}"), std::string::npos);
}

TEST_F(OutputTest, JsonWithoutMetricsIsAnEmptyArray) {
  JsonSink sink;
  configure(sink, params_map());
  sink.begin(run_info(dir_));
  sink.finish({});
  const std::string text = read(dir_ / "summary.json");
  EXPECT_NE(text.find("\"metrics\": []\n}\n"), std::string::npos) << text;
}

TEST_F(OutputTest, JsonAbortAndDestructionLeaveNothing) {
  {
    JsonSink sink;
    configure(sink, params_map());
    feed(sink, dir_);
    sink.abort();
    EXPECT_TRUE(files(dir_).empty());
    EXPECT_THROW(sink.finish(summary()), std::logic_error);
  }
  {
    JsonSink sink;
    configure(sink, params_map());
    feed(sink, dir_);
  }
  EXPECT_TRUE(files(dir_).empty());
}

TEST_F(OutputTest, JsonIsByteIdenticalForIdenticalInput) {
  for (const char* name : {"one", "two"}) {
    fs::create_directories(dir_ / name);
    JsonSink sink;
    configure(sink, params_map());
    feed(sink, dir_ / name);
    sink.finish(summary());
  }
  EXPECT_EQ(read(dir_ / "one" / "summary.json"), read(dir_ / "two" / "summary.json"));
}

TEST_F(OutputTest, JsonUnwritableFolderIsAClearError) {
  std::ofstream(dir_ / "not_a_folder") << "x";
  JsonSink sink;
  configure(sink, params_map());
  try {
    sink.begin(run_info(dir_ / "not_a_folder"));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not_a_folder"), std::string::npos) << e.what();
  }
  EXPECT_EQ(files(dir_), std::vector<std::string>{"not_a_folder"});
}

TEST_F(OutputTest, JsonFileMustBeAPlainName) {
  JsonSink sink;
  EXPECT_THROW(configure(sink, params_map({{"file", "sub/summary.json"}})), sdk::ParamError);
  EXPECT_THROW(configure(sink, params_map({{"file", ".."}})), sdk::ParamError);
}

}  // namespace
}  // namespace vertisim::plugins
