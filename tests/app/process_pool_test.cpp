// Tests of the process pool with /bin/sh children. They assert behaviour, never speed: where
// children must overlap they wait for each other through marker files, a child that must be
// stopped sleeps far longer than any bound (kLongSleep), and the bounds (kHungS) are only there
// to end a test whose pool hangs, so machine load does not matter.
#include "app/process_pool.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "temp_folder.hpp"

namespace {

namespace fs = std::filesystem;
using vertisim::app::describe;
using vertisim::app::PoolOptions;
using vertisim::app::ProcessJob;
using vertisim::app::ProcessOutcome;
using vertisim::app::ProcessPool;
using vertisim::app::ProcessResult;
using Clock = std::chrono::steady_clock;
using test_support::read_file;

// What a passing test needs is at most about 1 s: time limits and grace periods of 0.3-1 s, the
// one `sleep 1` below, and a few shells starting. Only a hung pool or a hung machine takes kHungS.
constexpr double kHungS = 120.0;
// A job that only the pool may end: it sleeps well past kHungS, so a pool that fails to stop it
// cannot pass the bound by the job ending on its own.
const std::string kLongSleep = "sleep 600";

// A temporary folder whose `/` gives paths as strings, for shell command lines.
struct TempDir : test_support::TempFolder {
  TempDir() : TempFolder("pool") {}
  std::string operator/(const std::string& name) const { return (path() / name).string(); }
};

ProcessJob sh(std::string id, std::string script, fs::path log = {}) {
  ProcessJob job;
  job.id = std::move(id);
  job.argv = {"/bin/sh", "-c", std::move(script)};
  job.log_file = std::move(log);
  return job;
}

pid_t read_pid(const fs::path& path) {
  return static_cast<pid_t>(std::stol(read_file(path)));
}

template <class Predicate>
bool eventually(Predicate predicate) {
  const auto until = Clock::now() + std::chrono::duration<double>(kHungS);
  while (!predicate()) {
    if (Clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

// A direct child of ours: the pool must have reaped it, so the pid no longer exists.
bool reaped(pid_t pid) {
  return ::kill(pid, 0) == -1 && errno == ESRCH;
}

// A grandchild is reparented when its parent dies and reaped by init (or not, in a container
// whose pid 1 does not reap): dead means gone or a zombie.
bool dead(pid_t pid) {
  if (::kill(pid, 0) == -1 && errno == ESRCH) return true;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;
  const auto paren = line.rfind(')');
  return paren != std::string::npos && paren + 2 < line.size() && line[paren + 2] == 'Z';
}

// No child of this process is left, neither running nor a zombie.
bool no_children() {
  return ::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD;
}

std::atomic<int> g_test_handler_calls{0};
void test_handler(int) {
  g_test_handler_calls.fetch_add(1);
}

// Installs test_handler for `sig` for the test's duration: a stray signal cannot kill gtest,
// and we can check that the pool put it back.
class TestHandler {
 public:
  explicit TestHandler(int sig) : sig_(sig) {
    struct sigaction action {};
    action.sa_handler = test_handler;
    sigemptyset(&action.sa_mask);
    sigaction(sig_, &action, &old_);
    g_test_handler_calls.store(0);
  }
  ~TestHandler() { sigaction(sig_, &old_, nullptr); }
  bool still_installed() const {
    struct sigaction now {};
    sigaction(sig_, nullptr, &now);
    return now.sa_handler == test_handler;
  }

 private:
  int sig_;
  struct sigaction old_ {};
};

TEST(ProcessPool, ExitCodesInJobOrderCallbackInCompletionOrder) {
  TempDir dir;
  // The slow job finishes last: it waits for the others' markers.
  const std::vector<ProcessJob> jobs = {
      sh("slow", "while [ ! -e " + dir / "b" + " ] || [ ! -e " + dir / "c" +
                     " ]; do sleep 0.05; done; exit 3"),
      sh("b", "touch " + dir / "b" + "; exit 0"),
      sh("c", "touch " + dir / "c" + "; exit 1"),
  };
  std::vector<std::string> order;
  std::vector<std::size_t> counts;
  const auto caller = std::this_thread::get_id();
  ProcessPool pool(PoolOptions{3});
  const auto results =
      pool.run_all(jobs, [&](const ProcessResult& r, std::size_t done, std::size_t total) {
        EXPECT_EQ(std::this_thread::get_id(), caller);
        EXPECT_EQ(total, 3u);
        order.push_back(r.id);
        counts.push_back(done);
      });
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0].id, "slow");
  EXPECT_EQ(results[1].id, "b");
  EXPECT_EQ(results[2].id, "c");
  for (const auto& r : results) EXPECT_EQ(r.outcome, ProcessOutcome::exited) << r.id;
  EXPECT_EQ(results[0].exit_code, 3);
  EXPECT_EQ(results[1].exit_code, 0);
  EXPECT_EQ(results[2].exit_code, 1);
  EXPECT_TRUE(results[1].succeeded());
  EXPECT_FALSE(results[2].succeeded());
  EXPECT_EQ(describe(results[2]), "exited with 1");
  ASSERT_EQ(order.size(), 3u);
  EXPECT_EQ(order.back(), "slow");
  EXPECT_EQ(counts, (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_FALSE(pool.interrupted());
  EXPECT_TRUE(no_children());
}

TEST(ProcessPool, ChildKilledBySignal) {
  ProcessPool pool(PoolOptions{1});
  const auto results = pool.run_all({sh("segv", "kill -SEGV $$")});
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].outcome, ProcessOutcome::signalled);
  EXPECT_EQ(results[0].signal, SIGSEGV);
  EXPECT_EQ(results[0].exit_code, -1);
  EXPECT_EQ(describe(results[0]), "killed by signal 11 (Segmentation fault)");
}

TEST(ProcessPool, MissingProgramIsReportedAndOthersStillRun) {
  TempDir dir;
  ProcessJob missing;
  missing.id = "missing";
  missing.argv = {"/nonexistent/vertisim-no-such-program", "--flag"};
  missing.log_file = dir / "missing.log";
  ProcessPool pool(PoolOptions{2});
  const auto results = pool.run_all({missing, sh("ok", "exit 0")});
  ASSERT_EQ(results.size(), 2u);
  const ProcessResult& r = results[0];
  EXPECT_EQ(r.outcome, ProcessOutcome::failed_to_start);
  EXPECT_EQ(r.exit_code, 127);
  EXPECT_NE(r.last_error_line.find("/nonexistent/vertisim-no-such-program"), std::string::npos)
      << r.last_error_line;
  EXPECT_NE(r.last_error_line.find("No such file or directory"), std::string::npos);
  EXPECT_EQ(describe(r), "could not start: " + r.last_error_line);
  EXPECT_NE(read_file(missing.log_file).find("error: cannot execute"), std::string::npos);
  EXPECT_TRUE(results[1].succeeded());
  EXPECT_TRUE(no_children());
}

TEST(ProcessPool, UnusableLogFileOrWorkingDirectoryFailsToStart) {
  TempDir dir;
  ProcessJob bad_log = sh("bad log", "exit 0", dir / "no-such-dir/x.log");
  ProcessJob bad_dir = sh("bad dir", "exit 0");
  bad_dir.working_dir = dir / "no-such-dir";
  ProcessPool pool(PoolOptions{2});
  const auto results = pool.run_all({bad_log, bad_dir});
  EXPECT_EQ(results[0].outcome, ProcessOutcome::failed_to_start);
  EXPECT_NE(results[0].last_error_line.find("cannot open log file"), std::string::npos);
  EXPECT_EQ(results[1].outcome, ProcessOutcome::failed_to_start);
  EXPECT_NE(results[1].last_error_line.find("cannot change to working directory"),
            std::string::npos)
      << results[1].last_error_line;
  EXPECT_TRUE(no_children());
}

TEST(ProcessPool, EmptyProgramIsACallerError) {
  ProcessPool pool;
  ProcessJob job;
  job.id = "nothing";
  EXPECT_THROW(pool.run_all({job}), std::invalid_argument);
  EXPECT_GE(pool.jobs(), 1u);  // 0 → hardware_concurrency, at least 1
  EXPECT_TRUE(pool.run_all({}).empty());
}

TEST(ProcessPool, LogWorkingDirectoryStdinDescriptorsAndSignalMask) {
  TempDir dir;
  fs::create_directory(dir.path() / "work");
  // Our stdin becomes a pipe whose write end is closed: a child that inherited it would read it
  // to its end at once, and show it as fd 0 (the check below), without any time limit.
  int stdin_pipe[2];
  ASSERT_EQ(::pipe(stdin_pipe), 0);
  ::close(stdin_pipe[1]);
  const int saved_stdin = ::dup(STDIN_FILENO);
  ASSERT_GE(saved_stdin, 0);
  ::dup2(stdin_pipe[0], STDIN_FILENO);
  // A descriptor of ours without O_CLOEXEC must not reach the child.
  const int leaky = ::open("/dev/null", O_RDONLY);
  ASSERT_GE(leaky, 0);
  const int leaked = ::dup2(leaky, 57);
  ASSERT_EQ(leaked, 57);
  // A signal blocked in our thread must not be blocked in the child.
  sigset_t usr1, old_mask;
  sigemptyset(&usr1);
  sigaddset(&usr1, SIGUSR1);
  pthread_sigmask(SIG_BLOCK, &usr1, &old_mask);

  ProcessJob io = sh("io",
                     "pwd; echo to-stderr >&2; cat; echo cat-done; readlink /proc/$$/fd/0; "
                     "if [ -e /proc/$$/fd/57 ]; then echo fd-leaked; else echo fd-clean; fi",
                     dir / "io.log");
  io.working_dir = dir.path() / "work";
  // The mask is read by the exec'd program itself: a shell blocks signals while it waits.
  ProcessJob mask;
  mask.id = "mask";
  mask.argv = {"/bin/grep", "SigBlk", "/proc/self/status"};
  mask.log_file = dir / "mask.log";
  ProcessPool pool(PoolOptions{2});
  const auto results = pool.run_all({io, mask});
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  ::close(leaky);
  ::close(leaked);
  ::dup2(saved_stdin, STDIN_FILENO);
  ::close(saved_stdin);
  ::close(stdin_pipe[0]);

  ASSERT_TRUE(results[0].succeeded()) << describe(results[0]);
  const std::string log = read_file(dir / "io.log");
  EXPECT_NE(log.find(fs::canonical(dir.path() / "work").string() + "\n"), std::string::npos) << log;
  EXPECT_NE(log.find("to-stderr"), std::string::npos);
  EXPECT_NE(log.find("cat-done\n/dev/null\n"), std::string::npos) << log;
  EXPECT_NE(log.find("fd-clean"), std::string::npos) << log;
  ASSERT_TRUE(results[1].succeeded()) << describe(results[1]);
  EXPECT_EQ(read_file(dir / "mask.log"), "SigBlk:\t0000000000000000\n");

  // The log is truncated by a second run.
  const auto again = pool.run_all({sh("again", "echo second", dir / "io.log")});
  EXPECT_EQ(read_file(dir / "io.log"), "second\n");
}

TEST(ProcessPool, JobsLimitIsRespectedAndReached) {
  for (const unsigned limit : {1u, 2u, 3u}) {
    TempDir dir;
    fs::create_directory(dir.path() / "markers");
    const std::string events = dir / "events";
    std::vector<ProcessJob> jobs;
    for (unsigned i = 0; i < 2 * limit + 1; ++i) {
      // "+" at start, "-" at end, appended in real order (O_APPEND, one small write each). Each
      // child waits until `limit` children have started (giving up after 2400 rounds of at
      // least 50 ms, past kHungS, should the pool not start them), so the first `limit` overlap
      // however slow the machine is; more than `limit` never can if the pool is right.
      jobs.push_back(sh("job" + std::to_string(i),
                        "echo + >> " + events + "; mkdir " + dir / "markers/" + std::to_string(i) +
                            "; n=0; while [ $(ls " + dir / "markers" + " | wc -l) -lt " +
                            std::to_string(limit) +
                            " ] && [ $n -lt 2400 ]; do sleep 0.05; n=$((n+1)); done; sleep 0.1; "
                            "echo - >> " +
                            events));
    }
    ProcessPool pool(PoolOptions{limit});
    const auto results = pool.run_all(jobs);
    for (const auto& r : results) EXPECT_TRUE(r.succeeded()) << r.id << ": " << describe(r);
    int running = 0, most = 0, lines = 0;
    std::istringstream in(read_file(events));
    for (std::string line; std::getline(in, line); ++lines) {
      running += line == "+" ? 1 : -1;
      most = std::max(most, running);
    }
    EXPECT_EQ(lines, static_cast<int>(2 * jobs.size()));
    EXPECT_EQ(most, static_cast<int>(limit)) << "jobs limit " << limit;
  }
}

TEST(ProcessPool, TimeLimitTerminatesTheWholeGroup) {
  TempDir dir;
  ProcessJob job = sh("sleeper", kLongSleep + " & echo $! > " + dir / "grandchild" + "; wait");
  job.time_limit_s = 0.5;
  ProcessPool pool(PoolOptions{1});
  const auto start = Clock::now();
  const auto results = pool.run_all({job});
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), kHungS);
  EXPECT_EQ(results[0].outcome, ProcessOutcome::timed_out);
  EXPECT_EQ(results[0].signal, SIGTERM);
  EXPECT_EQ(describe(results[0]), "timed out after 0.5 s");
  EXPECT_TRUE(eventually([&] { return fs::exists(dir / "grandchild"); }));
  const pid_t grandchild = read_pid(dir / "grandchild");
  EXPECT_TRUE(eventually([&] { return dead(grandchild); })) << "sleep " << grandchild;
  EXPECT_TRUE(no_children());
}

TEST(ProcessPool, TimeLimitSignalsEveryProcessOfTheJob) {
  // The shell ignores SIGTERM (set after starting `sleep`, which keeps the default), so only a
  // SIGTERM to the whole group ends `sleep`; `wait $!` then returns 143 and the shell exits with
  // it, long before the grace period (beyond kHungS) would bring SIGKILL.
  ProcessJob job = sh("group", kLongSleep + " & trap '' TERM; wait $!");
  job.time_limit_s = 0.5;
  ProcessPool pool(PoolOptions{1, 2 * kHungS});
  const auto start = Clock::now();
  const auto results = pool.run_all({job});
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), kHungS);
  EXPECT_EQ(results[0].outcome, ProcessOutcome::timed_out);
  EXPECT_EQ(results[0].exit_code, 128 + SIGTERM);
  EXPECT_EQ(results[0].signal, 0);
  EXPECT_TRUE(no_children());
}

TEST(ProcessPool, TimeLimitEscalatesToSigkill) {
  ProcessJob job = sh("stubborn", "trap '' TERM; " + kLongSleep);
  job.time_limit_s = 0.3;
  ProcessPool pool(PoolOptions{1, 0.5});
  const auto start = Clock::now();
  const auto results = pool.run_all({job});
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), kHungS);
  EXPECT_EQ(results[0].outcome, ProcessOutcome::timed_out);
  EXPECT_EQ(results[0].signal, SIGKILL);
  EXPECT_TRUE(no_children());
}

TEST(ProcessPool, LastErrorLine) {
  using vertisim::app::last_error_line;
  EXPECT_EQ(last_error_line(""), "");
  EXPECT_EQ(last_error_line("\n  \n"), "");
  EXPECT_EQ(last_error_line("one\ntwo\n\n  \n"), "two");
  EXPECT_EQ(last_error_line("a\n[error] first\nb\n  ERROR: cbc failed  \r\nc\n"),
            "ERROR: cbc failed");
  EXPECT_EQ(last_error_line("no newline at end"), "no newline at end");
  EXPECT_EQ(last_error_line("Errors: 2\nsummary"), "Errors: 2");

  TempDir dir;
  ProcessPool pool(PoolOptions{2});
  const auto results = pool.run_all(
      {sh("err", "echo solving; echo 'error: infeasible model' >&2; echo cleanup; exit 2",
          dir / "err.log"),
       sh("plain", "echo first; echo last; printf '\\n\\n'; exit 1", dir / "plain.log"),
       sh("quiet", "exit 1")});
  EXPECT_EQ(results[0].last_error_line, "error: infeasible model");
  EXPECT_EQ(results[1].last_error_line, "last");
  EXPECT_EQ(results[2].last_error_line, "");  // no log
}

TEST(ProcessPool, SigintStopsEverythingAndRestoresTheHandler) {
  TempDir dir;
  TestHandler handler(SIGINT);
  std::vector<ProcessJob> jobs;
  for (int i = 0; i < 2; ++i) {
    const std::string n = std::to_string(i);
    jobs.push_back(sh("long" + n, "echo $$ > " + dir / ("pid" + n) + "; " + kLongSleep +
                                      " & echo $! > " + dir / ("tmp" + n) + "; mv " +
                                      dir / ("tmp" + n) + " " + dir / ("grandchild" + n) +
                                      "; wait"));
  }
  // Ctrl-C, once both long jobs (and their grandchildren) run. $PPID is this test process.
  jobs.push_back(sh("interrupter", "while [ ! -e " + dir / "grandchild0" + " ] || [ ! -e " +
                                       dir / "grandchild1" +
                                       " ]; do sleep 0.05; done; kill -INT $PPID"));
  for (int i = 3; i < 5; ++i)
    jobs.push_back(sh("later" + std::to_string(i), "touch " + dir / ("ran" + std::to_string(i))));

  std::vector<std::string> reported;
  ProcessPool pool(PoolOptions{3});
  const auto start = Clock::now();
  const auto results = pool.run_all(
      jobs, [&](const ProcessResult& r, std::size_t, std::size_t) { reported.push_back(r.id); });
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), kHungS);

  EXPECT_TRUE(pool.interrupted());
  EXPECT_EQ(pool.interrupt_signal(), SIGINT);
  ASSERT_EQ(results.size(), 5u);
  EXPECT_EQ(results[0].outcome, ProcessOutcome::cancelled);
  EXPECT_EQ(results[1].outcome, ProcessOutcome::cancelled);
  EXPECT_EQ(describe(results[0]), "cancelled");
  EXPECT_TRUE(results[2].outcome == ProcessOutcome::exited ||
              results[2].outcome == ProcessOutcome::cancelled)
      << describe(results[2]);
  for (int i = 3; i < 5; ++i) {
    EXPECT_EQ(results[i].outcome, ProcessOutcome::not_started);
    EXPECT_EQ(results[i].id, "later" + std::to_string(i));
    EXPECT_FALSE(fs::exists(dir / ("ran" + std::to_string(i))));
  }
  EXPECT_EQ(reported.size(), 3u);  // the started jobs only
  for (int i = 0; i < 2; ++i) {
    const std::string n = std::to_string(i);
    EXPECT_TRUE(reaped(read_pid(dir / ("pid" + n))));
    const pid_t grandchild = read_pid(dir / ("grandchild" + n));
    EXPECT_TRUE(eventually([&] { return dead(grandchild); })) << "sleep " << grandchild;
  }
  EXPECT_TRUE(no_children());

  // Our handler is back and the pool swallowed the signal it handled.
  EXPECT_TRUE(handler.still_installed());
  EXPECT_EQ(g_test_handler_calls.load(), 0);
  ::raise(SIGINT);
  EXPECT_EQ(g_test_handler_calls.load(), 1);

  // The next run_all starts afresh.
  const auto next = pool.run_all({sh("after", "exit 0")});
  EXPECT_FALSE(pool.interrupted());
  EXPECT_TRUE(next[0].succeeded());
}

TEST(ProcessPool, SigtermFromAnotherThread) {
  TempDir dir;
  TestHandler handler(SIGTERM);
  std::vector<ProcessJob> jobs = {
      sh("long", "touch " + dir / "started" + "; " + kLongSleep),
      sh("queued", "exit 0"),
  };
  std::thread sender([&] {
    if (eventually([&] { return fs::exists(dir / "started"); })) ::kill(::getpid(), SIGTERM);
  });
  ProcessPool pool(PoolOptions{1});
  const auto results = pool.run_all(jobs);
  sender.join();
  EXPECT_TRUE(pool.interrupted());
  EXPECT_EQ(pool.interrupt_signal(), SIGTERM);
  EXPECT_EQ(results[0].outcome, ProcessOutcome::cancelled);
  EXPECT_EQ(results[0].signal, SIGTERM);
  EXPECT_EQ(results[1].outcome, ProcessOutcome::not_started);
  EXPECT_TRUE(no_children());
  EXPECT_TRUE(handler.still_installed());
}

TEST(ProcessPool, SecondSignalKillsAtOnce) {
  TempDir dir;
  TestHandler handler(SIGINT);
  // Both ignore SIGTERM; the grace period (twice kHungS) would outlast the bound below.
  const std::vector<ProcessJob> jobs = {
      sh("stubborn", "trap '' TERM; touch " + dir / "started" + "; " + kLongSleep),
      sh("interrupter", "trap '' TERM; while [ ! -e " + dir / "started" +
                            " ]; do sleep 0.05; done; kill -INT $PPID; sleep 1; kill -INT $PPID; " +
                            kLongSleep),
  };
  ProcessPool pool(PoolOptions{2, 2 * kHungS});
  const auto start = Clock::now();
  const auto results = pool.run_all(jobs);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), kHungS);
  EXPECT_TRUE(pool.interrupted());
  for (const auto& r : results) {
    EXPECT_EQ(r.outcome, ProcessOutcome::cancelled) << r.id;
    EXPECT_EQ(r.signal, SIGKILL) << r.id;
  }
  EXPECT_TRUE(no_children());
  EXPECT_TRUE(handler.still_installed());
}

TEST(ProcessPool, IgnoredSigintStaysIgnored) {
  struct sigaction ignore {
  }, old{};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGINT, &ignore, &old);
  ProcessPool pool(PoolOptions{2});
  const auto results =
      pool.run_all({sh("interrupter", "kill -INT $PPID; sleep 0.2"), sh("other", "sleep 0.5")});
  struct sigaction after {};
  sigaction(SIGINT, &old, &after);
  EXPECT_EQ(after.sa_handler, SIG_IGN);
  EXPECT_FALSE(pool.interrupted());
  for (const auto& r : results) EXPECT_TRUE(r.succeeded()) << r.id << ": " << describe(r);
}

TEST(ProcessPool, ThrowingCallbackTerminatesAndReapsChildren) {
  TempDir dir;
  TestHandler handler(SIGINT);
  const std::vector<ProcessJob> jobs = {
      sh("long", "echo $$ > " + dir / "tmp" + "; mv " + dir / "tmp" + " " + dir / "pid" + "; " +
                     kLongSleep),
      sh("quick", "while [ ! -e " + dir / "pid" + " ]; do sleep 0.05; done; exit 0"),
      sh("never", "touch " + dir / "never"),
  };
  ProcessPool pool(PoolOptions{2, 1.0});
  const auto start = Clock::now();
  EXPECT_THROW(pool.run_all(jobs, [](const ProcessResult&, std::size_t,
                                     std::size_t) { throw std::runtime_error("callback failed"); }),
               std::runtime_error);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), kHungS);
  EXPECT_TRUE(reaped(read_pid(dir / "pid")));
  EXPECT_FALSE(fs::exists(dir / "never"));
  EXPECT_TRUE(no_children());
  EXPECT_TRUE(handler.still_installed());
  EXPECT_TRUE(pool.run_all({sh("after", "exit 0")})[0].succeeded());  // the pool is usable again
}

TEST(ProcessPool, NestedRunAllIsRefused) {
  ProcessPool outer(PoolOptions{1});
  ProcessPool inner(PoolOptions{1});
  EXPECT_THROW(
      outer.run_all({sh("a", "exit 0")}, [&](const ProcessResult&, std::size_t,
                                             std::size_t) { inner.run_all({sh("b", "exit 0")}); }),
      std::logic_error);
  EXPECT_TRUE(no_children());
}

TEST(ProcessPool, Describe) {
  ProcessResult r;
  r.outcome = ProcessOutcome::exited;
  r.exit_code = 0;
  EXPECT_EQ(describe(r), "exited with 0");
  r.outcome = ProcessOutcome::timed_out;
  r.time_limit_s = 12;
  EXPECT_EQ(describe(r), "timed out after 12.0 s");
  r.outcome = ProcessOutcome::not_started;
  EXPECT_EQ(describe(r), "not started");
  r.outcome = ProcessOutcome::signalled;
  r.signal = SIGKILL;
  EXPECT_EQ(describe(r), "killed by signal 9 (Killed)");
}

}  // namespace
