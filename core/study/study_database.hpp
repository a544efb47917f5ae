#pragma once
// The study's results as tables: one SQLite database (study.sqlite) and the same tables as CSV
// files. docs/study.md documents every table and column.
//
// A table is a name, typed columns and a row source, so that a large table (the flight table:
// about 1.2 million rows for the default study) streams into SQLite and CSV without being held
// as cells in memory.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <variant>
#include <vector>

namespace vertisim::study {

using Cell = std::variant<std::monostate, std::int64_t, double, std::string>;  // monostate: NULL

struct Column {
  std::string name;
  std::string type;  // SQLite type: INTEGER, REAL or TEXT
};

struct StudyTable {
  std::string name;
  std::vector<Column> columns;
  std::size_t rows = 0;
  // Fills `cells` (sized to the columns) with row `i`.
  std::function<void(std::size_t i, std::vector<Cell>& cells)> row;
  // Indexes built after the rows, each a column list ("distance_mi, direction").
  std::vector<std::string> indexes = {};
};

// A table from rows held in memory.
StudyTable table_of(std::string name, std::vector<Column> columns,
                    std::vector<std::vector<Cell>> rows);

// Writes every table into a new SQLite database at `file`: built under a temporary name in the
// same folder, in one transaction, then renamed over `file`, so a reader sees the old database
// or the new one, never a mix. Throws std::runtime_error naming the file and SQLite's message.
void write_study_database(const std::filesystem::path& file, const std::vector<StudyTable>& tables);

// `folder`/<table>.csv for each table (header row, NULL as an empty field), each atomically.
void write_study_csv(const std::filesystem::path& folder, const std::vector<StudyTable>& tables);

}  // namespace vertisim::study
