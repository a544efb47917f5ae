#include "vertisim/sdk/text_lines.hpp"

namespace vertisim::sdk {

LineRead read_line_within(std::istream& in, std::string& line, std::size_t& total_bytes,
                          const LineLimits& limits) {
  line.clear();
  std::streambuf* sb = in.rdbuf();
  if (sb == nullptr) return LineRead::end;
  while (true) {
    const int c = sb->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      return line.empty() ? LineRead::end : LineRead::line;
    }
    if (++total_bytes > limits.max_total_bytes) return LineRead::input_too_large;
    if (c == '\n') return LineRead::line;
    if (line.size() >= limits.max_line_bytes) return LineRead::line_too_long;
    line.push_back(static_cast<char>(c));
  }
}

}  // namespace vertisim::sdk
