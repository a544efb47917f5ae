#include "sweep/sweep_database.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include "config/content_hash.hpp"
#include "storage/sqlite_database.hpp"
#include "vertisim/sdk/atomic_file.hpp"
#include "vertisim/sdk/json_text.hpp"

namespace vertisim::sweep {
namespace {

namespace fs = std::filesystem;
using storage::SqliteDatabase;
using storage::SqliteStatement;

constexpr const char* kSchema = R"(
CREATE TABLE IF NOT EXISTS sweep (key TEXT PRIMARY KEY, value TEXT);
CREATE TABLE IF NOT EXISTS variants (variant TEXT PRIMARY KEY, position INTEGER, overrides TEXT);
CREATE TABLE IF NOT EXISTS axes (axis TEXT PRIMARY KEY, position INTEGER, vals TEXT);
CREATE TABLE IF NOT EXISTS cells (cell INTEGER PRIMARY KEY, label TEXT);
CREATE TABLE IF NOT EXISTS cell_values (cell INTEGER, axis TEXT, value TEXT,
  PRIMARY KEY (cell, axis));
CREATE TABLE IF NOT EXISTS runs (run_id TEXT PRIMARY KEY, position INTEGER, variant TEXT,
  cell INTEGER, seed INTEGER, status TEXT, error TEXT, wall_s REAL, plugins TEXT, shard INTEGER);
CREATE TABLE IF NOT EXISTS metrics (run_id TEXT, metric TEXT, value REAL, unit TEXT,
  PRIMARY KEY (run_id, metric));
)";

std::string json_list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? "," : "") + sdk::json_string(items[i]);
  return out + "]";
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + '"';
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::string sweep_hash(const std::vector<SweepRun>& runs) {
  config::ContentHash h;
  h.add("vertisim sweep");
  for (const SweepRun& r : runs) h.add(r.id);
  return h.hex();
}

void SweepDatabase::exec(const std::string& sql) const {
  db_->exec(sql);
}

// Ends a failed transaction; an error here would hide the one being reported.
void rollback(const SqliteDatabase& db) {
  try {
    db.exec("ROLLBACK");
  } catch (const std::exception&) {
  }
}

SweepDatabase::SweepDatabase(const fs::path& file, const SweepSpec& spec,
                             const std::vector<SweepRun>& all_runs,
                             const std::vector<SweepRun>& runs, const std::string& vertisim_version)
    : file_(file) {
  std::error_code ec;
  if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
  db_ = std::make_unique<SqliteDatabase>(file, SqliteDatabase::Mode::create, "sweep database");
  try {
    exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
    exec("BEGIN IMMEDIATE");
    // A database of another kind (a run's study.sqlite, say) is refused before anything is
    // written into it.
    {
      SqliteStatement tables = db_->prepare("SELECT name FROM sqlite_master WHERE type='table'");
      bool any = false, sweep_table = false;
      while (tables.next()) {
        any = true;
        sweep_table = sweep_table || tables.text(0) == "sweep";
      }
      if (any && !sweep_table)
        throw std::runtime_error(file.string() +
                                 ": not a sweep database (it has no 'sweep' table); give the "
                                 "sweep an output folder of its own");
    }
    exec(kSchema);
    const std::string hash = sweep_hash(all_runs);
    {
      SqliteStatement get = db_->prepare("SELECT value FROM sweep WHERE key='sweep_hash'");
      if (get.next() && get.text(0) != hash) {
        SqliteStatement name = db_->prepare("SELECT value FROM sweep WHERE key='name'");
        const std::string other = name.next() ? name.text(0) : "?";
        throw std::runtime_error(
            file.string() + ": the database holds the runs of another expansion (sweep '" + other +
            "', hash " + get.text(0) + "; this sweep's is " + hash +
            "): the sweep file, its scenario or a plugin version changed; write to another "
            "output folder (--set output=...) or remove the database to start over");
      }
    }
    std::vector<std::string> variant_names;
    for (const auto& v : spec.variants) variant_names.push_back(v.name);
    const std::vector<std::pair<std::string, std::string>> facts{
        {"name", spec.name},
        {"sweep_file", spec.source_file.filename().string()},
        {"scenario", spec.scenario_file.filename().string()},
        {"baseline", spec.baseline},
        {"replications", std::to_string(spec.replications)},
        {"first_seed", std::to_string(spec.first_seed)},
        {"metrics", json_list(spec.metrics)},
        {"runs", std::to_string(all_runs.size())},
        {"sweep_hash", hash},
        {"vertisim_version", vertisim_version}};
    SqliteStatement fact = db_->prepare("INSERT OR REPLACE INTO sweep (key, value) VALUES (?, ?)");
    for (const auto& [k, v] : facts) fact.bind(1, k).bind(2, v).run();
    SqliteStatement variant = db_->prepare("INSERT OR REPLACE INTO variants VALUES (?, ?, ?)");
    for (std::size_t i = 0; i < spec.variants.size(); ++i) {
      std::vector<std::string> texts;
      for (const auto& a : spec.variants[i].assignments) texts.push_back(a.text);
      variant.bind(1, spec.variants[i].name)
          .bind(2, static_cast<std::int64_t>(i))
          .bind(3, json_list(texts))
          .run();
    }
    SqliteStatement axis = db_->prepare("INSERT OR REPLACE INTO axes VALUES (?, ?, ?)");
    for (std::size_t i = 0; i < spec.axes.size(); ++i)
      axis.bind(1, spec.axes[i].key_path)
          .bind(2, static_cast<std::int64_t>(i))
          .bind(3, json_list(spec.axes[i].values))
          .run();
    SqliteStatement cell = db_->prepare("INSERT OR REPLACE INTO cells VALUES (?, ?)");
    SqliteStatement value = db_->prepare("INSERT OR REPLACE INTO cell_values VALUES (?, ?, ?)");
    for (std::size_t c = 0; c < spec.cells(); ++c) {
      cell.bind(1, static_cast<std::int64_t>(c)).bind(2, spec.cell_label(c)).run();
      const auto levels = spec.levels(c);
      for (std::size_t a = 0; a < spec.axes.size(); ++a)
        value.bind(1, static_cast<std::int64_t>(c))
            .bind(2, spec.axes[a].key_path)
            .bind(3, spec.axes[a].labels[levels[a]])
            .run();
    }
    SqliteStatement run = db_->prepare(
        "INSERT OR IGNORE INTO runs (run_id, position, variant, cell, seed, status, "
        "plugins) VALUES (?, ?, ?, ?, ?, 'pending', ?)");
    for (const SweepRun& r : runs)
      run.bind(1, r.id)
          .bind(2, static_cast<std::int64_t>(r.position))
          .bind(3, spec.variants.at(r.variant).name)
          .bind(4, static_cast<std::int64_t>(r.cell))
          .bind(5, static_cast<std::int64_t>(r.seed))
          .bind(6, json_list(r.plugins))
          .run();
    exec("COMMIT");
  } catch (...) {
    rollback(*db_);
    throw;
  }
}

SweepDatabase::~SweepDatabase() = default;

std::set<std::string> SweepDatabase::completed() const {
  std::set<std::string> out;
  SqliteStatement s = db_->prepare("SELECT run_id FROM runs WHERE status='ok'");
  while (s.next()) out.insert(s.text(0));
  return out;
}

std::set<std::string> SweepDatabase::completed_in(const fs::path& file) {
  std::set<std::string> out;
  if (!fs::is_regular_file(file)) return out;
  const SqliteDatabase db(file, SqliteDatabase::Mode::read_only, "sweep database");
  SqliteStatement s = db.prepare("SELECT run_id FROM runs WHERE status='ok'");
  while (s.next()) out.insert(s.text(0));
  return out;
}

std::vector<std::pair<std::string, std::string>> SweepDatabase::failures() const {
  std::vector<std::pair<std::string, std::string>> out;
  SqliteStatement s =
      db_->prepare("SELECT run_id, error FROM runs WHERE status='failed' ORDER BY position");
  while (s.next()) out.emplace_back(s.text(0), s.text(1));
  return out;
}

// The columns of `table` in the attached schema `schema` but its own run_id, with their types.
std::vector<std::pair<std::string, std::string>> table_columns(const SqliteDatabase& db,
                                                               const std::string& schema,
                                                               const std::string& table) {
  std::vector<std::pair<std::string, std::string>> out;
  SqliteStatement s = db.prepare("SELECT name, type FROM pragma_table_info(?, ?)");
  s.bind(1, table).bind(2, schema);
  while (s.next())
    if (s.text(0) != "run_id") out.emplace_back(s.text(0), s.text(1));
  return out;
}

std::string quoted(const std::string& name) {
  return storage::quoted_identifier(name);
}

// Copies the rows of the run tables of `schema` (an attached run or shard database) into the
// sweep's tables of the same name, keyed by the sweep's run id: `run_id` (a run database: every
// row is this run's) or the shard's own run_id column (`run_id` empty).
void copy_run_tables(const SqliteDatabase& db, const std::string& schema,
                     const std::string& run_id) {
  for (const char* table : kRunTables) {
    const auto columns = table_columns(db, schema, table);
    if (columns.empty()) continue;
    std::string create = "CREATE TABLE IF NOT EXISTS main." + quoted(table) + " (run_id TEXT";
    std::string list;
    for (const auto& [name, type] : columns) {
      create += ", " + quoted(name) + " " + type;
      list += ", " + quoted(name);
    }
    db.prepare(create + ")").run();
    db.prepare("CREATE INDEX IF NOT EXISTS main." + quoted(std::string(table) + "_run") + " ON " +
               quoted(table) + " (run_id)")
        .run();
    if (!run_id.empty()) {
      SqliteStatement erase = db.prepare("DELETE FROM main." + quoted(table) + " WHERE run_id = ?");
      erase.bind(1, run_id).run();
      SqliteStatement copy =
          db.prepare("INSERT INTO main." + quoted(table) + " (run_id" + list + ") SELECT ?" + list +
                     " FROM " + schema + "." + quoted(table));
      copy.bind(1, run_id).run();
    } else {
      // Rows of the shard's ok runs replace this database's rows of those runs.
      const std::string ok = "SELECT run_id FROM " + schema + ".runs WHERE status='ok'";
      db.prepare("DELETE FROM main." + quoted(table) + " WHERE run_id IN (" + ok + ")").run();
      db.prepare("INSERT INTO main." + quoted(table) + " (run_id" + list + ") SELECT run_id" +
                 list + " FROM " + schema + "." + quoted(table) + " WHERE run_id IN (" + ok + ")")
          .run();
    }
  }
}

void SweepDatabase::record(const RunResult& r) {
  if (r.ok && !r.tables.empty())
    exec("ATTACH DATABASE " + storage::quoted_literal(r.tables.string()) + " AS run");
  struct Detach {
    const SweepDatabase* self;
    bool attached;
    ~Detach() {
      if (!attached) return;
      try {
        self->exec("DETACH DATABASE run");
      } catch (const std::exception&) {
      }
    }
  } detach{this, r.ok && !r.tables.empty()};
  exec("BEGIN IMMEDIATE");
  try {
    SqliteStatement update =
        db_->prepare("UPDATE runs SET status=?, error=?, wall_s=?, shard=? WHERE run_id=?");
    update.bind(1, std::string(r.ok ? "ok" : "failed"));
    if (r.ok)
      update.bind_null(2);
    else
      update.bind(2, r.error);
    update.bind(3, r.wall_s);
    if (r.shard)
      update.bind(4, static_cast<std::int64_t>(*r.shard));
    else
      update.bind_null(4);
    update.bind(5, r.run_id).run();
    if (db_->changes() != 1)
      throw std::runtime_error(file_.string() + ": no run '" + r.run_id + "' to record");
    SqliteStatement erase = db_->prepare("DELETE FROM metrics WHERE run_id=?");
    erase.bind(1, r.run_id).run();
    SqliteStatement insert = db_->prepare("INSERT OR REPLACE INTO metrics VALUES (?, ?, ?, ?)");
    if (r.ok)
      for (const MetricValue& m : r.metrics)
        insert.bind(1, r.run_id).bind(2, m.name).bind(3, m.value).bind(4, m.unit).run();
    if (detach.attached) copy_run_tables(*db_, "run", r.run_id);
    exec("COMMIT");
  } catch (...) {
    rollback(*db_);
    throw;
  }
}

std::size_t SweepDatabase::merge(const fs::path& shard) {
  if (!fs::is_regular_file(shard))
    throw std::runtime_error(shard.string() + ": no such shard database");
  std::string hash;
  {
    SqliteStatement get = db_->prepare("SELECT value FROM sweep WHERE key='sweep_hash'");
    if (get.next()) hash = get.text(0);
  }
  exec("ATTACH DATABASE " + storage::quoted_literal(shard.string()) + " AS shard");
  std::size_t finished = 0;
  try {
    {
      SqliteStatement other = db_->prepare("SELECT value FROM shard.sweep WHERE key='sweep_hash'");
      const std::string theirs = other.next() ? other.text(0) : "";
      if (theirs != hash)
        throw std::runtime_error(shard.string() + ": a shard of another expansion (hash '" +
                                 theirs + "', this sweep's " + "is " + hash +
                                 "); it is not merged: collect it into its own sweep's folder");
    }
    exec("BEGIN IMMEDIATE");
    // Finished runs of the shard replace this database's, except that an ok run stays ok.
    exec(
        "DELETE FROM metrics WHERE run_id IN (SELECT s.run_id FROM shard.runs s JOIN runs m "
        "ON m.run_id = s.run_id WHERE s.status='ok' OR (s.status='failed' AND "
        "m.status<>'ok'))");
    exec(
        "UPDATE runs SET (status, error, wall_s, shard) = (SELECT s.status, s.error, s.wall_s, "
        "s.shard FROM shard.runs s WHERE s.run_id = runs.run_id) WHERE run_id IN (SELECT "
        "s.run_id FROM shard.runs s WHERE s.status='ok' OR (s.status='failed' AND "
        "runs.status<>'ok'))");
    exec(
        "INSERT OR REPLACE INTO metrics SELECT x.run_id, x.metric, x.value, x.unit FROM "
        "shard.metrics x JOIN shard.runs s ON s.run_id = x.run_id WHERE s.status='ok'");
    copy_run_tables(*db_, "shard", "");
    SqliteStatement count = db_->prepare("SELECT count(*) FROM shard.runs WHERE status<>'pending'");
    if (count.next()) finished = static_cast<std::size_t>(count.integer(0));
    exec("COMMIT");
  } catch (...) {
    rollback(*db_);
    try {
      exec("DETACH DATABASE shard");
    } catch (const std::exception&) {
    }
    throw;
  }
  exec("DETACH DATABASE shard");
  return finished;
}

void SweepDatabase::write_csv(const fs::path& file) const {
  std::vector<std::string> axes;
  {
    SqliteStatement s = db_->prepare("SELECT axis FROM axes ORDER BY position");
    while (s.next()) axes.push_back(s.text(0));
  }
  std::map<std::pair<std::int64_t, std::string>, std::string> values;
  {
    SqliteStatement s = db_->prepare("SELECT cell, axis, value FROM cell_values");
    while (s.next()) values[{s.integer(0), s.text(1)}] = s.text(2);
  }
  sdk::AtomicFile out(file);
  auto& o = out.stream();
  o << "run_id,variant,cell";
  for (const auto& a : axes) o << ',' << csv_field(a);
  o << ",seed,status,metric,value,unit\n";
  SqliteStatement s = db_->prepare(
      "SELECT r.run_id, r.variant, r.cell, r.seed, r.status, m.metric, m.value, m.unit "
      "FROM runs r LEFT JOIN metrics m ON m.run_id = r.run_id ORDER BY r.position, "
      "m.metric");
  while (s.next()) {
    const std::int64_t cell = s.integer(2);
    o << s.text(0) << ',' << csv_field(s.text(1)) << ',' << cell;
    for (const auto& a : axes) o << ',' << csv_field(values[{cell, a}]);
    o << ',' << s.integer(3) << ',' << s.text(4) << ',' << csv_field(s.text(5)) << ',';
    if (!s.is_null(6)) o << number_text(s.real(6));
    o << ',' << csv_field(s.text(7)) << '\n';
  }
  out.commit();
}

}  // namespace vertisim::sweep
