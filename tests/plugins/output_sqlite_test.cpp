#include "sqlite_sink.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "plugin_test_support.hpp"

namespace vertisim::plugins {
namespace {

namespace fs = std::filesystem;
using sdk::Value;
using test::configure;
using test::params_map;

using Rows = std::vector<std::vector<std::string>>;

// A connection of the test's own, to read what the sink wrote.
class Db {
 public:
  explicit Db(const fs::path& file) {
    if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK)
      throw std::runtime_error("test cannot open " + file.string());
  }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;
  ~Db() { sqlite3_close(db_); }

  // Every row of `sql`, each value as "<type>:<text>" (i: integer, r: real, t: text, null).
  Rows query(const std::string& sql) const {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK)
      throw std::runtime_error(sql + ": " + sqlite3_errmsg(db_));
    Rows rows;
    int rc = SQLITE_ROW;
    while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
        const int type = sqlite3_column_type(stmt, c);
        const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt, c));
        switch (type) {
          case SQLITE_INTEGER: row.push_back("i:" + std::string(text)); break;
          case SQLITE_FLOAT: row.push_back("r:" + std::string(text)); break;
          case SQLITE_TEXT: row.push_back("t:" + std::string(text)); break;
          default: row.push_back("null");
        }
      }
      rows.push_back(std::move(row));
    }
    sqlite3_finalize(stmt);
    if (rc != SQLITE_DONE) throw std::runtime_error(sql + ": " + sqlite3_errmsg(db_));
    return rows;
  }
  std::string scalar(const std::string& sql) const {
    const Rows rows = query(sql);
    return rows.empty() || rows[0].empty() ? "" : rows[0][0];
  }
  int exec(const std::string& sql) const {
    return sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr);
  }
  // Every table's schema and rows, in name order.
  Rows dump() const {
    Rows out = query("SELECT type, name, sql FROM sqlite_schema ORDER BY name");
    for (const auto& t :
         query("SELECT name FROM sqlite_schema WHERE type = 'table' ORDER BY name")) {
      const std::string name = t[0].substr(2);
      for (auto& row : query("SELECT * FROM \"" + name + "\" ORDER BY rowid")) {
        row.insert(row.begin(), name);
        out.push_back(std::move(row));
      }
    }
    return out;
  }

 private:
  sqlite3* db_ = nullptr;
};

class SqliteSinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("vertisim_sqlite_test_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  static sdk::RunInfo run_info(const fs::path& dir, std::uint64_t seed = 42) {
    sdk::RunInfo run;
    run.scenario = {"two_ports", "scenarios/two_ports.yaml", seed, 1714521600, 86400.0};
    run.scenario_text = "name: two_ports\nseed: " + std::to_string(seed) + "\n";
    run.output_dir = dir.string();
    run.tables = {{"flights", {"aircraft", "origin", "duration_s"}},
                  {"passengers", {"id", "wait_s"}}};
    return run;
  }

  // One run: `flights` flight rows and one passenger row, then finish() unless told not to.
  static void feed(SqliteSink& sink, const sdk::RunInfo& run, int flights, bool finish = true) {
    sink.begin(run);
    for (int i = 0; i < flights; ++i) {
      const std::vector<Value> row{std::int64_t{i}, std::string(i % 2 ? "B" : "A"),
                                   1000.0 + i / 4.0};
      sink.row(0, row);
    }
    const std::vector<Value> passenger{std::int64_t{7}, 1.0 / 3.0};
    sink.row(1, passenger);
    if (finish)
      sink.finish({{{"flights.count", static_cast<double>(flights), "1"},
                    {"passengers.wait_s.p95", 312.25, "s"}}});
  }

  std::unique_ptr<SqliteSink> sink(const std::string& file = "study.sqlite",
                                   const std::string& timeout = "30 s") const {
    auto s = std::make_unique<SqliteSink>();
    configure(*s, params_map({{"file", file}, {"busy_timeout", timeout}}));
    return s;
  }

  static std::string error_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected std::runtime_error";
    return {};
  }

  fs::path study() const { return dir_ / "study.sqlite"; }

  fs::path dir_;
};

TEST_F(SqliteSinkTest, TwoRunsAppendToOneDatabase) {
  feed(*sink(), run_info(dir_, 42), 2);
  auto second = sink();
  feed(*second, run_info(dir_, 43), 3);
  EXPECT_EQ(second->database(), study().string());

  Db db(study());
  EXPECT_EQ(db.query("SELECT run_id, scenario, scenario_file, seed, start_unix_s, start_utc, "
                     "horizon_s, scenario_yaml FROM runs ORDER BY run_id"),
            (Rows{{"i:1", "t:two_ports", "t:scenarios/two_ports.yaml", "i:42", "i:1714521600",
                   "t:2024-05-01T00:00:00Z", "r:86400.0", "t:name: two_ports\nseed: 42\n"},
                  {"i:2", "t:two_ports", "t:scenarios/two_ports.yaml", "i:43", "i:1714521600",
                   "t:2024-05-01T00:00:00Z", "r:86400.0", "t:name: two_ports\nseed: 43\n"}}));
  EXPECT_EQ(db.query("SELECT run_id, name, value, unit FROM metrics ORDER BY rowid"),
            (Rows{{"i:1", "t:flights.count", "r:2.0", "t:1"},
                  {"i:1", "t:passengers.wait_s.p95", "r:312.25", "t:s"},
                  {"i:2", "t:flights.count", "r:3.0", "t:1"},
                  {"i:2", "t:passengers.wait_s.p95", "r:312.25", "t:s"}}));
  EXPECT_EQ(db.query("SELECT * FROM flights ORDER BY rowid"),
            (Rows{{"i:1", "i:0", "t:A", "r:1000.0"},
                  {"i:1", "i:1", "t:B", "r:1000.25"},
                  {"i:2", "i:0", "t:A", "r:1000.0"},
                  {"i:2", "i:1", "t:B", "r:1000.25"},
                  {"i:2", "i:2", "t:A", "r:1000.5"}}));
  EXPECT_EQ(db.scalar("SELECT count(*) FROM passengers WHERE run_id = 2"), "i:1");
  EXPECT_EQ(db.scalar("SELECT wait_s FROM passengers WHERE run_id = 1"), "r:0.333333333333333");
  EXPECT_EQ(db.query("SELECT wait_s = 1.0 / 3.0 FROM passengers"), (Rows{{"i:1"}, {"i:1"}}));
  // Columns are typed from the first row's values, run_id first.
  EXPECT_EQ(db.query("SELECT name, type FROM pragma_table_info('flights') ORDER BY cid"),
            (Rows{{"t:run_id", "t:INTEGER"},
                  {"t:aircraft", "t:INTEGER"},
                  {"t:origin", "t:TEXT"},
                  {"t:duration_s", "t:REAL"}}));
}

// With a staging folder (the host's output folder as a set): a database named by a plain file
// name is copied from the published folder into the staging folder and the run appended to the
// copy, the published file untouched; one in a subfolder or outside is written in place.
TEST_F(SqliteSinkTest, ARunStagedByTheHostAppendsToACopyOfTheFoldersDatabase) {
  const fs::path published = dir_ / "out";
  const fs::path staging = published / ".staging-1";
  fs::create_directories(staging);
  fs::create_directories(published / "db");
  feed(*sink(), run_info(published, 1), 2);  // the folder's earlier run
  sdk::RunInfo run = run_info(staging, 2);
  run.published_dir = published.string();
  auto staged = sink();
  feed(*staged, run, 3);
  EXPECT_EQ(staged->database(), (staging / "study.sqlite").string());
  EXPECT_EQ(Db(staging / "study.sqlite").scalar("SELECT count(*) FROM runs"), "i:2");
  EXPECT_EQ(Db(staging / "study.sqlite").scalar("SELECT count(*) FROM flights"), "i:5");
  EXPECT_EQ(Db(published / "study.sqlite").scalar("SELECT count(*) FROM runs"), "i:1");

  auto in_subfolder = sink("db/runs.sqlite");
  feed(*in_subfolder, run, 1);
  EXPECT_EQ(in_subfolder->database(), (published / "db" / "runs.sqlite").string());
  auto shared = sink("../shared.sqlite");
  feed(*shared, run, 1);
  EXPECT_EQ(shared->database(), (dir_ / "shared.sqlite").string());
  EXPECT_FALSE(fs::exists(staging / "db"));
}

TEST_F(SqliteSinkTest, NothingIsVisibleBeforeFinishAndARunHoldsNoLock) {
  feed(*sink(), run_info(dir_, 1), 2);
  auto running = sink();
  feed(*running, run_info(dir_, 2), 5, /*finish=*/false);
  {
    Db other(study());
    EXPECT_EQ(other.scalar("SELECT count(*) FROM runs"), "i:1");
    EXPECT_EQ(other.scalar("SELECT count(*) FROM flights"), "i:2");
    // Another writer (say, a parallel run of the same study) is not blocked by this run.
    EXPECT_EQ(other.exec("CREATE TABLE notes (x); INSERT INTO notes VALUES (1)"), SQLITE_OK);
  }
  running->finish({});
  Db db(study());
  EXPECT_EQ(db.scalar("SELECT count(*) FROM runs"), "i:2");
  EXPECT_EQ(db.scalar("SELECT count(*) FROM flights WHERE run_id = 2"), "i:5");
  EXPECT_EQ(db.scalar("SELECT count(*) FROM metrics WHERE run_id = 2"), "i:0");
}

TEST_F(SqliteSinkTest, AbortLeavesEarlierRunsAndAddsNothing) {
  feed(*sink(), run_info(dir_, 1), 2);
  const Rows before = Db(study()).dump();
  {
    auto s = sink();
    feed(*s, run_info(dir_, 2), 4, /*finish=*/false);
    s->abort();
    EXPECT_THROW(s->finish({}), std::logic_error);
  }
  EXPECT_EQ(Db(study()).dump(), before);
  {
    auto s = sink();
    feed(*s, run_info(dir_, 3), 4, /*finish=*/false);
  }  // destroyed without finish()
  EXPECT_EQ(Db(study()).dump(), before);
  // The next run still gets the next number.
  feed(*sink(), run_info(dir_, 4), 1);
  EXPECT_EQ(Db(study()).query("SELECT run_id, seed FROM runs ORDER BY run_id"),
            (Rows{{"i:1", "i:1"}, {"i:2", "i:4"}}));
}

TEST_F(SqliteSinkTest, AbortedFirstRunLeavesNoFile) {
  auto s = sink();
  feed(*s, run_info(dir_), 3, /*finish=*/false);
  s->abort();
  EXPECT_FALSE(fs::exists(study()));
}

TEST_F(SqliteSinkTest, SameInputsGiveIdenticalTables) {
  for (const char* name : {"one", "two"}) {
    fs::create_directories(dir_ / name);
    feed(*sink(), run_info(dir_ / name, 42), 3);
    feed(*sink(), run_info(dir_ / name, 43), 2);
  }
  const Rows one = Db(dir_ / "one" / "study.sqlite").dump();
  EXPECT_GT(one.size(), 10u);
  EXPECT_EQ(one, Db(dir_ / "two" / "study.sqlite").dump());
}

TEST_F(SqliteSinkTest, FileRelativeToTheOutputFolderOrAbsolute) {
  fs::create_directories(dir_ / "run_a");
  fs::create_directories(dir_ / "run_b");
  feed(*sink("../shared.sqlite"), run_info(dir_ / "run_a", 1), 1);
  feed(*sink("../shared.sqlite"), run_info(dir_ / "run_b", 2), 1);
  EXPECT_EQ(Db(dir_ / "shared.sqlite").scalar("SELECT count(*) FROM runs"), "i:2");
  const fs::path absolute = dir_ / "elsewhere.sqlite";
  feed(*sink(absolute.string()), run_info(dir_ / "run_a", 3), 1);
  EXPECT_EQ(Db(absolute).scalar("SELECT seed FROM runs"), "i:3");
}

TEST_F(SqliteSinkTest, SpecialValuesEmptyTablesAndNewColumns) {
  sdk::RunInfo run = run_info(dir_, std::numeric_limits<std::uint64_t>::max());
  run.tables.push_back({"events", {"kind"}});  // no rows in this run
  auto s = sink();
  s->begin(run);
  const std::vector<Value> nan_row{std::int64_t{1}, std::string("it's \"quoted\""), std::nan("")};
  s->row(0, nan_row);
  s->finish({{{"nan", std::nan(""), "1"}}});
  {
    Db db(study());
    EXPECT_EQ(db.scalar("SELECT seed FROM runs"), "i:-1");  // the same 64 bits
    EXPECT_EQ(db.query("SELECT origin, duration_s FROM flights"),
              (Rows{{"t:it's \"quoted\"", "null"}}));
    EXPECT_EQ(db.scalar("SELECT value FROM metrics"), "null");
    EXPECT_EQ(db.scalar("SELECT count(*) FROM events"), "i:0");
    EXPECT_EQ(db.scalar("SELECT count(*) FROM passengers"), "i:0");
  }
  // A later run with an extra column adds it.
  sdk::RunInfo wider = run_info(dir_, 5);
  wider.tables[1].columns.push_back("trip_s");
  s->begin(wider);
  const std::vector<Value> passenger{std::int64_t{3}, 10.0, 99.5};
  s->row(1, passenger);
  s->finish({});
  Db db(study());
  EXPECT_EQ(db.query("SELECT run_id, id, wait_s, trip_s FROM passengers"),
            (Rows{{"i:2", "i:3", "r:10.0", "r:99.5"}}));
}

TEST_F(SqliteSinkTest, UnwritablePathsAreClearErrors) {
  const std::string missing = error_of([&] { feed(*sink(), run_info(dir_ / "missing"), 1); });
  EXPECT_NE(missing.find((dir_ / "missing" / "study.sqlite").string()), std::string::npos)
      << missing;
  EXPECT_NE(missing.find("unable to open database file"), std::string::npos) << missing;

  std::ofstream(dir_ / "study.sqlite") << "this is not a database, just some text......\n";
  const std::string garbage = error_of([&] { feed(*sink(), run_info(dir_), 1); });
  EXPECT_NE(garbage.find("output.sqlite: " + study().string()), std::string::npos) << garbage;
  EXPECT_NE(garbage.find("file is not a database"), std::string::npos) << garbage;
}

TEST_F(SqliteSinkTest, LockedDatabaseFailsWithoutWritingAnything) {
  feed(*sink(), run_info(dir_, 1), 2);
  const Rows before = Db(study()).dump();
  {
    // Another writer holds the write lock while this run finishes.
    Db other(study());
    ASSERT_EQ(other.exec("BEGIN IMMEDIATE; INSERT INTO metrics VALUES (99, 'x', 1, '1')"),
              SQLITE_OK);
    auto s = sink("study.sqlite", "0.1 s");
    feed(*s, run_info(dir_, 2), 3, /*finish=*/false);
    const std::string locked = error_of([&] { s->finish({}); });
    EXPECT_NE(locked.find(study().string()), std::string::npos) << locked;
    EXPECT_NE(locked.find("database is locked"), std::string::npos) << locked;
    ASSERT_EQ(other.exec("ROLLBACK"), SQLITE_OK);
    // An exclusive lock stops the run at begin(): it cannot even read the file.
    ASSERT_EQ(other.exec("BEGIN EXCLUSIVE"), SQLITE_OK);
    const std::string exclusive = error_of([&] { feed(*s, run_info(dir_, 3), 1, false); });
    EXPECT_NE(exclusive.find("database is locked"), std::string::npos) << exclusive;
    ASSERT_EQ(other.exec("ROLLBACK"), SQLITE_OK);
  }
  EXPECT_EQ(Db(study()).dump(), before);
}

TEST_F(SqliteSinkTest, ReservedNamesAndBadRowsAreRefused) {
  auto s = sink();
  for (const char* name : {"runs", "Metrics", "sqlite_stat1"}) {
    sdk::RunInfo run = run_info(dir_);
    run.tables.push_back({name, {"x"}});
    EXPECT_NE(error_of([&] { s->begin(run); }).find("clashes"), std::string::npos) << name;
  }
  sdk::RunInfo twice = run_info(dir_);
  twice.tables.push_back({"FLIGHTS", {"x"}});
  EXPECT_NE(error_of([&] { s->begin(twice); }).find("appears twice"), std::string::npos);
  sdk::RunInfo column = run_info(dir_);
  column.tables[0].columns.push_back("RUN_ID");
  EXPECT_NE(error_of([&] { s->begin(column); }).find("reserved column name 'RUN_ID'"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(study()));

  s->begin(run_info(dir_));
  const std::vector<Value> short_row{std::int64_t{1}};
  EXPECT_THROW(s->row(1, short_row), std::invalid_argument);
  EXPECT_THROW(s->row(5, short_row), std::out_of_range);
  s->abort();
  EXPECT_THROW(s->row(0, short_row), std::logic_error);
  EXPECT_THROW(SqliteSink().finish({}), std::logic_error);
}

TEST_F(SqliteSinkTest, BadParams) {
  SqliteSink s;
  EXPECT_THROW(configure(s, params_map({{"file", ""}})), sdk::ParamError);
  EXPECT_THROW(configure(s, params_map({{"busy_timeout", "-1 s"}})), sdk::ParamError);
  EXPECT_THROW(configure(s, params_map({{"busy_timeout", "5 kg"}})), sdk::ParamError);
  EXPECT_THROW(configure(s, params_map({{"fiel", "x.sqlite"}})), sdk::ParamError);
}

}  // namespace
}  // namespace vertisim::plugins
