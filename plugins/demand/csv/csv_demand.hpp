#pragma once
// demand.csv: passenger arrivals read from a file, one passenger per row:
//
//   # Monterey day, 2019-07-01 (lines starting with '#' are comments; blank lines are skipped)
//   time,origin,destination
//   0,A,B
//   75.5,B,A
//   2019-07-01T06:30:00Z,A,B
//
// The first line that is neither blank nor a comment is the header; it must name the columns
// `time`, `origin` and `destination`, in any order (other columns, e.g. a passenger id, are
// ignored). Fields are separated by commas and trimmed of spaces; a field may be quoted ("A")
// with "" for a quote inside. Each row has exactly as many fields as the header.
//   time         seconds since the scenario start (a plain number such as 75.5), or an ISO-8601
//                UTC date-time: 2019-07-01T06:30:00Z, 2019-07-01 06:30, 2019-07-01T06:30:00.25Z,
//                2019-07-01T08:30:00+02:00 (converted to UTC), or a date (midnight); the time
//                is then taken relative to the scenario's start (ScenarioInfo::start_unix_s).
//                The forms are those of sdk::parse_utc_time (vertisim/sdk/utc_time.hpp).
//   origin, destination   vertiport ids of the scenario's network, different from each other.
// Rows must be sorted by time (equal times are fine) and lie in [0, horizon).
//
// A bad row is one error, `<file>:<line>:<column>: <problem>[; <hint>]` (an sdk::ParamError
// whose SourceMark is the file, its 1-based line and the column of the offending field): a
// missing or extra field, an unreadable or non-finite time, a time before the previous row's,
// before the scenario start or not before the horizon, an unknown vertiport id (with the
// closest id as a suggestion), origin equal to destination. The file is read and checked in
// configure(); ids and the horizon, which need the network, in generate(). Limits: a file of at
// most kMaxFileBytes and lines of at most kMaxLineBytes characters (a longer one stops the
// reader at once); values quoted in messages are clipped to 60 characters.
//
// Parameters:
//   file: arrivals.csv   required; a relative path is resolved against the folder of the
//                        scenario file (ScenarioInfo::source_file), or the working directory
//                        for a scenario built in code

#include <cstddef>
#include <string>
#include <vector>

#include "vertisim/sdk/demand_model.hpp"

namespace vertisim::plugins {

class CsvDemand final : public sdk::DemandModel {
 public:
  static constexpr std::size_t kMaxFileBytes = std::size_t{1} << 30;  // 1 GiB
  static constexpr std::size_t kMaxLineBytes = 4096;                  // characters per line

  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  void configure(const sdk::PluginContext& context) override;
  // The file's passengers, sorted by time, then origin, then destination.
  std::vector<sdk::PassengerRequest> generate(const sdk::NetworkInfo& network,
                                              double horizon_s) override;

  // The file as resolved in configure().
  const std::string& file() const { return file_; }

 private:
  struct Row {
    double time_s = 0.0;  // since the scenario start
    std::string origin;
    std::string destination;
    int line = 0;
    int time_column = 0;
    int origin_column = 0;
    int destination_column = 0;
  };

  [[noreturn]] void fail(int line, int column, std::string problem, std::string hint = {}) const;

  std::string file_;
  std::vector<Row> rows_;
};

}  // namespace vertisim::plugins
