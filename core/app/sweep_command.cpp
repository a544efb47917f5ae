// `vertisim sweep`: variants × grid × replications of a scenario, one process per run, every
// run recorded in sweep.sqlite (docs/sweep.md).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "app/commands.hpp"
#include "app/host_files.hpp"
#include "app/process_pool.hpp"
#include "app/progress.hpp"
#include "app/scenario_run.hpp"
#include "app/slurm_backend.hpp"
#include "app/sweep_runs.hpp"
#include "sweep/sweep_database.hpp"
#include "sweep/sweep_report.hpp"
#include "sweep/sweep_spec.hpp"
#include "vertisim/sdk/params.hpp"

namespace vertisim::app {
namespace {

namespace fs = std::filesystem;

struct ShardChoice {
  int k = 0, n = 0;  // 0/0: the whole sweep
};

ShardChoice parse_shard(const std::string& text) {
  ShardChoice s;
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no /");
    std::size_t end = 0;
    s.k = std::stoi(text.substr(0, slash), &end);
    if (end != slash) throw std::invalid_argument("k");
    const std::string n = text.substr(slash + 1);
    s.n = std::stoi(n, &end);
    if (end != n.size()) throw std::invalid_argument("n");
  } catch (const std::exception&) {
    throw sdk::ParamError({"--shard", 0, 0}, "", "expected K/N, found '" + text + "'",
                          "e.g. --shard 2/8 runs the second of eight shards");
  }
  if (s.n < 1 || s.k < 1 || s.k > s.n)
    throw sdk::ParamError({"--shard", 0, 0}, "", "'" + text + "': expected 1 <= K <= N");
  return s;
}

// The metrics a run's process wrote with `vertisim run --result`.
std::vector<sweep::MetricValue> read_result(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("the run wrote no result file " + file.string());
  std::vector<sweep::MetricValue> out;
  std::string line;
  while (std::getline(in, line)) {
    const auto a = line.find('\t');
    const auto b = a == std::string::npos ? a : line.find('\t', a + 1);
    if (b == std::string::npos) throw std::runtime_error(file.string() + ": malformed line");
    out.push_back(
        {line.substr(0, a), std::strtod(line.c_str() + a + 1, nullptr), line.substr(b + 1)});
  }
  return out;
}

// Where a sweep keeps its files, all absolute (the runs' processes share the working directory,
// but paths in messages and databases should not depend on it).
struct SweepFolders {
  fs::path root, database, csv, logs, work, shards, report, slurm;
  explicit SweepFolders(const sweep::SweepSpec& spec)
      : root(fs::absolute(spec.output_dir).lexically_normal()),
        database(root / "sweep.sqlite"),
        csv(root / "sweep.csv"),
        logs(root / "logs"),
        work(root / "work"),
        shards(root / "shards"),
        report(root / "report"),
        slurm(root / "slurm") {}
  fs::path shard_database(int k) const {
    return shards / ("shard-" + std::to_string(k) + ".sqlite");
  }
};

// The process of one run: this binary, `run` on the scenario with the run's overrides and seed.
ProcessJob run_job(const GlobalOptions& global, const sweep::SweepSpec& spec,
                   const SweepExpansion& expansion, const sweep::SweepRun& run,
                   const SweepFolders& folders, double time_limit_s) {
  ProcessJob job;
  job.id = run.id;
  job.argv = {this_executable().string(), "--log-level", "warn"};
  for (const auto& p : global.plugin_paths) {
    job.argv.push_back("--plugin-path");
    job.argv.push_back(fs::absolute(p).string());
  }
  job.argv.insert(job.argv.end(), {"run", spec.scenario_file.string()});
  for (const auto& o : expansion.overrides_of(run, spec.cells())) {
    job.argv.push_back("--set");
    job.argv.push_back(o.assignment);
  }
  job.argv.insert(job.argv.end(), {"--seed", std::to_string(run.seed)});
  if (spec.tables) {
    // The run's rows through the output.sqlite sink alone, into a folder of its own.
    job.argv.insert(job.argv.end(),
                    {"--set", "outputs.sinks=[{plugin: output.sqlite, params: {file: run.sqlite}}]",
                     "-o", (folders.work / run.id).string()});
  } else {
    job.argv.push_back("--no-outputs");
  }
  job.argv.insert(job.argv.end(), {"--result", (folders.work / (run.id + ".tsv")).string()});
  job.log_file = folders.logs / (run.id + ".log");
  job.time_limit_s = time_limit_s;
  return job;
}

void print_runs(const sweep::SweepSpec& spec, const std::vector<sweep::SweepRun>& runs,
                const std::set<std::string>& done) {
  std::size_t vw = 7;
  for (const auto& v : spec.variants) vw = std::max(vw, v.name.size());
  std::printf("%-5s  %-16s  %-*s  %-6s  %-7s  %s\n", "#", "RUN", static_cast<int>(vw), "VARIANT",
              "SEED", "STATUS", "CELL");
  for (const auto& r : runs)
    std::printf("%-5zu  %-16s  %-*s  %-6llu  %-7s  %s\n", r.position, r.id.c_str(),
                static_cast<int>(vw), spec.variants[r.variant].name.c_str(),
                static_cast<unsigned long long>(r.seed), done.count(r.id) ? "ok" : "-",
                spec.cell_label(r.cell).c_str());
}

// Runs `todo` locally, recording each in `db`. Returns the pool (for its interruption state)
// and counts.
struct LocalOutcome {
  std::size_t ok = 0, failed = 0;
  int interrupt_signal = 0;
};

LocalOutcome run_locally(const GlobalOptions& global, const sweep::SweepSpec& spec,
                         const SweepExpansion& expansion, const std::vector<sweep::SweepRun>& todo,
                         const SweepFolders& folders, sweep::SweepDatabase& db, unsigned jobs,
                         double time_limit_s, std::optional<int> shard) {
  LocalOutcome outcome;
  if (todo.empty()) return outcome;
  fs::create_directories(folders.logs);
  fs::create_directories(folders.work);
  std::vector<ProcessJob> process_jobs;
  for (const auto& r : todo)
    process_jobs.push_back(run_job(global, spec, expansion, r, folders, time_limit_s));

  std::map<std::string, const sweep::SweepRun*> by_id;
  for (const auto& r : todo) by_id[r.id] = &r;
  ProcessPool pool(PoolOptions{jobs, 5.0});
  Progress progress("sweep " + spec.name, todo.size());
  pool.run_all(process_jobs, [&](const ProcessResult& p, std::size_t done, std::size_t) {
    if (p.outcome == ProcessOutcome::cancelled || p.outcome == ProcessOutcome::not_started)
      return;  // interrupted: stays pending, the next invocation runs it
    sweep::RunResult r;
    r.run_id = p.id;
    r.wall_s = p.wall_s;
    r.shard = shard;
    const fs::path result = folders.work / (p.id + ".tsv");
    if (p.succeeded()) {
      try {
        r.metrics = read_result(result);
        r.ok = true;
      } catch (const std::exception& e) {
        r.error = e.what();
      }
    } else {
      r.error = describe(p);
      if (!p.last_error_line.empty() && p.outcome != ProcessOutcome::failed_to_start)
        r.error += ": " + p.last_error_line;
    }
    if (spec.tables) r.tables = folders.work / p.id / "run.sqlite";
    db.record(r);
    std::error_code ec;
    fs::remove(result, ec);
    if (spec.tables) fs::remove_all(folders.work / p.id, ec);
    if (r.ok) {
      ++outcome.ok;
      fs::remove(folders.logs / (p.id + ".log"), ec);  // a failed run's log is kept
    } else {
      ++outcome.failed;
      const sweep::SweepRun& run = *by_id.at(p.id);
      spdlog::debug("run {} ({}, seed {}) failed: {}", p.id, spec.variants[run.variant].name,
                    run.seed, r.error);
    }
    progress.update(done, outcome.failed ? std::to_string(outcome.failed) + " failed" : "");
  });
  progress.finish();
  outcome.interrupt_signal = pool.interrupt_signal();
  return outcome;
}

int finish(const sweep::SweepSpec& spec, const SweepFolders& folders,
           const sweep::SweepDatabase& db, std::size_t total, std::size_t skipped,
           const LocalOutcome& o, bool write_csv) {
  if (write_csv) db.write_csv(folders.csv);
  const std::size_t ok = db.completed().size();
  const auto failures = db.failures();
  std::printf("%s: %zu runs: %zu ok (%zu already done), %zu failed, %zu pending\n",
              spec.name.c_str(), total, ok, skipped, failures.size(), total - ok - failures.size());
  for (std::size_t i = 0; i < failures.size() && i < 10; ++i)
    std::printf("  failed %s: %s (log %s)\n", failures[i].first.c_str(), failures[i].second.c_str(),
                (folders.logs / (failures[i].first + ".log")).string().c_str());
  if (failures.size() > 10) std::printf("  ... and %zu more\n", failures.size() - 10);
  std::printf("database %s\n", db.file().string().c_str());
  if (o.interrupt_signal) {
    std::fflush(stdout);
    std::fprintf(stderr, "vertisim: sweep interrupted; run the same command to resume\n");
    return 128 + o.interrupt_signal;
  }
  return failures.empty() ? 0 : 1;
}

// `--backend slurm`: one array task per shard, each `vertisim sweep FILE --shard K/N` into its
// own shard database; with --wait, followed to its end and collected.
int submit_to_slurm(const GlobalOptions& global, const SweepOptions& options,
                    const sweep::SweepSpec& spec, const SweepExpansion& expansion,
                    const SweepFolders& folders) {
  namespace slurm = vertisim::app::slurm;
  slurm::SlurmArray job;
  job.job_name = "vertisim-" + spec.name;
  const int wanted = options.shards ? *options.shards : spec.slurm.shards;
  if (wanted < 0) throw sdk::ParamError({"--shards", 0, 0}, "", "expected a positive number");
  job.shards = static_cast<int>(
      std::min<std::size_t>(wanted > 0 ? static_cast<std::size_t>(wanted)
                                       : std::min<std::size_t>(expansion.runs.size(), 100),
                            expansion.runs.size()));
  job.resources = {spec.slurm.partition, spec.slurm.time,          spec.slurm.mem,
                   spec.slurm.account,   spec.slurm.cpus_per_task, spec.slurm.options};
  job.slurm_dir = folders.slurm;
  job.working_dir = fs::current_path();
  job.task_argv = {this_executable().string(), "--log-level", global.log_level};
  for (const auto& p : global.plugin_paths) {
    job.task_argv.push_back("--plugin-path");
    job.task_argv.push_back(fs::absolute(p).string());
  }
  job.task_argv.insert(job.task_argv.end(), {"sweep", spec.source_file.string(), "--jobs",
                                             std::to_string(spec.slurm.cpus_per_task)});
  for (const auto& o : options.overrides) {
    job.task_argv.push_back("--set");
    job.task_argv.push_back(o);
  }
  if (options.run_time_limit_s > 0) {
    job.task_argv.push_back("--run-time-limit");
    job.task_argv.push_back(std::to_string(options.run_time_limit_s));
  }
  // The main database records the expansion now, so --dry-run and --report see every run.
  {
    const sweep::SweepDatabase db(folders.database, spec, expansion.runs, expansion.runs,
                                  VERTISIM_VERSION);
  }
  const slurm::SubmittedArray submitted = slurm::submit_array(job);
  std::printf("%s: %zu runs in %d array tasks: Slurm job %s (script %s)\n", spec.name.c_str(),
              expansion.runs.size(), job.shards, submitted.job_id.c_str(),
              (folders.slurm / "sweep.sbatch").string().c_str());
  if (!options.wait) {
    std::printf("when it has ended: vertisim sweep %s --collect\n",
                spec.source_file.string().c_str());
    return 0;
  }
  slurm::WaitOptions wait;
  wait.poll_interval = std::chrono::milliseconds(2000);
  Progress progress("slurm job " + submitted.job_id, static_cast<std::size_t>(job.shards));
  wait.progress = [&](const slurm::ArrayProgress& p) {
    progress.update(static_cast<std::size_t>(p.finished),
                    std::to_string(p.running) + " running, " + std::to_string(p.pending) +
                        " pending" +
                        (p.pending_reason.empty() ? "" : " (" + p.pending_reason + ")"));
  };
  const slurm::ArrayOutcome outcome =
      slurm::wait_for_array(submitted.job_id, job.shards, job.slurm_dir, wait);
  progress.finish();
  // A task that exited 1 ran its shard to the end with some runs failed: those are listed
  // with their errors below. Any other outcome means the task itself did not finish.
  bool tasks_ok = true;
  for (const auto& t : outcome.tasks)
    if (!t.exit_code || (*t.exit_code != 0 && *t.exit_code != 1)) {
      tasks_ok = false;
      std::printf("  array %s\n", slurm::describe(t).c_str());
    }
  SweepOptions collect = options;
  collect.collect = true;
  collect.wait = false;
  const int rc = sweep_command(global, collect);
  return tasks_ok && !outcome.timed_out ? rc : std::max(rc, 1);
}

}  // namespace

int sweep_command(const GlobalOptions& global, const SweepOptions& options) {
  const sweep::SweepSpec spec = sweep::load_sweep(options.file, options.overrides);
  const SweepFolders folders(spec);
  if (options.backend != "local" && options.backend != "slurm")
    throw sdk::ParamError({"--backend", 0, 0}, "", "unknown backend '" + options.backend + "'",
                          "local or slurm");
  const ShardChoice shard = options.shard.empty() ? ShardChoice{} : parse_shard(options.shard);

  const config::Scenario base = config::load_scenario(spec.scenario_file);
  const plugin::PluginCatalog catalog = open_catalog(HostOptions{global.plugin_paths, true}, &base);
  const SweepExpansion expansion = expand_sweep(spec, catalog);
  std::vector<sweep::SweepRun> mine =
      shard.n ? shard_of(expansion.runs, shard.k, shard.n) : expansion.runs;

  if (options.dry_run) {
    std::set<std::string> done;
    if (fs::exists(folders.database)) {
      const sweep::SweepDatabase db(folders.database, spec, expansion.runs, {}, VERTISIM_VERSION);
      done = db.completed();
    }
    std::printf(
        "%s: %zu variants x %zu cells x %d replications = %zu runs%s\n", spec.name.c_str(),
        spec.variants.size(), spec.cells(), spec.replications, expansion.runs.size(),
        shard.n ? (", shard " + options.shard + ": " + std::to_string(mine.size())).c_str() : "");
    print_runs(spec, mine, done);
    return 0;
  }

  if (options.collect) {
    sweep::SweepDatabase db(folders.database, spec, expansion.runs, expansion.runs,
                            VERTISIM_VERSION);
    std::vector<fs::path> shards;
    if (fs::is_directory(folders.shards))
      for (const auto& e : fs::directory_iterator(folders.shards))
        if (e.path().extension() == ".sqlite") shards.push_back(e.path());
    std::sort(shards.begin(), shards.end());
    if (shards.empty())
      throw std::runtime_error("no shard databases in " + folders.shards.string() +
                               " to collect (they are written by --backend slurm's tasks)");
    for (const auto& s : shards) {
      const std::size_t n = db.merge(s);
      std::printf("collected %s: %zu finished runs\n", s.filename().string().c_str(), n);
    }
    return finish(spec, folders, db, expansion.runs.size(), 0, {}, true);
  }

  if (options.report) {
    if (!fs::exists(folders.database))
      throw std::runtime_error("no sweep database " + folders.database.string() +
                               " to report on; run the sweep first");
    {
      // Checks the database belongs to this expansion before reporting on it.
      const sweep::SweepDatabase db(folders.database, spec, expansion.runs, {}, VERTISIM_VERSION);
    }
    sweep::SweepReportOptions report;
    if (!options.no_figures) {
      report.python = python_interpreter();
      report.figures_module = python_module("vertisim_figures.py");
    }
    sweep::write_sweep_report(folders.database, folders.report, report);
    std::printf("report in %s\n", (folders.report / "report.html").string().c_str());
    return 0;
  }

  if (options.backend == "slurm") return submit_to_slurm(global, options, spec, expansion, folders);

  if (shard.n) {
    // A shard leaves out what the main database already holds (a sweep begun locally and
    // finished on a cluster runs nothing twice).
    const std::set<std::string> in_main = sweep::SweepDatabase::completed_in(folders.database);
    std::erase_if(mine, [&](const sweep::SweepRun& r) { return in_main.count(r.id) > 0; });
  }
  const fs::path db_file = shard.n ? folders.shard_database(shard.k) : folders.database;
  sweep::SweepDatabase db(db_file, spec, expansion.runs, mine, VERTISIM_VERSION);
  const std::set<std::string> done = db.completed();
  std::vector<sweep::SweepRun> todo;
  for (const auto& r : mine)
    if (!done.count(r.id)) todo.push_back(r);
  const unsigned jobs = options.jobs ? *options.jobs : spec.jobs;
  spdlog::info("sweep {}: {} runs, {} already done, {} to run", spec.name, mine.size(),
               mine.size() - todo.size(), todo.size());
  const LocalOutcome o =
      run_locally(global, spec, expansion, todo, folders, db, jobs, options.run_time_limit_s,
                  shard.n ? std::optional<int>(shard.k) : std::nullopt);
  return finish(spec, folders, db, mine.size(), mine.size() - todo.size(), o, shard.n == 0);
}

}  // namespace vertisim::app
