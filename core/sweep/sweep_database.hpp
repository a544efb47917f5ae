#pragma once
// sweep.sqlite: a sweep's runs and their scalar metrics (docs/sweep.md has the schema). One
// writer: the sweep process (or one Slurm array task, into its own shard database). Each run's
// result is committed in a transaction of its own, in WAL mode, so a sweep killed at any point
// leaves a consistent database that the next invocation resumes from.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "sweep/sweep_spec.hpp"

namespace vertisim::storage {
class SqliteDatabase;
}

namespace vertisim::sweep {

// A run of the expansion.
struct SweepRun {
  std::string id;            // 16 hex digits, see sweep_runs
  std::size_t position = 0;  // in the expansion: variant-major, then cell, then seed
  std::size_t variant = 0;   // index into SweepSpec::variants
  std::size_t cell = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> plugins;  // "dispatch.on_demand@1.2.0", in slot order
};

struct MetricValue {
  std::string name;
  double value = 0;
  std::string unit;
};

struct RunResult {
  std::string run_id;
  bool ok = false;
  std::string error;  // why it failed: the signal, or the run's error line
  double wall_s = 0;  // the run's process, fork to exit
  std::vector<MetricValue> metrics;
  std::optional<int> shard;  // the Slurm array task that ran it
  // A run database written by the output.sqlite sink, whose `flights` and `passengers` rows
  // are stored with the run (sweeps with `tables: true`); empty: none.
  std::filesystem::path tables;
};

// The run tables a sweep with `tables: true` stores, as output.sqlite names them.
inline constexpr const char* kRunTables[] = {"flights", "passengers"};

// The hash of the run ids in order: the identity of an expansion.
std::string sweep_hash(const std::vector<SweepRun>& runs);

class SweepDatabase {
 public:
  // Opens `file` (created with its folder when missing) for the sweep `spec` whose full
  // expansion is `all_runs`, and records `runs` (all_runs, or one shard's part of it) as pending
  // unless the database has them already. Throws std::runtime_error naming the file when it is
  // not a sweep database or belongs to another expansion (another sweep_hash), with a hint.
  SweepDatabase(const std::filesystem::path& file, const SweepSpec& spec,
                const std::vector<SweepRun>& all_runs, const std::vector<SweepRun>& runs,
                const std::string& vertisim_version);
  ~SweepDatabase();
  SweepDatabase(const SweepDatabase&) = delete;
  SweepDatabase& operator=(const SweepDatabase&) = delete;

  const std::filesystem::path& file() const { return file_; }

  // Ids of the runs whose status is ok.
  std::set<std::string> completed() const;
  // The same of the sweep database `file` (read only; empty when it does not exist), for a
  // shard that should not run again what the main database already has.
  static std::set<std::string> completed_in(const std::filesystem::path& file);
  // Ids and errors of the runs whose status is failed.
  std::vector<std::pair<std::string, std::string>> failures() const;

  // Records a finished run (status ok with its metrics, or failed with its error) in one
  // transaction, replacing what the database held for it.
  void record(const RunResult& result);

  // Copies every finished run of the shard database `shard` into this one, in one transaction.
  // Idempotent; an ok run is never replaced by a failed one. Throws std::runtime_error when
  // `shard` belongs to another expansion. Returns the number of finished runs it held.
  std::size_t merge(const std::filesystem::path& shard);

  // The tidy CSV: one row per run and metric (docs/sweep.md), written atomically.
  void write_csv(const std::filesystem::path& file) const;

 private:
  void exec(const std::string& sql) const;
  std::filesystem::path file_;
  std::unique_ptr<storage::SqliteDatabase> db_;
};

}  // namespace vertisim::sweep
