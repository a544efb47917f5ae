// `vertisim sweep` end to end, through the real binary and real plugin libraries: expansion and
// run ids, isolation of crashing plugins, resume after kill -9, shard merging and the report.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.hpp"
#include "temp_folder.hpp"

namespace {

namespace fs = std::filesystem;
using cli_support::CliResult;
using test_support::read_file;
using test_support::TempFolder;

const std::string kMonterey = std::string(VERTISIM_SOURCE_DIR) + "/scenarios/monterey.yaml";

CliResult vertisim(const std::string& arguments) {
  return cli_support::run_cli(VERTISIM_CLI, arguments);
}

// Rows of a query, each row its columns joined by '|'.
std::vector<std::string> query(const fs::path& db_file, const std::string& sql,
                               bool quiet = false) {
  sqlite3* db = nullptr;
  std::vector<std::string> rows;
  if (sqlite3_open_v2(db_file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    ADD_FAILURE() << "cannot open " << db_file;
    return rows;
  }
  sqlite3_busy_timeout(db, 10000);  // the sweep may be writing
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
    if (!quiet) ADD_FAILURE() << sqlite3_errmsg(db) << " in " << sql;
  } else {
    while (sqlite3_step(s) == SQLITE_ROW) {
      std::string row;
      for (int c = 0; c < sqlite3_column_count(s); ++c) {
        const auto* t = sqlite3_column_text(s, c);
        row += (c ? "|" : "") + std::string(t ? reinterpret_cast<const char*>(t) : "NULL");
      }
      rows.push_back(row);
    }
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
  return rows;
}

// What must agree between two executions of one sweep: every run's status and error, and every
// metric but the wall times.
std::vector<std::string> results_of(const fs::path& db) {
  auto rows = query(db,
                    "SELECT run_id, position, variant, cell, seed, status, error FROM runs "
                    "ORDER BY position");
  for (const auto& r : query(db,
                             "SELECT run_id, metric, quote(value), unit FROM metrics WHERE "
                             "metric NOT LIKE '%wall_s%' ORDER BY run_id, metric"))
    rows.push_back(r);
  return rows;
}

// Two on_demand variants (5 and 10 min of waiting) x two demand levels x three seeds.
std::string small_sweep(const fs::path& output, int replications = 3) {
  return "name: small\n"
         "scenario: " +
         kMonterey +
         "\n"
         "variants:\n"
         "  wait5: {}\n"
         "  wait10: {plugins.dispatch.params.max_wait: 10 min}\n"
         "grid:\n"
         "  plugins.demand.params.passengers_per_direction_per_day: [200, 400]\n"
         "replications: " +
         std::to_string(replications) +
         "\n"
         "first_seed: 11\n"
         "metrics: [passengers.wait_s.mean, passengers.unserved]\n"
         "output: " +
         output.string() + "\n";
}

// The run ids of a dry run, in order.
std::vector<std::string> dry_run_ids(const std::string& output) {
  std::vector<std::string> ids;
  std::istringstream in(output);
  std::string line;
  const std::regex row(R"(^(\d+)\s+([0-9a-f]{16})\s)");
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, row)) ids.push_back(m[2]);
  return ids;
}

TEST(SweepCli, DryRunListsEveryRunWithIdsThatDependOnTheScenarioAlone) {
  TempFolder folder("dry-run");
  const fs::path file = folder.write("small.yaml", small_sweep(folder.path() / "out"));
  const CliResult r = vertisim("sweep " + file.string() + " --dry-run");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 variants x 2 cells x 3 replications = 12 runs"), std::string::npos)
      << r.output;
  const auto ids = dry_run_ids(r.output);
  ASSERT_EQ(ids.size(), 12u) << r.output;
  EXPECT_EQ(std::set<std::string>(ids.begin(), ids.end()).size(), 12u);
  EXPECT_FALSE(fs::exists(folder.path() / "out")) << "a dry run writes nothing";

  // The same sweep from another working directory, with another output folder: the same ids.
  const CliResult elsewhere = vertisim(
      "sweep " + file.string() + " --dry-run --set output=" + (folder.path() / "other").string());
  EXPECT_EQ(dry_run_ids(elsewhere.output), ids);

  // Changing one variant changes its runs' ids and no others (wait10 is positions 6..11).
  const CliResult changed =
      vertisim("sweep " + file.string() +
               " --dry-run --set 'variants.wait10={plugins.dispatch.params.max_wait: 15 min}'");
  const auto changed_ids = dry_run_ids(changed.output);
  ASSERT_EQ(changed_ids.size(), 12u) << changed.output;
  for (std::size_t i = 0; i < 12; ++i) {
    if (i < 6)
      EXPECT_EQ(changed_ids[i], ids[i]) << i;
    else
      EXPECT_NE(changed_ids[i], ids[i]) << i;
  }
  // Seeds are shared by the variants: seed 11..13 in each cell (common random numbers).
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(wait10\s+13\s)"))) << r.output;
}

TEST(SweepCli, BadInputInTheSweepOrAnyRunStopsBeforeTheFirstRun) {
  TempFolder folder("bad-input");
  const fs::path out = folder.path() / "out";
  const fs::path file = folder.write("small.yaml", small_sweep(out));
  const CliResult baseline = vertisim("sweep " + file.string() + " --set baseline=wait50");
  EXPECT_EQ(baseline.exit_code, 2) << baseline.output;
  EXPECT_NE(baseline.output.find("baseline: no variant named 'wait50'"), std::string::npos)
      << baseline.output;
  EXPECT_NE(baseline.output.find("did you mean 'wait5'?"), std::string::npos) << baseline.output;

  // A typo in one variant's key is located at the value in the sweep file, and costs no runs.
  std::string text = small_sweep(out);
  text.replace(text.find("  wait10: {plugins.dispatch.params.max_wait: 10 min}"),
               std::string("  wait10: {plugins.dispatch.params.max_wait: 10 min}").size(),
               "  wait10: {plugins.dispatch.params.max_wiat: 10 min}");
  const fs::path typo_file = folder.write("typo.yaml", text);
  const CliResult typo = vertisim("sweep " + typo_file.string());
  EXPECT_EQ(typo.exit_code, 2) << typo.output;
  EXPECT_NE(typo.output.find("typo.yaml:5:46: plugins.dispatch.params.max_wiat: unknown key"),
            std::string::npos)
      << typo.output;
  EXPECT_NE(typo.output.find("did you mean 'max_wait'?"), std::string::npos) << typo.output;
  EXPECT_FALSE(fs::exists(out / "sweep.sqlite"));
  // The same typo given with --set on the sweep file is located in the --set.
  const CliResult set = vertisim("sweep " + file.string() +
                                 " --set 'variants.wait10={plugins.dispatch.params.max_wiat: 1}'");
  EXPECT_EQ(set.exit_code, 2) << set.output;
  EXPECT_NE(set.output.find("--set:1:"), std::string::npos) << set.output;

  // Two variants that run the same scenario would share their runs.
  const CliResult same =
      vertisim("sweep " + file.string() +
               " --set 'variants.wait10={plugins.dispatch.params.charge_to: 90 %}'");
  EXPECT_EQ(same.exit_code, 2) << same.output;
  EXPECT_NE(same.output.find("run the same scenario"), std::string::npos) << same.output;
}

TEST(SweepCli, ACrashingPluginFailsOnlyItsOwnRuns) {
  TempFolder folder("crash");
  const fs::path out = folder.path() / "out";
  const fs::path file = folder.write(
      "crash.yaml",
      "name: crash\n"
      "scenario: " +
          kMonterey +
          "\n"
          "set: {plugins.demand.params.passengers_per_direction_per_day: 100}\n"
          "variants:\n"
          "  calm: {plugins.wind.plugin: wind.constant, plugins.wind.params: {speed: 0 mph, from: "
          "0 deg}}\n"
          "  segfault: {plugins.wind.plugin: wind.crashing, plugins.wind.params: {crash: segfault, "
          "on_seeds: [2]}}\n"
          "  abort: {plugins.wind.plugin: wind.crashing, plugins.wind.params: {crash: abort, "
          "on_seeds: [1, 3]}}\n"
          "  exit: {plugins.wind.plugin: wind.crashing, plugins.wind.params: {crash: exit, "
          "on_seeds: [1]}}\n"
          "replications: 3\n"
          "output: " +
          out.string() + "\n");
  const CliResult r = vertisim("--plugin-path " + std::string(VERTISIM_TEST_PLUGIN_DIR) +
                               " sweep " + file.string() + " --jobs 2");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("12 runs: 8 ok (0 already done), 4 failed, 0 pending"), std::string::npos)
      << r.output;
  const auto runs = query(out / "sweep.sqlite",
                          "SELECT variant, seed, status, coalesce(error, '') FROM runs ORDER BY "
                          "position");
  ASSERT_EQ(runs.size(), 12u);
  std::map<std::string, std::string> by;  // "variant seed" -> "status|error"
  for (const auto& row : runs) {
    const auto a = row.find('|'), b = row.find('|', a + 1);
    by[row.substr(0, a) + " " + row.substr(a + 1, b - a - 1)] = row.substr(b + 1);
  }
  for (const char* ok :
       {"calm 1", "calm 2", "calm 3", "segfault 1", "segfault 3", "abort 2", "exit 2", "exit 3"})
    EXPECT_EQ(by[ok], "ok|") << ok;
  // The run's error names the signal and the plugin call that raised it.
  EXPECT_NE(by["segfault 2"].find("failed|killed by signal 11"), std::string::npos)
      << by["segfault 2"];
  EXPECT_NE(by["segfault 2"].find("in plugin wind.crashing (plugins.wind) during wind"),
            std::string::npos)
      << by["segfault 2"];
  EXPECT_NE(by["abort 1"].find("failed|killed by signal 6"), std::string::npos) << by["abort 1"];
  EXPECT_NE(by["abort 3"].find("failed|killed by signal 6"), std::string::npos) << by["abort 3"];
  // exit(0) from inside a plugin is an error of its own (exit status 70), never a success.
  EXPECT_NE(by["exit 1"].find("failed|exited with 70: vertisim: fatal: plugin wind.crashing "
                              "(plugins.wind) during wind called exit()"),
            std::string::npos)
      << by["exit 1"];
  // The ok runs have their metrics; the failed ones none, and their logs are kept.
  EXPECT_EQ(query(out / "sweep.sqlite", "SELECT count(DISTINCT run_id) FROM metrics").front(), "8");
  for (const auto& id :
       query(out / "sweep.sqlite", "SELECT run_id FROM runs WHERE status='failed'"))
    EXPECT_TRUE(fs::exists(out / "logs" / (id + ".log"))) << id;
}

// Starts `vertisim args...` as a child process (not through a shell), so the test can kill it.
pid_t start(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    static std::string cli = VERTISIM_CLI;
    argv.push_back(cli.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    // A runner started in the background inherits SIGINT ignored, and the sweep keeps an ignored
    // SIGINT ignored: the test's SIGINT must reach it whatever started the test.
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigaction(SIGINT, &dfl, nullptr);
    sigaction(SIGTERM, &dfl, nullptr);
    execv(cli.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// small_sweep(output, 5) with the calm wind of wind.crashing, whose runs of seed 15 (the last
// replication: positions 4, 9, 14 and 19) wait at their first wind query until `release` exists.
// The sweep therefore stops at a known point whatever the machine's load, so a test interrupts
// it there; with `release` present the sweep runs straight through, with the same run ids.
std::string held_sweep(const fs::path& output, const fs::path& release) {
  return small_sweep(output, 5) +
         "set: {plugins.wind.plugin: wind.crashing, plugins.wind.params: {hold_on_seeds: [15], "
         "hold_until: " +
         release.string() + "}}\n";
}

const std::string kTestPlugins = "--plugin-path " + std::string(VERTISIM_TEST_PLUGIN_DIR) + " ";

int ok_runs(const fs::path& db) {
  if (!fs::exists(db)) return 0;
  // (The database may not have its tables yet: a failing query counts as none done.)
  const auto done = query(db, "SELECT count(*) FROM runs WHERE status='ok'", true);
  return done.empty() ? 0 : std::stoi(done.front());
}

// Polls until `ready()`; false, with the child `pid` reaped (its status in `status`), if it
// ended first. The deadline only turns a hang into a failure: what `ready` waits for is a state
// the sweep cannot leave on its own, so a slow machine cannot make the test pass or fail by timing.
template <typename Ready>
bool wait_for(pid_t pid, int& status, Ready ready) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(10);
  while (!ready()) {
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    if (std::chrono::steady_clock::now() > deadline) {
      ADD_FAILURE() << "the sweep did not reach the held run within 10 minutes";
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

TEST(SweepCli, ResumingAfterKill9GivesTheDatabaseOfAnUninterruptedSweep) {
  TempFolder folder("resume");
  const fs::path whole = folder.path() / "whole", killed = folder.path() / "killed";
  const fs::path release = folder.path() / "release";
  const fs::path file = folder.write("small.yaml", held_sweep(whole, release));
  std::ofstream(release) << "go\n";
  const CliResult uninterrupted = vertisim(kTestPlugins + "sweep " + file.string() + " --jobs 1");
  ASSERT_EQ(uninterrupted.exit_code, 0) << uninterrupted.output;
  ASSERT_FALSE(fs::exists(release.string() + ".held")) << "a released run does not wait";

  // The same sweep into another folder, killed with SIGKILL while position 4 waits: the first
  // four runs are in, the fifth in flight.
  fs::remove(release);
  const pid_t pid = start({"--plugin-path", VERTISIM_TEST_PLUGIN_DIR, "sweep", file.string(),
                           "--jobs", "1", "--set", "output=" + killed.string()});
  ASSERT_GT(pid, 0);
  int status = 0;
  const bool held = wait_for(pid, status, [&] { return fs::exists(release.string() + ".held"); });
  ASSERT_TRUE(held) << "the sweep ended before it could be killed, status " << status;
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
  const int done_before = ok_runs(killed / "sweep.sqlite");
  EXPECT_EQ(done_before, 4);

  std::ofstream(release) << "go\n";
  const CliResult resumed = vertisim(kTestPlugins + "sweep " + file.string() +
                                     " --jobs 1 --set output=" + killed.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  // The resumed sweep ran only what was missing (the killed run's process died with the sweep).
  EXPECT_NE(resumed.output.find("20 runs: 20 ok"), std::string::npos) << resumed.output;
  const std::regex skipped(R"(\((\d+) already done\))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(resumed.output, m, skipped)) << resumed.output;
  EXPECT_EQ(std::stoi(m[1]), done_before);
  EXPECT_EQ(results_of(killed / "sweep.sqlite"), results_of(whole / "sweep.sqlite"));
  EXPECT_FALSE(fs::exists(killed / "work") && !fs::is_empty(killed / "work") &&
               std::distance(fs::directory_iterator(killed / "work"), {}) > 1)
      << "result files of finished runs are removed";
}

TEST(SweepCli, CtrlCStopsTheRunsLeavesTheDatabaseConsistentAndTheNextInvocationResumes) {
  TempFolder folder("interrupt");
  const fs::path whole = folder.path() / "whole", stopped = folder.path() / "stopped";
  const fs::path release = folder.path() / "release";
  const fs::path file = folder.write("small.yaml", held_sweep(whole, release));
  std::ofstream(release) << "go\n";
  ASSERT_EQ(vertisim(kTestPlugins + "sweep " + file.string() + " --jobs 2").exit_code, 0);

  // Two workers: positions 4 and 9 wait, so the sweep comes to rest with runs 0-3 and 5-8 in
  // and no worker free; SIGINT then finds it in the middle.
  fs::remove(release);
  const pid_t pid = start({"--plugin-path", VERTISIM_TEST_PLUGIN_DIR, "sweep", file.string(),
                           "--jobs", "2", "--set", "output=" + stopped.string()});
  ASSERT_GT(pid, 0);
  int status = 0;
  const bool held = wait_for(pid, status, [&] { return ok_runs(stopped / "sweep.sqlite") >= 8; });
  ASSERT_TRUE(held) << "the sweep ended before it could be interrupted, status " << status;
  kill(pid, SIGINT);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 130);
  // The held runs the interruption cancelled are pending, not failed: nothing half-recorded.
  EXPECT_EQ(ok_runs(stopped / "sweep.sqlite"), 8);
  EXPECT_EQ(
      query(stopped / "sweep.sqlite", "SELECT count(*) FROM runs WHERE status='failed'").front(),
      "0");
  EXPECT_EQ(query(stopped / "sweep.sqlite",
                  "SELECT count(*) FROM runs r WHERE status='ok' AND NOT EXISTS (SELECT 1 FROM "
                  "metrics m WHERE m.run_id = r.run_id)")
                .front(),
            "0");
  std::ofstream(release) << "go\n";
  const CliResult resumed = vertisim(kTestPlugins + "sweep " + file.string() +
                                     " --jobs 2 --set output=" + stopped.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("20 runs: 20 ok (8 already done)"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(results_of(stopped / "sweep.sqlite"), results_of(whole / "sweep.sqlite"));
}

TEST(SweepCli, ShardsCollectedEqualOneProcessAndOtherSweepsAreRefused) {
  TempFolder folder("shards");
  const fs::path one = folder.path() / "one", sharded = folder.path() / "sharded";
  const fs::path file = folder.write("small.yaml", small_sweep(one));
  ASSERT_EQ(vertisim("sweep " + file.string()).exit_code, 0);
  for (int k = 1; k <= 3; ++k) {
    const CliResult r = vertisim("sweep " + file.string() + " --shard " + std::to_string(k) +
                                 "/3 --set output=" + sharded.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("4 runs: 4 ok"), std::string::npos) << r.output;
  }
  const CliResult collect =
      vertisim("sweep " + file.string() + " --collect --set output=" + sharded.string());
  ASSERT_EQ(collect.exit_code, 0) << collect.output;
  EXPECT_EQ(results_of(sharded / "sweep.sqlite"), results_of(one / "sweep.sqlite"));
  // Collecting again changes nothing.
  ASSERT_EQ(
      vertisim("sweep " + file.string() + " --collect --set output=" + sharded.string()).exit_code,
      0);
  EXPECT_EQ(results_of(sharded / "sweep.sqlite"), results_of(one / "sweep.sqlite"));
  EXPECT_EQ(query(sharded / "sweep.sqlite", "SELECT count(DISTINCT shard) FROM runs").front(), "3");

  // A shard of a sweep whose main database has its runs already runs nothing again.
  const CliResult again =
      vertisim("sweep " + file.string() + " --shard 2/3 --set output=" + one.string());
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("small: 0 runs"), std::string::npos) << again.output;

  // A shard of another sweep (one more replication: another expansion) is refused, and the
  // database is left as it was.
  const fs::path other = folder.path() / "other";
  ASSERT_EQ(vertisim("sweep " + file.string() +
                     " --shard 1/3 --set replications=4 --set output=" + other.string())
                .exit_code,
            0);
  fs::copy_file(other / "shards" / "shard-1.sqlite", sharded / "shards" / "shard-9.sqlite");
  const CliResult mixed =
      vertisim("sweep " + file.string() + " --collect --set output=" + sharded.string());
  EXPECT_EQ(mixed.exit_code, 1) << mixed.output;
  EXPECT_NE(mixed.output.find("a shard of another expansion"), std::string::npos) << mixed.output;
  EXPECT_EQ(results_of(sharded / "sweep.sqlite"), results_of(one / "sweep.sqlite"));
  // And so is resuming into a database of another expansion.
  const CliResult into = vertisim("sweep " + file.string() + " --set replications=4");
  EXPECT_EQ(into.exit_code, 1) << into.output;
  EXPECT_NE(into.output.find("holds the runs of another expansion"), std::string::npos)
      << into.output;
}

TEST(SweepCli, WithTablesEachRunsFlightsAndPassengersAreStoredAndMergedFromShards) {
  TempFolder folder("tables");
  const fs::path one = folder.path() / "one", sharded = folder.path() / "sharded";
  const fs::path file = folder.write("small.yaml", small_sweep(one, 2) + "tables: true\n");
  ASSERT_EQ(vertisim("sweep " + file.string()).exit_code, 0);
  // Every run's rows, keyed by its id: as many flights as the run's flights.flown metric.
  const auto counts = query(one / "sweep.sqlite",
                            "SELECT r.run_id, (SELECT count(*) FROM flights f WHERE f.run_id = "
                            "r.run_id), CAST(m.value AS INTEGER), (SELECT count(*) FROM passengers "
                            "p WHERE p.run_id = r.run_id) FROM runs r JOIN metrics m ON m.run_id "
                            "= r.run_id AND m.metric = 'flights.flown' ORDER BY r.position");
  ASSERT_EQ(counts.size(), 8u);
  for (const auto& row : counts) {
    std::vector<std::string> c;
    std::stringstream s(row);
    for (std::string x; std::getline(s, x, '|');) c.push_back(x);
    ASSERT_EQ(c.size(), 4u) << row;
    EXPECT_EQ(c[1], c[2]) << row;
    EXPECT_GT(std::stoi(c[3]), 0) << row;
  }
  for (int k = 1; k <= 2; ++k)
    ASSERT_EQ(vertisim("sweep " + file.string() + " --shard " + std::to_string(k) +
                       "/2 --set output=" + sharded.string())
                  .exit_code,
              0);
  ASSERT_EQ(
      vertisim("sweep " + file.string() + " --collect --set output=" + sharded.string()).exit_code,
      0);
  const std::string rows = "SELECT * FROM flights ORDER BY run_id, flight";
  EXPECT_EQ(query(sharded / "sweep.sqlite", rows), query(one / "sweep.sqlite", rows));
  EXPECT_TRUE(fs::is_empty(one / "work")) << "the runs' folders are removed once recorded";
}

TEST(SweepCli, TheReportsStatisticsAreThoseOfTheDatabase) {
  TempFolder folder("report");
  const fs::path out = folder.path() / "out";
  const fs::path file = folder.write("small.yaml", small_sweep(out));
  ASSERT_EQ(vertisim("sweep " + file.string()).exit_code, 0);
  const CliResult r = vertisim("sweep " + file.string() + " --report --no-figures");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"statistics.csv", "differences.csv", "report.md", "report.html"})
    EXPECT_TRUE(fs::exists(out / "report" / f)) << f;
  // The mean wait of wait10 at 400 passengers, from the database, is the report's.
  const std::string mean = query(out / "sweep.sqlite",
                                 "SELECT avg(m.value) FROM runs r JOIN metrics m USING (run_id) "
                                 "WHERE r.variant='wait10' AND r.cell=1 AND "
                                 "m.metric='passengers.wait_s.mean'")
                               .front();
  std::ifstream csv(out / "report" / "statistics.csv");
  std::string line;
  bool found = false;
  while (std::getline(csv, line))
    if (line.rfind("wait10,1,", 0) == 0 &&
        line.find(",passengers.wait_s.mean,") != std::string::npos) {
      found = true;
      std::vector<std::string> cells;
      std::stringstream s(line);
      for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
      ASSERT_GE(cells.size(), 8u) << line;
      EXPECT_EQ(cells[5], "3") << line;  // n
      EXPECT_NEAR(std::stod(cells[6]), std::stod(mean), 1e-9 * std::abs(std::stod(mean))) << line;
    }
  EXPECT_TRUE(found);
}

}  // namespace
