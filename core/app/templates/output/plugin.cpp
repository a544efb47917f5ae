#include "@MODEL@.hpp"

#include <filesystem>

#include "vertisim/sdk/atomic_file.hpp"

namespace @MODEL@_plugin {

namespace sdk = vertisim::sdk;

vertisim::sdk::ParamSpecList @CLASS@::parameters() {
  using K = vertisim::sdk::ParamKind;
  // name, kind, unit of a plain number, default, range, doc
  static constexpr vertisim::sdk::ParamSpec specs[] = {
      {"file", K::string, "", "@MODEL@.txt", "", "the file written in the run's output folder"},
  };
  return vertisim::sdk::param_list(specs);
}

void @CLASS@::configure(const sdk::PluginContext& context) {
  file_ = context.params.string("file", "@MODEL@.txt");
  if (file_.empty() || file_.find('/') != std::string::npos)
    context.params.fail("file", "must be a plain file name");
}

void @CLASS@::begin(const sdk::RunInfo& run) {
  output_dir_ = run.output_dir;
  tables_.clear();
  for (const auto& table : run.tables) tables_.push_back(table.name);
  rows_.assign(tables_.size(), 0);
}

void @CLASS@::row(std::size_t table, std::span<const sdk::Value>) { ++rows_.at(table); }

void @CLASS@::finish(const sdk::RunSummary& summary) {
  sdk::AtomicFile file(std::filesystem::path(output_dir_) / file_);
  for (std::size_t i = 0; i < tables_.size(); ++i)
    file.stream() << "table " << tables_[i] << ' ' << rows_[i] << '\n';
  for (const auto& m : summary.metrics)
    file.stream() << "metric " << m.name << ' ' << m.value << ' ' << m.unit << '\n';
  file.commit();
}

void @CLASS@::abort() {}  // nothing is written before finish()

}  // namespace @MODEL@_plugin
