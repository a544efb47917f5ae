// `vertisim study` end to end on a tiny study (tests/study/tiny-study.yaml): the real binary, the
// real plugin loader, planner processes and the figures module. The database is checked for
// consistency, every plan against its own inputs, and a study interrupted by Ctrl-C and resumed
// must give the same database as one run straight through.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "fleet_milp.hpp"
#include "planning/plan_file.hpp"

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kTiny = std::string(VERTISIM_SOURCE_DIR) + "/tests/study/tiny-study.yaml";
const char* const kFigures[] = {
    "demand",        "energy_clusters", "duration_clusters", "energy_by_cluster", "charging_time",
    "fleet_heatmap", "elbow",           "spill_matrix"};
const char* const kTables[] = {"study",      "distances",       "flights", "days",
                               "clusters",   "centroids",       "elbow",   "demand",
                               "plans",      "validations",     "cross",   "sample_runs",
                               "resilience", "resilient_fleet", "replays"};

using Result = cli_support::CliResult;

Result vertisim(const std::string& arguments) {
  return cli_support::run_cli(VERTISIM_CLI, arguments);
}

Result run_study(const fs::path& dir, const std::string& extra = "") {
  return vertisim("study " + kTiny + " --set outputs.dir=" + dir.string() + " " + extra);
}

// A query's rows as text, one string per row ("|" between columns).
class Db {
 public:
  explicit Db(const fs::path& file) {
    if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK)
      ADD_FAILURE() << "cannot open " << file;
  }
  ~Db() { sqlite3_close(db_); }
  std::vector<std::vector<std::string>> rows(const std::string& sql) const {
    std::vector<std::vector<std::string>> out;
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db_);
      return out;
    }
    while (sqlite3_step(s) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int c = 0; c < sqlite3_column_count(s); ++c) {
        const auto* text = sqlite3_column_text(s, c);
        row.push_back(text ? reinterpret_cast<const char*>(text) : "NULL");
      }
      out.push_back(std::move(row));
    }
    sqlite3_finalize(s);
    return out;
  }
  std::string one(const std::string& sql) const {
    const auto r = rows(sql);
    return r.empty() || r[0].empty() ? "" : r[0][0];
  }

 private:
  sqlite3* db_ = nullptr;
};

// Every table: what a rerun must reproduce exactly (the wall times are in study-info.json).
std::map<std::string, std::vector<std::vector<std::string>>> results_of(const fs::path& file) {
  const Db db(file);
  std::map<std::string, std::vector<std::vector<std::string>>> out;
  for (const char* t : kTables) out[t] = db.rows(std::string("SELECT * FROM \"") + t + "\"");
  return out;
}

class StudyRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("vertisim-study-test-" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    first_ = run_study(root_ / "a");
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static fs::path root_;
  static Result first_;
};
fs::path StudyRun::root_;
Result StudyRun::first_;

TEST_F(StudyRun, ProducesTheDatabaseFiguresReportAndCsv) {
  ASSERT_EQ(first_.exit_code, 0) << first_.output;
  const fs::path dir = root_ / "a";
  EXPECT_TRUE(fs::exists(dir / "study.sqlite"));
  for (const char* t : kTables)
    EXPECT_TRUE(fs::exists(dir / "csv" / (std::string(t) + ".csv"))) << t;
  for (const char* f : kFigures)
    for (const char* ext : {".png", ".svg"}) {
      const fs::path p = dir / "figures" / (std::string(f) + ext);
      ASSERT_TRUE(fs::exists(p)) << p;
      EXPECT_GT(fs::file_size(p), 2000u) << p;
    }
  // Not blank: the pixels of every PNG vary (read with Debian's matplotlib).
  std::string pngs;
  for (const char* f : kFigures)
    pngs += " " + (dir / "figures" / (std::string(f) + ".png")).string();
  const auto check = cli_support::run_cli(
      "/usr/bin/python3",
      "-c 'import sys, matplotlib.image as m; bad = [f for f in sys.argv[1:] if "
      "m.imread(f)[..., :3].std() < 0.01]; print(bad); sys.exit(1 if bad else 0)'" +
          pngs);
  EXPECT_EQ(check.exit_code, 0) << check.output;
  std::ifstream in(dir / "report.md");
  std::stringstream report;
  report << in.rdbuf();
  EXPECT_NE(report.str().find("| energy in headwinds | up to +43 % |"), std::string::npos)
      << report.str();
  EXPECT_NE(report.str().find("resilient fleet"), std::string::npos);
}

TEST_F(StudyRun, DatabaseIsConsistent) {
  ASSERT_EQ(first_.exit_code, 0) << first_.output;
  const Db db(root_ / "a" / "study.sqlite");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM distances"), "2");
  // The flight table: 2 distances x 2 directions x 30 days x 24 hours.
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM flights"), "2880");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM flights WHERE duration_s <= 0 OR energy_kwh <= 0"), "0");
  // Every day in exactly one cluster, per distance; shares sum to 1; sizes add up.
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM days"), "60");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM (SELECT distance_mi, day FROM days GROUP BY 1, 2 "
                   "HAVING COUNT(*) != 1)"),
            "0");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM days WHERE cluster < 0 OR cluster >= 2"), "0");
  for (const auto& r : db.rows("SELECT SUM(share), SUM(days) FROM clusters GROUP BY distance_mi")) {
    EXPECT_NEAR(std::stod(r[0]), 1.0, 1e-12);
    EXPECT_EQ(r[1], "30");
  }
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM clusters c JOIN (SELECT distance_mi, cluster, COUNT(*) n "
                   "FROM days GROUP BY 1, 2) d USING (distance_mi, cluster) WHERE c.days != d.n"),
            "0");
  // The medoid day belongs to its cluster.
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM clusters c JOIN days d ON d.distance_mi = c.distance_mi "
                   "AND d.day = c.medoid_day WHERE d.cluster != c.cluster"),
            "0");
  // Infeasible hours are counted from the flights, not dropped.
  EXPECT_EQ(db.one("SELECT SUM(infeasible_hours) FROM days"),
            db.one("SELECT COUNT(*) FROM flights WHERE below_reserve = 1"));
  // Elbow: k = 1 explains nothing; explained variation grows with k (restarts keep the best).
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM elbow WHERE clusters = 1 AND ABS(explained) > 1e-9"), "0");
  // Centroids: 2 distances x 2 clusters x 2 directions x 24 hours.
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM centroids"), "192");
  // One plan per (distance, cluster), each with a status, and every plan validated on its
  // medoid day with the audit passed (no error) and no spill on that day.
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM plans"), "4");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM plans WHERE status = 'optimal' AND fleet > 0"), "4");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM validations"), "4");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM validations WHERE error IS NOT NULL OR spill IS NULL"),
            "0");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM validations v JOIN clusters c ON c.distance_mi = "
                   "v.distance_mi AND c.cluster = v.cluster WHERE v.day != c.medoid_day"),
            "0");
  // The cross-evaluation: each plan on each cluster's medoid day (2 x 2 per distance), and the
  // resilience runs on the sample days.
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM cross"), "8");
  // Every plan replayed in its own world is flown exactly as planned (docs/study.md, "Replay").
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM replays"), "4");
  EXPECT_EQ(
      db.one("SELECT COUNT(*) FROM replays WHERE exact = 1 AND flights_flown = "
             "flights_planned AND off_step = 0 AND spill = 0 AND swaps = 0 AND error IS NULL"),
      "4");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM resilience WHERE days != 6"), "0");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM resilient_fleet"), "2");
  // What the evaluation counts: spill, safety events and failed runs apart. No run of the tiny
  // study fails or has a safety event; every sample day is recorded (4 plans x 6 days).
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM sample_runs"), "24");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM resilience WHERE failed_days != 0 OR safety_days != 0"),
            "0");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM sample_runs WHERE error IS NOT NULL OR spill IS NULL OR "
                   "energy_exhausted != 0 OR reserve_intrusions != 0"),
            "0");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM validations WHERE energy_exhausted != 0 OR "
                   "reserve_intrusions != 0 OR energy_exhausted IS NULL"),
            "0");
  EXPECT_EQ(
      db.one("SELECT COUNT(*) FROM cross WHERE error IS NOT NULL OR energy_exhausted IS NULL"),
      "0");
  // The counts are those of the sample days, and add up.
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM resilience r JOIN (SELECT distance_mi, plan_cluster, "
                   "COUNT(*) n, SUM(spill > 0) s, SUM(spill = 0 AND energy_exhausted = 0 AND "
                   "reserve_intrusions = 0) c FROM sample_runs GROUP BY 1, 2) x USING "
                   "(distance_mi, plan_cluster) WHERE r.days != x.n OR r.spill_days != x.s OR "
                   "r.clean_days != x.c OR r.zero_spill_days + r.spill_days + r.failed_days != "
                   "r.days OR ABS(r.share - 1.0 * r.clean_days / r.days) > 1e-12"),
            "0");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM resilience"), "4");
  // A resilient fleet, or the cause of there being none.
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM resilient_fleet WHERE (fleet IS NULL) = (cause IS NULL)"),
            "0");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM demand WHERE flights < 0"), "0");
  EXPECT_GT(std::stoi(db.one("SELECT SUM(flights) FROM demand")), 300);
}

TEST_F(StudyRun, EveryPlanIsVerifiedAgainstItsOwnInputs) {
  ASSERT_EQ(first_.exit_code, 0) << first_.output;
  int plans = 0;
  for (const auto& e : fs::directory_iterator(root_ / "a" / "plans")) {
    const fs::path plan_file = e.path() / "plan.json";
    ASSERT_TRUE(fs::exists(plan_file)) << plan_file;
    const vertisim::sdk::RunPlan run = vertisim::planning::read_plan_json(plan_file, {"A", "B"});
    const vertisim::sdk::PlanningInputs own =
        vertisim::planning::read_planning_inputs_json(e.path() / "inputs.json");
    EXPECT_EQ(run.inputs.flight_steps, own.flight_steps) << e.path();
    EXPECT_EQ(run.inputs.flight_levels, own.flight_levels) << e.path();
    EXPECT_EQ(run.inputs.flight_demand, own.flight_demand) << e.path();
    const auto problems = vertisim::plugins::planner::verify_plan(own, run.plan);
    EXPECT_TRUE(problems.empty()) << e.path() << ": " << (problems.empty() ? "" : problems[0]);
    ++plans;
  }
  EXPECT_EQ(plans, 4);
}

// Each cell's scenario describes its own distance and cluster, not the base scenario's 80 miles.
TEST_F(StudyRun, CellScenariosDescribeTheirOwnDistance) {
  ASSERT_EQ(first_.exit_code, 0) << first_.output;
  for (const auto& [cell, distance] : {std::pair{"d005-c0", "5"}, std::pair{"d005-c1", "5"},
                                       std::pair{"d080-c0", "80"}, std::pair{"d080-c1", "80"}}) {
    std::ifstream in(root_ / "a" / "plans" / cell / "scenario.yaml");
    std::stringstream text;
    text << in.rdbuf();
    const std::string want = std::string("description: \"tiny-study: A and B ") + distance +
                             " miles apart on the 13 deg course, the plan of wind cluster " +
                             cell[6] + " ";
    EXPECT_NE(text.str().find(want), std::string::npos) << cell << ":\n" << text.str();
    EXPECT_EQ(text.str().find("80 miles apart, 500 passengers"), std::string::npos) << cell;
  }
}

TEST_F(StudyRun, ARerunFliesAndSolvesNothingAgainAndGivesTheSameResults) {
  ASSERT_EQ(first_.exit_code, 0) << first_.output;
  const auto before = results_of(root_ / "a" / "study.sqlite");
  const auto bytes = [](const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string database = bytes(root_ / "a" / "study.sqlite");
  const Result again = run_study(root_ / "a", "--no-figures --log-level info");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("2 of 2 distances cached, 0 to fly"), std::string::npos)
      << again.output;
  EXPECT_NE(again.output.find("0 to solve"), std::string::npos) << again.output;
  EXPECT_EQ(results_of(root_ / "a" / "study.sqlite"), before);
  // Byte for byte: the wall times and absolute paths are in the record, not in the database.
  EXPECT_EQ(bytes(root_ / "a" / "study.sqlite"), database);
  const std::string info = bytes(root_ / "a" / "study-info.json");
  EXPECT_NE(info.find("\"stage\": \"plans\""), std::string::npos) << info;
  EXPECT_NE(info.find("\"solve_s\": "), std::string::npos) << info;
  // --no-figures: this set has no figures, so the earlier ones went with the earlier set.
  EXPECT_FALSE(fs::exists(root_ / "a" / "figures"));
}

TEST_F(StudyRun, AStudyInterruptedAndResumedGivesTheSameDatabase) {
  ASSERT_EQ(first_.exit_code, 0) << first_.output;
  const fs::path dir = root_ / "b";
  // Interrupt once the flight stage is done (its cache written), i.e. during planning or later.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // A test runner started in the background inherits SIGINT ignored, which the study keeps.
    signal(SIGINT, SIG_DFL);
    const std::string out = "outputs.dir=" + dir.string();
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(VERTISIM_CLI, VERTISIM_CLI, "study", kTiny.c_str(), "--set", out.c_str(), "--no-figures",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  bool interrupted = false;
  for (int i = 0; i < 6000 && !interrupted; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (fs::exists(dir / "plans")) {
      kill(pid, SIGINT);
      interrupted = true;
    }
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  // 130 when the interrupt landed during the study, 0 if the study was already finishing.
  EXPECT_TRUE(WEXITSTATUS(status) == 130 || WEXITSTATUS(status) == 0) << WEXITSTATUS(status);
  if (WEXITSTATUS(status) == 130) EXPECT_FALSE(fs::exists(dir / "study.sqlite"));
  const Result resumed = run_study(dir, "--no-figures");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(results_of(dir / "study.sqlite"), results_of(root_ / "a" / "study.sqlite"));
  // No temporary file is left behind.
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

// A study on gridded wind data (wind.gridded, unchanged): two windy days then two calm ones. The
// data's first record is the period's first hour, the clusters separate the windy days from the
// calm ones exactly, and the headwind costs energy.
TEST(StudyCli, GriddedWindDataIsStudiedDayByDay) {
  const fs::path dir = fs::temp_directory_path() / ("vertisim-gridded-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream csv(dir / "wind.csv");
    csv << "# units: altitude=ft speed=mph\ntime,lat,lon,altitude,speed,direction\n";
    for (int h = 0; h < 4 * 24; ++h) {
      char time[32];
      std::snprintf(time, sizeof time, "2015-01-%02dT%02d:00:00Z", 1 + h / 24, h % 24);
      const int speed = h < 48 ? 40 : 0;  // from 13 deg: a headwind A -> B
      for (const char* lat : {"36.0", "38.0"})
        for (const char* lon : {"-122.5", "-121.0"})
          csv << time << ',' << lat << ',' << lon << ",1500," << speed << ",13\n";
    }
  }
  std::ofstream(dir / "study.yaml")
      << "name: gridded\nscenario: " << VERTISIM_SOURCE_DIR
      << "/scenarios/monterey.yaml\nroutes: {distances: [40 mi]}\n"
         "wind: {plugin: wind.gridded, params: {file: "
      << (dir / "wind.csv").string()
      << "}}\nperiod: {start: 2015-01-01, end: 2015-01-05}\n"
         "clustering: {clusters: 2, max_clusters: 3}\n"
         "planning: {step: 15 min, soc_levels: 8, time_limit: 1e6 s}\n"
         "validation: {sample_days: 0}\nfigures: {draw: false}\noutputs: {dir: "
      << (dir / "out").string() << "}\n";
  const Result r = vertisim("study " + (dir / "study.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Db db(dir / "out" / "study.sqlite");
  EXPECT_EQ(
      db.rows("SELECT day, cluster FROM days ORDER BY day"),
      (std::vector<std::vector<std::string>>{
          {"2015-01-01", "0"}, {"2015-01-02", "0"}, {"2015-01-03", "1"}, {"2015-01-04", "1"}}));
  // Calm days fly at the still-air energy; the headwind days need more A -> B.
  const double calm = std::stod(db.one("SELECT still_air_energy_ab_kwh FROM distances"));
  EXPECT_NEAR(std::stod(db.one("SELECT MAX(energy_kwh) FROM flights WHERE direction = 'AB' AND "
                               "day >= '2015-01-03'")),
              calm, 1e-9 * calm);
  EXPECT_GT(std::stod(db.one("SELECT MIN(energy_kwh) FROM flights WHERE direction = 'AB' AND "
                             "day < '2015-01-03'")),
            calm * 1.05);
  // Every day of the period flown by both plans (sample_days: 0).
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM resilience WHERE days = 4"), "2");
  fs::remove_all(dir);
}

TEST(StudyCli, BadStudyFileIsOneLocatedError) {
  const Result set = vertisim("study " + kTiny + " --set clustering.restarts=0");
  EXPECT_EQ(set.exit_code, 2) << set.output;
  EXPECT_NE(set.output.find("clustering.restarts: value 0 is out of range"), std::string::npos)
      << set.output;
  // A typo in the file: file, line and column, the key path and the closest key.
  const fs::path file =
      fs::temp_directory_path() / ("vertisim-bad-study-" + std::to_string(getpid()) + ".yaml");
  std::ofstream(file) << "name: bad\nscenario: " << VERTISIM_SOURCE_DIR
                      << "/scenarios/monterey.yaml\nwind: {plugin: wind.calm}\n"
                         "clustering:\n  clusters: 2\n  restartz: 3\n";
  const Result typo = vertisim("study " + file.string());
  fs::remove(file);
  EXPECT_EQ(typo.exit_code, 2) << typo.output;
  EXPECT_NE(typo.output.find(file.string() + ":6:3: clustering.restartz"), std::string::npos)
      << typo.output;
  EXPECT_NE(typo.output.find("restarts"), std::string::npos) << typo.output;
  EXPECT_EQ(std::count(typo.output.begin(), typo.output.end(), '\n'), 1) << typo.output;
}

TEST(StudyCli, FiguresOnlyNeedsAStudy) {
  const fs::path empty =
      fs::temp_directory_path() / ("vertisim-no-study-" + std::to_string(getpid()));
  const Result r =
      vertisim("study " + kTiny + " --figures-only --set outputs.dir=" + empty.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("run the study first"), std::string::npos) << r.output;
}

}  // namespace
