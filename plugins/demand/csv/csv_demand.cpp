#include "csv_demand.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <utility>

#include "vertisim/sdk/network.hpp"
#include "vertisim/sdk/text_lines.hpp"
#include "vertisim/sdk/utc_time.hpp"

namespace vertisim::plugins {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxQuoted = 60;  // characters of a value quoted in a message

// A value quoted in a message, clipped: a huge field does not make a huge message.
std::string clip(std::string_view s) {
  if (s.size() <= kMaxQuoted) return std::string(s);
  return std::string(s.substr(0, kMaxQuoted)) + "... (" + std::to_string(s.size()) + " characters)";
}

struct Field {
  std::string text;
  int column = 0;  // 1-based, where the field starts in the line
};

bool is_space(char c) {
  return c == ' ' || c == '\t';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Splits one line at commas; a field may be quoted, with "" for a quote. Returns false (and the
// column in `bad_column`) for an unterminated quote or text after a closing quote.
bool split(std::string_view line, std::vector<Field>& fields, int& bad_column) {
  fields.clear();
  std::size_t i = 0;
  while (true) {
    while (i < line.size() && is_space(line[i])) ++i;
    Field field;
    field.column = static_cast<int>(i) + 1;
    if (i < line.size() && line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            field.text += '"';
            i += 2;
            continue;
          }
          ++i;
          closed = true;
          break;
        }
        field.text += line[i++];
      }
      while (i < line.size() && is_space(line[i])) ++i;
      if (!closed || (i < line.size() && line[i] != ',')) {
        bad_column = field.column;
        return false;
      }
    } else {
      const std::size_t end = std::min(line.find(',', i), line.size());
      field.text = std::string(trim(line.substr(i, end - i)));
      i = end;
    }
    fields.push_back(std::move(field));
    if (i >= line.size()) return true;
    ++i;  // the comma
  }
}

std::string format_seconds(double s) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, s);
  return (ec == std::errc() ? std::string(buffer, end) : std::to_string(s)) + " s";
}

// "1234-12-31" at the start of `text`.
bool looks_like_date(std::string_view text) {
  if (text.size() < 10 || text[4] != '-' || text[7] != '-') return false;
  for (std::size_t i : {0, 1, 2, 3, 5, 6, 8, 9})
    if (text[i] < '0' || text[i] > '9') return false;
  return true;
}

}  // namespace

void CsvDemand::fail(int line, int column, std::string problem, std::string hint) const {
  throw sdk::ParamError(sdk::SourceMark{file_, line, column}, "", std::move(problem),
                        std::move(hint));
}

sdk::ParamSpecList CsvDemand::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"file", K::string, "", "", "required",
       "arrivals file (time, origin, destination); relative to the scenario file"},
  };
  return sdk::param_list(specs);
}

void CsvDemand::configure(const sdk::PluginContext& context) {
  const sdk::Params& params = context.params;
  const std::string written = params.require_string("file");
  if (written.empty()) params.fail("file", "the file name is empty");
  fs::path path(written);
  if (path.is_relative() && !context.scenario.source_file.empty())
    path = fs::path(context.scenario.source_file).parent_path() / path;
  file_ = path.lexically_normal().string();
  rows_.clear();

  std::error_code ec;
  if (fs::is_directory(path, ec))
    params.fail("file", "'" + file_ + "' is a folder, not an arrivals file");
  if (const auto size = fs::file_size(path, ec); !ec && size > kMaxFileBytes)
    params.fail("file", "'" + file_ + "' has " + std::to_string(size >> 20) +
                            " MiB, beyond the reader's limit of " +
                            std::to_string(kMaxFileBytes >> 20) + " MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    params.fail("file", "cannot open '" + file_ + "': " + std::strerror(error),
                fs::path(written).is_relative()
                    ? "a relative path is resolved against the scenario file's folder"
                    : "");
  }

  const double start = static_cast<double>(context.scenario.start_unix_s);
  std::string text;
  std::vector<Field> fields;
  int line_number = 0;
  int time_index = -1, origin_index = -1, destination_index = -1;
  std::size_t columns = 0;
  bool header_seen = false;
  double previous_time = 0.0;
  int previous_line = 0;  // 0: no row yet
  std::size_t total_bytes = 0;
  const sdk::LineLimits limits{CsvDemand::kMaxLineBytes, CsvDemand::kMaxFileBytes};
  for (sdk::LineRead status;
       (status = sdk::read_line_within(in, text, total_bytes, limits)) != sdk::LineRead::end;) {
    ++line_number;
    if (status == sdk::LineRead::input_too_large)
      fail(line_number, 1,
           "the file is larger than " + std::to_string(kMaxFileBytes >> 20) +
               " MiB, the reader's limit");
    if (status == sdk::LineRead::line_too_long)
      fail(line_number, 1,
           "the line is longer than " + std::to_string(kMaxLineBytes) +
               " characters, the reader's limit",
           "expected rows such as 75.5,A,B");
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (line_number == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 BOM
    const std::string_view content = trim(text);
    if (content.empty() || content.front() == '#') continue;
    int bad_column = 0;
    if (!split(text, fields, bad_column))
      fail(line_number, bad_column, "unterminated quote or text after a closing quote");

    if (!header_seen) {
      header_seen = true;
      columns = fields.size();
      for (std::size_t i = 0; i < fields.size(); ++i) {
        int* slot = fields[i].text == "time"          ? &time_index
                    : fields[i].text == "origin"      ? &origin_index
                    : fields[i].text == "destination" ? &destination_index
                                                      : nullptr;
        if (slot == nullptr) continue;
        if (*slot >= 0)
          fail(line_number, fields[i].column,
               "column '" + clip(fields[i].text) + "' appears twice");
        *slot = static_cast<int>(i);
      }
      for (const auto& [index, name] : {std::pair{time_index, "time"},
                                        {origin_index, "origin"},
                                        {destination_index, "destination"}}) {
        if (index < 0)
          fail(line_number, 1, std::string("the header lacks the column '") + name + "'",
               "expected a header line such as time,origin,destination");
      }
      continue;
    }

    if (fields.size() != columns) {
      const int column =
          fields.size() < columns ? static_cast<int>(text.size()) + 1 : fields[columns].column;
      fail(line_number, column,
           "the row has " + std::to_string(fields.size()) + " fields, the header has " +
               std::to_string(columns),
           fields.size() < columns ? "a column is missing" : "remove the extra field");
    }
    const Field& time_field = fields[static_cast<std::size_t>(time_index)];
    const Field& origin_field = fields[static_cast<std::size_t>(origin_index)];
    const Field& destination_field = fields[static_cast<std::size_t>(destination_index)];

    Row row;
    row.line = line_number;
    row.time_column = time_field.column;
    row.origin_column = origin_field.column;
    row.destination_column = destination_field.column;
    const std::string& t = time_field.text;
    if (t.empty()) fail(line_number, time_field.column, "the time is missing");
    if (looks_like_date(t)) {
      std::string why;
      const auto utc = sdk::parse_utc_time(t, &why, sdk::UtcReason::without_text);
      if (!utc)
        fail(line_number, time_field.column, "cannot read the date-time '" + clip(t) + "'", why);
      row.time_s = *utc - start;
    } else {
      double value = 0.0;
      const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
      if (ec != std::errc() || end != t.data() + t.size())
        fail(line_number, time_field.column, "cannot read the time '" + clip(t) + "'",
             "expected seconds since the scenario start (e.g. 75.5) or an ISO-8601 UTC "
             "date-time (e.g. 2019-07-01T06:30:00Z)");
      if (!std::isfinite(value))
        fail(line_number, time_field.column, "the time '" + clip(t) + "' is not a finite number");
      row.time_s = value;
    }
    if (row.time_s < 0.0)
      fail(line_number, time_field.column,
           "the time " + format_seconds(row.time_s) + " is before the scenario start",
           looks_like_date(t)
               ? "the scenario starts at Unix time " + std::to_string(context.scenario.start_unix_s)
               : std::string());
    if (previous_line > 0 && row.time_s < previous_time)
      fail(line_number, time_field.column,
           "the time " + format_seconds(row.time_s) + " is earlier than the " +
               format_seconds(previous_time) + " of line " + std::to_string(previous_line),
           "rows must be sorted by time");
    row.origin = origin_field.text;
    row.destination = destination_field.text;
    if (row.origin.empty()) fail(line_number, origin_field.column, "the origin is missing");
    if (row.destination.empty())
      fail(line_number, destination_field.column, "the destination is missing");
    if (row.origin == row.destination)
      fail(line_number, destination_field.column,
           "origin and destination are both '" + clip(row.origin) + "'");
    previous_time = row.time_s;
    previous_line = line_number;
    rows_.push_back(std::move(row));
  }
  if (in.bad()) params.fail("file", "cannot read '" + file_ + "': " + std::strerror(errno));
  if (!header_seen)
    fail(line_number + 1, 1, "the file has no header line",
         "expected a header line such as time,origin,destination");
}

std::vector<sdk::PassengerRequest> CsvDemand::generate(const sdk::NetworkInfo& network,
                                                       double horizon_s) {
  auto resolve = [&](const std::string& id, int line, int column) {
    return sdk::require_vertiport(network, id, sdk::SourceMark{file_, line, column}, "");
  };

  std::vector<sdk::PassengerRequest> out;
  out.reserve(rows_.size());
  for (const Row& row : rows_) {
    if (!(row.time_s < horizon_s))
      fail(row.line, row.time_column,
           "the time " + format_seconds(row.time_s) + " is not before the horizon (" +
               format_seconds(horizon_s) + ")");
    out.push_back({row.time_s, resolve(row.origin, row.line, row.origin_column),
                   resolve(row.destination, row.line, row.destination_column)});
  }
  // The file is sorted by time; order equal times by origin, then destination.
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    if (a.arrival_time_s != b.arrival_time_s) return a.arrival_time_s < b.arrival_time_s;
    if (a.origin != b.origin) return a.origin < b.origin;
    return a.destination < b.destination;
  });
  return out;
}

}  // namespace vertisim::plugins
