#include "storage/sqlite_database.hpp"

#include <sqlite3.h>

#include <stdexcept>

namespace vertisim::storage {

SqliteDatabase::SqliteDatabase(const std::filesystem::path& file, Mode mode, std::string label)
    : file_(file), label_(std::move(label)) {
  const int flags = mode == Mode::read_only    ? SQLITE_OPEN_READONLY
                    : mode == Mode::read_write ? SQLITE_OPEN_READWRITE
                                               : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  if (sqlite3_open_v2(file.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error(label_ + " '" + file_.string() + "': cannot open: " + why);
  }
  sqlite3_busy_timeout(db_, 10000);  // a reader waits for another process's commit
}

SqliteDatabase::~SqliteDatabase() {
  if (db_) sqlite3_close(db_);
}

void SqliteDatabase::close() {
  if (db_ && sqlite3_close(db_) != SQLITE_OK) fail("cannot close");
  db_ = nullptr;
}

void SqliteDatabase::fail(std::string_view what) const {
  throw std::runtime_error(label_ + " '" + file_.string() + "': " + std::string(what) + ": " +
                           (db_ ? sqlite3_errmsg(db_) : "closed"));
}

void SqliteDatabase::exec(std::string_view sql) const {
  char* message = nullptr;
  const std::string text(sql);
  if (sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string why = message ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    throw std::runtime_error(label_ + " '" + file_.string() + "': " + why +
                             " (in: " + text.substr(0, 80) + ")");
  }
}

SqliteStatement SqliteDatabase::prepare(std::string_view sql) const {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &s, nullptr) != SQLITE_OK) {
    sqlite3_finalize(s);
    fail("cannot prepare '" + std::string(sql.substr(0, 80)) + "'");
  }
  return SqliteStatement(*this, s);
}

int SqliteDatabase::changes() const {
  return sqlite3_changes(db_);
}

SqliteStatement::SqliteStatement(const SqliteDatabase& db, sqlite3_stmt* statement)
    : db_(&db), statement_(statement) {}

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
    : db_(other.db_), statement_(other.statement_) {
  other.statement_ = nullptr;
}

SqliteStatement& SqliteStatement::operator=(SqliteStatement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(statement_);
    db_ = other.db_;
    statement_ = other.statement_;
    other.statement_ = nullptr;
  }
  return *this;
}

SqliteStatement::~SqliteStatement() {
  sqlite3_finalize(statement_);
}

SqliteStatement& SqliteStatement::bind(int i, std::string_view text) {
  sqlite3_bind_text(statement_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  return *this;
}

SqliteStatement& SqliteStatement::bind(int i, std::int64_t value) {
  sqlite3_bind_int64(statement_, i, value);
  return *this;
}

SqliteStatement& SqliteStatement::bind(int i, double value) {
  sqlite3_bind_double(statement_, i, value);  // SQLite itself stores a NaN as NULL
  return *this;
}

SqliteStatement& SqliteStatement::bind_null(int i) {
  sqlite3_bind_null(statement_, i);
  return *this;
}

void SqliteStatement::run() {
  if (sqlite3_step(statement_) != SQLITE_DONE) {
    sqlite3_reset(statement_);
    db_->fail("cannot write");
  }
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
}

bool SqliteStatement::next() {
  const int rc = sqlite3_step(statement_);
  if (rc == SQLITE_ROW) return true;
  sqlite3_reset(statement_);
  if (rc != SQLITE_DONE) db_->fail("cannot read");
  return false;
}

bool SqliteStatement::is_null(int c) const {
  return sqlite3_column_type(statement_, c) == SQLITE_NULL;
}

std::string SqliteStatement::text(int c) const {
  const auto* p = sqlite3_column_text(statement_, c);
  return p ? std::string(reinterpret_cast<const char*>(p),
                         static_cast<std::size_t>(sqlite3_column_bytes(statement_, c)))
           : std::string();
}

std::int64_t SqliteStatement::integer(int c) const {
  return sqlite3_column_int64(statement_, c);
}

double SqliteStatement::real(int c) const {
  return sqlite3_column_double(statement_, c);
}

int SqliteStatement::columns() const {
  return sqlite3_column_count(statement_);
}

std::string quoted_identifier(std::string_view name) {
  std::string out = "\"";
  for (char c : name) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + '"';
}

std::string quoted_literal(std::string_view text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + '\'';
}

}  // namespace vertisim::storage
