#pragma once
// The host's one SQLite wrapper (study.sqlite, sweep.sqlite and their readers): a database
// handle and prepared statements that close themselves, and errors that name the file.
// SQLite stays behind this header.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace vertisim::storage {

class SqliteDatabase;

// A prepared statement. Bind parameters are 1-based, result columns 0-based.
class SqliteStatement {
 public:
  SqliteStatement(SqliteStatement&&) noexcept;
  SqliteStatement& operator=(SqliteStatement&&) noexcept;
  ~SqliteStatement();

  SqliteStatement& bind(int i, std::string_view text);
  SqliteStatement& bind(int i, std::int64_t value);
  SqliteStatement& bind(int i, double value);  // NaN is stored as NULL
  SqliteStatement& bind_null(int i);
  // Runs a statement without rows to its end, then resets it for the next bindings.
  void run();
  // Steps to the next row; false at the end (then the statement is reset).
  bool next();

  bool is_null(int column) const;
  std::string text(int column) const;  // "" for NULL
  std::int64_t integer(int column) const;
  double real(int column) const;
  int columns() const;

 private:
  friend class SqliteDatabase;
  SqliteStatement(const SqliteDatabase& db, sqlite3_stmt* statement);
  const SqliteDatabase* db_;
  sqlite3_stmt* statement_;
};

class SqliteDatabase {
 public:
  enum class Mode { read_only, read_write, create };  // create: read-write, created if missing

  // Throws std::runtime_error "<label> '<file>': cannot open: <why>". `label` names the
  // database in every error ("sweep database").
  SqliteDatabase(const std::filesystem::path& file, Mode mode, std::string label);
  ~SqliteDatabase();
  SqliteDatabase(const SqliteDatabase&) = delete;
  SqliteDatabase& operator=(const SqliteDatabase&) = delete;

  // Runs one or more statements without rows.
  void exec(std::string_view sql) const;
  SqliteStatement prepare(std::string_view sql) const;
  // Rows changed by the last INSERT, UPDATE or DELETE.
  int changes() const;
  // Closes now, reporting a failure (the destructor closes silently).
  void close();

  const std::filesystem::path& file() const { return file_; }
  // "<label> '<file>': <what>: <SQLite's message>".
  [[noreturn]] void fail(std::string_view what) const;

 private:
  std::filesystem::path file_;
  std::string label_;
  sqlite3* db_ = nullptr;
};

// A name quoted as an SQL identifier: "name", inner quotes doubled.
std::string quoted_identifier(std::string_view name);
// A string quoted as an SQL literal: 'text', inner quotes doubled.
std::string quoted_literal(std::string_view text);

}  // namespace vertisim::storage
