// The sweep report (core/sweep/sweep_report.hpp) on a sweep.sqlite built here by hand with the
// schema of docs/sweep.md: 2 variants (a, the baseline, and b), 2 cells, 3 seeds, one failed run;
// statistics.csv and differences.csv against values computed by hand, report.md/report.html,
// byte-identical when written twice, the errors of a database that is not one, and the figures
// of python/vertisim_figures.py (--sweep) drawn from it.
#include "sweep/sweep_report.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "temp_folder.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::read_file;
using test_support::TempFolder;
using vertisim::sweep::SweepReportOptions;
using vertisim::sweep::write_sweep_report;

void exec(sqlite3* db, const std::string& sql) {
  char* error = nullptr;
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK)
      << (error ? error : "") << "\n"
      << sql;
}

// The metric values of the runs, by variant, cell and seed (seed 2 of b in cell 1 failed):
//
//   wait [s]   cell 0 (demand=300)   cell 1 (demand=500)      fleet [1]  cell 0     cell 1
//   a          10 12 14              20 22 27                 a          10 10 10   10 10 10
//   b           6  7 11              15  -  20                b           9 10 11   12  - 12
//
// and a metric `other` that the sweep does not report.
const std::map<std::string, std::vector<std::vector<double>>> kWait = {
    {"a", {{10, 12, 14}, {20, 22, 27}}}, {"b", {{6, 7, 11}, {15, -1, 20}}}};
const std::map<std::string, std::vector<std::vector<double>>> kFleet = {
    {"a", {{10, 10, 10}, {10, 10, 10}}}, {"b", {{9, 10, 11}, {12, -1, 12}}}};

void make_sweep_database(const fs::path& file, const std::string& metrics_key =
                                                   "[\"wait\", "
                                                   "\"fleet\"]") {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  exec(db, R"(
    PRAGMA journal_mode = WAL;
    CREATE TABLE sweep(key TEXT PRIMARY KEY, value TEXT);
    CREATE TABLE variants(variant TEXT PRIMARY KEY, position INTEGER, overrides TEXT);
    CREATE TABLE axes(axis TEXT PRIMARY KEY, position INTEGER, vals TEXT);
    CREATE TABLE cells(cell INTEGER PRIMARY KEY, label TEXT);
    CREATE TABLE cell_values(cell INTEGER, axis TEXT, value TEXT, PRIMARY KEY (cell, axis));
    CREATE TABLE runs(run_id TEXT PRIMARY KEY, position INTEGER, variant TEXT, cell INTEGER,
                      seed INTEGER, status TEXT, error TEXT, wall_s REAL, plugins TEXT,
                      shard INTEGER);
    CREATE TABLE metrics(run_id TEXT, metric TEXT, value REAL, unit TEXT,
                         PRIMARY KEY (run_id, metric));
    INSERT INTO sweep VALUES ('name', 'tiny'), ('sweep_file', 'tiny-sweep.yaml'),
      ('scenario', 'monterey.yaml'), ('baseline', 'a'), ('replications', '3'),
      ('first_seed', '1'), ('sweep_hash', '0123456789abcdef'), ('vertisim_version', '0.0.0');
    INSERT INTO variants VALUES
      ('b', 1, '["plugins.dispatch.plugin=dispatch.first_available"]'),
      ('a', 0, '["plugins.dispatch.plugin=dispatch.on_demand"]');
    INSERT INTO axes VALUES ('demand', 0, '[300, 500]');
    INSERT INTO cells VALUES (0, 'demand=300'), (1, 'demand=500');
    INSERT INTO cell_values VALUES (0, 'demand', '300'), (1, 'demand', '500');
  )");
  exec(db, "INSERT INTO sweep VALUES ('metrics', '" + metrics_key + "')");
  int position = 0;
  for (const char* variant : {"a", "b"})
    for (int cell = 0; cell < 2; ++cell)
      for (int seed = 1; seed <= 3; ++seed) {
        const std::string id =
            std::string(variant) + std::to_string(cell) + std::to_string(seed) + "0000000000000";
        const double wait = kWait.at(variant)[cell][seed - 1];
        const double fleet = kFleet.at(variant)[cell][seed - 1];
        const bool failed = wait < 0;
        exec(db, "INSERT INTO runs VALUES ('" + id + "', " + std::to_string(position++) + ", '" +
                     variant + "', " + std::to_string(cell) + ", " + std::to_string(seed) + ", " +
                     (failed ? "'failed', 'run process killed by signal 11 (Segmentation fault)'"
                             : "'ok', NULL") +
                     ", 1.5, '[\"dispatch.on_demand@1.0.0\"]', NULL)");
        if (failed) continue;
        exec(db, "INSERT INTO metrics VALUES ('" + id + "', 'wait', " + std::to_string(wait) +
                     ", 's'), ('" + id + "', 'fleet', " + std::to_string(fleet) + ", '1'), ('" +
                     id + "', 'other', 1, '1')");
      }
  sqlite3_close(db);
}

// A CSV without quoted fields as rows of fields, header first.
std::vector<std::vector<std::string>> rows_of(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::size_t p = 0;
    while (true) {
      const auto q = line.find(',', p);
      fields.push_back(line.substr(p, q == std::string::npos ? std::string::npos : q - p));
      if (q == std::string::npos) break;
      p = q + 1;
    }
    rows.push_back(fields);
  }
  return rows;
}

// The row whose first fields are `key` (variant, cell, ...).
std::vector<std::string> find_row(const std::vector<std::vector<std::string>>& rows,
                                  const std::vector<std::pair<std::size_t, std::string>>& key) {
  for (const auto& r : rows) {
    bool match = true;
    for (const auto& [c, v] : key) match = match && c < r.size() && r[c] == v;
    if (match) return r;
  }
  return {};
}

double num(const std::string& s) {
  return s.empty() ? -12345.0 : std::stod(s);
}

TEST(SweepReport, StatisticsAgainstHandComputedValues) {
  const TempFolder folder("statistics");
  make_sweep_database(folder.path() / "sweep.sqlite");
  write_sweep_report(folder.path() / "sweep.sqlite", folder.path() / "report", {});
  const auto rows = rows_of(read_file(folder.path() / "report" / "statistics.csv"));
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], (std::vector<std::string>{"variant", "cell", "cell_label", "metric", "unit",
                                               "n", "mean", "sd", "ci_low", "ci_high"}));
  // 2 variants × 2 cells × 2 reported metrics (not `other`), variant by variant in the order of
  // their position.
  ASSERT_EQ(rows.size(), 1u + 8u);
  EXPECT_EQ(rows[1][0], "a");
  EXPECT_EQ(rows.back()[0], "b");
  for (const auto& r : rows) EXPECT_NE(r[3], "other");

  struct Expected {
    std::string variant, cell, metric;
    int n;
    double mean, sd, half_width;
  };
  // t(0.975, 2) = 4.302653, t(0.975, 1) = 12.706205.
  //   a/0/wait {10, 12, 14}: mean 12, sd 2, hw 4.302653 · 2 / √3 = 4.968275
  //   b/0/wait {6, 7, 11}: mean 8, sd √((4 + 1 + 9) / 2) = √7 = 2.645751, hw 6.572411
  //   a/1/wait {20, 22, 27}: mean 23, sd √((9 + 1 + 16) / 2) = √13 = 3.605551, hw 8.956686
  //   b/1/wait {15, 20} (seed 2 failed): mean 17.5, sd √12.5 = 3.535534,
  //            hw 12.706205 · 3.535534 / √2 = 31.765512
  //   a/*/fleet {10, 10, 10}: mean 10, sd 0, hw 0
  //   b/0/fleet {9, 10, 11}: mean 10, sd 1, hw 4.302653 / √3 = 2.484138
  //   b/1/fleet {12, 12}: mean 12, sd 0, hw 0
  const Expected expected[] = {{"a", "0", "wait", 3, 12.0, 2.0, 4.968275},
                               {"b", "0", "wait", 3, 8.0, 2.645751, 6.572411},
                               {"a", "1", "wait", 3, 23.0, 3.605551, 8.956686},
                               {"b", "1", "wait", 2, 17.5, 3.535534, 31.765512},
                               {"a", "0", "fleet", 3, 10.0, 0.0, 0.0},
                               {"a", "1", "fleet", 3, 10.0, 0.0, 0.0},
                               {"b", "0", "fleet", 3, 10.0, 1.0, 2.484138},
                               {"b", "1", "fleet", 2, 12.0, 0.0, 0.0}};
  for (const Expected& e : expected) {
    const auto r = find_row(rows, {{0, e.variant}, {1, e.cell}, {3, e.metric}});
    ASSERT_EQ(r.size(), 10u) << e.variant << '/' << e.cell << '/' << e.metric;
    EXPECT_EQ(r[2], e.cell == "0" ? "demand=300" : "demand=500");
    EXPECT_EQ(r[4], e.metric == "wait" ? "s" : "1");
    EXPECT_EQ(r[5], std::to_string(e.n));
    EXPECT_NEAR(num(r[6]), e.mean, 1e-9) << e.variant << '/' << e.cell << '/' << e.metric;
    EXPECT_NEAR(num(r[7]), e.sd, 1e-6) << e.variant << '/' << e.cell << '/' << e.metric;
    EXPECT_NEAR(num(r[8]), e.mean - e.half_width, 1e-5) << e.variant << '/' << e.cell;
    EXPECT_NEAR(num(r[9]), e.mean + e.half_width, 1e-5) << e.variant << '/' << e.cell;
  }
  // Shortest round-trip numbers: the mean 17.5 is written as such.
  EXPECT_EQ(find_row(rows, {{0, "b"}, {1, "1"}, {3, "wait"}})[6], "17.5");
}

TEST(SweepReport, PairedDifferencesAgainstHandComputedValues) {
  const TempFolder folder("differences");
  make_sweep_database(folder.path() / "sweep.sqlite");
  write_sweep_report(folder.path() / "sweep.sqlite", folder.path() / "report", {});
  const auto rows = rows_of(read_file(folder.path() / "report" / "differences.csv"));
  ASSERT_EQ(rows.size(), 1u + 4u);  // b − a, 2 cells × 2 metrics
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"variant", "baseline", "cell", "metric", "n_pairs",
                                      "diff_mean", "diff_low", "diff_high", "excludes_zero"}));
  struct Expected {
    std::string cell, metric;
    int n;
    double mean, half_width;
    std::string excludes;
  };
  //   0/wait {6−10, 7−12, 11−14} = {−4, −5, −3}: mean −4, sd 1, hw 2.484138:
  //          [−6.484138, −1.515862] excludes zero
  //   1/wait seeds 1 and 3 only: {15−20, 20−27} = {−5, −7}: mean −6, sd √2,
  //          hw 12.706205 · √2 / √2 = 12.706205: [−18.706, 6.706] does not
  //   0/fleet {−1, 0, 1}: mean 0, sd 1, hw 2.484138, does not
  //   1/fleet {2, 2}: mean 2, sd 0, hw 0: [2, 2] excludes zero
  const Expected expected[] = {{"0", "wait", 3, -4.0, 2.484138, "1"},
                               {"1", "wait", 2, -6.0, 12.706205, "0"},
                               {"0", "fleet", 3, 0.0, 2.484138, "0"},
                               {"1", "fleet", 2, 2.0, 0.0, "1"}};
  for (const Expected& e : expected) {
    const auto r = find_row(rows, {{0, "b"}, {2, e.cell}, {3, e.metric}});
    ASSERT_EQ(r.size(), 9u) << e.cell << '/' << e.metric;
    EXPECT_EQ(r[1], "a");
    EXPECT_EQ(r[4], std::to_string(e.n));
    EXPECT_NEAR(num(r[5]), e.mean, 1e-9) << e.cell << '/' << e.metric;
    EXPECT_NEAR(num(r[6]), e.mean - e.half_width, 1e-5) << e.cell << '/' << e.metric;
    EXPECT_NEAR(num(r[7]), e.mean + e.half_width, 1e-5) << e.cell << '/' << e.metric;
    EXPECT_EQ(r[8], e.excludes) << e.cell << '/' << e.metric;
  }
}

TEST(SweepReport, ReportTablesAndFailedRuns) {
  const TempFolder folder("report");
  make_sweep_database(folder.path() / "sweep.sqlite");
  write_sweep_report(folder.path() / "sweep.sqlite", folder.path() / "report", {});
  const std::string md = read_file(folder.path() / "report" / "report.md");
  for (const char* text :
       {"# Sweep tiny\n", "- variants: a (baseline), b\n", "- cells: 2; seeds: 1–3\n",
        "- runs: 12 (11 ok, 1 failed, 0 pending)\n", "\n## wait [s]\n\n| cell | a | b |\n",
        "| demand=300 | 12.00 ± 4.97 s | 8.000 ± 6.572 s |\n",
        "| demand=500 | 23.00 ± 8.96 s | 17.50 ± 31.77 s (n=2) |\n", "\n## fleet\n",
        "| demand=300 | 10 ± 0 | 10.00 ± 2.48 |\n", "Paired differences, variant − a",
        "| demand=300 | -4.000 ± 2.484 s * |\n", "| demand=500 | -6.00 ± 12.71 s (n=2) |\n",
        "| demand=500 | 2 ± 0 * (n=2) |\n", "## Failed runs\n",
        "| b120000000000000 | b | 1 | 2 | run process killed by signal 11 (Segmentation fault) "
        "|\n"})
    EXPECT_NE(md.find(text), std::string::npos) << text << "\n" << md;
  EXPECT_EQ(md.find("other"), std::string::npos) << md;
  EXPECT_LT(md.find("## wait"), md.find("## fleet")) << md;  // the order of the metrics key
  EXPECT_EQ(md.find("figures/"), std::string::npos) << md;   // none drawn
  const std::string html = read_file(folder.path() / "report" / "report.html");
  for (const char* text :
       {"<!DOCTYPE html>", "<h2>wait [s]</h2>", "<th>a</th><th>b</th>",
        "<td class=\"n sig\">-4.000 ± 2.484 s *</td>", "<td class=\"n\">17.50 ± 31.77 s (n=2)</td>",
        "run process killed by signal 11 (Segmentation fault)"})
    EXPECT_NE(html.find(text), std::string::npos) << text << "\n" << html;
  // No temporary left behind.
  for (const auto& entry : fs::directory_iterator(folder.path() / "report"))
    EXPECT_EQ(entry.path().filename().string().find("tmp"), std::string::npos) << entry.path();
}

TEST(SweepReport, EveryMetricWhenTheSweepListsNone) {
  const TempFolder folder("all-metrics");
  make_sweep_database(folder.path() / "sweep.sqlite", "[]");
  write_sweep_report(folder.path() / "sweep.sqlite", folder.path() / "report", {});
  const auto rows = rows_of(read_file(folder.path() / "report" / "statistics.csv"));
  ASSERT_EQ(rows.size(), 1u + 12u);  // 2 variants × 2 cells × 3 metrics, by name
  EXPECT_EQ(rows[1][3], "fleet");
  EXPECT_EQ(rows[2][3], "other");
  EXPECT_EQ(rows[3][3], "wait");
}

TEST(SweepReport, ByteIdenticalWhenWrittenTwice) {
  const TempFolder folder("twice");
  make_sweep_database(folder.path() / "sweep.sqlite");
  const fs::path first = folder.path() / "first", second = folder.path() / "second";
  write_sweep_report(folder.path() / "sweep.sqlite", first, {});
  std::map<std::string, std::string> files;
  for (const char* f : {"statistics.csv", "differences.csv", "report.md", "report.html"})
    files[f] = read_file(first / f);
  write_sweep_report(folder.path() / "sweep.sqlite", first, {});
  write_sweep_report(folder.path() / "sweep.sqlite", second, {});
  for (const auto& [name, text] : files) {
    EXPECT_FALSE(text.empty()) << name;
    EXPECT_EQ(read_file(first / name), text) << name;
    EXPECT_EQ(read_file(second / name), text) << name;
  }
}

// The message of the runtime_error write_sweep_report throws, or "" when it does not.
std::string error_of(const fs::path& database, const fs::path& report) {
  try {
    write_sweep_report(database, report, {});
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return {};
}

TEST(SweepReport, ADatabaseThatIsNotOneIsOneClearError) {
  const TempFolder folder("errors");
  const fs::path report = folder.path() / "report";
  const fs::path missing = folder.path() / "nowhere.sqlite";
  EXPECT_EQ(error_of(missing, report),
            "sweep report: no sweep database '" + missing.string() + "' (no such file)");

  const fs::path text = folder.path() / "text.sqlite";
  std::ofstream(text) << "this is not a database, but it is long enough to have a header........"
                         "......................................................................";
  const std::string not_sqlite = error_of(text, report);
  EXPECT_NE(not_sqlite.find("'" + text.string() + "' is not a sweep database: "), std::string::npos)
      << not_sqlite;

  const fs::path study = folder.path() / "study.sqlite";  // SQLite, but another schema
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(study.c_str(), &db), SQLITE_OK);
  exec(db, "CREATE TABLE study(key TEXT PRIMARY KEY, value TEXT);");
  sqlite3_close(db);
  EXPECT_EQ(error_of(study, report),
            "sweep report: '" + study.string() + "' is not a sweep database: no table 'sweep'");

  const fs::path old = folder.path() / "old.sqlite";  // a column missing
  make_sweep_database(old);
  ASSERT_EQ(sqlite3_open(old.c_str(), &db), SQLITE_OK);
  exec(db, "ALTER TABLE runs DROP COLUMN error;");
  sqlite3_close(db);
  EXPECT_EQ(error_of(old, report), "sweep report: '" + old.string() +
                                       "' is not a sweep database: table 'runs' has no column "
                                       "'error'");
  EXPECT_FALSE(fs::exists(report / "report.md"));
}

// The figures: python/vertisim_figures.py --sweep, run by the report, PNG and SVG of both kinds
// per reported metric, linked and embedded by the HTML, byte-identical when drawn again.
TEST(SweepReport, FiguresAreDrawnLinkedAndDeterministic) {
  // Debian's python3 with matplotlib (scripts/setup.sh installs both): a missing one fails.
  ASSERT_TRUE(fs::exists("/usr/bin/python3")) << "no /usr/bin/python3: run scripts/setup.sh";
  const TempFolder folder("figures");
  make_sweep_database(folder.path() / "sweep.sqlite");
  SweepReportOptions options;
  options.python = "/usr/bin/python3";
  options.figures_module = fs::path(VERTISIM_SOURCE_DIR) / "python" / "vertisim_figures.py";
  const fs::path report = folder.path() / "report";
  write_sweep_report(folder.path() / "sweep.sqlite", report, options);
  std::map<std::string, std::string> figures;
  for (const char* stem : {"mean_wait", "seeds_wait", "mean_fleet", "seeds_fleet"})
    for (const char* ext : {".png", ".svg"}) {
      const fs::path f = report / "figures" / (std::string(stem) + ext);
      ASSERT_TRUE(fs::exists(f)) << f;
      EXPECT_GT(fs::file_size(f), 1000u) << f;
      figures[f.filename().string()] = read_file(f);
    }
  EXPECT_FALSE(fs::exists(report / "figures" / "mean_other.png"));
  const std::string html = read_file(report / "report.html");
  EXPECT_NE(html.find("<a href=\"figures/mean_wait.svg\"><img src=\"figures/mean_wait.png\""),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<img src=\"figures/seeds_fleet.png\""), std::string::npos) << html;
  const std::string md = read_file(report / "report.md");
  EXPECT_NE(md.find("(figures/mean_wait.png)](figures/mean_wait.svg)"), std::string::npos) << md;
  const std::string html_once = html;
  write_sweep_report(folder.path() / "sweep.sqlite", report, options);
  for (const auto& [name, bytes] : figures)
    EXPECT_EQ(read_file(report / "figures" / name), bytes) << name;
  EXPECT_EQ(read_file(report / "report.html"), html_once);

  // A failing module is an error naming the command.
  options.figures_module = folder.path() / "no_such_module.py";
  try {
    write_sweep_report(folder.path() / "sweep.sqlite", report, options);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the figures failed: '/usr/bin/python3 "),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
