// A command's output folder as one set, through the real binary: identical runs give identical
// bytes (the record aside), a run that fails while writing its database (a full disk, here a
// file-size limit) or that finds the folder in use changes nothing, and a plan without a
// schedule removes the plan file a later run would otherwise fly.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "temp_folder.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::read_file;
using test_support::TempFolder;

const std::string kScenario = std::string(VERTISIM_SOURCE_DIR) + "/scenarios/monterey.yaml";
// The monterey day planned on a coarse grid: proven optimal in a few seconds.
const std::string kCoarsePlan = " --set 'planning.step=10 min' --set planning.soc_levels=8";

cli_support::CliResult vertisim(const std::string& arguments, const fs::path& working_dir = {}) {
  const std::string cd = working_dir.empty() ? "" : "cd '" + working_dir.string() + "' && ";
  return cli_support::run_cli(cd + VERTISIM_CLI, arguments);
}

// Every file of a folder (lock file and record aside) with its bytes.
std::map<std::string, std::string> contents(const fs::path& folder, const std::string& record) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (name == ".vertisim.lock" || name == record) continue;
    out[name] = e.is_regular_file() ? read_file(e.path()) : "(folder)";
  }
  return out;
}

TEST(OutputSetCli, TwoRunsFromDifferentFoldersWriteTheSameBytesApartFromTheRecord) {
  const TempFolder tmp("output-set");
  fs::create_directories(tmp.path() / "elsewhere");
  const auto a = vertisim("run " + kScenario + " -o " + (tmp.path() / "a").string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto b =
      vertisim("run " + kScenario + " -o " + (tmp.path() / "b").string(), tmp.path() / "elsewhere");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const auto first = contents(tmp.path() / "a", "run-info.json");
  EXPECT_EQ(first, contents(tmp.path() / "b", "run-info.json"));
  for (const char* f : {"summary.json", "study.sqlite", "flights.csv", "trajectory.csv"})
    EXPECT_EQ(first.count(f), 1u) << f;
  EXPECT_EQ(first.at("summary.json").find("wall_s"), std::string::npos);
  // The record has what differs: the wall time and the scenario's absolute path.
  const std::string record = read_file(tmp.path() / "a" / "run-info.json");
  EXPECT_NE(record.find("\"simulation_wall_s\": "), std::string::npos) << record;
  EXPECT_NE(record.find("\"scenario_file\": \"" + kScenario + "\""), std::string::npos) << record;
  EXPECT_NE(record.find("\"study.sqlite\""), std::string::npos) << record;
}

TEST(OutputSetCli, TwoPlansWriteTheSameBytesApartFromTheRecord) {
  const TempFolder tmp("output-set");
  for (const char* dir : {"a", "b"}) {
    const auto r =
        vertisim("plan " + kScenario + kCoarsePlan + " -o " + (tmp.path() / dir).string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const auto first = contents(tmp.path() / "a", "plan-info.json");
  EXPECT_EQ(first, contents(tmp.path() / "b", "plan-info.json"));
  ASSERT_EQ(first.count("plan.json"), 1u);
  EXPECT_EQ(first.at("plan.json").find("solve_s"), std::string::npos);
  EXPECT_EQ(first.at("plan_summary.json").find("solve_s"), std::string::npos);
  EXPECT_NE(read_file(tmp.path() / "a" / "plan-info.json").find("\"solve_s\": "),
            std::string::npos);
}

// The run's process with a file-size limit (writes past it fail with EFBIG, as on a full disk).
int run_with_file_size_limit(const std::string& scenario, const fs::path& out, const char* seed,
                             rlim_t limit_bytes, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails instead of killing
    const rlimit limit{limit_bytes, limit_bytes};
    setrlimit(RLIMIT_FSIZE, &limit);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    const std::string set_seed = std::string("seed=") + seed;
    execl(VERTISIM_CLI, VERTISIM_CLI, "run", scenario.c_str(), "-o", out.c_str(), "--set",
          set_seed.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(OutputSetCli, ARunWhoseDatabaseCannotBeWrittenLeavesThePreviousSetWhole) {
  const TempFolder tmp("output-set");
  const fs::path out = tmp.path() / "out";
  const auto first = vertisim("run " + kScenario + " -o " + out.string() + " --set seed=1");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const auto before = contents(out, "");
  const std::uintmax_t database = fs::file_size(out / "study.sqlite");
  std::uintmax_t largest_other = 0;
  for (const auto& [name, text] : before)
    if (name != "study.sqlite")
      largest_other = std::max<std::uintmax_t>(largest_other, text.size());
  // Room for every CSV and JSON file and for the copy of the first run's database, not for the
  // database with a second run: the run fails while committing into its database.
  ASSERT_LT(largest_other * 5 / 4, database) << "the limit below needs a larger database";
  const rlim_t limit = database + database / 4;
  const fs::path log = tmp.path() / "run.log";
  EXPECT_EQ(run_with_file_size_limit(kScenario, out, "2", limit, log), 1) << read_file(log);
  EXPECT_NE(read_file(log).find("output.sqlite: " + (out / "study.sqlite").string()),
            std::string::npos)
      << read_file(log);
  EXPECT_EQ(contents(out, ""), before);  // no file of seed 2, no temporary, no staging folder
}

TEST(OutputSetCli, ARunIntoAFolderAnotherProcessWritesIsRefused) {
  const TempFolder tmp("output-set");
  const fs::path out = tmp.path() / "out";
  const auto first = vertisim("run " + kScenario + " -o " + out.string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const auto before = contents(out, "");
  // This process holds the folder as a running vertisim would.
  EXPECT_FALSE(fs::exists(out / ".vertisim.lock"));  // removed when the first run ended
  const int fd = ::open((out / ".vertisim.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string pid = std::to_string(::getpid());
  ASSERT_EQ(::ftruncate(fd, 0), 0);
  ASSERT_EQ(::pwrite(fd, pid.data(), pid.size(), 0), static_cast<ssize_t>(pid.size()));
  const auto second = vertisim("run " + kScenario + " -o " + out.string() + " --set seed=9");
  ::close(fd);
  EXPECT_EQ(second.exit_code, 1) << second.output;
  EXPECT_NE(second.output.find("is being written by another vertisim process (pid " + pid + ")"),
            std::string::npos)
      << second.output;
  ::unlink((out / ".vertisim.lock").c_str());
  EXPECT_EQ(contents(out, ""), before);
  // Once the holder is gone, the folder is free again.
  const auto third = vertisim("run " + kScenario + " -o " + out.string() + " --set seed=9");
  EXPECT_EQ(third.exit_code, 0) << third.output;
}

TEST(OutputSetCli, APlanWithoutAScheduleRemovesTheEarlierPlanFile) {
  const TempFolder tmp("output-set");
  const fs::path out = tmp.path() / "plan";
  const auto solved = vertisim("plan " + kScenario + kCoarsePlan + " -o " + out.string());
  ASSERT_EQ(solved.exit_code, 0) << solved.output;
  ASSERT_TRUE(fs::exists(out / "plan.json"));
  // 400 miles: no SoC level reaches the other vertiport, so the plan is infeasible.
  const auto failed =
      vertisim("plan " + kScenario + kCoarsePlan +
               " --set 'network.vertiports.1.from.distance=400 mi' -o " + out.string());
  EXPECT_EQ(failed.exit_code, 1) << failed.output;
  EXPECT_NE(failed.output.find("the earlier plan.json in " + out.string() + " was removed"),
            std::string::npos)
      << failed.output;
  EXPECT_FALSE(fs::exists(out / "plan.json"));
  EXPECT_NE(read_file(out / "plan_summary.json").find("\"status\": \"infeasible\""),
            std::string::npos);
  // A run told to fly this folder's plan says there is none, instead of flying the old one.
  const auto run = vertisim("run " + kScenario + kCoarsePlan +
                            " --set plugins.dispatch.plugin=dispatch.optimized"
                            " --set 'plugins.dispatch.params={}' --set planning.plan=" +
                            out.string() + " --no-outputs");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("no plan.json in"), std::string::npos) << run.output;
}

}  // namespace
