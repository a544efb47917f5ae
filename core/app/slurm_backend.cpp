#include "app/slurm_backend.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <thread>

extern char** environ;

namespace vertisim::app::slurm {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

bool is_safe_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
         std::strchr("_@%+=:,./-", c) != nullptr;
}

bool is_safe_word(std::string_view word) {
  return !word.empty() && std::all_of(word.begin(), word.end(), is_safe_char);
}

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(first, last - first + 1));
}

bool contains(std::string_view haystack, std::string_view needle) {
  return haystack.find(needle) != std::string_view::npos;
}

void require_no_newline(std::string_view value, std::string_view what) {
  if (value.find_first_of("\r\n") != std::string_view::npos)
    throw std::invalid_argument("slurm: " + std::string(what) +
                                " must not contain a newline (it is an #SBATCH line)");
}

// Slurm's --output filename pattern: % starts a replacement (%a, %j, ...), %% is a literal %.
std::string escape_filename_pattern(std::string_view path) {
  std::string out;
  for (char c : path) {
    out += c;
    if (c == '%') out += '%';
  }
  return out;
}

struct Fd {
  int fd = -1;
  Fd() = default;
  explicit Fd(int f) : fd(f) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { reset(); }
  void reset() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

std::string read_text_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::optional<int> parse_int(std::string_view text) {
  const std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  std::size_t pos = 0;
  const bool negative = t[0] == '-';
  if (negative) pos = 1;
  if (pos == t.size()) return std::nullopt;
  long value = 0;
  for (; pos < t.size(); ++pos) {
    if (t[pos] < '0' || t[pos] > '9') return std::nullopt;
    value = value * 10 + (t[pos] - '0');
    if (value > 1'000'000'000) return std::nullopt;
  }
  return static_cast<int>(negative ? -value : value);
}

std::string first_lines(std::string_view text, std::size_t max_chars = 2000) {
  std::string t = trim(text);
  if (t.size() > max_chars) t = t.substr(0, max_chars) + " ...";
  return t;
}

// Final states of a job (squeue -t all, scontrol, sacct): the task will not run again.
bool is_final_state(std::string_view state) {
  static constexpr std::string_view kFinal[] = {
      "COMPLETED", "FAILED",    "CANCELLED", "TIMEOUT",  "OUT_OF_MEMORY",
      "NODE_FAIL", "PREEMPTED", "BOOT_FAIL", "DEADLINE", "REVOKED"};
  // sacct says "CANCELLED by 0".
  const std::string_view word = state.substr(0, state.find(' '));
  return std::find(std::begin(kFinal), std::end(kFinal), word) != std::end(kFinal);
}

bool is_running_state(std::string_view state) {
  return state == "RUNNING" || state == "COMPLETING" || state == "SIGNALING" ||
         state == "STAGE_OUT";
}

// Array task ids as squeue/scontrol print them: "3", "[2-4,7]", "2-4%1" (a throttle).
std::vector<int> parse_task_ids(std::string_view text) {
  std::string t = trim(text);
  if (const auto pct = t.find('%'); pct != std::string::npos) t.resize(pct);
  t.erase(std::remove_if(t.begin(), t.end(), [](char c) { return c == '[' || c == ']'; }), t.end());
  std::vector<int> ids;
  std::stringstream parts(t);
  std::string part;
  while (std::getline(parts, part, ',')) {
    const auto dash = part.find('-');
    if (dash == std::string::npos) {
      if (auto id = parse_int(part)) ids.push_back(*id);
      continue;
    }
    const auto lo = parse_int(std::string_view(part).substr(0, dash));
    const auto hi = parse_int(std::string_view(part).substr(dash + 1));
    if (!lo || !hi || *hi < *lo || *hi - *lo > 1'000'000) continue;
    for (int id = *lo; id <= *hi; ++id) ids.push_back(id);
  }
  return ids;
}

// key=value tokens of one `scontrol show job -o` line (values have no spaces, except the last
// ones that we do not read).
std::map<std::string, std::string> parse_scontrol_line(std::string_view line) {
  std::map<std::string, std::string> fields;
  std::stringstream words{std::string(line)};
  std::string word;
  while (words >> word) {
    const auto eq = word.find('=');
    if (eq == std::string::npos || eq == 0) continue;
    fields.emplace(word.substr(0, eq), word.substr(eq + 1));
  }
  return fields;
}

// "2:0" → exit 2, signal 0.
std::pair<std::optional<int>, int> parse_exit_pair(std::string_view text) {
  const auto colon = text.find(':');
  const auto code = parse_int(text.substr(0, colon));
  int sig = 0;
  if (colon != std::string_view::npos) sig = parse_int(text.substr(colon + 1)).value_or(0);
  return {code, sig};
}

std::string slurm_conf_note() {
  const char* conf = std::getenv("SLURM_CONF");
  return conf ? std::string("SLURM_CONF=") + conf : std::string("SLURM_CONF is not set");
}

std::string submit_hint(std::string_view err) {
  if (contains(err, "Unable to contact slurm controller") ||
      contains(err, "Could not establish a configuration source") || contains(err, "slurm.conf") ||
      contains(err, "Connection refused") || contains(err, "Zero Bytes were transmitted"))
    return "check that slurmctld is running and that SLURM_CONF names this cluster's slurm.conf (" +
           slurm_conf_note() + ")";
  if (contains(err, "Munge") || contains(err, "munge") || contains(err, "Authentication"))
    return "munged is not running or its key differs from the cluster's (" + slurm_conf_note() +
           ")";
  if (contains(err, "Invalid partition"))
    return "check the partition (sweep file slurm.partition or --partition; `sinfo -s` lists "
           "them)";
  if (contains(err, "account") || contains(err, "Account"))
    return "check the account (slurm.account / --account; `sacctmgr show assoc user=$USER`)";
  if (contains(err, "time limit") || contains(err, "Invalid time"))
    return "check the time limit (slurm.time, e.g. 00:30:00) against the partition's MaxTime";
  if (contains(err, "node configuration is not available") || contains(err, "Memory") ||
      contains(err, "memory"))
    return "no node offers the requested cpus_per_task/mem (`sinfo -o '%P %c %m'` shows what "
           "the nodes have)";
  return "see sbatch's message above (" + slurm_conf_note() + ")";
}

// Runs a query tool; nullopt (and the reason in `error`) when it could not run or failed.
std::optional<std::string> query(const std::vector<std::string>& argv, double timeout_s,
                                 std::string& error) {
  const CommandResult r = run_command(argv, timeout_s);
  if (!r.started) {
    error = "cannot run " + argv[0] + ": " + std::generic_category().message(r.spawn_error);
    return std::nullopt;
  }
  if (r.timed_out) {
    error =
        argv[0] + " did not answer within " + std::to_string(static_cast<int>(timeout_s)) + " s";
    return std::nullopt;
  }
  if (r.exit_code != 0) {
    error = argv[0] + " exited with " + std::to_string(r.exit_code) + ": " + first_lines(r.err);
    return std::nullopt;
  }
  return r.out;
}

struct SeenTask {
  std::string state;
  std::string reason;
};

}  // namespace

// ---- Quoting and the script ------------------------------------------------------------------

std::string shell_quote(std::string_view word) {
  if (is_safe_word(word)) return std::string(word);
  std::string out = "'";
  for (char c : word) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  out += '\'';
  return out;
}

std::string sbatch_quote(std::string_view word) {
  if (is_safe_word(word)) return std::string(word);
  std::string out = "\"";
  for (char c : word) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
  return out;
}

std::string sbatch_script(const SlurmArray& job) {
  if (job.shards < 1)
    throw std::invalid_argument("slurm: shards must be at least 1, not " +
                                std::to_string(job.shards));
  if (job.task_argv.empty() || job.task_argv[0].empty())
    throw std::invalid_argument("slurm: the task's argv is empty");
  if (job.slurm_dir.empty() || !job.slurm_dir.is_absolute())
    throw std::invalid_argument("slurm: slurm_dir must be an absolute path, not '" +
                                job.slurm_dir.string() + "'");
  if (job.working_dir.empty() || !job.working_dir.is_absolute())
    throw std::invalid_argument("slurm: working_dir must be an absolute path, not '" +
                                job.working_dir.string() + "'");
  const std::string slurm_dir = job.slurm_dir.lexically_normal().string();
  const std::string working_dir = job.working_dir.lexically_normal().string();
  if (contains(slurm_dir, "\\"))
    throw std::invalid_argument(
        "slurm: slurm_dir must not contain a backslash (Slurm's --output filename patterns "
        "treat it specially): '" +
        slurm_dir + "'");
  const std::string name = job.job_name.empty() ? "vertisim-sweep" : job.job_name;
  require_no_newline(name, "the job name");
  require_no_newline(slurm_dir, "slurm_dir");
  require_no_newline(working_dir, "working_dir");
  const SlurmResources& res = job.resources;
  require_no_newline(res.partition, "the partition");
  require_no_newline(res.time, "the time limit");
  require_no_newline(res.mem, "mem");
  require_no_newline(res.account, "the account");
  if (res.cpus_per_task < 0)
    throw std::invalid_argument("slurm: cpus_per_task must not be negative");
  for (const std::string& option : res.extra) {
    require_no_newline(option, "an extra sbatch option");
    if (option.size() < 2 || option[0] != '-')
      throw std::invalid_argument(
          "slurm: an extra sbatch option must look like --key=value, not '" + option + "'");
  }

  const std::string n = std::to_string(job.shards);
  std::string s;
  s += "#!/bin/bash\n";
  s += "# vertisim sweep: one Slurm array task per shard (written by vertisim; submit with "
       "sbatch).\n";
  s += "# Task K runs the command below with --shard K/" + n + " and writes its exit code to\n";
  s += "# the slurm folder's task-K.exit; its output goes to task-K.log there.\n";
  auto directive = [&s](std::string_view option, std::string_view value) {
    s += "#SBATCH ";
    s += option;
    s += '=';
    s += sbatch_quote(value);
    s += '\n';
  };
  directive("--job-name", name);
  directive("--array", "1-" + n);
  directive("--output", escape_filename_pattern(slurm_dir) + "/task-%a.log");
  directive("--chdir", working_dir);
  directive("--ntasks", "1");
  if (res.cpus_per_task > 0) directive("--cpus-per-task", std::to_string(res.cpus_per_task));
  if (!res.partition.empty()) directive("--partition", res.partition);
  if (!res.time.empty()) directive("--time", res.time);
  if (!res.mem.empty()) directive("--mem", res.mem);
  if (!res.account.empty()) directive("--account", res.account);
  for (const std::string& option : res.extra) s += "#SBATCH " + sbatch_quote(option) + "\n";

  s += "\nset -u\n";
  s += "task=${SLURM_ARRAY_TASK_ID:?not a Slurm array task: submit this script with sbatch}\n";
  s += "slurm_dir=" + shell_quote(slurm_dir) + "\n";
  s += "exit_file=\"$slurm_dir/task-$task.exit\"\n";
  s += "rm -f -- \"$exit_file\" \"$exit_file.tmp\"\n";
  s += "echo \"vertisim: slurm job ${SLURM_ARRAY_JOB_ID:-?} task $task/" + n +
       " on $(hostname) from $(date -u +%FT%TZ)\"\n";
  s += "cd -- " + shell_quote(working_dir) + "\n";
  s += "status=$?\n";
  s += "if [ \"$status\" -eq 0 ]; then\n  ";
  for (const std::string& arg : job.task_argv) s += shell_quote(arg) + " ";
  s += "--shard \"$task/" + n + "\"\n";
  s += "  status=$?\n";
  s += "fi\n";
  s += "echo \"vertisim: task $task/" + n + " exit $status at $(date -u +%FT%TZ)\"\n";
  s += "printf '%d\\n' \"$status\" >\"$exit_file.tmp\" && mv -f -- \"$exit_file.tmp\" "
       "\"$exit_file\"\n";
  s += "exit \"$status\"\n";
  return s;
}

// ---- Running programs ------------------------------------------------------------------------

CommandResult run_command(const std::vector<std::string>& argv, double timeout_s) {
  if (argv.empty() || argv[0].empty())
    throw std::invalid_argument("slurm: run_command needs a program");
  CommandResult result;
  int out_pipe[2];
  int err_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0)
    throw std::system_error(errno, std::generic_category(), "pipe2");
  Fd out_read(out_pipe[0]), out_write(out_pipe[1]);
  if (::pipe2(err_pipe, O_CLOEXEC) != 0)
    throw std::system_error(errno, std::generic_category(), "pipe2");
  Fd err_read(err_pipe[0]), err_write(err_pipe[1]);

  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  ::posix_spawn_file_actions_init(&actions);
  ::posix_spawnattr_init(&attr);
  ::posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  ::posix_spawn_file_actions_adddup2(&actions, out_write.fd, 1);
  ::posix_spawn_file_actions_adddup2(&actions, err_write.fd, 2);
  // The child starts with an empty signal mask and default dispositions for the signals a
  // caller (e.g. ProcessPool) may have handlers or SIG_IGN for.
  sigset_t empty;
  sigemptyset(&empty);
  ::posix_spawnattr_setsigmask(&attr, &empty);
  sigset_t defaults;
  sigemptyset(&defaults);
  for (int sig : {SIGPIPE, SIGINT, SIGTERM, SIGCHLD, SIGHUP, SIGQUIT}) sigaddset(&defaults, sig);
  ::posix_spawnattr_setsigdefault(&attr, &defaults);
  ::posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = ::posix_spawnp(&pid, argv[0].c_str(), &actions, &attr, args.data(), environ);
  ::posix_spawn_file_actions_destroy(&actions);
  ::posix_spawnattr_destroy(&attr);
  out_write.reset();
  err_write.reset();
  if (rc != 0) {
    result.spawn_error = rc;
    return result;
  }
  result.started = true;

  const auto deadline =
      Clock::now() + std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000));
  char buffer[8192];
  while (out_read.fd >= 0 || err_read.fd >= 0) {
    pollfd fds[2];
    nfds_t count = 0;
    if (out_read.fd >= 0) fds[count++] = {out_read.fd, POLLIN, 0};
    if (err_read.fd >= 0) fds[count++] = {err_read.fd, POLLIN, 0};
    int wait_ms = -1;
    if (timeout_s > 0) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      if (left <= 0) {
        result.timed_out = true;
        break;
      }
      wait_ms = static_cast<int>(std::min<long long>(left, 1000));
    }
    const int ready = ::poll(fds, count, wait_ms);
    if (ready < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (nfds_t i = 0; i < count; ++i) {
      if ((fds[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
      Fd& fd = fds[i].fd == out_read.fd ? out_read : err_read;
      std::string& sink = fds[i].fd == out_read.fd ? result.out : result.err;
      const ssize_t got = ::read(fd.fd, buffer, sizeof buffer);
      if (got > 0)
        sink.append(buffer, static_cast<std::size_t>(got));
      else if (got == 0 || errno != EINTR)
        fd.reset();
    }
  }
  if (result.timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      status = 0;
      break;
    }
  }
  if (WIFEXITED(status) && !result.timed_out) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

// ---- Submitting --------------------------------------------------------------------------------

std::string submit(const fs::path& script, const SlurmTools& tools) {
  const CommandResult r =
      run_command({tools.sbatch, "--parsable", script.string()}, tools.command_timeout_s);
  if (!r.started) {
    std::string message = "slurm: cannot run '" + tools.sbatch +
                          "': " + std::generic_category().message(r.spawn_error);
    if (r.spawn_error == ENOENT)
      message +=
          ". Hint: the Slurm backend needs Slurm's client tools (sbatch, squeue) on PATH: run "
          "it on the cluster's login node, or install them (Debian: slurm-client) and point "
          "SLURM_CONF at the cluster's slurm.conf; a local test cluster: "
          "tests/sweep/slurm_cluster.sh start DIR";
    throw SlurmError(message);
  }
  if (r.timed_out)
    throw SlurmError("slurm: sbatch did not finish within " +
                     std::to_string(static_cast<int>(tools.command_timeout_s)) + " s (" +
                     first_lines(r.err) + "). Hint: " + submit_hint(r.err));
  if (r.exit_code != 0) {
    const std::string how = r.exit_code >= 0 ? "exit " + std::to_string(r.exit_code)
                                             : "signal " + std::to_string(r.signal);
    throw SlurmError("slurm: sbatch failed (" + how + ") for " + script.string() + ": " +
                     first_lines(r.err.empty() ? r.out : r.err) + "\nHint: " + submit_hint(r.err));
  }
  // --parsable prints "ID" or "ID;CLUSTER"; take the last line that is one.
  std::string id;
  std::stringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    line = trim(line);
    if (const auto semi = line.find(';'); semi != std::string::npos) line.resize(semi);
    if (!line.empty() &&
        std::all_of(line.begin(), line.end(), [](char c) { return c >= '0' && c <= '9'; }))
      id = line;
  }
  if (id.empty())
    throw SlurmError("slurm: sbatch printed no job id (stdout: '" + first_lines(r.out) +
                     "', stderr: '" + first_lines(r.err) + "')");
  return id;
}

SubmittedArray submit_array(const SlurmArray& job, const SlurmTools& tools) {
  const std::string text = sbatch_script(job);  // validates before anything is touched
  SubmittedArray sub;
  sub.script = job.slurm_dir / "sweep.sbatch";
  sub.id_file = job.slurm_dir / "job-id";
  fs::create_directories(job.slurm_dir);
  // Files of an earlier submission would be taken for this one's.
  for (const auto& entry : fs::directory_iterator(job.slurm_dir)) {
    const std::string file = entry.path().filename().string();
    if (file.rfind("task-", 0) != 0) continue;
    if (file.ends_with(".exit") || file.ends_with(".exit.tmp") || file.ends_with(".log"))
      fs::remove(entry.path());
  }
  fs::remove(sub.id_file);
  {
    std::ofstream out(sub.script, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw SlurmError("slurm: cannot write " + sub.script.string());
  }
  fs::permissions(sub.script, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                  fs::perms::others_read | fs::perms::others_exec);
  sub.job_id = submit(sub.script, tools);
  std::ofstream id(sub.id_file, std::ios::binary | std::ios::trunc);
  id << sub.job_id << '\n';
  if (!id.flush()) throw SlurmError("slurm: cannot write " + sub.id_file.string());
  return sub;
}

// ---- Waiting -----------------------------------------------------------------------------------

bool ArrayOutcome::all_succeeded() const {
  return !timed_out && !tasks.empty() &&
         std::all_of(tasks.begin(), tasks.end(),
                     [](const TaskOutcome& t) { return t.succeeded(); });
}

std::vector<int> ArrayOutcome::failed_tasks() const {
  std::vector<int> failed;
  for (const TaskOutcome& t : tasks)
    if (!t.succeeded()) failed.push_back(t.task);
  return failed;
}

std::string describe(const TaskOutcome& task) {
  std::string s = "task " + std::to_string(task.task) + ": " + task.state;
  if (task.exit_code)
    s += ", exit " + std::to_string(*task.exit_code);
  else
    s += is_final_state(task.state) ? ", no exit code (killed by Slurm or did not start)"
                                    : ", no exit code";
  if (!task.reason.empty() && task.reason != "None") s += ", reason " + task.reason;
  if (!task.succeeded()) s += " (log: " + task.log.string() + ")";
  return s;
}

ArrayOutcome wait_for_array(const std::string& job_id, int shards, const fs::path& slurm_dir,
                            const WaitOptions& options) {
  if (shards < 1) throw std::invalid_argument("slurm: shards must be at least 1");
  if (job_id.empty()) throw std::invalid_argument("slurm: empty job id");
  const SlurmTools& tools = options.tools;
  const auto start = Clock::now();
  const auto elapsed_s = [&start] {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  ArrayOutcome outcome;
  outcome.job_id = job_id;
  std::map<int, SeenTask> seen;  // the last state squeue showed for each task
  int failures = 0;
  std::string last_error;

  for (;;) {
    const CommandResult r =
        run_command({tools.squeue, "-h", "-r", "-t", "all", "-j", job_id, "-o", "%K|%T|%r"},
                    tools.command_timeout_s);
    bool gone = false;  // the controller no longer knows the job
    bool ok = false;
    std::map<int, SeenTask> now;
    if (!r.started) {
      last_error =
          "cannot run " + tools.squeue + ": " + std::generic_category().message(r.spawn_error);
      if (r.spawn_error == ENOENT)
        throw SlurmError("slurm: " + last_error + " (Slurm's client tools are not on PATH)");
    } else if (r.timed_out) {
      last_error = tools.squeue + " did not answer within " +
                   std::to_string(static_cast<int>(tools.command_timeout_s)) + " s";
    } else if (r.exit_code != 0) {
      if (contains(r.err, "Invalid job id")) {
        gone = ok = true;
      } else {
        last_error = tools.squeue + " exited with " + std::to_string(r.exit_code) + ": " +
                     first_lines(r.err);
      }
    } else {
      ok = true;
      std::stringstream lines(r.out);
      std::string line;
      while (std::getline(lines, line)) {
        const auto bar1 = line.find('|');
        if (bar1 == std::string::npos) continue;
        const auto bar2 = line.find('|', bar1 + 1);
        SeenTask task;
        task.state = trim(
            line.substr(bar1 + 1, bar2 == std::string::npos ? std::string::npos : bar2 - bar1 - 1));
        if (bar2 != std::string::npos) task.reason = trim(line.substr(bar2 + 1));
        if (task.reason == "None") task.reason.clear();
        for (int id : parse_task_ids(line.substr(0, bar1))) now[id] = task;
      }
    }
    if (!ok) {
      if (++failures >= options.max_query_failures)
        throw SlurmError("slurm: cannot follow job " + job_id + ": " + last_error + " (" +
                         std::to_string(failures) + " polls in a row; " + slurm_conf_note() +
                         "). The array may still be running: squeue -j " + job_id);
    } else {
      failures = 0;
      ArrayProgress progress;
      progress.job_id = job_id;
      progress.shards = shards;
      for (int task = 1; task <= shards; ++task) {
        const auto it = now.find(task);
        if (gone || it == now.end()) {
          ++progress.finished;  // left the queue (or never known: reported below)
          continue;
        }
        seen[task] = it->second;
        if (is_final_state(it->second.state)) {
          ++progress.finished;
        } else if (is_running_state(it->second.state)) {
          ++progress.running;
        } else {
          if (progress.pending == 0) progress.pending_reason = it->second.reason;
          ++progress.pending;
        }
      }
      progress.elapsed_s = elapsed_s();
      if (options.progress) options.progress(progress);
      if (progress.pending == 0 && progress.running == 0) break;
    }
    auto sleep_for = options.poll_interval;
    if (options.timeout.count() > 0) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          start + options.timeout - Clock::now());
      if (left.count() <= 0) {
        outcome.timed_out = true;
        break;
      }
      sleep_for = std::min(sleep_for, left);
    }
    std::this_thread::sleep_for(sleep_for);
  }

  // Each task's end: the exit file, then what Slurm remembers.
  bool missing = false;
  for (int task = 1; task <= shards; ++task) {
    TaskOutcome t;
    t.task = task;
    t.log = slurm_dir / ("task-" + std::to_string(task) + ".log");
    if (const auto it = seen.find(task); it != seen.end()) {
      t.state = it->second.state;
      t.reason = it->second.reason;
    }
    const fs::path exit_file = slurm_dir / ("task-" + std::to_string(task) + ".exit");
    std::error_code ec;
    if (fs::is_regular_file(exit_file, ec)) {
      if (auto code = parse_int(read_text_file(exit_file))) {
        t.exit_code = code;
        t.exit_file = true;
      }
    }
    if (!t.exit_code || !is_final_state(t.state)) missing = true;
    outcome.tasks.push_back(std::move(t));
  }
  auto fill = [&outcome](int task, const std::string& state, const std::string& exit_pair,
                         const std::string& reason) {
    if (task < 1 || task > static_cast<int>(outcome.tasks.size())) return;
    TaskOutcome& t = outcome.tasks[static_cast<std::size_t>(task - 1)];
    if (!state.empty() && !is_final_state(t.state)) t.state = state;
    if (!reason.empty() && reason != "None" && t.reason.empty()) t.reason = reason;
    if (!t.exit_code && !exit_pair.empty()) {
      const auto [code, sig] = parse_exit_pair(exit_pair);
      // A task Slurm killed reports its signal; only a plain exit is an exit code.
      if (code && sig == 0 && (t.state == "COMPLETED" || t.state == "FAILED")) t.exit_code = code;
      if (sig != 0 && t.reason.empty()) t.reason = "signal " + std::to_string(sig);
    }
  };
  if (missing && !outcome.timed_out) {
    std::string error;
    if (auto out =
            query({tools.scontrol, "show", "job", "-o", job_id}, tools.command_timeout_s, error)) {
      std::stringstream lines(*out);
      std::string line;
      while (std::getline(lines, line)) {
        auto f = parse_scontrol_line(line);
        if (!f.count("ArrayTaskId")) continue;
        for (int id : parse_task_ids(f["ArrayTaskId"]))
          fill(id, f["JobState"], f["ExitCode"], f["Reason"]);
      }
    }
    missing = std::any_of(outcome.tasks.begin(), outcome.tasks.end(), [](const TaskOutcome& t) {
      return !t.exit_code || !is_final_state(t.state);
    });
  }
  if (missing && !outcome.timed_out) {
    std::string error;  // accounting disabled (no slurmdbd): sacct fails, nothing to add
    if (auto out =
            query({tools.sacct, "-n", "-P", "-X", "-j", job_id, "-o", "JobID,State,ExitCode"},
                  tools.command_timeout_s, error)) {
      std::stringstream lines(*out);
      std::string line;
      while (std::getline(lines, line)) {
        std::stringstream fields(line);
        std::string id, state, exit_pair;
        std::getline(fields, id, '|');
        std::getline(fields, state, '|');
        std::getline(fields, exit_pair, '|');
        const auto underscore = id.find('_');
        if (underscore == std::string::npos || id.substr(0, underscore) != job_id) continue;
        const std::string st = state.substr(0, state.find(' '));
        for (int task : parse_task_ids(id.substr(underscore + 1))) fill(task, st, exit_pair, "");
      }
    }
  }
  // The job left the controller's memory (MinJobAge) with no accounting: the exit file says what
  // Slurm would have (a batch script's exit code decides COMPLETED or FAILED).
  for (TaskOutcome& t : outcome.tasks)
    if (t.state == "UNKNOWN" && t.exit_file) t.state = *t.exit_code == 0 ? "COMPLETED" : "FAILED";
  outcome.wall_s = elapsed_s();
  return outcome;
}

}  // namespace vertisim::app::slurm
