#pragma once
// output.sqlite: one SQLite database per study; every run appends to it.
//
// Tables (created when missing):
//   runs     (run_id INTEGER PRIMARY KEY, scenario TEXT, scenario_file TEXT, seed INTEGER,
//             start_unix_s INTEGER, start_utc TEXT, horizon_s REAL, scenario_yaml TEXT)
//            run_id is the creation order: 1 + the largest run_id already in the file. There
//            is no wall-clock timestamp, so the same runs give the same rows.
//   metrics  (run_id INTEGER, name TEXT, value REAL, unit TEXT), one row per summary metric
//   <table>  one per table of the run (flights, passengers, ...): run_id INTEGER, then the
//            table's columns, declared INTEGER, REAL or TEXT after the values of the run's
//            first row of that table (undeclared when a run creates the table without rows).
//            A later run whose table has a column the file lacks adds it (ALTER TABLE).
//            Each table has an index on run_id. Rows keep the order they were written in.
// A NaN double is stored as NULL. Scenario seeds are at most 2^63 − 1; a larger seed would be
// stored with the same 64 bits, i.e. as seed − 2^64.
//
// Atomicity and concurrency: a database directly in the run's output folder (a plain file
// name) belongs to the run's set of files: begin() copies the earlier runs (SQLite's backup)
// into the staging folder the host hands the sink (RunInfo::output_dir), and the host publishes
// the copy with the run's other files. Any other database (an absolute path, `../x.sqlite`, a
// subfolder) is written in place. Rows are staged in a private
// temporary database while the run goes on, so a run in progress holds no lock on the study
// file (other processes may finish their runs meanwhile). finish() copies the run into the
// study file in ONE transaction
// (BEGIN IMMEDIATE … COMMIT, waiting up to busy_timeout for other writers); if any step fails
// it rolls back and nothing of the run is in the file. abort() drops the staged rows: the file
// is left as it was (a file created by begin() and still empty is removed again).
//
// Errors (unwritable or missing folder, a file that is not a database, a read-only file, a
// database locked beyond busy_timeout, a table or column name that clashes) throw
// std::runtime_error naming the file and giving SQLite's message. The file is opened and
// checked in begin(), so such problems surface before the run.
//
// Parameters:
//   file: study.sqlite   the database; a relative path is taken in the run's output folder
//                        (use e.g. ../study.sqlite or an absolute path to share one file
//                        between scenarios with different output folders)
//   busy_timeout: 30 s   how long to wait for another writer's lock (plain number: seconds)
//
// Reserved names: a run table may not be called runs or metrics, and no column may be called
// run_id (SQLite compares names without regard to ASCII case).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "vertisim/sdk/output_sink.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace vertisim::plugins {

class SqliteSink final : public sdk::OutputSink {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  SqliteSink() = default;
  SqliteSink(const SqliteSink&) = delete;
  SqliteSink& operator=(const SqliteSink&) = delete;
  ~SqliteSink() override;

  void configure(const sdk::PluginContext& context) override;
  // Opens (or creates) the database and a private staging database. Forgets an earlier,
  // unfinished run.
  void begin(const sdk::RunInfo& run) override;
  // Stages one row; std::invalid_argument for a row of the wrong width, std::out_of_range for
  // an unknown table.
  void row(std::size_t table, std::span<const sdk::Value> values) override;
  // Appends the run (runs row, metrics, tables) to the database in one transaction.
  void finish(const sdk::RunSummary& summary) override;
  void abort() override;

  // The database file the current (or last) run writes, as resolved in begin().
  const std::string& database() const { return path_; }

 private:
  struct Table {
    std::string name;
    std::vector<std::string> columns;
    std::vector<std::string> types;  // declared types, set by the first row
    bool staged = false;             // the staging table exists (the run has rows)
    sqlite3_stmt* insert = nullptr;  // into the staging table
  };

  [[noreturn]] void fail(const std::string& what) const;
  void exec(const std::string& sql, const char* what);
  void finalize_inserts();
  void close();
  void copy_table(const Table& table, long long run_id);
  void copy_earlier_runs(const std::string& from, const std::string& to);

  std::string file_;
  int busy_timeout_ms_ = 30000;

  std::string path_;   // the file written: in the staging folder when inside the output folder
  std::string shown_;  // the file as the user sees it, for messages
  sqlite3* db_ = nullptr;
  bool created_file_ = false;
  sdk::ScenarioInfo scenario_;
  std::string scenario_text_;
  std::vector<Table> tables_;
};

}  // namespace vertisim::plugins
