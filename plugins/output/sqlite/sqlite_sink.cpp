#include "sqlite_sink.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <system_error>
#include <type_traits>
#include <utility>

#include "vertisim/sdk/utc_time.hpp"

namespace vertisim::plugins {
namespace {

namespace fs = std::filesystem;

// "flights" → "\"flights\"", doubling quotes inside.
std::string quote(std::string_view name) {
  std::string out = "\"";
  for (const char c : name) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

const char* declared_type(const sdk::Value& value) {
  switch (value.index()) {
    case 0: return "INTEGER";
    case 1: return "REAL";
    default: return "TEXT";
  }
}

// A prepared statement, finalized when it goes out of scope.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) {
    if (sqlite3_prepare_v2(db, sql.c_str(), static_cast<int>(sql.size()), &stmt_, nullptr) !=
        SQLITE_OK) {
      sqlite3_finalize(stmt_);
      stmt_ = nullptr;
    }
  }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement() { sqlite3_finalize(stmt_); }
  explicit operator bool() const { return stmt_ != nullptr; }
  sqlite3_stmt* get() const { return stmt_; }

 private:
  sqlite3_stmt* stmt_ = nullptr;
};

int bind(sqlite3_stmt* stmt, int index, const sdk::Value& value) {
  return std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::int64_t>) {
          return sqlite3_bind_int64(stmt, index, v);
        } else if constexpr (std::is_same_v<T, double>) {
          return std::isnan(v) ? sqlite3_bind_null(stmt, index)
                               : sqlite3_bind_double(stmt, index, v);
        } else {
          return sqlite3_bind_text(stmt, index, v.data(), static_cast<int>(v.size()),
                                   SQLITE_TRANSIENT);
        }
      },
      value);
}

int bind_text(sqlite3_stmt* stmt, int index, const std::string& text) {
  return sqlite3_bind_text(stmt, index, text.data(), static_cast<int>(text.size()),
                           SQLITE_TRANSIENT);
}

}  // namespace

void SqliteSink::copy_earlier_runs(const std::string& from, const std::string& to) {
  std::error_code ec;
  if (!fs::exists(from, ec)) return;
  fs::create_directories(fs::path(to).parent_path(), ec);
  // SQLite's online backup: a consistent copy even while another connection writes the file.
  sqlite3* source = nullptr;
  sqlite3* copy = nullptr;
  std::string error;
  if (sqlite3_open_v2(from.c_str(), &source, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    error = sqlite3_errmsg(source);
  } else if (sqlite3_open_v2(to.c_str(), &copy, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                             nullptr) != SQLITE_OK) {
    error = sqlite3_errmsg(copy);
  } else {
    sqlite3_busy_timeout(source, busy_timeout_ms_);
    sqlite3_backup* backup = sqlite3_backup_init(copy, "main", source, "main");
    if (backup == nullptr) {
      error = sqlite3_errmsg(copy);
    } else {
      const int rc = sqlite3_backup_step(backup, -1);
      sqlite3_backup_finish(backup);
      if (rc != SQLITE_DONE) error = sqlite3_errstr(rc);
    }
  }
  sqlite3_close(copy);
  sqlite3_close(source);
  if (!error.empty())
    throw std::runtime_error("output.sqlite: " + from + ": cannot read the earlier runs: " + error);
}

SqliteSink::~SqliteSink() {
  abort();
}

sdk::ParamSpecList SqliteSink::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"file", K::string, "", "study.sqlite", "",
       "the database; relative to the run's output folder"},
      {"busy_timeout", K::quantity, "s", "30 s", "[0, 1 day]",
       "how long to wait for another writer's lock"},
  };
  return sdk::param_list(specs);
}

void SqliteSink::configure(const sdk::PluginContext& context) {
  const sdk::Params& params = context.params;
  file_ = params.string("file", "study.sqlite");
  if (file_.empty()) params.fail("file", "the file name is empty");
  const double timeout_s = params.quantity("busy_timeout", "30 s", {0.0, 86400.0});
  busy_timeout_ms_ = static_cast<int>(std::lround(timeout_s * 1000.0));
}

void SqliteSink::fail(const std::string& what) const {
  const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
  throw std::runtime_error("output.sqlite: " + shown_ + ": " + what + ": " + message);
}

void SqliteSink::exec(const std::string& sql, const char* what) {
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) fail(what);
}

void SqliteSink::finalize_inserts() {
  for (Table& t : tables_) {
    sqlite3_finalize(t.insert);
    t.insert = nullptr;
  }
}

void SqliteSink::close() {
  finalize_inserts();
  if (db_ != nullptr) sqlite3_close(db_);  // rolls back an open transaction
  db_ = nullptr;
}

void SqliteSink::begin(const sdk::RunInfo& run) {
  abort();  // forget any earlier, unfinished run
  // A database directly in the output folder (a plain file name) is part of the run's set: the run
  // appends to a copy in its staging folder, which the host publishes with the run's other files.
  // One outside it (an absolute path, `../study.sqlite`) is shared between folders and written in
  // place, in the run's own transaction.
  const fs::path file(file_);
  const fs::path published = run.published_dir.empty() ? run.output_dir : run.published_dir;
  const fs::path normal = file.lexically_normal();
  // (A file in a subfolder is written in place too: publishing it would replace the subfolder.)
  const bool in_folder = file.is_relative() && normal == normal.filename() && normal != "..";
  shown_ = (file.is_absolute() ? file : published / file).lexically_normal().string();
  path_ = in_folder ? (fs::path(run.output_dir) / normal).string() : shown_;
  if (in_folder && path_ != shown_) copy_earlier_runs(shown_, path_);

  // Names SQLite would confuse with the study tables or with each other.
  std::set<std::string> names;
  for (const sdk::TableSchema& schema : run.tables) {
    const std::string name = lower(schema.name);
    if (schema.name.empty())
      throw std::runtime_error("output.sqlite: " + shown_ + ": a run table has no name");
    if (name == "runs" || name == "metrics" || name.rfind("sqlite_", 0) == 0)
      throw std::runtime_error("output.sqlite: " + shown_ + ": run table '" + schema.name +
                               "' clashes with a table of the study database");
    if (!names.insert(name).second)
      throw std::runtime_error("output.sqlite: " + shown_ + ": run table '" + schema.name +
                               "' appears twice (names are compared without case)");
    std::set<std::string> columns;
    for (const std::string& column : schema.columns) {
      const std::string c = lower(column);
      if (column.empty() || c == "run_id" || !columns.insert(c).second)
        throw std::runtime_error("output.sqlite: " + shown_ + ": table '" + schema.name +
                                 "' has an empty, duplicate or reserved column name '" + column +
                                 "' (run_id is added by the sink)");
    }
  }

  std::error_code ec;
  created_file_ = !fs::exists(path_, ec);
  try {
    const int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
    if (sqlite3_open_v2(path_.c_str(), &db_, flags, nullptr) != SQLITE_OK) fail("cannot open");
    if (sqlite3_db_readonly(db_, "main") == 1) {
      throw std::runtime_error("output.sqlite: " + shown_ + ": the file is read-only");
    }
    sqlite3_extended_result_codes(db_, 1);
    sqlite3_busy_timeout(db_, busy_timeout_ms_);
    // Reads the schema: fails now for a file that is not a database or is locked.
    exec("SELECT count(*) FROM main.sqlite_schema", "cannot read the database");
    exec("ATTACH DATABASE '' AS stage", "cannot create the staging database");
    exec("BEGIN", "cannot start the staging transaction");
  } catch (...) {
    abort();
    throw;
  }
  scenario_ = run.scenario;
  scenario_text_ = run.scenario_text;
  for (const sdk::TableSchema& schema : run.tables)
    tables_.push_back(Table{schema.name, schema.columns, {}, false, nullptr});
}

void SqliteSink::row(std::size_t table, std::span<const sdk::Value> values) {
  if (db_ == nullptr) throw std::logic_error("output.sqlite: row() without begin()");
  if (table >= tables_.size())
    throw std::out_of_range("output.sqlite: no table number " + std::to_string(table));
  Table& t = tables_[table];
  if (values.size() != t.columns.size())
    throw std::invalid_argument("output.sqlite: table '" + t.name + "' has " +
                                std::to_string(t.columns.size()) + " columns, the row has " +
                                std::to_string(values.size()) + " values");
  if (!t.staged) {
    std::string create = "CREATE TABLE stage." + quote(t.name) + " (";
    std::string insert = "INSERT INTO stage." + quote(t.name) + " VALUES (";
    t.types.clear();
    for (std::size_t c = 0; c < values.size(); ++c) {
      t.types.emplace_back(declared_type(values[c]));
      create += (c > 0 ? ", " : "") + quote(t.columns[c]) + " " + t.types.back();
      insert += c > 0 ? ", ?" : "?";
    }
    exec(create + ")", ("cannot create the staging table " + t.name).c_str());
    const std::string sql = insert + ")";
    if (sqlite3_prepare_v2(db_, sql.c_str(), static_cast<int>(sql.size()), &t.insert, nullptr) !=
        SQLITE_OK)
      fail("cannot prepare the insert into " + t.name);
    t.staged = true;
  }
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (bind(t.insert, static_cast<int>(c) + 1, values[c]) != SQLITE_OK)
      fail("cannot bind a value of table " + t.name);
  }
  const int rc = sqlite3_step(t.insert);
  sqlite3_reset(t.insert);
  if (rc != SQLITE_DONE) fail("cannot stage a row of table " + t.name);
}

void SqliteSink::copy_table(const Table& t, long long run_id) {
  const std::string table = "main." + quote(t.name);
  std::string create =
      "CREATE TABLE IF NOT EXISTS " + table + " (run_id INTEGER NOT NULL REFERENCES runs(run_id)";
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    create += ", " + quote(t.columns[c]);
    if (!t.types.empty()) create += " " + t.types[c];
  }
  exec(create + ")", ("cannot create table " + t.name).c_str());
  exec("CREATE INDEX IF NOT EXISTS main." + quote(t.name + "_run_id") + " ON " + quote(t.name) +
           " (run_id)",
       ("cannot index table " + t.name).c_str());

  // Columns an earlier run's table lacks.
  std::set<std::string> existing;
  {
    Statement info(db_, "PRAGMA main.table_info(" + quote(t.name) + ")");
    if (!info) fail("cannot read the columns of table " + t.name);
    int rc = SQLITE_ROW;
    while ((rc = sqlite3_step(info.get())) == SQLITE_ROW) {
      const unsigned char* name = sqlite3_column_text(info.get(), 1);
      existing.insert(lower(name != nullptr ? reinterpret_cast<const char*>(name) : ""));
    }
    if (rc != SQLITE_DONE) fail("cannot read the columns of table " + t.name);
  }
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    if (existing.contains(lower(t.columns[c]))) continue;
    exec("ALTER TABLE " + table + " ADD COLUMN " + quote(t.columns[c]) +
             (t.types.empty() ? "" : " " + t.types[c]),
         ("cannot add column " + t.columns[c] + " to table " + t.name).c_str());
  }
  if (!t.staged) return;  // no rows in this run

  std::string columns;
  for (const std::string& c : t.columns) columns += ", " + quote(c);
  Statement copy(db_, "INSERT INTO " + table + " (run_id" + columns + ") SELECT ?1" + columns +
                          " FROM stage." + quote(t.name) + " ORDER BY rowid");
  if (!copy) fail("cannot prepare the copy of table " + t.name);
  sqlite3_bind_int64(copy.get(), 1, run_id);
  if (sqlite3_step(copy.get()) != SQLITE_DONE) fail("cannot write table " + t.name);
}

void SqliteSink::finish(const sdk::RunSummary& summary) {
  if (db_ == nullptr) throw std::logic_error("output.sqlite: finish() without begin()");
  try {
    finalize_inserts();
    exec("COMMIT", "cannot close the staging transaction");
    exec("BEGIN IMMEDIATE", "cannot lock the database for writing");
    exec(
        "CREATE TABLE IF NOT EXISTS main.runs (run_id INTEGER PRIMARY KEY, scenario TEXT NOT "
        "NULL, scenario_file TEXT NOT NULL, seed INTEGER NOT NULL, start_unix_s INTEGER NOT "
        "NULL, start_utc TEXT NOT NULL, horizon_s REAL NOT NULL, scenario_yaml TEXT NOT NULL)",
        "cannot create table runs");
    exec(
        "CREATE TABLE IF NOT EXISTS main.metrics (run_id INTEGER NOT NULL REFERENCES "
        "runs(run_id), name TEXT NOT NULL, value REAL, unit TEXT NOT NULL)",
        "cannot create table metrics");
    exec("CREATE INDEX IF NOT EXISTS main.metrics_run_id ON metrics (run_id)",
         "cannot index table metrics");

    long long run_id = 1;
    {
      Statement next(db_, "SELECT COALESCE(MAX(run_id), 0) + 1 FROM main.runs");
      if (!next || sqlite3_step(next.get()) != SQLITE_ROW) fail("cannot number the run");
      run_id = sqlite3_column_int64(next.get(), 0);
    }
    {
      Statement insert(db_,
                       "INSERT INTO main.runs (run_id, scenario, scenario_file, seed, "
                       "start_unix_s, start_utc, horizon_s, scenario_yaml) VALUES (?, ?, ?, ?, "
                       "?, ?, ?, ?)");
      if (!insert) fail("cannot prepare the insert into runs");
      sqlite3_stmt* s = insert.get();
      sqlite3_bind_int64(s, 1, run_id);
      bind_text(s, 2, scenario_.name);
      bind_text(s, 3, scenario_.source_file);
      // Scenario seeds are at most 2^63 - 1; a larger one keeps its bits (seed - 2^64).
      sqlite3_bind_int64(s, 4, static_cast<sqlite3_int64>(scenario_.seed));
      sqlite3_bind_int64(s, 5, scenario_.start_unix_s);
      bind_text(s, 6, sdk::format_utc_time(static_cast<double>(scenario_.start_unix_s)));
      bind(s, 7, sdk::Value{scenario_.horizon_s});
      bind_text(s, 8, scenario_text_);
      if (sqlite3_step(s) != SQLITE_DONE) fail("cannot write the runs row");
    }
    {
      Statement insert(db_,
                       "INSERT INTO main.metrics (run_id, name, value, unit) VALUES (?, ?, ?, ?)");
      if (!insert) fail("cannot prepare the insert into metrics");
      sqlite3_stmt* s = insert.get();
      for (const sdk::Metric& m : summary.metrics) {
        sqlite3_bind_int64(s, 1, run_id);
        bind_text(s, 2, m.name);
        bind(s, 3, sdk::Value{m.value});
        bind_text(s, 4, m.unit);
        if (sqlite3_step(s) != SQLITE_DONE) fail("cannot write metric " + m.name);
        sqlite3_reset(s);
      }
    }
    for (const Table& t : tables_) copy_table(t, run_id);
    exec("COMMIT", "cannot commit the run");
  } catch (...) {
    if (sqlite3_get_autocommit(db_) == 0) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    created_file_ = false;  // keep the file: other runs may be in it
    close();
    tables_.clear();
    throw;
  }
  created_file_ = false;
  close();
  tables_.clear();
}

void SqliteSink::abort() {
  close();
  tables_.clear();
  if (created_file_) {
    // A database this run created and nobody wrote to: remove it again.
    std::error_code ec;
    if (fs::exists(path_, ec) && fs::file_size(path_, ec) == 0 && !ec) fs::remove(path_, ec);
    created_file_ = false;
  }
}

}  // namespace vertisim::plugins
