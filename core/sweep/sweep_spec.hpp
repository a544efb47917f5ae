#pragma once
// The sweep file: variants × grid cells × replications of one scenario (docs/sweep.md has the
// format). Reading it checks the file's own keys; the scenarios of its runs are checked when
// the sweep is expanded (sweep_runs.hpp).
//
//   name: dispatch-policies        required; [A-Za-z0-9_.-]+
//   scenario: monterey.yaml        required, relative to the sweep file
//   set: {key.path: value}         optional, applied to every run first
//   variants: {NAME: {key.path: value}}   required, at least one; in file order
//   baseline: NAME                 default: the first variant
//   grid: {key.path: [v1, v2]}     optional; axes crossed in file order (row-major)
//   replications: 10               default 1
//   first_seed: 1                  default 1
//   metrics: [name, ...]           reported by --report (every metric is stored); default all
//   jobs: 0                        local workers; 0: every core
//   tables: false                  also store each run's flights and passengers tables
//   output: out/<name>             relative to the working directory
//   slurm: {shards, partition, time, cpus_per_task, mem, account, options: [--x=y]}
//
// Errors are sdk::ParamError "<file>:<line>:<col>: <key.path>: ...", as for scenarios.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace vertisim::sweep {

// One `key.path=value` assignment (the value as YAML text), where it was written.
struct Assignment {
  std::string text;          // "plugins.dispatch.plugin=dispatch.optimized"
  std::string label;         // "variants.optimized.plugins.dispatch.plugin": names it in marks
  std::string file;          // the sweep file, as given
  int line = 0, column = 0;  // of the value
};

struct SweepVariant {
  std::string name;
  std::vector<Assignment> assignments;
};

struct GridAxis {
  std::string key_path;             // "fleet.size"
  std::vector<std::string> values;  // as YAML text, one per level: "24", "{A: 12, B: 12}"
  std::vector<std::string> labels;  // one line each, for tables and figures
};

struct SlurmSpec {
  int shards = 0;  // 0: one per run, at most 100
  std::string partition, time, mem, account;
  int cpus_per_task = 1;
  std::vector<std::string> options;  // verbatim sbatch options, "--qos=short"
};

struct SweepSpec {
  std::string name;
  std::filesystem::path source_file;    // absolute
  std::filesystem::path scenario_file;  // absolute
  std::vector<Assignment> set;
  std::vector<SweepVariant> variants;
  std::string baseline;
  std::vector<GridAxis> axes;
  int replications = 1;
  std::uint64_t first_seed = 1;
  std::vector<std::string> metrics;
  unsigned jobs = 0;
  bool tables = false;               // also store each run's `flights` and `passengers` rows
  std::filesystem::path output_dir;  // as written, relative to the working directory
  SlurmSpec slurm;

  std::size_t cells() const;  // the product of the axes' sizes (1 without a grid)
  // The level of each axis in `cell` (row-major: the last axis varies fastest).
  std::vector<std::size_t> levels(std::size_t cell) const;
  // "fleet.size=24, planning.step=10 min", or "all" without a grid.
  std::string cell_label(std::size_t cell) const;
};

// Reads `file`, applies `overrides` (key.path=value on the sweep file itself) and checks it.
SweepSpec load_sweep(const std::filesystem::path& file,
                     const std::vector<std::string>& overrides = {});

}  // namespace vertisim::sweep
