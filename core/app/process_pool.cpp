#include "app/process_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace vertisim::app {

namespace {

using Clock = std::chrono::steady_clock;

// ---- Signal handling: the only global state ------------------------------------------------
//
// Waiting is event-driven with a self-pipe: the handlers for SIGCHLD, SIGINT and SIGTERM write a
// byte to it and run_all poll()s its read end with a timeout up to the next deadline. Unlike
// sigtimedwait/signalfd this does not require SIGCHLD to be blocked in every thread of the process
// (which a library cannot ensure), because the handler may run on any thread. The poll timeout is
// capped at kSafetyPoll so that even a lost wake-up (e.g. all threads blocking SIGCHLD) only
// delays reaping a little.
//
// The pipe is created once and never closed: closing it could race with a handler that is still
// running on another thread and would then write into whatever file reused the descriptor.
int g_wake_read = -1;
std::atomic<int> g_wake_write{-1};
std::atomic<int> g_signal_count{0};  // SIGINT/SIGTERM received during the active run_all
std::atomic<int> g_last_signal{0};
std::atomic<bool> g_active{false};  // one run_all at a time: the handlers are process-wide
static_assert(std::atomic<int>::is_always_lock_free, "used from a signal handler");

constexpr auto kSafetyPoll = std::chrono::milliseconds(250);
constexpr std::size_t kLogTailBytes = 256 * 1024;
constexpr int kHandledSignals[] = {SIGCHLD, SIGINT, SIGTERM};

void on_signal(int sig) {
  const int saved_errno = errno;
  if (sig != SIGCHLD) {
    g_last_signal.store(sig);
    g_signal_count.fetch_add(1);
  }
  const int fd = g_wake_write.load();
  if (fd >= 0) {
    const char byte = 0;
    [[maybe_unused]] const ssize_t n = ::write(fd, &byte, 1);  // full pipe: already awake
  }
  errno = saved_errno;
}

std::string error_text(int err) {
  return std::generic_category().message(err);  // thread-safe, unlike strerror
}

[[noreturn]] void throw_errno(const char* what) {
  throw std::system_error(errno, std::generic_category(), what);
}

// Installs the handlers for the duration of one run_all and restores the old dispositions.
class SignalScope {
 public:
  SignalScope() {
    if (g_active.exchange(true))
      throw std::logic_error("ProcessPool::run_all: another run_all is active in this process");
    try {
      if (g_wake_read < 0) {
        int fds[2];
        if (::pipe2(fds, O_CLOEXEC | O_NONBLOCK) != 0) throw_errno("process pool: pipe2");
        g_wake_read = fds[0];
        g_wake_write.store(fds[1]);
      }
      drain();
      g_signal_count.store(0);
      g_last_signal.store(0);
      struct sigaction action {};
      action.sa_handler = on_signal;
      sigfillset(&action.sa_mask);  // handlers do not nest
      for (std::size_t i = 0; i < std::size(kHandledSignals); ++i) {
        const int sig = kHandledSignals[i];
        if (::sigaction(sig, nullptr, &old_[i]) != 0) throw_errno("process pool: sigaction");
        // SIGCHLD is always caught (SIG_IGN would make the kernel reap our children). An ignored
        // SIGINT/SIGTERM stays ignored, the convention for background jobs.
        if (sig != SIGCHLD && old_[i].sa_handler == SIG_IGN) continue;
        action.sa_flags = SA_RESTART | (sig == SIGCHLD ? SA_NOCLDSTOP : 0);
        if (::sigaction(sig, &action, nullptr) != 0) throw_errno("process pool: sigaction");
        installed_[i] = true;
      }
    } catch (...) {
      restore();
      throw;
    }
  }
  ~SignalScope() { restore(); }
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

  // Whether the child must reset `sig` to SIG_DFL (our handler must not run there before exec).
  bool installed(int sig) const {
    for (std::size_t i = 0; i < std::size(kHandledSignals); ++i)
      if (kHandledSignals[i] == sig) return installed_[i];
    return false;
  }

  static void drain() {
    char buffer[256];
    while (::read(g_wake_read, buffer, sizeof buffer) > 0) {
    }
  }

  // Sleeps until a signal arrives or `timeout` passes.
  static void wait(Clock::duration timeout) {
    const auto ms = std::chrono::ceil<std::chrono::milliseconds>(
        std::clamp<Clock::duration>(timeout, Clock::duration::zero(), kSafetyPoll));
    pollfd p{g_wake_read, POLLIN, 0};
    ::poll(&p, 1, static_cast<int>(ms.count()));  // EINTR is just a wake-up
  }

 private:
  void restore() noexcept {
    for (std::size_t i = 0; i < std::size(kHandledSignals); ++i) {
      if (installed_[i]) ::sigaction(kHandledSignals[i], &old_[i], nullptr);
      installed_[i] = false;
    }
    g_active.store(false);
  }

  struct sigaction old_[std::size(kHandledSignals)]{};
  bool installed_[std::size(kHandledSignals)] = {};
};

// ---- Small helpers -------------------------------------------------------------------------

class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

Clock::duration seconds(double s) {
  s = std::clamp(s, 0.0, 1e9);  // ~31 years: no overflow
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

pid_t wait_blocking(pid_t pid, int* status) {
  pid_t r;
  do r = ::waitpid(pid, status, 0);
  while (r < 0 && errno == EINTR);
  return r;
}

// SIGTERM to the whole group, and SIGCONT so that a stopped job can act on it.
void terminate_group(pid_t pid) {
  ::kill(-pid, SIGTERM);
  ::kill(-pid, SIGCONT);
}

std::string read_log_tail(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size <= 0) return {};
  const std::streamoff start =
      size > static_cast<std::streamoff>(kLogTailBytes) ? size - kLogTailBytes : 0;
  in.seekg(start);
  std::string text(static_cast<std::size_t>(size - start), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (start > 0) {  // drop the partial first line
    const auto newline = text.find('\n');
    text.erase(0, newline == std::string::npos ? text.size() : newline + 1);
  }
  return text;
}

// ---- The child side of fork ------------------------------------------------------------------
//
// Between fork and exec only async-signal-safe calls are made (the caller may have threads), so
// everything is prepared in the parent. Failures are sent to the parent through a close-on-exec
// pipe: EOF on it means exec succeeded.

enum class ChildStage : int { redirect, working_dir, exec };
struct ChildFailure {
  ChildStage stage;
  int error;
};

struct ChildSetup {
  char* const* argv;
  const char* working_dir;  // nullptr: inherit
  int log_fd;
  int null_fd;
  int report_fd;
  pid_t parent;
  int max_fd;  // for the close() fallback on kernels without close_range
  const SignalScope* signals;
};

[[noreturn]] void fail_in_child(int report_fd, ChildStage stage, int error) {
  const ChildFailure failure{stage, error};
  [[maybe_unused]] const ssize_t n = ::write(report_fd, &failure, sizeof failure);
  ::_exit(127);
}

[[noreturn]] void run_child(const ChildSetup& s) {
  ::setpgid(0, 0);
  // Die with the pool. Safe because the forking thread stays inside run_all while children
  // exist (PDEATHSIG follows the thread, not the process).
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != s.parent) ::_exit(127);  // the pool died before prctl

  for (const int sig : kHandledSignals) {
    if (!s.signals->installed(sig)) continue;
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    ::sigaction(sig, &dfl, nullptr);
  }
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);  // the pool's SIGTERM must reach the child

  // Move our descriptors above 2 first, so that the dup2 calls below cannot clobber them.
  const int report = ::fcntl(s.report_fd, F_DUPFD_CLOEXEC, 3);
  if (report < 0) ::_exit(127);
  const int log = ::fcntl(s.log_fd, F_DUPFD_CLOEXEC, 3);
  const int null = ::fcntl(s.null_fd, F_DUPFD_CLOEXEC, 3);
  if (log < 0 || null < 0 || ::dup2(null, STDIN_FILENO) < 0 || ::dup2(log, STDOUT_FILENO) < 0 ||
      ::dup2(log, STDERR_FILENO) < 0)
    fail_in_child(report, ChildStage::redirect, errno);
  // Nothing but 0, 1, 2 reaches the program (the caller's other descriptors, e.g. a database,
  // may lack O_CLOEXEC). `report` is close-on-exec already.
  if (::close_range(3, ~0U, CLOSE_RANGE_CLOEXEC) != 0) {
    for (int fd = 3; fd < s.max_fd; ++fd)
      if (fd != report) ::close(fd);
  }

  if (s.working_dir != nullptr && ::chdir(s.working_dir) != 0)
    fail_in_child(report, ChildStage::working_dir, errno);
  ::execv(s.argv[0], s.argv);
  fail_in_child(report, ChildStage::exec, errno);
}

// ---- One run_all ---------------------------------------------------------------------------

struct Running {
  std::size_t index;
  pid_t pid;
  Clock::time_point started;
  std::optional<Clock::time_point> deadline;  // time limit; reset once SIGTERM was sent
  std::optional<Clock::time_point> kill_at;   // SIGKILL due; reset once sent
  bool timed_out = false;
  bool cancelled = false;
};

class Run {
 public:
  Run(const std::vector<ProcessJob>& jobs, std::vector<ProcessResult>& results,
      const ProcessDone& done, unsigned limit, double grace_s, const SignalScope& signals)
      : jobs_(jobs),
        results_(results),
        done_(done),
        limit_(limit),
        grace_(seconds(grace_s)),
        signals_(signals) {
    const long open_max = ::sysconf(_SC_OPEN_MAX);
    max_fd_ = open_max > 0 ? static_cast<int>(std::min<long>(open_max, 65536)) : 1024;
  }

  // Exception path (the callback or an allocation threw): terminate and reap, no callbacks.
  ~Run() {
    if (!running_.empty()) abandon();
  }
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  void run() {
    std::size_t next = 0;
    int signals_seen = 0;
    bool stopping = false;
    for (;;) {
      // Drain first, then look at the state: a signal after this point wakes the poll below.
      SignalScope::drain();
      if (const int count = g_signal_count.load(); count != signals_seen) {
        signals_seen = count;
        if (!stopping) {
          stopping = true;
          interrupt_signal_ = g_last_signal.load();
          reap(true);  // jobs that already ended keep their real outcome
          cancel_all();
        }
        if (count >= 2)  // a second signal (possibly seen together with the first): kill now
          for (const Running& r : running_) ::kill(-r.pid, SIGKILL);
      }
      reap(true);
      while (!stopping && running_.size() < limit_ && next < jobs_.size()) start(next++);
      if (running_.empty() && (stopping || next == jobs_.size())) break;
      SignalScope::wait(enforce_deadlines(Clock::now()));
    }
  }

  int interrupt_signal() const { return interrupt_signal_; }

 private:
  void start(std::size_t index) {
    const ProcessJob& job = jobs_[index];
    ProcessResult& result = results_[index];
    const auto started = Clock::now();
    auto fail = [&](std::string why) {
      result.outcome = ProcessOutcome::failed_to_start;
      result.last_error_line = std::move(why);
      result.wall_s = seconds_between(started, Clock::now());
      report(result);
    };

    std::vector<char*> argv;
    argv.reserve(job.argv.size() + 1);
    for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);

    const char* log_path = job.log_file.empty() ? "/dev/null" : job.log_file.c_str();
    Fd log(::open(log_path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
    if (log.get() < 0)
      return fail("cannot open log file '" + job.log_file.string() + "': " + error_text(errno));
    Fd null(::open("/dev/null", O_RDONLY | O_CLOEXEC));
    if (null.get() < 0) return fail("cannot open /dev/null: " + error_text(errno));
    int report_pipe[2];
    if (::pipe2(report_pipe, O_CLOEXEC) != 0)
      return fail("cannot create a pipe: " + error_text(errno));
    Fd report_read(report_pipe[0]);
    Fd report_write(report_pipe[1]);

    const ChildSetup setup{argv.data(),
                           job.working_dir.empty() ? nullptr : job.working_dir.c_str(),
                           log.get(),
                           null.get(),
                           report_write.get(),
                           ::getpid(),
                           max_fd_,
                           &signals_};
    // Block signals across fork so that no handler of ours runs in the child before it has reset
    // the dispositions; the child then empties its mask.
    sigset_t all, old;
    sigfillset(&all);
    ::pthread_sigmask(SIG_BLOCK, &all, &old);
    const pid_t pid = ::fork();
    if (pid == 0) run_child(setup);
    const int fork_errno = errno;
    ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
    if (pid < 0) return fail("cannot fork: " + error_text(fork_errno));
    ::setpgid(pid, pid);  // also here, so the group exists before we might signal it
    report_write.reset();

    ChildFailure failure{};
    ssize_t n;
    do n = ::read(report_read.get(), &failure, sizeof failure);
    while (n < 0 && errno == EINTR);
    if (n == static_cast<ssize_t>(sizeof failure)) {  // the child did not reach the program
      std::string why;
      switch (failure.stage) {
        case ChildStage::redirect: why = "cannot redirect output to the log: "; break;
        case ChildStage::working_dir:
          why = "cannot change to working directory '" + job.working_dir.string() + "': ";
          break;
        case ChildStage::exec: why = "cannot execute '" + job.argv[0] + "': "; break;
      }
      why += error_text(failure.error);
      const std::string line = "error: " + why + "\n";
      [[maybe_unused]] const ssize_t w = ::write(log.get(), line.data(), line.size());
      int status = 0;
      if (wait_blocking(pid, &status) == pid && WIFEXITED(status))
        result.exit_code = WEXITSTATUS(status);
      return fail(std::move(why));
    }

    Running r{index, pid, started, std::nullopt, std::nullopt};
    if (job.time_limit_s > 0) r.deadline = started + seconds(job.time_limit_s);
    running_.push_back(r);
  }

  // Reaps every job whose main process has ended; with `report`, records and reports it.
  void reap(bool report_results) {
    for (auto it = running_.begin(); it != running_.end();) {
      siginfo_t info{};
      // WNOWAIT: look without reaping, so the zombie keeps the process group id reserved while
      // we SIGKILL whatever the job left running in its group.
      const int rc =
          ::waitid(P_PID, static_cast<id_t>(it->pid), &info, WEXITED | WNOHANG | WNOWAIT);
      if (rc == 0 && info.si_pid == 0) {
        ++it;
        continue;
      }
      if (rc == 0) ::kill(-it->pid, SIGKILL);
      int status = 0;
      const bool reaped = wait_blocking(it->pid, &status) == it->pid;
      const Running r = *it;
      it = running_.erase(it);
      if (report_results) finish(r, reaped, status);
    }
  }

  void finish(const Running& r, bool reaped, int status) {
    ProcessResult& result = results_[r.index];
    result.wall_s = seconds_between(r.started, Clock::now());
    if (!reaped) {  // someone else in the process waited for our child
      result.outcome = ProcessOutcome::exited;
      result.last_error_line = "the process was reaped outside the pool; exit status unknown";
      report(result);
      return;
    }
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
    result.outcome = r.timed_out           ? ProcessOutcome::timed_out
                     : r.cancelled         ? ProcessOutcome::cancelled
                     : WIFSIGNALED(status) ? ProcessOutcome::signalled
                                           : ProcessOutcome::exited;
    const ProcessJob& job = jobs_[r.index];
    if (!job.log_file.empty())
      result.last_error_line = last_error_line(read_log_tail(job.log_file));
    report(result);
  }

  void report(const ProcessResult& result) {
    ++done_count_;
    if (done_) done_(result, done_count_, jobs_.size());
  }

  void cancel_all() {
    const auto now = Clock::now();
    for (Running& r : running_) {
      if (r.timed_out) continue;  // already being terminated, and stays timed_out
      r.cancelled = true;
      r.deadline.reset();
      terminate_group(r.pid);
      r.kill_at = now + grace_;
    }
  }

  // Sends the signals that are due; returns how long until the next one is.
  Clock::duration enforce_deadlines(Clock::time_point now) {
    Clock::time_point next = now + kSafetyPoll;
    for (Running& r : running_) {
      if (r.deadline && now >= *r.deadline) {
        r.deadline.reset();
        r.timed_out = true;
        terminate_group(r.pid);
        r.kill_at = now + grace_;
      }
      if (r.kill_at && now >= *r.kill_at) {
        r.kill_at.reset();
        ::kill(-r.pid, SIGKILL);
      }
      if (r.deadline) next = std::min(next, *r.deadline);
      if (r.kill_at) next = std::min(next, *r.kill_at);
    }
    return next - now;
  }

  void abandon() noexcept {
    for (const Running& r : running_) terminate_group(r.pid);
    const auto kill_at = Clock::now() + grace_;
    const int signals_seen = g_signal_count.load();
    for (;;) {
      SignalScope::drain();
      reap(false);
      const auto now = Clock::now();
      if (running_.empty() || now >= kill_at || g_signal_count.load() != signals_seen) break;
      SignalScope::wait(kill_at - now);
    }
    for (const Running& r : running_) ::kill(-r.pid, SIGKILL);
    for (const Running& r : running_) {
      int status;
      wait_blocking(r.pid, &status);
    }
    running_.clear();
  }

  const std::vector<ProcessJob>& jobs_;
  std::vector<ProcessResult>& results_;
  const ProcessDone& done_;
  const std::size_t limit_;
  const Clock::duration grace_;
  const SignalScope& signals_;
  int max_fd_ = 1024;
  std::vector<Running> running_;
  std::size_t done_count_ = 0;
  int interrupt_signal_ = 0;
};

bool contains_error(std::string_view line) {
  constexpr std::string_view kWord = "error";
  if (line.size() < kWord.size()) return false;
  for (std::size_t i = 0; i + kWord.size() <= line.size(); ++i) {
    bool match = true;
    for (std::size_t k = 0; k < kWord.size() && match; ++k)
      match = std::tolower(static_cast<unsigned char>(line[i + k])) == kWord[k];
    if (match) return true;
  }
  return false;
}

}  // namespace

ProcessPool::ProcessPool(PoolOptions options)
    : jobs_(options.jobs != 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency())),
      kill_grace_s_(std::max(0.0, options.kill_grace_s)) {}

std::vector<ProcessResult> ProcessPool::run_all(const std::vector<ProcessJob>& jobs,
                                                const ProcessDone& done) {
  for (const ProcessJob& job : jobs)
    if (job.argv.empty() || job.argv[0].empty())
      throw std::invalid_argument("ProcessPool: job '" + job.id + "' has no program");
  interrupt_signal_ = 0;
  std::vector<ProcessResult> results(jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    results[i].id = jobs[i].id;
    results[i].time_limit_s = std::max(0.0, jobs[i].time_limit_s);
  }
  if (jobs.empty()) return results;

  const SignalScope signals;  // destroyed after `run`, so SIGCHLD keeps waking its cleanup
  Run run(jobs, results, done, jobs_, kill_grace_s_, signals);
  run.run();
  interrupt_signal_ = run.interrupt_signal();
  return results;
}

std::string describe(const ProcessResult& r) {
  char buffer[64];
  switch (r.outcome) {
    case ProcessOutcome::exited:
      if (r.exit_code < 0) return "ended with unknown status";
      return "exited with " + std::to_string(r.exit_code);
    case ProcessOutcome::signalled: {
      const char* what = ::sigdescr_np(r.signal);
      return "killed by signal " + std::to_string(r.signal) + " (" +
             (what != nullptr ? what : "unknown signal") + ")";
    }
    case ProcessOutcome::timed_out:
      std::snprintf(buffer, sizeof buffer, "timed out after %.1f s",
                    r.time_limit_s > 0 ? r.time_limit_s : r.wall_s);
      return buffer;
    case ProcessOutcome::not_started: return "not started";
    case ProcessOutcome::cancelled: return "cancelled";
    case ProcessOutcome::failed_to_start: return "could not start: " + r.last_error_line;
  }
  return "unknown outcome";
}

std::string last_error_line(std::string_view text) {
  std::string_view last;
  std::string last_error;
  bool continuing = false;  // the lines after an error line that are indented belong to it
  while (!text.empty()) {
    const auto newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    const auto first = line.find_first_not_of(" \t\r\f\v");
    if (first == std::string_view::npos) continue;
    const bool indented = first > 0;
    line = line.substr(first, line.find_last_not_of(" \t\r\f\v") - first + 1);
    last = line;
    if (contains_error(line) && !(continuing && indented)) {
      last_error = line;
      continuing = true;
    } else if (continuing && indented && last_error.size() < 4096) {
      last_error += (last_error.back() == ':' ? " " : "; ") + std::string(line);
    } else {
      continuing = false;
    }
  }
  return last_error.empty() ? std::string(last) : last_error;
}

}  // namespace vertisim::app
