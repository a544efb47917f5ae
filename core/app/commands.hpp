#pragma once
// The subcommands of `vertisim`, one function each; main.cpp only parses the command line.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "config/scenario.hpp"

namespace vertisim::app {

struct GlobalOptions {
  std::string log_level = "info";
  std::vector<std::filesystem::path> plugin_paths;
};

struct ScenarioOptions {
  std::filesystem::path file;
  std::vector<std::string> overrides;  // --set key.path=value
  std::optional<std::uint64_t> seed;   // --seed
};

struct RunCommandOptions {
  std::optional<std::filesystem::path> output_dir;
  bool no_outputs = false;
  bool strict = false;  // RunOptions::strict
  // Also write the summary's metrics here, one a line: name TAB value TAB unit (%.17g), atomically.
  std::filesystem::path result;
};

// Loads the scenario with --set and --seed applied (--seed wins over a --set seed=...).
config::Scenario load(const ScenarioOptions& options);

int run_command(const GlobalOptions& global, const ScenarioOptions& scenario,
                const RunCommandOptions& options);
int validate_command(const GlobalOptions& global, const ScenarioOptions& scenario);
int plugins_command(const GlobalOptions& global, const std::string& scenario_file);
// `vertisim plugins --describe NAME [--markdown]`: the plugin's kind, version, library, summary
// and its declared parameters (name, kind/unit, default, range, doc); with `markdown`, only the
// parameter table as Markdown (the tables of docs/plugins.md). An unknown NAME returns 2 with the
// closest name as a suggestion.
int describe_plugin_command(const GlobalOptions& global, const std::string& scenario_file,
                            const std::string& name, bool markdown);

}  // namespace vertisim::app

namespace vertisim::app {

struct FlyOptions {
  std::string from, to;      // vertiport ids; default: the first two
  std::string depart = "0";  // seconds since the scenario start, or a UTC date-time
  int passengers = 4;
  double initial_soc = 1.0;
  std::string format = "table";  // table, csv, json
  std::string trajectory_file;   // also write the trajectory CSV here
};

struct FlightTableOptions {
  std::string period;    // "<start>/<end>" UTC, default the scenario's horizon
  double step_h = 1.0;   // hours between departures
  unsigned threads = 0;  // 0: every core
  int passengers = 4;
  std::filesystem::path output;  // CSV file; "-" for standard output
};

int fly_command(const GlobalOptions& global, const ScenarioOptions& scenario,
                const FlyOptions& options);
int flight_table_command(const GlobalOptions& global, const ScenarioOptions& scenario,
                         const FlightTableOptions& options);

}  // namespace vertisim::app

namespace vertisim::app {

struct PlanOptions {
  // Each overrides its `planning` key of the scenario when given.
  std::optional<double> step_min;      // planning.step, minutes
  std::optional<int> soc_levels;       // planning.soc_levels
  std::optional<double> max_wait_min;  // planning.max_wait, minutes
  std::filesystem::path inputs;        // plan: read these planning inputs instead of building
  std::filesystem::path output;        // plan-inputs: the JSON file; plan: the output folder
};

int plan_inputs_command(const GlobalOptions& global, const ScenarioOptions& scenario,
                        const PlanOptions& options);
int plan_command(const GlobalOptions& global, const ScenarioOptions& scenario,
                 const PlanOptions& options);

}  // namespace vertisim::app

namespace vertisim::app {

// One column of `vertisim compare`: a name and the overrides ("key.path=value") that make the
// variant from the base scenario.
struct Variant {
  std::string name;
  std::vector<std::string> overrides;
};

// Parses "NAME: key=value; key=value" (the name [A-Za-z0-9_.-]+; at least one assignment).
// Throws sdk::ParamError naming the --variant option.
Variant parse_variant(const std::string& text);

struct CompareOptions {
  std::vector<Variant> variants;  // empty: heuristic (dispatch.on_demand) vs optimized
  std::filesystem::path output;   // the table as CSV; default <outputs.dir>/compare.csv
  bool variant_outputs = false;   // also write each variant's run outputs to <dir>/<variant>/
  // --replications R: each variant runs with the seeds seed .. seed + R − 1 (the scenario's seed
  // or --seed first; the same seeds for every variant, common random numbers); the table then
  // shows mean ± 95 % CI and the paired differences against the baseline, the CSV a tidy layout.
  std::size_t replications = 1;
  std::string baseline;  // --baseline NAME: the paired differences are against it (default: first)
};

// Runs the scenario once per variant (same seed and demand) and prints a side-by-side table of
// fleet, flights, repositioning, energy, passenger wait and plan adherence, then every other
// metric the dispatch policies report (metrics()); writes it as CSV. A variant that swaps a
// slot's plugin gets that plugin's default params unless it sets them. Bad input in a variant
// throws sdk::ParamError naming it, before any run; a variant whose run fails is marked failed
// (with the reason) and the others run; returns 1 when any failed. With replications > 1 every
// run of a variant is one seed, a failed run counts against its variant's n, and the statistics
// are those of its ok runs (sweep/replication_statistics.hpp).
int compare_command(const GlobalOptions& global, const ScenarioOptions& scenario,
                    const CompareOptions& options);

}  // namespace vertisim::app

namespace vertisim::app {

struct StudyOptions {
  std::filesystem::path file;          // the study YAML
  std::vector<std::string> overrides;  // --set key.path=value, on the study file
  bool figures_only = false;           // redraw the figures (and report) of an existing study
  bool no_figures = false;             // skip the figures
};

// Runs the study of `options.file` (docs/study.md): flight tables (cached), day clustering, one
// fleet plan per (distance, cluster) in planner processes, validation and cross-evaluation runs,
// then study.sqlite, csv/, report.md and figures/ in the study's output folder. Resumable: a
// rerun reuses cached flight tables and solved plans. Returns 130 when interrupted (Ctrl-C).
int study_command(const GlobalOptions& global, const StudyOptions& options);

}  // namespace vertisim::app

namespace vertisim::app {

struct NewPluginOptions {
  std::string kind;           // wind, aircraft, charger, demand, dispatch, output or planner
  std::string name;           // "<kind>.<model>", e.g. dispatch.my_policy ("my_policy" too)
  std::filesystem::path dir;  // the project folder; default ./<model>; must be new or empty
};

// Writes a plugin project of that kind into options.dir from the templates embedded in the
// binary (core/app/templates/): the plugin class, its manifest, a GoogleTest unit test on the
// SDK test kit, CMakeLists.txt with find_package(vertisim), a scenario snippet and a README.
// Returns 2, with one error line, for an unknown kind, a bad name or a non-empty folder.
int new_plugin_command(const NewPluginOptions& options);

}  // namespace vertisim::app

namespace vertisim::app {

struct SweepOptions {
  std::filesystem::path file;          // the sweep YAML
  std::vector<std::string> overrides;  // --set key.path=value, on the sweep file
  bool dry_run = false;                // list the runs and stop
  bool report = false;                 // write <output>/report/ from the database and stop
  bool no_figures = false;             // --report without the figures
  bool collect = false;                // merge <output>/shards/*.sqlite and stop
  std::string backend = "local";       // local or slurm
  std::optional<unsigned> jobs;        // local workers (default: the sweep's jobs, else cores)
  std::string shard;                   // "K/N": run only shard K of N (a Slurm array task)
  std::optional<int> shards;           // slurm: array tasks (default: the sweep's slurm.shards)
  bool wait = false;                   // slurm: follow the array, then collect
  double run_time_limit_s = 0;         // 0: none; a run taking longer is killed and failed
};

// `vertisim sweep` (docs/sweep.md): expands the sweep, checks every run's scenario, then runs
// what the database does not have yet, one process per run (or submits a Slurm job array), and
// records each run as it finishes. Exit 0 when every run is ok, 1 when some failed, 2 for bad
// input, 128 + signal when interrupted (the database stays consistent; run again to resume).
int sweep_command(const GlobalOptions& global, const SweepOptions& options);

}  // namespace vertisim::app
