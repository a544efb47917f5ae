#pragma once
// output.json: the run's summary as one JSON document, `<output_dir>/<file>`:
//
//   {
//     "scenario": "paper_80mi",
//     "scenario_file": "scenarios/paper_80mi.yaml",
//     "seed": 42,
//     "start_unix_s": 1714521600,
//     "start_utc": "2024-05-01T00:00:00Z",
//     "horizon_s": 86400,
//     "metrics": [
//       {"name": "flights.count", "value": 212, "unit": "1"}
//     ]
//   }
//
// Numbers are written in their shortest round-trip form (NaN and infinities as null), strings
// with JSON escapes, keys in this fixed order: identical runs give byte-identical files. The file
// is created in begin() (so an unwritable folder fails before the run) and appears in finish().
//
// Parameters:
//   file: summary.json   the file name inside the run's output folder

#include <cstddef>
#include <memory>
#include <span>
#include <string>

#include "vertisim/sdk/atomic_file.hpp"
#include "vertisim/sdk/output_sink.hpp"

namespace vertisim::plugins {

class JsonSink final : public sdk::OutputSink {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  void configure(const sdk::PluginContext& context) override;
  void begin(const sdk::RunInfo& run) override;
  // Rows are not part of the summary: ignored.
  void row(std::size_t table, std::span<const sdk::Value> values) override;
  void finish(const sdk::RunSummary& summary) override;
  void abort() override;

 private:
  std::string file_name_;
  sdk::ScenarioInfo scenario_;
  std::unique_ptr<sdk::AtomicFile> file_;
};

}  // namespace vertisim::plugins
