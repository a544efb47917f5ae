// The sweep report: statistics.csv, differences.csv, report.md and report.html from the
// documented schema of sweep.sqlite (docs/sweep.md), and the figures through the Python module.
#include "sweep/sweep_report.hpp"

#include "storage/sqlite_database.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "sweep/replication_statistics.hpp"
#include "vertisim/sdk/atomic_file.hpp"

extern char** environ;

namespace vertisim::sweep {
namespace {

namespace fs = std::filesystem;

// ---- reading the database

class Database {
 public:
  explicit Database(fs::path path) : path_(std::move(path)), db_(open(path_)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("sweep report: '" + path_.string() +
                             "' is not a sweep database: " + what);
  }

  using Row = storage::SqliteStatement;

  template <class F>
  void each(const std::string& sql, F&& f) const {
    try {
      Row s = db_.prepare(sql);
      while (s.next()) f(static_cast<const Row&>(s));
    } catch (const std::runtime_error& e) {
      fail(e.what());
    }
  }

  // Fails naming the first table or column of `reads` the database lacks.
  void require(const std::vector<std::pair<std::string, std::vector<std::string>>>& reads) const {
    std::set<std::string> tables;
    each("SELECT name FROM sqlite_master WHERE type = 'table'",
         [&](const Row& r) { tables.insert(r.text(0)); });
    for (const auto& [table, columns] : reads) {
      if (!tables.count(table)) fail("no table '" + table + "'");
      std::set<std::string> have;
      each("PRAGMA table_info(\"" + table + "\")", [&](const Row& r) { have.insert(r.text(1)); });
      for (const std::string& c : columns)
        if (!have.count(c)) fail("table '" + table + "' has no column '" + c + "'");
    }
  }

 private:
  static storage::SqliteDatabase open(const fs::path& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
      throw std::runtime_error("sweep report: no sweep database '" + path.string() +
                               "' (no such file)");
    return storage::SqliteDatabase(path, storage::SqliteDatabase::Mode::read_only,
                                   "sweep report: database");
  }
  fs::path path_;
  storage::SqliteDatabase db_;
};

// A JSON list of strings (the `metrics` key): the strings, or nullopt when it is not one.
std::optional<std::vector<std::string>> json_strings(const std::string& text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  auto space = [&] {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  };
  space();
  if (i >= text.size() || text[i++] != '[') return std::nullopt;
  space();
  if (i < text.size() && text[i] == ']') {
    ++i;
    space();
    return i == text.size() ? std::optional(out) : std::nullopt;
  }
  while (true) {
    space();
    if (i >= text.size() || text[i++] != '"') return std::nullopt;
    std::string s;
    while (i < text.size() && text[i] != '"') {
      char c = text[i++];
      if (c == '\\') {
        if (i >= text.size()) return std::nullopt;
        const char e = text[i++];
        switch (e) {
          case 'n': c = '\n'; break;
          case 't': c = '\t'; break;
          case 'r': c = '\r'; break;
          case 'b': c = '\b'; break;
          case 'f': c = '\f'; break;
          case 'u': {
            if (i + 4 > text.size()) return std::nullopt;
            const std::string hex = text.substr(i, 4);
            if (hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
              return std::nullopt;
            const unsigned cp = static_cast<unsigned>(std::stoul(hex, nullptr, 16));
            i += 4;
            if (cp < 0x80) {
              s += static_cast<char>(cp);
            } else if (cp < 0x800) {
              s += static_cast<char>(0xC0 | (cp >> 6));
              s += static_cast<char>(0x80 | (cp & 0x3F));
            } else {
              s += static_cast<char>(0xE0 | (cp >> 12));
              s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
              s += static_cast<char>(0x80 | (cp & 0x3F));
            }
            continue;
          }
          default: c = e;  // \" \\ \/
        }
      }
      s += c;
    }
    if (i >= text.size()) return std::nullopt;
    ++i;  // the closing quote
    out.push_back(std::move(s));
    space();
    if (i < text.size() && text[i] == ',') {
      ++i;
      continue;
    }
    if (i < text.size() && text[i] == ']') {
      ++i;
      space();
      return i == text.size() ? std::optional(out) : std::nullopt;
    }
    return std::nullopt;
  }
}

struct Run {
  std::string id;
  std::string variant;
  std::int64_t cell = 0;
  std::int64_t seed = 0;
  std::string status;
  std::string error;
};

struct Sweep {
  std::map<std::string, std::string> keys;
  std::vector<std::string> variants;
  std::string baseline;
  std::vector<std::pair<std::int64_t, std::string>> cells;      // cell, label
  std::vector<Run> runs;                                        // in expansion order
  std::map<std::string, std::map<std::string, double>> values;  // run id -> metric -> value
  std::map<std::string, std::string> units;                     // metric -> unit
  std::vector<std::string> metrics;                             // reported, in order
};

Sweep read_sweep(const fs::path& file) {
  const Database db(file);
  db.require({{"sweep", {"key", "value"}},
              {"variants", {"variant", "position"}},
              {"cells", {"cell", "label"}},
              {"runs", {"run_id", "position", "variant", "cell", "seed", "status", "error"}},
              {"metrics", {"run_id", "metric", "value", "unit"}}});
  Sweep s;
  db.each("SELECT key, value FROM sweep ORDER BY key",
          [&](const Database::Row& r) { s.keys[r.text(0)] = r.text(1); });
  db.each("SELECT variant FROM variants ORDER BY position, variant",
          [&](const Database::Row& r) { s.variants.push_back(r.text(0)); });
  if (s.variants.empty()) db.fail("the table 'variants' is empty");
  s.baseline = s.keys.count("baseline") && !s.keys["baseline"].empty() ? s.keys["baseline"]
                                                                       : s.variants.front();
  if (std::find(s.variants.begin(), s.variants.end(), s.baseline) == s.variants.end())
    db.fail("the baseline '" + s.baseline + "' is not in the table 'variants'");
  db.each("SELECT cell, label FROM cells ORDER BY cell",
          [&](const Database::Row& r) { s.cells.emplace_back(r.integer(0), r.text(1)); });
  if (s.cells.empty()) db.fail("the table 'cells' is empty");
  db.each("SELECT run_id, variant, cell, seed, status, error FROM runs ORDER BY position, run_id",
          [&](const Database::Row& r) {
            s.runs.push_back({r.text(0), r.text(1), r.integer(2), r.integer(3), r.text(4),
                              r.is_null(5) ? std::string() : r.text(5)});
          });
  std::set<std::string> ok;
  for (const Run& r : s.runs)
    if (r.status == "ok") ok.insert(r.id);
  std::set<std::string> all_metrics;
  db.each(
      "SELECT run_id, metric, value, unit FROM metrics WHERE value IS NOT NULL "
      "ORDER BY metric, run_id",
      [&](const Database::Row& r) {
        const std::string metric = r.text(1);
        all_metrics.insert(metric);
        if (!s.units.count(metric) && !r.is_null(3)) s.units[metric] = r.text(3);
        if (ok.count(r.text(0))) s.values[r.text(0)][metric] = r.real(2);
      });
  const std::string listed = s.keys.count("metrics") ? s.keys["metrics"] : "";
  if (!listed.empty()) {
    const auto names = json_strings(listed);
    if (!names) db.fail("the sweep key 'metrics' is not a JSON list of strings: " + listed);
    for (const std::string& n : *names)
      if (std::find(s.metrics.begin(), s.metrics.end(), n) == s.metrics.end())
        s.metrics.push_back(n);
  }
  if (s.metrics.empty()) s.metrics.assign(all_metrics.begin(), all_metrics.end());
  return s;
}

// ---- the statistics

struct Stat {
  std::size_t runs = 0;  // of the variant and cell, any status
  Summary summary;
};

struct Diff {
  std::size_t runs = 0;  // seeds the two variants have in the cell
  PairedDifference paired;
};

struct Tables {
  // [metric][variant][cell index]
  std::map<std::string, std::map<std::string, std::vector<Stat>>> stats;
  // [metric][variant][cell index], variants other than the baseline
  std::map<std::string, std::map<std::string, std::vector<Diff>>> diffs;
};

Tables compute(const Sweep& s) {
  // variant -> cell -> seed -> run
  std::map<std::string, std::map<std::int64_t, std::map<std::int64_t, const Run*>>> by;
  for (const Run& r : s.runs) by[r.variant][r.cell][r.seed] = &r;
  auto value = [&](const Run* r, const std::string& metric) -> std::optional<double> {
    if (r == nullptr || r->status != "ok") return std::nullopt;
    const auto run = s.values.find(r->id);
    if (run == s.values.end()) return std::nullopt;
    const auto v = run->second.find(metric);
    return v == run->second.end() ? std::nullopt : std::optional(v->second);
  };
  Tables t;
  for (const std::string& metric : s.metrics)
    for (const std::string& variant : s.variants)
      for (const auto& [cell, label] : s.cells) {
        const auto& seeds = by[variant][cell];
        std::vector<double> values;
        for (const auto& [seed, run] : seeds)
          if (const auto v = value(run, metric)) values.push_back(*v);
        t.stats[metric][variant].push_back({seeds.size(), summarise(values)});
        if (variant == s.baseline) continue;
        const auto& base = by[s.baseline][cell];
        std::vector<double> a, b;
        std::size_t common = 0;
        for (const auto& [seed, run] : seeds) {
          const auto other = base.find(seed);
          if (other == base.end()) continue;
          ++common;
          const auto x = value(run, metric), y = value(other->second, metric);
          if (x && y) a.push_back(*x), b.push_back(*y);
        }
        t.diffs[metric][variant].push_back({common, paired_difference(a, b)});
      }
  return t;
}

// ---- writing

// The shortest text that reads back as the same double; empty for NaN.
std::string number(double v) {
  if (std::isnan(v)) return {};
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string csv(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + '"';
}

std::string md(const std::string& text) {  // a Markdown table cell
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

void write_file(const fs::path& path, const std::string& text) {
  sdk::AtomicFile out(path);
  out.stream() << text;
  out.commit();
}

std::string unit_of(const Sweep& s, const std::string& metric) {
  const auto it = s.units.find(metric);
  return it == s.units.end() ? std::string() : it->second;
}

std::string statistics_csv(const Sweep& s, const Tables& t) {
  std::string out = "variant,cell,cell_label,metric,unit,n,mean,sd,ci_low,ci_high\n";
  for (const std::string& variant : s.variants)
    for (std::size_t c = 0; c < s.cells.size(); ++c)
      for (const std::string& metric : s.metrics) {
        const Summary& m = t.stats.at(metric).at(variant)[c].summary;
        out += csv(variant) + ',' + std::to_string(s.cells[c].first) + ',' +
               csv(s.cells[c].second) + ',' + csv(metric) + ',' + csv(unit_of(s, metric)) + ',' +
               std::to_string(m.n) + ',' + number(m.mean) + ',' + (m.n > 1 ? number(m.sd) : "") +
               ',' + (m.has_interval ? number(m.low) : "") + ',' +
               (m.has_interval ? number(m.high) : "") + '\n';
      }
  return out;
}

std::string differences_csv(const Sweep& s, const Tables& t) {
  std::string out =
      "variant,baseline,cell,metric,n_pairs,diff_mean,diff_low,diff_high,excludes_zero\n";
  for (const std::string& variant : s.variants) {
    if (variant == s.baseline) continue;
    for (std::size_t c = 0; c < s.cells.size(); ++c)
      for (const std::string& metric : s.metrics) {
        const PairedDifference& p = t.diffs.at(metric).at(variant)[c].paired;
        const Summary& d = p.difference;
        out += csv(variant) + ',' + csv(s.baseline) + ',' + std::to_string(s.cells[c].first) + ',' +
               csv(metric) + ',' + std::to_string(d.n) + ',' + number(d.mean) + ',' +
               (d.has_interval ? number(d.low) : "") + ',' +
               (d.has_interval ? number(d.high) : "") + ',' + (p.excludes_zero ? "1" : "0") + '\n';
      }
  }
  return out;
}

// The text of a table cell: mean ± half width, with n when runs of the cell are missing.
std::string stat_text(const Stat& st, const std::string& unit) {
  std::string text = format_interval(st.summary, unit);
  if (st.summary.n < st.runs) text += " (n=" + std::to_string(st.summary.n) + ")";
  return text;
}

std::string diff_text(const Diff& d, const std::string& unit) {
  std::string text = format_interval(d.paired.difference, unit);
  if (d.paired.excludes_zero) text += " *";
  if (d.paired.difference.n < d.runs) text += " (n=" + std::to_string(d.paired.difference.n) + ")";
  return text;
}

struct Counts {
  std::size_t ok = 0, failed = 0, pending = 0;
};

Counts count(const Sweep& s) {
  Counts c;
  for (const Run& r : s.runs) {
    if (r.status == "ok")
      ++c.ok;
    else if (r.status == "failed")
      ++c.failed;
    else
      ++c.pending;
  }
  return c;
}

std::string key_or(const Sweep& s, const std::string& key, const std::string& fallback) {
  const auto it = s.keys.find(key);
  return it == s.keys.end() || it->second.empty() ? fallback : it->second;
}

std::string seeds_text(const Sweep& s) {
  std::set<std::int64_t> seeds;
  for (const Run& r : s.runs) seeds.insert(r.seed);
  if (seeds.empty()) return "none";
  const std::int64_t lo = *seeds.begin(), hi = *seeds.rbegin();
  if (static_cast<std::int64_t>(seeds.size()) == hi - lo + 1)
    return lo == hi ? std::to_string(lo) : std::to_string(lo) + "–" + std::to_string(hi);
  std::string out;
  for (const std::int64_t x : seeds) out += (out.empty() ? "" : ", ") + std::to_string(x);
  return out;
}

// The figures of a metric that exist, each as (kind, file name of the image, of the link).
struct Figure {
  std::string caption, image, link;
};

std::vector<Figure> figures_of(const fs::path& report_dir, const std::string& metric,
                               const std::vector<std::string>& formats, bool drawn) {
  std::vector<Figure> out;
  if (!drawn) return out;
  const std::pair<const char*, const char*> kinds[] = {{"mean", "mean ± 95 % CI per variant"},
                                                       {"seeds", "distribution over the seeds"}};
  for (const auto& [kind, caption] : kinds) {
    const std::string stem = figure_stem(kind, metric);
    std::string image, link;
    for (const char* ext : {"png", "svg"}) {
      if (std::find(formats.begin(), formats.end(), ext) == formats.end()) continue;
      const std::string name = "figures/" + stem + "." + ext;
      std::error_code ec;
      if (!fs::exists(report_dir / name, ec)) continue;
      if (image.empty()) image = name;
      link = name;  // the SVG when there is one
    }
    if (!image.empty()) out.push_back({caption, image, link});
  }
  return out;
}

const char* kMethod =
    "Means over the ok replications with their 95 % confidence interval, mean ± t(0.975, n − 1) "
    "· s / √n (Student t; no interval for n < 2); (n=k) where fewer than all runs of the variant "
    "and cell are ok.";

std::string report_md(const Sweep& s, const Tables& t, const fs::path& report_dir,
                      const std::vector<std::string>& formats, bool drawn) {
  const Counts c = count(s);
  std::ostringstream o;
  o << "# Sweep " << key_or(s, "name", "(unnamed)") << "\n\n";
  if (s.keys.count("sweep_file")) o << "- sweep file: `" << s.keys.at("sweep_file") << "`\n";
  if (s.keys.count("scenario")) o << "- scenario: `" << s.keys.at("scenario") << "`\n";
  o << "- variants: ";
  for (std::size_t i = 0; i < s.variants.size(); ++i)
    o << (i ? ", " : "") << s.variants[i] << (s.variants[i] == s.baseline ? " (baseline)" : "");
  o << "\n- cells: " << s.cells.size() << "; seeds: " << seeds_text(s) << "\n";
  o << "- runs: " << s.runs.size() << " (" << c.ok << " ok, " << c.failed << " failed, "
    << c.pending << " pending)\n\n"
    << kMethod << "\n";
  for (const std::string& metric : s.metrics) {
    const std::string unit = unit_of(s, metric);
    o << "\n## " << metric << (unit.empty() || unit == "1" ? "" : " [" + unit + "]") << "\n\n";
    o << "| cell |";
    for (const std::string& v : s.variants) o << ' ' << md(v) << " |";
    o << "\n|---|";
    for (std::size_t i = 0; i < s.variants.size(); ++i) o << "---:|";
    o << '\n';
    for (std::size_t k = 0; k < s.cells.size(); ++k) {
      o << "| " << md(s.cells[k].second) << " |";
      for (const std::string& v : s.variants)
        o << ' ' << md(stat_text(t.stats.at(metric).at(v)[k], unit)) << " |";
      o << '\n';
    }
    if (s.variants.size() > 1) {
      o << "\nPaired differences, variant − " << s.baseline
        << ", over the seeds where both runs are ok (`*`: the 95 % interval excludes zero):\n\n";
      o << "| cell |";
      for (const std::string& v : s.variants)
        if (v != s.baseline) o << ' ' << md(v) << " |";
      o << "\n|---|";
      for (std::size_t i = 1; i < s.variants.size(); ++i) o << "---:|";
      o << '\n';
      for (std::size_t k = 0; k < s.cells.size(); ++k) {
        o << "| " << md(s.cells[k].second) << " |";
        for (const std::string& v : s.variants)
          if (v != s.baseline) o << ' ' << md(diff_text(t.diffs.at(metric).at(v)[k], unit)) << " |";
        o << '\n';
      }
    }
    const auto figures = figures_of(report_dir, metric, formats, drawn);
    if (!figures.empty()) o << '\n';
    for (const Figure& f : figures)
      o << "[![" << metric << ": " << f.caption << "](" << f.image << ")](" << f.link << ")\n";
  }
  o << "\n## Failed runs\n\n";
  if (c.failed == 0) {
    o << "None.\n";
  } else {
    o << "| run | variant | cell | seed | error |\n|---|---|---|---:|---|\n";
    for (const Run& r : s.runs)
      if (r.status == "failed")
        o << "| " << r.id << " | " << md(r.variant) << " | " << r.cell << " | " << r.seed << " | "
          << md(r.error) << " |\n";
  }
  if (c.pending > 0)
    o << "\n"
      << c.pending << " run" << (c.pending == 1 ? " has" : "s have") << " not run yet (pending).\n";
  return o.str();
}

std::string report_html(const Sweep& s, const Tables& t, const fs::path& report_dir,
                        const std::vector<std::string>& formats, bool drawn) {
  const Counts c = count(s);
  const std::string name = key_or(s, "name", "(unnamed)");
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Sweep "
    << html(name) << "</title>\n<style>\n"
    << "body { font-family: sans-serif; max-width: 72em; margin: 2em auto; padding: 0 1em; }\n"
    << "table { border-collapse: collapse; margin: 0.5em 0 1em; }\n"
    << "th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; }\n"
    << "th { background: #f4f4f4; }\n"
    << "td.n { text-align: right; white-space: nowrap; font-variant-numeric: tabular-nums; }\n"
    << "td.sig { font-weight: bold; }\n"
    << "figure { display: inline-block; margin: 0.5em; }\n"
    << "img { max-width: 34em; }\n"
    << "</style>\n</head>\n<body>\n";
  o << "<h1>Sweep " << html(name) << "</h1>\n<ul>\n";
  if (s.keys.count("sweep_file"))
    o << "<li>sweep file: <code>" << html(s.keys.at("sweep_file")) << "</code></li>\n";
  if (s.keys.count("scenario"))
    o << "<li>scenario: <code>" << html(s.keys.at("scenario")) << "</code></li>\n";
  o << "<li>variants: ";
  for (std::size_t i = 0; i < s.variants.size(); ++i)
    o << (i ? ", " : "") << html(s.variants[i])
      << (s.variants[i] == s.baseline ? " (baseline)" : "");
  o << "</li>\n<li>cells: " << s.cells.size() << "; seeds: " << seeds_text(s) << "</li>\n";
  o << "<li>runs: " << s.runs.size() << " (" << c.ok << " ok, " << c.failed << " failed, "
    << c.pending << " pending)</li>\n</ul>\n<p>" << html(kMethod) << "</p>\n";
  for (const std::string& metric : s.metrics) {
    const std::string unit = unit_of(s, metric);
    o << "<h2>" << html(metric) << (unit.empty() || unit == "1" ? "" : " [" + html(unit) + "]")
      << "</h2>\n<table>\n<tr><th>cell</th>";
    for (const std::string& v : s.variants) o << "<th>" << html(v) << "</th>";
    o << "</tr>\n";
    for (std::size_t k = 0; k < s.cells.size(); ++k) {
      o << "<tr><td>" << html(s.cells[k].second) << "</td>";
      for (const std::string& v : s.variants)
        o << "<td class=\"n\">" << html(stat_text(t.stats.at(metric).at(v)[k], unit)) << "</td>";
      o << "</tr>\n";
    }
    o << "</table>\n";
    if (s.variants.size() > 1) {
      o << "<p>Paired differences, variant − " << html(s.baseline)
        << ", over the seeds where both runs are ok (*: the 95 % interval excludes zero):</p>\n"
        << "<table>\n<tr><th>cell</th>";
      for (const std::string& v : s.variants)
        if (v != s.baseline) o << "<th>" << html(v) << "</th>";
      o << "</tr>\n";
      for (std::size_t k = 0; k < s.cells.size(); ++k) {
        o << "<tr><td>" << html(s.cells[k].second) << "</td>";
        for (const std::string& v : s.variants) {
          if (v == s.baseline) continue;
          const Diff& d = t.diffs.at(metric).at(v)[k];
          o << "<td class=\"n" << (d.paired.excludes_zero ? " sig" : "") << "\">"
            << html(diff_text(d, unit)) << "</td>";
        }
        o << "</tr>\n";
      }
      o << "</table>\n";
    }
    for (const Figure& f : figures_of(report_dir, metric, formats, drawn))
      o << "<figure><a href=\"" << html(f.link) << "\"><img src=\"" << html(f.image) << "\" alt=\""
        << html(metric + ": " + f.caption) << "\"></a><figcaption>" << html(f.caption)
        << "</figcaption></figure>\n";
  }
  o << "<h2>Failed runs</h2>\n";
  if (c.failed == 0) {
    o << "<p>None.</p>\n";
  } else {
    o << "<table>\n<tr><th>run</th><th>variant</th><th>cell</th><th>seed</th><th>error</th></tr>\n";
    for (const Run& r : s.runs)
      if (r.status == "failed")
        o << "<tr><td><code>" << html(r.id) << "</code></td><td>" << html(r.variant)
          << "</td><td class=\"n\">" << r.cell << "</td><td class=\"n\">" << r.seed << "</td><td>"
          << html(r.error) << "</td></tr>\n";
    o << "</table>\n";
  }
  if (c.pending > 0)
    o << "<p>" << c.pending << " run" << (c.pending == 1 ? " has" : "s have")
      << " not run yet (pending).</p>\n";
  o << "</body>\n</html>\n";
  return o.str();
}

// Runs argv[0] (searched on PATH) with argv; throws naming the command unless it exits 0.
void run_process(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::string command;
  for (const std::string& a : argv) command += (command.empty() ? "" : " ") + a;
  pid_t pid = 0;
  if (const int e = posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ); e != 0)
    throw std::runtime_error("sweep report: cannot start '" + command + "': " + std::strerror(e));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR)
      throw std::runtime_error("sweep report: waiting for '" + command +
                               "': " + std::strerror(errno));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  throw std::runtime_error("sweep report: the figures failed: '" + command + "' " +
                           (WIFEXITED(status)
                                ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                : "was killed by signal " + std::to_string(WTERMSIG(status))));
}

}  // namespace

std::string figure_stem(const std::string& kind, const std::string& metric) {
  std::string stem = kind + "_";
  for (char c : metric)
    stem +=
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' ? c : '_';
  return stem;
}

void write_sweep_report(const fs::path& database, const fs::path& report_dir,
                        const SweepReportOptions& options) {
  const Sweep s = read_sweep(database);
  const Tables t = compute(s);
  fs::create_directories(report_dir);
  write_file(report_dir / "statistics.csv", statistics_csv(s, t));
  write_file(report_dir / "differences.csv", differences_csv(s, t));
  const bool draw = !options.python.empty() && !options.figures_module.empty();
  if (draw) {
    std::string formats;
    for (const std::string& f : options.formats) formats += (formats.empty() ? "" : ",") + f;
    run_process({options.python, options.figures_module.string(), "--sweep", database.string(),
                 (report_dir / "figures").string(), "--statistics",
                 (report_dir / "statistics.csv").string(), "--formats", formats});
  }
  write_file(report_dir / "report.md", report_md(s, t, report_dir, options.formats, draw));
  write_file(report_dir / "report.html", report_html(s, t, report_dir, options.formats, draw));
}

}  // namespace vertisim::sweep
