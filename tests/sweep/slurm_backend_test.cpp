// Unit tests of the Slurm backend of `vertisim sweep` (core/app/slurm_backend.hpp) that need no
// cluster: the job script's text and quoting (the script is also run by bash here, as an array
// task would be, with paths full of spaces, quotes and $), run_command, and submit/wait_for_array
// against fake sbatch/squeue/scontrol/sacct scripts that print what the real ones print. The
// real cluster is tests/sweep/slurm_backend_integration.sh (CTest label `slurm`).
#include "app/slurm_backend.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "temp_folder.hpp"

namespace {

namespace fs = std::filesystem;
using namespace vertisim::app::slurm;
using namespace std::chrono_literals;
using test_support::read_file;

// A temporary folder whose `/` gives paths as strings, for shell command lines.
struct TempDir : test_support::TempFolder {
  TempDir() : TempFolder("slurm") {}
  std::string operator/(const std::string& name) const { return (path() / name).string(); }
};

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// An executable bash script at `path`.
fs::path write_tool(const fs::path& path, const std::string& body) {
  write_file(path, "#!/bin/bash\n" + body);
  fs::permissions(path, fs::perms::owner_all);
  return path;
}

int count_of(const std::string& text, const std::string& needle) {
  int n = 0;
  for (auto pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1))
    ++n;
  return n;
}

SlurmArray simple_job() {
  SlurmArray job;
  job.job_name = "sweep-test";
  job.shards = 3;
  job.slurm_dir = "/out/sweep/slurm";
  job.working_dir = "/home/user/study";
  job.task_argv = {"/opt/vertisim/bin/vertisim", "--log-level", "info", "sweep",
                   "/home/user/study/sweep.yaml"};
  return job;
}

// ---- Quoting ------------------------------------------------------------------------------------

TEST(SlurmQuote, ShellQuoteLeavesSafeWordsAndSingleQuotesTheRest) {
  EXPECT_EQ(shell_quote("/usr/bin/vertisim"), "/usr/bin/vertisim");
  EXPECT_EQ(shell_quote("--set=a.b:1,2@x%y+z"), "--set=a.b:1,2@x%y+z");
  EXPECT_EQ(shell_quote(""), "''");
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote("$HOME"), "'$HOME'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote("a\\b`c`\"d\""), "'a\\b`c`\"d\"'");
}

TEST(SlurmQuote, ShellQuotedWordsReachAProgramUnchanged) {
  const std::vector<std::string> words = {
      "plain",       "",           "two words", "it's", "$HOME", "`id`",  "a\"b",
      "back\\slash", "semi;colon", "new\nline", "*",    "~",     "#hash", "!bang",
      "tab\there",   "'",          "''\\''"};
  std::string script = "printf '%s\\0'";
  for (const auto& w : words) script += " " + shell_quote(w);
  const CommandResult r = run_command({"/bin/bash", "-c", script}, 30);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> got;
  std::string current;
  for (char c : r.out) {
    if (c == '\0') {
      got.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  EXPECT_EQ(got, words);
}

TEST(SlurmQuote, SbatchQuoteDoubleQuotesAndEscapesQuoteAndBackslash) {
  EXPECT_EQ(sbatch_quote("00:30:00"), "00:30:00");
  EXPECT_EQ(sbatch_quote("/out/slurm/task-%a.log"), "/out/slurm/task-%a.log");
  EXPECT_EQ(sbatch_quote("a b"), "\"a b\"");
  EXPECT_EQ(sbatch_quote("say \"hi\""), "\"say \\\"hi\\\"\"");
  EXPECT_EQ(sbatch_quote("it's"), "\"it's\"");
  EXPECT_EQ(sbatch_quote("#not a comment"), "\"#not a comment\"");
  EXPECT_EQ(sbatch_quote("a\\b"), "\"a\\\\b\"");
  EXPECT_EQ(sbatch_quote(""), "\"\"");
}

// ---- The script ---------------------------------------------------------------------------------

TEST(SlurmScript, IsTheExpectedTextForASimpleJob) {
  SlurmArray job = simple_job();
  job.resources.partition = "debug";
  job.resources.time = "00:30:00";
  job.resources.mem = "1G";
  job.resources.cpus_per_task = 2;
  const std::string expected = R"SH(#!/bin/bash
# vertisim sweep: one Slurm array task per shard (written by vertisim; submit with sbatch).
# Task K runs the command below with --shard K/3 and writes its exit code to
# the slurm folder's task-K.exit; its output goes to task-K.log there.
#SBATCH --job-name=sweep-test
#SBATCH --array=1-3
#SBATCH --output=/out/sweep/slurm/task-%a.log
#SBATCH --chdir=/home/user/study
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=2
#SBATCH --partition=debug
#SBATCH --time=00:30:00
#SBATCH --mem=1G

set -u
task=${SLURM_ARRAY_TASK_ID:?not a Slurm array task: submit this script with sbatch}
slurm_dir=/out/sweep/slurm
exit_file="$slurm_dir/task-$task.exit"
rm -f -- "$exit_file" "$exit_file.tmp"
echo "vertisim: slurm job ${SLURM_ARRAY_JOB_ID:-?} task $task/3 on $(hostname) from $(date -u +%FT%TZ)"
cd -- /home/user/study
status=$?
if [ "$status" -eq 0 ]; then
  /opt/vertisim/bin/vertisim --log-level info sweep /home/user/study/sweep.yaml --shard "$task/3"
  status=$?
fi
echo "vertisim: task $task/3 exit $status at $(date -u +%FT%TZ)"
printf '%d\n' "$status" >"$exit_file.tmp" && mv -f -- "$exit_file.tmp" "$exit_file"
exit "$status"
)SH";
  EXPECT_EQ(sbatch_script(job), expected);
  EXPECT_EQ(sbatch_script(job), sbatch_script(job));  // deterministic
}

TEST(SlurmScript, WritesOnlyTheResourcesGivenAndExtraOptionsLast) {
  SlurmArray job = simple_job();
  job.resources.cpus_per_task = 0;
  std::string s = sbatch_script(job);
  EXPECT_EQ(s.find("--partition"), std::string::npos);
  EXPECT_EQ(s.find("--time"), std::string::npos);
  EXPECT_EQ(s.find("--mem"), std::string::npos);
  EXPECT_EQ(s.find("--account"), std::string::npos);
  EXPECT_EQ(s.find("--cpus-per-task"), std::string::npos);

  job.resources.account = "proj 42";
  job.resources.extra = {"--qos=short", "--constraint=a&b", "--comment=has #hash", "--exclusive"};
  s = sbatch_script(job);
  EXPECT_NE(s.find("#SBATCH --account=\"proj 42\"\n"), std::string::npos);
  const auto qos = s.find("#SBATCH --qos=short\n");
  ASSERT_NE(qos, std::string::npos);
  EXPECT_GT(qos, s.find("#SBATCH --account"));
  EXPECT_NE(s.find("#SBATCH \"--constraint=a&b\"\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH \"--comment=has #hash\"\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --exclusive\n"), std::string::npos);
  // Every #SBATCH line comes before the first command (sbatch stops reading them there).
  EXPECT_LT(s.rfind("#SBATCH"), s.find("set -u"));
}

TEST(SlurmScript, ShardCountIsInTheArrayAndTheShardArgument) {
  SlurmArray job = simple_job();
  for (int n : {1, 8, 1000}) {
    job.shards = n;
    const std::string s = sbatch_script(job);
    const std::string N = std::to_string(n);
    EXPECT_NE(s.find("#SBATCH --array=1-" + N + "\n"), std::string::npos) << n;
    EXPECT_NE(s.find("--shard \"$task/" + N + "\"\n"), std::string::npos) << n;
    EXPECT_EQ(count_of(s, "--shard"), 2) << n;  // the comment and the command
  }
}

TEST(SlurmScript, QuotesPathsWithSpacesQuotesDollarsAndPercent) {
  SlurmArray job = simple_job();
  job.slurm_dir = "/data/my study's \"run\" $HOME 100%/slurm";
  job.working_dir = "/data/my study's \"run\" $HOME 100%";
  job.task_argv = {"/opt/vertisim dir/vertisim", "sweep", "/data/a b/$x.yaml"};
  const std::string s = sbatch_script(job);
  // For sbatch: double quotes with \" escaped; % doubled in the --output pattern only.
  EXPECT_NE(
      s.find("#SBATCH --output=\"/data/my study's \\\"run\\\" $HOME 100%%/slurm/task-%a.log\"\n"),
      std::string::npos)
      << s;
  EXPECT_NE(s.find("#SBATCH --chdir=\"/data/my study's \\\"run\\\" $HOME 100%\"\n"),
            std::string::npos)
      << s;
  // For bash: single quotes.
  EXPECT_NE(s.find("slurm_dir='/data/my study'\\''s \"run\" $HOME 100%/slurm'\n"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("  '/opt/vertisim dir/vertisim' sweep '/data/a b/$x.yaml' --shard \"$task/3\""),
            std::string::npos)
      << s;
}

TEST(SlurmScript, RejectsWhatCannotBeWrittenSafely) {
  auto throws = [](auto change) {
    SlurmArray job = simple_job();
    change(job);
    EXPECT_THROW(sbatch_script(job), std::invalid_argument);
  };
  throws([](SlurmArray& j) { j.shards = 0; });
  throws([](SlurmArray& j) { j.task_argv.clear(); });
  throws([](SlurmArray& j) { j.slurm_dir = "relative/slurm"; });
  throws([](SlurmArray& j) { j.slurm_dir.clear(); });
  throws([](SlurmArray& j) { j.working_dir = "relative"; });
  throws([](SlurmArray& j) { j.slurm_dir = "/a\\b/slurm"; });
  throws([](SlurmArray& j) { j.slurm_dir = "/a\nb"; });
  throws([](SlurmArray& j) { j.job_name = "two\nlines"; });
  throws([](SlurmArray& j) { j.resources.partition = "debug\n#SBATCH --x"; });
  throws([](SlurmArray& j) { j.resources.extra = {"qos=short"}; });
  throws([](SlurmArray& j) { j.resources.cpus_per_task = -1; });
  SlurmArray job = simple_job();
  job.task_argv.push_back("multi\nline argument");  // fine in the script's body
  EXPECT_NO_THROW(sbatch_script(job));
}

// The script run by bash as Slurm would run array task 2 of 3: every argument arrives intact,
// --shard 2/3 is appended, the task runs in working_dir, the exit code is written and returned.
TEST(SlurmScript, RunsAsAnArrayTaskWithAwkwardPaths) {
  TempDir tmp;
  const fs::path base = tmp.path() / "my study's \"run\" $HOME 100% `x`";
  fs::create_directories(base / "slurm");
  SlurmArray job;
  job.shards = 3;
  job.slurm_dir = base / "slurm";
  job.working_dir = base;
  job.task_argv = {"/bin/sh",    "-c",          "printf '%s\\n' \"$PWD\" \"$@\" > args.txt; exit 3",
                   "sh",         "it's a $VAR", "`date`",
                   "back\\slash"};
  const fs::path script = base / "slurm" / "sweep.sbatch";
  write_file(script, sbatch_script(job));
  write_file(base / "slurm" / "task-2.exit", "stale\n");

  const CommandResult r = run_command({"/usr/bin/env", "SLURM_ARRAY_TASK_ID=2",
                                       "SLURM_ARRAY_JOB_ID=77", "/bin/bash", script.string()},
                                      30);
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_EQ(read_file(base / "args.txt"),
            base.string() + "\nit's a $VAR\n`date`\nback\\slash\n--shard\n2/3\n");
  EXPECT_EQ(read_file(base / "slurm" / "task-2.exit"), "3\n");
  EXPECT_FALSE(fs::exists(base / "slurm" / "task-2.exit.tmp"));
  EXPECT_NE(r.out.find("vertisim: slurm job 77 task 2/3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("vertisim: task 2/3 exit 3"), std::string::npos) << r.out;
}

TEST(SlurmScript, AWorkingDirectoryThatIsGoneIsAFailedTaskWithAnExitFile) {
  TempDir tmp;
  fs::create_directories(tmp.path() / "slurm");
  SlurmArray job;
  job.shards = 2;
  job.slurm_dir = tmp.path() / "slurm";
  job.working_dir = tmp.path() / "missing";
  job.task_argv = {"/bin/true"};
  const fs::path script = tmp.path() / "slurm" / "sweep.sbatch";
  write_file(script, sbatch_script(job));
  const CommandResult r =
      run_command({"/usr/bin/env", "SLURM_ARRAY_TASK_ID=1", "/bin/bash", script.string()}, 30);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(read_file(tmp.path() / "slurm" / "task-1.exit"), std::to_string(r.exit_code) + "\n");
  // Not an array task: refuses at once, writes nothing.
  const CommandResult direct = run_command({"/bin/bash", script.string()}, 30);
  EXPECT_NE(direct.exit_code, 0);
  EXPECT_NE(direct.err.find("not a Slurm array task"), std::string::npos) << direct.err;
}

// ---- run_command ------------------------------------------------------------------------------

TEST(SlurmRunCommand, CapturesStdoutStderrAndExitCode) {
  const CommandResult r =
      run_command({"/bin/sh", "-c", "echo out; echo err >&2; read x; echo \"[$x]\"; exit 4"}, 30);
  EXPECT_TRUE(r.started);
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_EQ(r.out, "out\n[]\n");  // stdin is /dev/null
  EXPECT_EQ(r.err, "err\n");
}

TEST(SlurmRunCommand, SearchesPathAndReportsAMissingProgram) {
  const CommandResult found = run_command({"sh", "-c", "exit 0"}, 30);
  EXPECT_EQ(found.exit_code, 0);
  const CommandResult missing = run_command({"vertisim-no-such-program-xyz"}, 30);
  EXPECT_FALSE(missing.started);
  EXPECT_EQ(missing.spawn_error, ENOENT);
}

TEST(SlurmRunCommand, KillsAtTheTimeLimit) {
  const auto start = std::chrono::steady_clock::now();
  const CommandResult r = run_command({"/bin/sleep", "30"}, 0.3);
  EXPECT_TRUE(r.timed_out);
  EXPECT_EQ(r.exit_code, -1);
  EXPECT_EQ(r.signal, SIGKILL);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 20s);
}

TEST(SlurmRunCommand, LargeOutputOnBothStreamsDoesNotDeadlock) {
  const CommandResult r = run_command(
      {"/bin/sh", "-c", "head -c 300000 /dev/zero; head -c 300000 /dev/zero >&2; echo done"}, 30);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.size(), 300005u);
  EXPECT_EQ(r.err.size(), 300000u);
}

// ---- submit with a fake sbatch
// -------------------------------------------------------------------

TEST(SlurmSubmit, ReturnsTheJobIdOfParsableOutput) {
  TempDir tmp;
  SlurmTools tools;
  tools.sbatch = write_tool(tmp.path() / "sbatch",
                            "[ \"$1\" = --parsable ] || exit 9\n"
                            "echo \"$2\" > \"$(dirname \"$0\")/submitted\"\n"
                            "echo '4242;cluster-a'\n")
                     .string();
  EXPECT_EQ(submit(tmp.path() / "job script.sbatch", tools), "4242");
  EXPECT_EQ(read_file(tmp.path() / "submitted"),
            (tmp.path() / "job script.sbatch").string() + "\n");
}

TEST(SlurmSubmit, FailureCarriesSbatchsMessageAndAHint) {
  TempDir tmp;
  SlurmTools tools;
  tools.sbatch = write_tool(tmp.path() / "sbatch",
                            "echo 'sbatch: error: Batch job submission failed: Invalid partition "
                            "name specified' >&2\nexit 1\n")
                     .string();
  try {
    submit(tmp.path() / "x.sbatch", tools);
    FAIL() << "no exception";
  } catch (const SlurmError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Invalid partition name specified"), std::string::npos) << what;
    EXPECT_NE(what.find("sinfo"), std::string::npos) << what;
  }
  tools.sbatch = write_tool(tmp.path() / "sbatch2",
                            "echo 'sbatch: error: Unable to contact slurm controller (connect "
                            "failure)' >&2\nexit 1\n")
                     .string();
  try {
    submit(tmp.path() / "x.sbatch", tools);
    FAIL() << "no exception";
  } catch (const SlurmError& e) {
    EXPECT_NE(std::string(e.what()).find("SLURM_CONF"), std::string::npos) << e.what();
  }
  tools.sbatch = write_tool(tmp.path() / "sbatch3", "echo 'Submitted batch job 5'\n").string();
  EXPECT_THROW(submit(tmp.path() / "x.sbatch", tools), SlurmError);  // not --parsable output
}

TEST(SlurmSubmit, MissingSbatchSaysHowToGetIt) {
  SlurmTools tools;
  tools.sbatch = "vertisim-no-such-sbatch";
  try {
    submit("/tmp/x.sbatch", tools);
    FAIL() << "no exception";
  } catch (const SlurmError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("vertisim-no-such-sbatch"), std::string::npos) << what;
    EXPECT_NE(what.find("slurm-client"), std::string::npos) << what;
  }
}

TEST(SlurmSubmit, SubmitArrayWritesScriptAndJobIdAndClearsOldTaskFiles) {
  TempDir tmp;
  SlurmTools tools;
  tools.sbatch = write_tool(tmp.path() / "sbatch", "echo 17\n").string();
  SlurmArray job = simple_job();
  job.slurm_dir = tmp.path() / "out" / "slurm";
  job.working_dir = tmp.path();
  fs::create_directories(job.slurm_dir);
  write_file(job.slurm_dir / "task-1.exit", "0\n");
  write_file(job.slurm_dir / "task-9.log", "old\n");
  write_file(job.slurm_dir / "notes.txt", "kept\n");
  const SubmittedArray sub = submit_array(job, tools);
  EXPECT_EQ(sub.job_id, "17");
  EXPECT_EQ(sub.script, job.slurm_dir / "sweep.sbatch");
  EXPECT_EQ(read_file(sub.script), sbatch_script(job));
  EXPECT_EQ(read_file(sub.id_file), "17\n");
  EXPECT_FALSE(fs::exists(job.slurm_dir / "task-1.exit"));
  EXPECT_FALSE(fs::exists(job.slurm_dir / "task-9.log"));
  EXPECT_TRUE(fs::exists(job.slurm_dir / "notes.txt"));
  EXPECT_EQ(::access(sub.script.c_str(), X_OK), 0);
}

// ---- wait_for_array with fake squeue/scontrol/sacct ---------------------------------------------

// A fake squeue that prints the n-th of `polls` on its n-th call (the last one from then on).
std::string fake_squeue(const fs::path& dir, const std::vector<std::string>& polls) {
  std::string body = "n=$(cat \"" + (dir / "polls").string() + "\" 2>/dev/null || echo 0)\n";
  body += "echo $((n + 1)) > \"" + (dir / "polls").string() + "\"\n";
  body += "echo \"$*\" > \"" + (dir / "squeue-args").string() + "\"\n";
  body += "case $n in\n";
  for (std::size_t i = 0; i < polls.size(); ++i) {
    body += (i + 1 == polls.size() ? std::string("*") : std::to_string(i)) + ")\n";
    body += polls[i] + "\n;;\n";
  }
  body += "esac\n";
  return write_tool(dir / "squeue", body).string();
}

TEST(SlurmWait, FollowsTheQueueThenReadsExitFilesThenScontrol) {
  TempDir tmp;
  const fs::path slurm_dir = tmp.path() / "slurm";
  fs::create_directories(slurm_dir);
  WaitOptions options;
  options.poll_interval = 10ms;
  options.tools.squeue = fake_squeue(
      tmp.path(), {"printf '1|RUNNING|None\\n2|PENDING|Resources\\n3|PENDING|Resources\\n'",
                   "printf '1|COMPLETED|None\\n2|RUNNING|None\\n3|RUNNING|None\\n'",
                   "printf '1|COMPLETED|None\\n2|COMPLETED|None\\n3|FAILED|NonZeroExitCode\\n'"});
  // Task 3 wrote no exit file (as if the file system lost it): scontrol knows its exit code.
  options.tools.scontrol = write_tool(tmp.path() / "scontrol",
                                      "echo 'JobId=12 ArrayJobId=10 ArrayTaskId=3 JobName=x "
                                      "JobState=FAILED Reason=NonZeroExitCode ExitCode=2:0'\n")
                               .string();
  options.tools.sacct =
      write_tool(tmp.path() / "sacct", "echo 'Slurm accounting storage is disabled' >&2; exit 1\n")
          .string();
  write_file(slurm_dir / "task-1.exit", "0\n");
  write_file(slurm_dir / "task-2.exit", "0\n");
  std::vector<ArrayProgress> seen;
  options.progress = [&seen](const ArrayProgress& p) { seen.push_back(p); };

  const ArrayOutcome out = wait_for_array("10", 3, slurm_dir, options);
  EXPECT_EQ(read_file(tmp.path() / "squeue-args"), "-h -r -t all -j 10 -o %K|%T|%r\n");
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[0].pending, 2);
  EXPECT_EQ(seen[0].running, 1);
  EXPECT_EQ(seen[0].finished, 0);
  EXPECT_EQ(seen[0].pending_reason, "Resources");
  EXPECT_EQ(seen[1].running, 2);
  EXPECT_EQ(seen[1].finished, 1);
  EXPECT_EQ(seen[2].finished, 3);
  EXPECT_EQ(seen[2].job_id, "10");
  EXPECT_EQ(seen[2].shards, 3);

  ASSERT_EQ(out.tasks.size(), 3u);
  EXPECT_FALSE(out.timed_out);
  EXPECT_EQ(out.job_id, "10");
  EXPECT_TRUE(out.tasks[0].succeeded());
  EXPECT_EQ(out.tasks[0].state, "COMPLETED");
  EXPECT_TRUE(out.tasks[0].exit_file);
  EXPECT_EQ(out.tasks[0].log, slurm_dir / "task-1.log");
  EXPECT_TRUE(out.tasks[1].succeeded());
  EXPECT_FALSE(out.tasks[2].succeeded());
  EXPECT_EQ(out.tasks[2].state, "FAILED");
  ASSERT_TRUE(out.tasks[2].exit_code.has_value());
  EXPECT_EQ(*out.tasks[2].exit_code, 2);
  EXPECT_FALSE(out.tasks[2].exit_file);
  EXPECT_FALSE(out.all_succeeded());
  EXPECT_EQ(out.failed_tasks(), std::vector<int>{3});
  EXPECT_EQ(describe(out.tasks[0]), "task 1: COMPLETED, exit 0");
  EXPECT_EQ(describe(out.tasks[2]), "task 3: FAILED, exit 2, reason NonZeroExitCode (log: " +
                                        (slurm_dir / "task-3.log").string() + ")");
}

TEST(SlurmWait, AJobThatLeftTheQueueIsJudgedByExitFilesAndSacct) {
  TempDir tmp;
  const fs::path slurm_dir = tmp.path();
  WaitOptions options;
  options.poll_interval = 10ms;
  options.tools.squeue = write_tool(tmp.path() / "squeue",
                                    "echo 'slurm_load_jobs error: Invalid job id specified' >&2\n"
                                    "exit 1\n")
                             .string();
  options.tools.scontrol = write_tool(tmp.path() / "scontrol",
                                      "echo 'slurm_load_jobs error: Invalid job id specified' "
                                      ">&2; exit 1\n")
                               .string();
  options.tools.sacct = write_tool(tmp.path() / "sacct",
                                   "printf '7_1|COMPLETED|0:0\\n7_2|TIMEOUT|0:15\\n"
                                   "7_3|CANCELLED by 0|0:15\\n'\n")
                            .string();
  write_file(slurm_dir / "task-1.exit", "0\n");
  const ArrayOutcome out = wait_for_array("7", 3, slurm_dir, options);
  ASSERT_EQ(out.tasks.size(), 3u);
  EXPECT_TRUE(out.tasks[0].succeeded());
  EXPECT_EQ(out.tasks[0].state, "COMPLETED");
  EXPECT_EQ(out.tasks[1].state, "TIMEOUT");
  EXPECT_FALSE(out.tasks[1].exit_code.has_value());
  EXPECT_EQ(out.tasks[1].reason, "signal 15");
  EXPECT_EQ(out.tasks[2].state, "CANCELLED");
  EXPECT_EQ(out.failed_tasks(), (std::vector<int>{2, 3}));
  EXPECT_NE(describe(out.tasks[1]).find("no exit code (killed by Slurm"), std::string::npos)
      << describe(out.tasks[1]);
}

TEST(SlurmWait, ACancelledTaskGetsItsSignalFromScontrol) {
  TempDir tmp;
  WaitOptions options;
  options.poll_interval = 10ms;
  options.tools.squeue =
      write_tool(tmp.path() / "squeue", "printf '1|CANCELLED|None\\n2|COMPLETED|None\\n'\n")
          .string();
  options.tools.scontrol = write_tool(tmp.path() / "scontrol",
                                      "echo 'JobId=4 ArrayJobId=3 ArrayTaskId=1 JobState=CANCELLED "
                                      "Reason=None ExitCode=0:15'\n"
                                      "echo 'JobId=3 ArrayJobId=3 ArrayTaskId=2 JobState=COMPLETED "
                                      "Reason=None ExitCode=0:0'\n")
                               .string();
  options.tools.sacct = write_tool(tmp.path() / "sacct", "exit 1\n").string();
  const ArrayOutcome out = wait_for_array("3", 2, tmp.path(), options);
  ASSERT_EQ(out.tasks.size(), 2u);
  EXPECT_EQ(out.tasks[0].state, "CANCELLED");
  EXPECT_FALSE(out.tasks[0].exit_code.has_value());
  EXPECT_EQ(out.tasks[0].reason, "signal 15");
  EXPECT_TRUE(out.tasks[1].succeeded());  // no exit file, but scontrol says it exited with 0
  EXPECT_FALSE(out.tasks[1].exit_file);
  EXPECT_EQ(out.failed_tasks(), std::vector<int>{1});
}

TEST(SlurmWait, UnknownEverywhereIsAFailureNotASuccess) {
  TempDir tmp;
  WaitOptions options;
  options.poll_interval = 10ms;
  options.tools.squeue = write_tool(tmp.path() / "squeue", "exit 0\n").string();  // empty queue
  options.tools.scontrol = write_tool(tmp.path() / "scontrol", "exit 1\n").string();
  options.tools.sacct = write_tool(tmp.path() / "sacct", "exit 1\n").string();
  const ArrayOutcome out = wait_for_array("8", 2, tmp.path(), options);
  ASSERT_EQ(out.tasks.size(), 2u);
  EXPECT_EQ(out.tasks[0].state, "UNKNOWN");
  EXPECT_FALSE(out.all_succeeded());
}

TEST(SlurmWait, AForgottenJobIsJudgedByItsExitFiles) {
  TempDir tmp;
  WaitOptions options;
  options.poll_interval = 10ms;
  options.tools.squeue = write_tool(tmp.path() / "squeue",
                                    "echo 'slurm_load_jobs error: Invalid job id specified' >&2\n"
                                    "exit 1\n")
                             .string();
  options.tools.scontrol = write_tool(tmp.path() / "scontrol", "exit 1\n").string();
  options.tools.sacct =
      write_tool(tmp.path() / "sacct", "echo 'Slurm accounting storage is disabled' >&2; exit 1\n")
          .string();
  write_file(tmp.path() / "task-1.exit", "0\n");
  write_file(tmp.path() / "task-2.exit", "5\n");
  const ArrayOutcome out = wait_for_array("11", 3, tmp.path(), options);
  ASSERT_EQ(out.tasks.size(), 3u);
  EXPECT_EQ(out.tasks[0].state, "COMPLETED");
  EXPECT_TRUE(out.tasks[0].succeeded());
  EXPECT_EQ(out.tasks[1].state, "FAILED");
  EXPECT_EQ(out.tasks[1].exit_code, 5);
  EXPECT_EQ(out.tasks[2].state, "UNKNOWN");
  EXPECT_EQ(out.failed_tasks(), (std::vector<int>{2, 3}));
}

TEST(SlurmWait, ExpandsCollapsedTaskRanges) {
  TempDir tmp;
  WaitOptions options;
  options.poll_interval = 10ms;
  options.tools.squeue = fake_squeue(tmp.path(), {"printf '[2-4%%2]|PENDING|JobArrayTaskLimit\\n"
                                                  "1|RUNNING|None\\n'",
                                                  "exit 0"});
  options.tools.scontrol = write_tool(tmp.path() / "scontrol", "exit 1\n").string();
  options.tools.sacct = write_tool(tmp.path() / "sacct", "exit 1\n").string();
  std::vector<ArrayProgress> seen;
  options.progress = [&seen](const ArrayProgress& p) { seen.push_back(p); };
  wait_for_array("9", 4, tmp.path(), options);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].pending, 3);
  EXPECT_EQ(seen[0].running, 1);
  EXPECT_EQ(seen[0].pending_reason, "JobArrayTaskLimit");
  EXPECT_EQ(seen[1].finished, 4);
}

TEST(SlurmWait, GivesUpAtTheTimeout) {
  TempDir tmp;
  WaitOptions options;
  options.poll_interval = 20ms;
  options.timeout = 200ms;
  options.tools.squeue =
      write_tool(tmp.path() / "squeue", "printf '1|RUNNING|None\\n2|PENDING|Priority\\n'\n")
          .string();
  const auto start = std::chrono::steady_clock::now();
  const ArrayOutcome out = wait_for_array("3", 2, tmp.path(), options);
  EXPECT_TRUE(out.timed_out);
  EXPECT_FALSE(out.all_succeeded());
  EXPECT_EQ(out.tasks[0].state, "RUNNING");
  EXPECT_EQ(out.tasks[1].state, "PENDING");
  EXPECT_EQ(out.tasks[1].reason, "Priority");
  EXPECT_GE(out.wall_s, 0.19);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 20s);
}

TEST(SlurmWait, AnUnreachableControllerIsAnErrorAfterRepeatedFailures) {
  TempDir tmp;
  WaitOptions options;
  options.poll_interval = 5ms;
  options.max_query_failures = 3;
  options.tools.squeue = write_tool(tmp.path() / "squeue",
                                    "echo 'squeue: error: Unable to contact slurm controller "
                                    "(connect failure)' >&2; exit 1\n")
                             .string();
  try {
    wait_for_array("5", 2, tmp.path(), options);
    FAIL() << "no exception";
  } catch (const SlurmError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Unable to contact slurm controller"), std::string::npos) << what;
    EXPECT_NE(what.find("squeue -j 5"), std::string::npos) << what;
  }
  options.tools.squeue = "vertisim-no-such-squeue";
  EXPECT_THROW(wait_for_array("5", 2, tmp.path(), options), SlurmError);
}

}  // namespace
