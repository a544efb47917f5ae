#include "study/study_database.hpp"

#include <unistd.h>
#include <charconv>
#include <memory>
#include <stdexcept>

#include "storage/sqlite_database.hpp"
#include "vertisim/sdk/atomic_file.hpp"

namespace vertisim::study {
namespace {

namespace fs = std::filesystem;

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
    storage::SqliteDatabase db(temporary, storage::SqliteDatabase::Mode::create, "study database");
    db.exec("PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF; BEGIN");
    std::vector<Cell> cells;
    for (const StudyTable& t : tables) {
      std::string create = "CREATE TABLE " + storage::quoted_identifier(t.name) + " (";
      std::string insert = "INSERT INTO " + storage::quoted_identifier(t.name) + " VALUES (";
      for (std::size_t c = 0; c < t.columns.size(); ++c) {
        create += (c ? ", " : "") + storage::quoted_identifier(t.columns[c].name) + " " +
                  t.columns[c].type;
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
            stmt.bind(k, *i);
          else if (const auto* d = std::get_if<double>(&v))
            stmt.bind(k, *d);
          else if (const auto* s = std::get_if<std::string>(&v))
            stmt.bind(k, *s);
          else
            stmt.bind_null(k);
        }
        stmt.run();
      }
      for (std::size_t i = 0; i < t.indexes.size(); ++i)
        db.exec("CREATE INDEX " + storage::quoted_identifier(t.name + "_" + std::to_string(i)) +
                " ON " + storage::quoted_identifier(t.name) + " (" + t.indexes[i] + ")");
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
