#pragma once
// The Slurm cluster backend of `vertisim sweep --backend slurm` (docs/sweep.md): one sbatch job
// array with one array task per shard; task K runs `<task argv> --shard K/N` and records its
// exit code in <slurm_dir>/task-K.exit. POSIX/Linux only.
//
// The flow the sweep command follows:
//
//   SlurmArray job;                       // name, shards, resources, folders, the task's argv
//   SubmittedArray sub = submit_array(job);  // writes <slurm_dir>/sweep.sbatch and job-id
//   ArrayOutcome out = wait_for_array(sub.job_id, job.shards, job.slurm_dir, options);  // --wait
//   if (!out.all_succeeded()) ... describe(task) for each failed task ...
//
// External programs (sbatch, squeue, scontrol, sacct) are started with posix_spawnp (PATH
// search, argv passed as is: no shell ever sees user data), stdin /dev/null, their stdout and
// stderr captured separately; each gets SlurmTools::command_timeout_s. Only the spawned child
// is waited for (waitpid on its pid). Nothing here installs signal handlers or keeps global
// state; the functions may be called from any one thread at a time each.
//
// Where a task's final state comes from, without a Slurm accounting database (slurmdbd; `sacct`
// then fails with "accounting storage is disabled"): the exit file the task's script writes
// (authoritative for the exit code), then `scontrol show job` (the controller keeps finished
// jobs for MinJobAge, 300 s by default), then `sacct` when accounting is enabled. A task
// killed by Slurm (scancel, time limit, out of memory, node failure) writes no exit file: its
// state (CANCELLED, TIMEOUT, ...) says why.

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vertisim::app::slurm {

// A submission or query failed: the message says which command, its stderr and a hint.
class SlurmError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What each array task asks for (one #SBATCH line each; empty/zero: not written, so the
// cluster's defaults apply). The sweep file's `slurm:` section fills it; flags win.
struct SlurmResources {
  std::string partition;  // --partition=debug
  std::string time;       // --time=00:30:00
  std::string mem;        // --mem=1G (per node, i.e. per task here)
  std::string account;    // --account=proj42
  int cpus_per_task = 1;  // --cpus-per-task=N (0: not written)
  // Verbatim sbatch options, each one argument "--key=value" (or "--flag"), one #SBATCH line
  // each, after the ones above (so they win). Must start with '-'.
  std::vector<std::string> extra;
};

struct SlurmArray {
  std::string job_name = "vertisim-sweep";  // --job-name
  int shards = 1;                           // --array=1-N; task K runs shard K of N
  SlurmResources resources;
  // <output>/slurm: the script, the job id, the tasks' logs (task-K.log, stdout+stderr) and exit
  // files (task-K.exit). Absolute; no backslash (Slurm's filename patterns would stop working).
  std::filesystem::path slurm_dir;
  // Where each task runs (--chdir and a cd in the script). Absolute.
  std::filesystem::path working_dir;
  // The task's command without --shard: the absolute vertisim path, global options, "sweep",
  // the absolute sweep file, ... The script appends: --shard "$SLURM_ARRAY_TASK_ID/N".
  std::vector<std::string> task_argv;
};

// The job script for `job`: bash, #SBATCH lines (quoted for sbatch's own parser), then the task
// command (each argument quoted for bash; spaces, quotes, $, `, \, newlines are safe), then its
// exit code written to <slurm_dir>/task-$SLURM_ARRAY_TASK_ID.exit (via a temporary file and a
// rename, so a reader never sees a partial one). The task exits with the command's code.
// Deterministic: the same job gives the same text, byte for byte. Throws std::invalid_argument
// for shards < 1, an empty argv, relative folders, a backslash in slurm_dir, a newline in any
// #SBATCH value or an extra option not starting with '-'.
std::string sbatch_script(const SlurmArray& job);

// Quoting used by sbatch_script, exposed for tests and messages. shell_quote: one bash word
// (as is when it only has [A-Za-z0-9_@%+=:,./-], else single-quoted with '\'' for a quote).
// sbatch_quote: one argument of an #SBATCH line (as is when safe, else double-quoted with \ before
// " and \); sbatch strips quotes and backslashes, and an unquoted # would start a comment.
std::string shell_quote(std::string_view word);
std::string sbatch_quote(std::string_view word);

// The programs used, and a time limit for each call (a controller that does not answer makes
// sbatch retry for a long time). Names are searched on PATH.
struct SlurmTools {
  std::string sbatch = "sbatch";
  std::string squeue = "squeue";
  std::string scontrol = "scontrol";
  std::string sacct = "sacct";
  double command_timeout_s = 120;
};

// Submits a job script with `sbatch --parsable SCRIPT` and returns the job id (the part before
// any ";cluster"). Throws SlurmError with sbatch's stderr and a hint (sbatch not on PATH:
// install Slurm's client tools or run on a login node; cannot reach the controller: check
// SLURM_CONF and slurmctld; invalid partition/account/time: check the sweep's slurm section).
std::string submit(const std::filesystem::path& script, const SlurmTools& tools = {});

struct SubmittedArray {
  std::string job_id;
  std::filesystem::path script;   // <slurm_dir>/sweep.sbatch
  std::filesystem::path id_file;  // <slurm_dir>/job-id (the id and a newline)
};

// Creates slurm_dir, removes the exit files of an earlier submission (task-*.exit), writes the
// script (sbatch_script, mode 0755), submits it and writes the job id file.
SubmittedArray submit_array(const SlurmArray& job, const SlurmTools& tools = {});

// One array task's end, as wait_for_array found it.
struct TaskOutcome {
  int task = 0;  // the array index = the shard, 1-based
  // Slurm's state (COMPLETED, FAILED, CANCELLED, TIMEOUT, OUT_OF_MEMORY, NODE_FAIL, ...),
  // when neither squeue, scontrol nor sacct knew the task any more: COMPLETED/FAILED from the
  // exit file's code if there is one, else "UNKNOWN". After a timeout: the last state seen
  // (PENDING, RUNNING, ...).
  std::string state = "UNKNOWN";
  std::optional<int> exit_code;  // the task command's exit code: exit file, else scontrol/sacct
  std::string reason;            // Slurm's reason for a pending/failed task, when it gave one
  std::filesystem::path log;     // <slurm_dir>/task-K.log
  bool exit_file = false;        // exit_code came from the task's exit file

  // The command ran and exited with 0.
  bool succeeded() const { return exit_code && *exit_code == 0; }
};

struct ArrayOutcome {
  std::string job_id;
  std::vector<TaskOutcome> tasks;  // tasks 1..shards, in order
  bool timed_out = false;  // WaitOptions::timeout passed first: some tasks may still run (not
                           // cancelled); their state is the last one seen
  double wall_s = 0;       // time spent waiting

  bool all_succeeded() const;
  std::vector<int> failed_tasks() const;  // the tasks that did not succeed
};

// One line for a task: "task 2: COMPLETED, exit 0", "task 3: FAILED, exit 1 (log: ...)",
// "task 1: TIMEOUT, no exit code (killed by Slurm; log: ...)".
std::string describe(const TaskOutcome& task);

// Counts after each poll, for progress lines such as "slurm job 42: 1 pending, 2 running, 5/8
// done".
struct ArrayProgress {
  std::string job_id;
  int shards = 0;
  int pending = 0;   // PENDING, CONFIGURING, REQUEUED, SUSPENDED, ... (not started or paused)
  int running = 0;   // RUNNING, COMPLETING
  int finished = 0;  // left the queue or reached a final state
  std::string pending_reason;  // the reason of the first pending task (e.g. Resources, Priority)
  double elapsed_s = 0;
};

struct WaitOptions {
  std::chrono::milliseconds poll_interval{5000};
  std::chrono::milliseconds timeout{0};  // 0: wait as long as it takes
  // Called after every poll (on the caller's thread); an exception from it propagates.
  std::function<void(const ArrayProgress&)> progress;
  // squeue/scontrol failing this many polls in a row (controller down) is a SlurmError.
  int max_query_failures = 12;
  SlurmTools tools;
};

// Polls `squeue -h -r -t all -j JOB -o "%K|%T|%r"` every poll_interval until no task of the
// array is pending or running (or the job has left the queue), then reads each task's exit file
// in slurm_dir and, for tasks without one, asks scontrol and then sacct. Returns one outcome per
// task 1..shards. Throws SlurmError when the queue cannot be read max_query_failures times in a
// row.
ArrayOutcome wait_for_array(const std::string& job_id, int shards,
                            const std::filesystem::path& slurm_dir,
                            const WaitOptions& options = {});

// The output of a finished external command (exposed for tests).
struct CommandResult {
  int exit_code = -1;      // -1: did not exit normally (signal, timeout) or did not start
  int signal = 0;          // the signal that ended it
  bool started = false;    // false: spawn failed, see spawn_error
  bool timed_out = false;  // killed (SIGKILL) at the time limit
  int spawn_error = 0;     // errno of posix_spawnp (ENOENT: not on PATH)
  std::string out;         // stdout
  std::string err;         // stderr
};

// Runs argv (argv[0] searched on PATH) with stdin /dev/null, capturing stdout and stderr; kills
// it with SIGKILL after timeout_s (0: no limit).
CommandResult run_command(const std::vector<std::string>& argv, double timeout_s);

}  // namespace vertisim::app::slurm
