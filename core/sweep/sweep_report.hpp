#pragma once
// The report of a sweep (docs/sweep.md, "Statistics"): read from sweep.sqlite through the
// documented schema alone, written into a report folder.
//
//   statistics.csv   variant, cell, cell_label, metric, unit, n, mean, sd, ci_low, ci_high: per
//                    variant, cell and reported metric over the ok replications (sd empty for
//                    n < 2, the interval empty without one)
//   differences.csv  variant, baseline, cell, metric, n_pairs, diff_mean, diff_low, diff_high,
//                    excludes_zero (1/0): per variant other than the baseline, paired by seed
//                    over the seeds where both runs are ok
//   report.md        one table per reported metric (rows cells, columns variants, mean ± CI),
//   report.html      the paired differences, the runs that failed with their errors, and (HTML:
//                    embedded, both: linked) the figures
//   figures/         drawn by the figures module when options name one (see below)
//
// The reported metrics are the sweep's `metrics` key, or every metric in the database (sorted
// by name) when it is empty or absent. Every file is written atomically (temporary name, then
// rename), and the same database gives byte-identical files.

#include <filesystem>
#include <string>
#include <vector>

namespace vertisim::sweep {

struct SweepReportOptions {
  // The figures: `python figures_module --sweep DATABASE REPORT_DIR/figures --statistics
  // REPORT_DIR/statistics.csv --formats F,...` (python/vertisim_figures.py), run after the CSV
  // files and before report.md/report.html. Either empty: no figures.
  std::string python;
  std::filesystem::path figures_module;
  std::vector<std::string> formats = {"png", "svg"};
};

// Throws std::runtime_error naming the file when the database is missing, is not SQLite or
// lacks a table or column of the schema, or when the figures module fails.
void write_sweep_report(const std::filesystem::path& database,
                        const std::filesystem::path& report_dir, const SweepReportOptions& options);

// The file stem of a metric's figures: "mean_<metric>" and "seeds_<metric>", with every
// character other than letters, digits, '.', '_' and '-' as '_' (vertisim_figures.py agrees).
std::string figure_stem(const std::string& kind, const std::string& metric);

}  // namespace vertisim::sweep
