#pragma once
// OutputSink: receives the records of a run (rows of named tables) and its summary.
//
// Atomicity: a sink writes into RunInfo::output_dir, a staging folder the host publishes as a
// whole after a successful run, and closes its files in finish() (see AtomicFile); after abort()
// nothing of this run remains.

#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "vertisim/sdk/plugin.hpp"

namespace vertisim::sdk {

using Value = std::variant<std::int64_t, double, std::string>;

struct TableSchema {
  std::string name;                  // "flights", "passengers", "events", ...
  std::vector<std::string> columns;  // with units in the name where one applies: "duration_s"
};

struct RunInfo {
  ScenarioInfo scenario;
  std::string scenario_text;  // the scenario as run (after overrides), for provenance
  // Where the sink writes its files: exists and is writable when begin() is called. It is the
  // run's staging folder; the host publishes its files in `published_dir` as one set once the
  // run and its audit succeed, and drops them otherwise.
  std::string output_dir;
  std::vector<TableSchema> tables;
  // The output folder the user named, where the files appear. A sink that adds to a file of
  // an earlier run (a database) copies it from here into output_dir first.
  std::string published_dir;
};

struct Metric {
  std::string name;  // "passengers.wait_s.p95"
  double value = 0.0;
  std::string unit;  // "s", "1", "kWh", ...
};

struct RunSummary {
  std::vector<Metric> metrics;
};

class VERTISIM_SDK_EXPORT OutputSink : public Plugin {
 public:
  static constexpr PluginKind kind = PluginKind::output;
  virtual void begin(const RunInfo& run) = 0;
  // One row of table run.tables[table]; values in column order.
  virtual void row(std::size_t table, std::span<const Value> values) = 0;
  // Writes the summary and publishes every file of this run.
  virtual void finish(const RunSummary& summary) = 0;
  // The run failed: drop everything written so far.
  virtual void abort() = 0;
};

}  // namespace vertisim::sdk
