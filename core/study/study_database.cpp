#include "study/study_database.hpp"

#include <sqlite3.h>

#include <unistd.h>
#include <charconv>
#include <memory>
#include <stdexcept>

#include "vertisim/sdk/atomic_file.hpp"

namespace vertisim::study {
namespace {

namespace fs = std::filesystem;

struct CloseDb {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
struct FinalizeStmt {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};

class Database {
 public:
  explicit Database(const fs::path& file) : file_(file) {
    sqlite3* raw = nullptr;
    const int rc =
        sqlite3_open_v2(file.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
    db_.reset(raw);
    if (rc != SQLITE_OK) fail("cannot open");
  }
  void exec(const std::string& sql) {
    char* message = nullptr;
    if (sqlite3_exec(db_.get(), sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
      const std::string what = message ? message : "unknown error";
      sqlite3_free(message);
      throw std::runtime_error("study database '" + file_.string() + "': " + what +
                               " (in: " + sql.substr(0, 80) + ")");
    }
  }
  std::unique_ptr<sqlite3_stmt, FinalizeStmt> prepare(const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_.get(), sql.c_str(), -1, &s, nullptr) != SQLITE_OK) fail(sql.c_str());
    return std::unique_ptr<sqlite3_stmt, FinalizeStmt>(s);
  }
  [[noreturn]] void fail(const char* what) {
    throw std::runtime_error("study database '" + file_.string() + "': " + what + ": " +
                             (db_ ? sqlite3_errmsg(db_.get()) : "out of memory"));
  }
  void close() {
    if (db_ && sqlite3_close(db_.release()) != SQLITE_OK)
      throw std::runtime_error("study database '" + file_.string() + "': cannot close");
  }

 private:
  fs::path file_;
  std::unique_ptr<sqlite3, CloseDb> db_;
};

std::string quoted(const std::string& name) {
  return "\"" + name + "\"";
}

void put_csv_cell(std::string& out, const Cell& c) {
  if (const auto* i = std::get_if<std::int64_t>(&c)) {
    char buf[24];
    out.append(buf, std::to_chars(buf, buf + sizeof buf, *i).ptr);
  } else if (const auto* d = std::get_if<double>(&c)) {
    char buf[32];
    out.append(buf, std::to_chars(buf, buf + sizeof buf, *d).ptr);
  } else if (const auto* s = std::get_if<std::string>(&c)) {
    if (s->find_first_of(",\"\n\r") == std::string::npos) {
      out += *s;
    } else {
      out += '"';
      for (char ch : *s) {
        if (ch == '"') out += '"';
        out += ch;
      }
      out += '"';
    }
  }
}

}  // namespace

StudyTable table_of(std::string name, std::vector<Column> columns,
                    std::vector<std::vector<Cell>> rows) {
  auto data = std::make_shared<std::vector<std::vector<Cell>>>(std::move(rows));
  StudyTable t{std::move(name), std::move(columns), data->size(), {}};
  t.row = [data](std::size_t i, std::vector<Cell>& cells) { cells = (*data)[i]; };
  return t;
}

void write_study_database(const fs::path& file, const std::vector<StudyTable>& tables) {
  if (!file.parent_path().empty()) fs::create_directories(file.parent_path());
  const fs::path temporary = file.string() + ".tmp-" + std::to_string(::getpid());
  fs::remove(temporary);
  try {
    Database db(temporary);
    db.exec("PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF; BEGIN");
    std::vector<Cell> cells;
    for (const StudyTable& t : tables) {
      std::string create = "CREATE TABLE " + quoted(t.name) + " (";
      std::string insert = "INSERT INTO " + quoted(t.name) + " VALUES (";
      for (std::size_t c = 0; c < t.columns.size(); ++c) {
        create += (c ? ", " : "") + quoted(t.columns[c].name) + " " + t.columns[c].type;
        insert += c ? ",?" : "?";
      }
      db.exec(create + ")");
      auto stmt = db.prepare(insert + ")");
      cells.assign(t.columns.size(), Cell{});
      for (std::size_t r = 0; r < t.rows; ++r) {
        t.row(r, cells);
        for (std::size_t c = 0; c < cells.size(); ++c) {
          const int k = static_cast<int>(c) + 1;
          const Cell& v = cells[c];
          if (const auto* i = std::get_if<std::int64_t>(&v))
            sqlite3_bind_int64(stmt.get(), k, *i);
          else if (const auto* d = std::get_if<double>(&v))
            sqlite3_bind_double(stmt.get(), k, *d);
          else if (const auto* s = std::get_if<std::string>(&v))
            sqlite3_bind_text(stmt.get(), k, s->c_str(), static_cast<int>(s->size()),
                              SQLITE_TRANSIENT);
          else
            sqlite3_bind_null(stmt.get(), k);
        }
        if (sqlite3_step(stmt.get()) != SQLITE_DONE) db.fail(("insert into " + t.name).c_str());
        sqlite3_reset(stmt.get());
      }
      for (std::size_t i = 0; i < t.indexes.size(); ++i)
        db.exec("CREATE INDEX " + quoted(t.name + "_" + std::to_string(i)) + " ON " +
                quoted(t.name) + " (" + t.indexes[i] + ")");
    }
    db.exec("COMMIT");
    db.close();
    fs::rename(temporary, file);
  } catch (...) {
    std::error_code ec;
    fs::remove(temporary, ec);
    throw;
  }
}

void write_study_csv(const fs::path& folder, const std::vector<StudyTable>& tables) {
  fs::create_directories(folder);
  std::vector<Cell> cells;
  for (const StudyTable& t : tables) {
    sdk::AtomicFile file(folder / (t.name + ".csv"));
    std::string buf;
    for (std::size_t c = 0; c < t.columns.size(); ++c) buf += (c ? "," : "") + t.columns[c].name;
    buf += '\n';
    cells.assign(t.columns.size(), Cell{});
    for (std::size_t r = 0; r < t.rows; ++r) {
      t.row(r, cells);
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (c) buf += ',';
        put_csv_cell(buf, cells[c]);
      }
      buf += '\n';
      if (buf.size() > (1 << 16)) {
        file.stream().write(buf.data(), static_cast<std::streamsize>(buf.size()));
        buf.clear();
      }
    }
    file.stream().write(buf.data(), static_cast<std::streamsize>(buf.size()));
    file.commit();
  }
}

}  // namespace vertisim::study
