#pragma once
// A pool of child processes, shared by `vertisim study` (each MILP solve is its own
// `vertisim plan ...` process because CBC is not thread-safe) and `vertisim sweep` (one process
// per simulation run). POSIX/Linux only.
//
// What the pool promises:
//  - Jobs start in the order given, at most `PoolOptions::jobs` at a time; results come back in
//    the order of the jobs, whatever order they finished in.
//  - Each child runs in its own process group with stdin = /dev/null and stdout+stderr = its log
//    file, the signal mask emptied and only stdin/stdout/stderr open (other descriptors are not
//    inherited). A job *is* its process group: timeouts and cancellation signal the whole group,
//    and when the job's main process ends, anything it left running in its group is SIGKILLed.
//    (Processes that leave the group with setsid/setpgid are out of the pool's reach.)
//  - If the pool's process dies (even by SIGKILL), its direct children get SIGKILL
//    (PR_SET_PDEATHSIG), so a crashed `vertisim study` does not leave solvers running.
//  - No zombies, no orphans: when run_all returns or throws (e.g. the ProcessDone callback
//    threw), every child it started has been terminated if need be and reaped.
//  - Only the pool's own children are waited for (waitpid on their pids, never waitpid(-1)).
//
// Signals. While run_all runs, the pool installs process-wide handlers for SIGINT, SIGTERM and
// SIGCHLD (a signal whose disposition was SIG_IGN when run_all began stays ignored: that is how
// a non-interactive shell starts background jobs) and restores the previous dispositions before
// returning. Consequences for the caller:
//  - Ctrl-C / SIGTERM during run_all do not end the process: the pool stops starting jobs,
//    sends SIGTERM to every running job (SIGKILL after `kill_grace_s`; a second SIGINT/SIGTERM
//    escalates to SIGKILL at once), waits for them, and returns with interrupted() true. The
//    signal is not re-raised: the caller puts its files in order and exits with
//    128 + interrupt_signal() (130 for SIGINT, 143 for SIGTERM).
//  - Children are in their own process groups, so a terminal's Ctrl-C reaches only the pool,
//    which then terminates them itself.
//  - Other threads of the process may see EINTR from calls that SA_RESTART does not restart
//    (poll, nanosleep, ...) when a child exits. Only one run_all may be active in the process at
//    a time (the handlers are process-wide); a second concurrent call throws std::logic_error.
//  - Signal handling needs a little global state in process_pool.cpp: the wake-up pipe
//    (created on first use and kept open, close-on-exec, for the process's lifetime: two
//    descriptors), the signal counter and the "active" flag. Nothing else is global.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace vertisim::app {

struct ProcessJob {
  std::string id;                 // the caller's name for the job, e.g. "plan d080 c3"
  std::vector<std::string> argv;  // argv[0] is the program path (execv: no PATH search)
  // The child's stdout+stderr (created/truncated; the directory must exist; a relative path is
  // relative to the caller's working directory, not to working_dir). Empty: /dev/null.
  std::filesystem::path log_file;
  std::filesystem::path working_dir;  // empty: inherit
  // 0: none. Else the pool sends SIGTERM to the job's group at the limit, SIGKILL
  // PoolOptions::kill_grace_s later.
  double time_limit_s = 0;
};

enum class ProcessOutcome {
  exited,           // ended by itself: see exit_code
  signalled,        // killed by a signal the pool did not send: see signal
  timed_out,        // the pool killed it at its time limit (signal: the one that ended it)
  not_started,      // never started because run_all was interrupted first
  cancelled,        // was running when run_all was interrupted, and the pool terminated it
  failed_to_start,  // could not be started: log file, fork, working_dir or exec failed;
                    // last_error_line says why (exec failure: exit_code 127, message in the log)
};

struct ProcessResult {
  std::string id;
  ProcessOutcome outcome = ProcessOutcome::not_started;
  int exit_code = -1;  // when the process exited (also for timed_out/cancelled if it did), else -1
  int signal = 0;      // the signal that ended it, else 0
  double wall_s = 0;   // from fork to reaping
  double time_limit_s = 0;  // the job's limit, for messages
  // The last non-empty line of the log that contains "error" (case-insensitive), with the
  // indented lines that follow it (an error's findings) joined by "; ", else the last non-empty
  // line; only the last 256 KiB of the log are read. For failed_to_start: the reason.
  // Meant for messages like "run d080 failed: <line>".
  std::string last_error_line;

  // exited with 0.
  bool succeeded() const { return outcome == ProcessOutcome::exited && exit_code == 0; }
};

struct PoolOptions {
  unsigned jobs = 0;          // at most this many children at once; 0: hardware_concurrency
  double kill_grace_s = 5.0;  // SIGTERM → SIGKILL delay for timeouts and interruption
};

// Called on run_all's thread, once per job that was started or failed to start (not for
// not_started jobs), in completion order; `done` counts the calls so far, `total` is the number
// of jobs. If it throws, run_all terminates and reaps the running children and rethrows.
using ProcessDone =
    std::function<void(const ProcessResult& result, std::size_t done, std::size_t total)>;

class ProcessPool {
 public:
  explicit ProcessPool(PoolOptions options = {});

  // Runs every job (see the header comment for the guarantees) and returns one result per job,
  // in the order of `jobs`. Throws std::invalid_argument (before starting anything) if a job has
  // an empty argv, std::logic_error if another run_all is active, std::system_error if the
  // pool's own set-up fails. A job that cannot be started is a result (failed_to_start), not an
  // exception. Call from one thread; the pool starts no threads.
  std::vector<ProcessResult> run_all(const std::vector<ProcessJob>& jobs,
                                     const ProcessDone& done = {});

  // Whether the last run_all was interrupted by SIGINT/SIGTERM, and by which signal (0: none).
  bool interrupted() const { return interrupt_signal_ != 0; }
  int interrupt_signal() const { return interrupt_signal_; }

  unsigned jobs() const { return jobs_; }

 private:
  unsigned jobs_;
  double kill_grace_s_;
  int interrupt_signal_ = 0;
};

// "exited with 1", "killed by signal 11 (Segmentation fault)", "timed out after 12.0 s",
// "cancelled", "not started", "could not start: cannot execute '/x': No such file or directory".
std::string describe(const ProcessResult& result);

// The line ProcessResult::last_error_line would hold for a log with this content.
std::string last_error_line(std::string_view log_text);

}  // namespace vertisim::app
