#pragma once
// output.csv: one CSV file per table of the run, `<output_dir>/<prefix><table>.csv`, with a
// header row of the column names. Doubles are written in their shortest round-trip form, so
// identical runs give byte-identical files; fields holding a comma, quote or line break are
// quoted per RFC 4180. Lines end in "\n". Files appear only in finish() (sdk::AtomicFile). The
// run summary is not written here: output.json writes it.
//
// Parameters:
//   tables: [flights, passengers]   only these tables (default: every table of the run); a name
//                                   the run does not have fails in begin(), listing the others
//   prefix: ""                      put in front of every file name, e.g. "run1_"

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "vertisim/sdk/atomic_file.hpp"
#include "vertisim/sdk/output_sink.hpp"

namespace vertisim::plugins {

class CsvSink final : public sdk::OutputSink {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  void configure(const sdk::PluginContext& context) override;
  // Creates the temporary files and writes their header rows. Throws std::runtime_error for an
  // unknown table in `tables` or a folder it cannot write.
  void begin(const sdk::RunInfo& run) override;
  void row(std::size_t table, std::span<const sdk::Value> values) override;
  // Publishes every file; if one fails, removes those already published and rethrows.
  void finish(const sdk::RunSummary& summary) override;
  void abort() override;

 private:
  struct Table {
    std::string name;
    std::size_t columns = 0;
    std::unique_ptr<sdk::AtomicFile> file;  // null: this table is not written
  };

  std::vector<std::string> selected_;  // `tables`; empty: every table
  std::string prefix_;
  std::vector<Table> tables_;  // parallel to RunInfo::tables
  std::string line_;           // reused for every row
};

}  // namespace vertisim::plugins
