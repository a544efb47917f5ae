#pragma once
// @NAME@: an output sink. Counts the rows of every table of a run and writes, in finish(),
// `<output dir>/@MODEL@.txt`: one line "table <name> <rows>" per table, then one line
// "metric <name> <value> <unit>" per summary metric. The file is written under a temporary
// name (sdk::AtomicFile) and appears only when the run succeeds; abort() leaves nothing.
//
// Parameters:
//   file: @MODEL@.txt   the file name inside the run's output folder

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "vertisim/sdk/output_sink.hpp"

namespace @MODEL@_plugin {

class @CLASS@ final : public vertisim::sdk::OutputSink {
 public:
  // Every key configure() reads, declared once (`vertisim plugins --describe <name>`).
  static vertisim::sdk::ParamSpecList parameters();
  void configure(const vertisim::sdk::PluginContext& context) override;
  void begin(const vertisim::sdk::RunInfo& run) override;
  void row(std::size_t table, std::span<const vertisim::sdk::Value> values) override;
  void finish(const vertisim::sdk::RunSummary& summary) override;
  void abort() override;

 private:
  std::string file_;
  std::string output_dir_;
  std::vector<std::string> tables_;
  std::vector<std::int64_t> rows_;
};

}  // namespace @MODEL@_plugin
