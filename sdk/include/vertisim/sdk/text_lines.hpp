#pragma once
// Reading a user's text file line by line within limits, for plugin readers (wind CSV, demand
// CSV): a wrong file (a binary, /dev/zero) must not be read into one endless line, nor a file
// beyond what the reader can hold read to its end before the error.

#include <cstddef>
#include <istream>
#include <string>

#include "vertisim/sdk/abi.hpp"

namespace vertisim::sdk {

struct LineLimits {
  std::size_t max_line_bytes = 4096;       // characters of one line, '\n' excluded
  std::size_t max_total_bytes = 1u << 30;  // of the whole input
};

enum class LineRead {
  line,             // `line` holds the next line
  end,              // no more lines
  line_too_long,    // the line passed max_line_bytes: stop with an error on this line
  input_too_large,  // the input passed max_total_bytes: stop with an error
};

// Reads the next line (without its '\n'; a '\r' before it is kept) into `line`. `total_bytes`
// counts the input read so far across calls (start it at 0). A last line without '\n' is a line.
VERTISIM_SDK_EXPORT LineRead read_line_within(std::istream& in, std::string& line,
                                              std::size_t& total_bytes, const LineLimits& limits);

}  // namespace vertisim::sdk
