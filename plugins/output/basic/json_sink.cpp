#include "json_sink.hpp"

#include <filesystem>
#include <stdexcept>

#include "text_format.hpp"
#include "vertisim/sdk/json_text.hpp"
#include "vertisim/sdk/utc_time.hpp"

namespace vertisim::plugins {

sdk::ParamSpecList JsonSink::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"file", K::string, "", "summary.json", "", "the summary file, in the run's output folder"},
  };
  return sdk::param_list(specs);
}

void JsonSink::configure(const sdk::PluginContext& context) {
  file_name_ = context.params.string("file", "summary.json");
  try {
    text::check_file_name(file_name_, "file");
  } catch (const std::runtime_error& e) {
    context.params.fail("file", e.what());
  }
}

void JsonSink::begin(const sdk::RunInfo& run) {
  file_.reset();  // forget any earlier, unfinished run
  scenario_ = run.scenario;
  file_ = std::make_unique<sdk::AtomicFile>(std::filesystem::path(run.output_dir) / file_name_);
}

void JsonSink::row(std::size_t /*table*/, std::span<const sdk::Value> /*values*/) {}

void JsonSink::finish(const sdk::RunSummary& summary) {
  if (!file_) throw std::logic_error("output.json: finish() without begin()");
  std::string out = "{\n  \"scenario\": ";
  sdk::append_json_string(out, scenario_.name);
  out += ",\n  \"scenario_file\": ";
  sdk::append_json_string(out, scenario_.source_file);
  out += ",\n  \"seed\": ";
  text::append_number(out, scenario_.seed);
  out += ",\n  \"start_unix_s\": ";
  text::append_number(out, scenario_.start_unix_s);
  out += ",\n  \"start_utc\": ";
  sdk::append_json_string(out, sdk::format_utc_time(static_cast<double>(scenario_.start_unix_s)));
  out += ",\n  \"horizon_s\": ";
  sdk::append_json_number(out, scenario_.horizon_s);
  out += ",\n  \"metrics\": [";
  for (std::size_t i = 0; i < summary.metrics.size(); ++i) {
    const sdk::Metric& m = summary.metrics[i];
    out += i == 0 ? "\n    {\"name\": " : ",\n    {\"name\": ";
    sdk::append_json_string(out, m.name);
    out += ", \"value\": ";
    sdk::append_json_number(out, m.value);
    out += ", \"unit\": ";
    sdk::append_json_string(out, m.unit);
    out += '}';
  }
  out += summary.metrics.empty() ? "]\n}\n" : "\n  ]\n}\n";
  std::unique_ptr<sdk::AtomicFile> file = std::move(file_);
  file->stream().write(out.data(), static_cast<std::streamsize>(out.size()));
  file->commit();
}

void JsonSink::abort() {
  file_.reset();
}

}  // namespace vertisim::plugins
