// app::OutputFolder: a command's files published as one set — the lock against a second
// writer, stale leftovers, a commit killed at each of its steps and finished by the next open.
#include "app/output_folder.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "temp_folder.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::read_file;
using test_support::TempFolder;
using vertisim::app::OutputFolder;

void write(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

// The folder's entries, the lock file left out.
std::set<std::string> entries(const fs::path& folder) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (name != OutputFolder::kLockFile) out.insert(name);
  }
  return out;
}

// A set of files with the given contents, published into `dir`.
void publish(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  OutputFolder folder(dir, "run-info.json", "run");
  folder.open();
  for (const auto& [name, text] : files) write(folder.staging() / name, text);
  folder.commit({{"seed", "7"}});
}

TEST(OutputFolder, CommitPublishesTheFilesAndTheRecordLast) {
  const TempFolder tmp("output-folder");
  const fs::path dir = tmp.path() / "out" / "run";  // parents created
  OutputFolder folder(dir, "run-info.json", "run");
  folder.open();
  EXPECT_TRUE(fs::is_directory(folder.staging()));
  write(folder.staging() / "b.csv", "b\n");
  write(folder.staging() / "a.csv", "a\n");
  std::vector<std::string> steps;
  folder.set_commit_observer([&](const std::string& s) { steps.push_back(s); });
  EXPECT_EQ(folder.commit({{"seed", "7"}, {"wall_s", "0.5"}}),
            (std::vector<std::string>{"a.csv", "b.csv"}));
  EXPECT_EQ(steps, (std::vector<std::string>{"journal", "renamed a.csv", "renamed b.csv",
                                             "renamed run-info.json"}));
  EXPECT_EQ(entries(dir), (std::set<std::string>{"a.csv", "b.csv", "run-info.json"}));
  EXPECT_EQ(read_file(dir / "a.csv"), "a\n");
  EXPECT_EQ(read_file(dir / "run-info.json"),
            "{\n  \"command\": \"run\",\n  \"files\": [\n    \"a.csv\",\n    \"b.csv\"\n  ],\n"
            "  \"seed\": 7,\n  \"wall_s\": 0.5\n}\n");
  EXPECT_EQ(OutputFolder::recorded_files(dir / "run-info.json"),
            (std::vector<std::string>{"a.csv", "b.csv"}));
  EXPECT_TRUE(fs::exists(dir / OutputFolder::kLockFile));  // held until the command ends
}

TEST(OutputFolder, TheLockFileGoesWithTheCommand) {
  const TempFolder tmp("output-folder");
  const fs::path dir = tmp.path() / "out";
  publish(dir, {{"a.csv", "1"}});
  EXPECT_FALSE(fs::exists(dir / OutputFolder::kLockFile));
  {
    OutputFolder failed(dir, "run-info.json", "run");
    failed.open();
  }
  EXPECT_FALSE(fs::exists(dir / OutputFolder::kLockFile));
}

TEST(OutputFolder, ANewSetReplacesTheRecordedOneAndLeavesOtherFilesAlone) {
  const TempFolder tmp("output-folder");
  const fs::path dir = tmp.path() / "out";
  publish(dir, {{"a.csv", "1"}, {"b.csv", "1"}});
  write(dir / "notes.txt", "the user's own file");
  publish(dir, {{"a.csv", "2"}, {"c.csv", "2"}});
  EXPECT_EQ(entries(dir), (std::set<std::string>{"a.csv", "c.csv", "notes.txt", "run-info.json"}));
  EXPECT_EQ(read_file(dir / "a.csv"), "2");
}

TEST(OutputFolder, WithoutCommitThePreviousSetStaysAndANewFolderIsRemoved) {
  const TempFolder tmp("output-folder");
  const fs::path dir = tmp.path() / "out";
  publish(dir, {{"a.csv", "1"}});
  {
    OutputFolder failed(dir, "run-info.json", "run");
    failed.open();
    write(failed.staging() / "a.csv", "2");
    write(failed.staging() / "b.csv", "2");
  }  // the run failed
  EXPECT_EQ(entries(dir), (std::set<std::string>{"a.csv", "run-info.json"}));
  EXPECT_EQ(read_file(dir / "a.csv"), "1");

  const fs::path fresh = tmp.path() / "new" / "deeper";
  {
    OutputFolder failed(fresh, "run-info.json", "run");
    failed.open();
    write(failed.staging() / "a.csv", "2");
  }
  EXPECT_FALSE(fs::exists(tmp.path() / "new"));
}

TEST(OutputFolder, ASecondWriterIsRefusedWithTheHoldersProcessId) {
  const TempFolder tmp("output-folder");
  const fs::path dir = tmp.path() / "out";
  publish(dir, {{"a.csv", "1"}});
  OutputFolder first(dir, "run-info.json", "run");
  first.open();
  OutputFolder second(dir, "plan-info.json", "plan");
  try {
    second.open();
    FAIL() << "a second writer was let in";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("is being written by another vertisim process (pid " +
                        std::to_string(::getpid()) + ")"),
              std::string::npos)
        << what;
  }
  // The refused writer touched nothing: the first one's staging folder is still there.
  EXPECT_TRUE(fs::is_directory(first.staging()));
  write(first.staging() / "a.csv", "2");
  first.commit({});
  EXPECT_EQ(read_file(dir / "a.csv"), "2");
}

TEST(OutputFolder, OpenRemovesStaleTemporariesAndStagingFolders) {
  const TempFolder tmp("output-folder");
  const fs::path dir = tmp.path() / "out";
  fs::create_directories(dir / ".staging-4242" / "sub");
  write(dir / ".staging-4242" / "flights.csv", "half");
  write(dir / "flights.csv.tmp-3141592653", "half");
  write(dir / "study.sqlite.tmp-77", "half");
  write(dir / "keep.tmp-notdigits", "user");
  write(dir / "keep.csv", "user");
  OutputFolder folder(dir, "run-info.json", "run");
  folder.open();
  EXPECT_EQ(entries(dir), (std::set<std::string>{folder.staging().filename().string(), "keep.csv",
                                                 "keep.tmp-notdigits"}));
}

TEST(OutputFolder, AFailedPlanReplacesAPlanFileNoRecordListed) {
  const TempFolder tmp("output-folder");
  const fs::path dir = tmp.path() / "plan";
  fs::create_directories(dir);
  write(dir / "plan.json", "{}");  // an older plan, written before any record
  OutputFolder folder(dir, "plan-info.json", "plan");
  folder.open();
  folder.replaces("plan.json");
  write(folder.staging() / "plan_summary.json", "{\"status\": \"infeasible\"}");
  folder.commit({});
  EXPECT_EQ(entries(dir), (std::set<std::string>{"plan-info.json", "plan_summary.json"}));
}

// The folder after a process that publishes {a: 2, b: 2, c: 2} over {a: 1, b: 1, old: 1} is
// killed at `kill_at`, then another process opens the folder.
struct KilledCommit {
  std::set<std::string> entries_after_kill;
  std::set<std::string> entries_after_recovery;
  std::string a, b;
};

KilledCommit kill_commit_at(const fs::path& dir, const std::string& kill_at) {
  publish(dir, {{"a.csv", "1"}, {"b.csv", "1"}, {"old.csv", "1"}});
  const pid_t pid = fork();
  if (pid == 0) {
    OutputFolder folder(dir, "run-info.json", "run");
    folder.open();
    for (const char* name : {"a.csv", "b.csv", "c.csv"}) write(folder.staging() / name, "2");
    if (kill_at == "before journal") _exit(9);
    folder.set_commit_observer([&](const std::string& step) {
      if (step == kill_at) _exit(9);  // as kill -9 would: no destructor, no cleanup
    });
    folder.commit({});
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  KilledCommit out;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 9) << status;
  out.entries_after_kill = entries(dir);
  {
    OutputFolder next(dir, "run-info.json", "run");
    next.open();  // recovers, then stages a run of its own, which fails (no commit)
  }
  out.entries_after_recovery = entries(dir);
  out.a = read_file(dir / "a.csv");
  out.b = read_file(dir / "b.csv");
  return out;
}

TEST(OutputFolder, AProcessKilledBeforeTheJournalLeavesThePreviousSetWhole) {
  const TempFolder tmp("output-folder");
  const KilledCommit k = kill_commit_at(tmp.path() / "out", "before journal");
  EXPECT_EQ(k.entries_after_kill.count(OutputFolder::kJournalFile), 0u);
  EXPECT_EQ(k.entries_after_recovery,
            (std::set<std::string>{"a.csv", "b.csv", "old.csv", "run-info.json"}));
  EXPECT_EQ(k.a + k.b, "11");
}

TEST(OutputFolder, ACommitKilledAtAnyStepAfterTheJournalIsFinishedByTheNextOpen) {
  for (const char* step : {"journal", "renamed a.csv", "renamed b.csv", "renamed c.csv"}) {
    SCOPED_TRACE(step);
    const TempFolder tmp("output-folder");
    const KilledCommit k = kill_commit_at(tmp.path() / "out", step);
    // Killed mid-commit: the journal is there (a reader can tell).
    EXPECT_EQ(k.entries_after_kill.count(OutputFolder::kJournalFile), 1u);
    EXPECT_EQ(k.entries_after_recovery,
              (std::set<std::string>{"a.csv", "b.csv", "c.csv", "run-info.json"}));
    EXPECT_EQ(k.a + k.b, "22");
    EXPECT_EQ(OutputFolder::recorded_files(tmp.path() / "out" / "run-info.json"),
              (std::vector<std::string>{"a.csv", "b.csv", "c.csv"}));
  }
}

TEST(OutputFolder, AFolderThatIsAFileIsOneClearError) {
  const TempFolder tmp("output-folder");
  write(tmp.path() / "taken", "a file");
  OutputFolder folder(tmp.path() / "taken", "run-info.json", "run");
  try {
    folder.open();
    FAIL() << "opened a file as a folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create output folder"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_file(tmp.path() / "taken"), "a file");
}

}  // namespace
