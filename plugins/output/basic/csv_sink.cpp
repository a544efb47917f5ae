#include "csv_sink.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <type_traits>

#include "text_format.hpp"

namespace vertisim::plugins {

sdk::ParamSpecList CsvSink::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"tables", K::list, "strings", "", "non-empty", "the tables to write; default every table"},
      {"prefix", K::string, "", "", "no '/'", "put in front of each file name"},
  };
  return sdk::param_list(specs);
}

void CsvSink::configure(const sdk::PluginContext& context) {
  const sdk::Params& params = context.params;
  selected_ = params.strings("tables");
  if (params.has("tables") && selected_.empty())
    params.fail("tables", "the list is empty", "leave `tables` out to write every table");
  prefix_ = params.string("prefix", "");
  if (prefix_.find('/') != std::string::npos)
    params.fail("prefix", "must not contain '/'", "it is put in front of each file name");
}

void CsvSink::begin(const sdk::RunInfo& run) {
  abort();  // forget any earlier, unfinished run
  for (const std::string& name : selected_) {
    const bool known = std::any_of(run.tables.begin(), run.tables.end(),
                                   [&](const sdk::TableSchema& t) { return t.name == name; });
    if (known) continue;
    std::string available;
    for (const auto& t : run.tables) available += (available.empty() ? "" : ", ") + t.name;
    throw std::runtime_error("output.csv: unknown table '" + name +
                             "' in `tables`; this run has: " + available);
  }
  try {
    for (const sdk::TableSchema& schema : run.tables) {
      Table& table = tables_.emplace_back(Table{schema.name, schema.columns.size(), nullptr});
      if (!selected_.empty() &&
          std::find(selected_.begin(), selected_.end(), schema.name) == selected_.end())
        continue;
      text::check_file_name(prefix_ + schema.name, "output.csv: table file name");
      table.file = std::make_unique<sdk::AtomicFile>(std::filesystem::path(run.output_dir) /
                                                     (prefix_ + schema.name + ".csv"));
      line_.clear();
      for (std::size_t c = 0; c < schema.columns.size(); ++c) {
        if (c > 0) line_ += ',';
        text::append_csv_field(line_, schema.columns[c]);
      }
      line_ += '\n';
      table.file->stream().write(line_.data(), static_cast<std::streamsize>(line_.size()));
    }
  } catch (...) {
    tables_.clear();  // removes the temporaries created so far
    throw;
  }
}

void CsvSink::row(std::size_t table, std::span<const sdk::Value> values) {
  if (table >= tables_.size())
    throw std::out_of_range("output.csv: no table number " + std::to_string(table));
  Table& t = tables_[table];
  if (!t.file) return;
  if (values.size() != t.columns)
    throw std::invalid_argument("output.csv: table '" + t.name + "' has " +
                                std::to_string(t.columns) + " columns, the row has " +
                                std::to_string(values.size()) + " values");
  line_.clear();
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (c > 0) line_ += ',';
    std::visit(
        [this](const auto& v) {
          if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::string>)
            text::append_csv_field(line_, v);
          else
            text::append_number(line_, v);
        },
        values[c]);
  }
  line_ += '\n';
  t.file->stream().write(line_.data(), static_cast<std::streamsize>(line_.size()));
}

void CsvSink::finish(const sdk::RunSummary& /*summary*/) {
  std::vector<std::filesystem::path> published;
  try {
    for (Table& t : tables_) {
      if (!t.file) continue;
      t.file->commit();
      published.push_back(t.file->target());
    }
  } catch (...) {
    std::error_code ignored;
    for (const auto& p : published) std::filesystem::remove(p, ignored);
    tables_.clear();
    throw;
  }
  tables_.clear();
}

void CsvSink::abort() {
  tables_.clear();
}

}  // namespace vertisim::plugins
