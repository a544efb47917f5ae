#pragma once
// Deterministic text formatting shared by the basic sinks: numbers that read back to the same
// double (std::to_chars, shortest form, independent of the locale), RFC 4180 CSV fields (JSON text:
// vertisim/sdk/json_text.hpp).

#include <cstdint>
#include <string>
#include <string_view>

namespace vertisim::plugins::text {

// Shortest text that parses back to exactly `value`: "0.1", "1e+300", "nan", "inf", "-inf".
void append_number(std::string& out, double value);
void append_number(std::string& out, std::int64_t value);
void append_number(std::string& out, std::uint64_t value);

// A CSV field: quoted, with quotes doubled, when it holds a comma, quote, CR or LF (RFC 4180).
void append_csv_field(std::string& out, std::string_view field);

// Throws std::runtime_error unless `name` is usable as a file name in a folder: not empty, not
// "." or "..", no '/' and no NUL. `what` names the value in the message.
void check_file_name(std::string_view name, std::string_view what);

}  // namespace vertisim::plugins::text
