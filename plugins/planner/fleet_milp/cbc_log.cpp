#include "cbc_log.hpp"

#include <string_view>

namespace vertisim::plugins::planner {

CbcLogHandler::CbcLogHandler(sdk::Log log, sdk::LogLevel info_level)
    : log_(log), info_level_(info_level) {
  setPrefix(true);  // keeps "Cbc0010I" style ids: they name the component and the message
}

int CbcLogHandler::print() {
  std::string_view text = messageBuffer();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' '))
    text.remove_suffix(1);
  if (text.empty()) return 0;
  sdk::LogLevel level = info_level_;
  switch (currentMessage().severity()) {
    case 'W': level = sdk::LogLevel::warn; break;
    case 'E':
    case 'S': level = sdk::LogLevel::error; break;
    default: break;
  }
  ++lines_;
  if (log_.enabled(level)) log_.write(level, std::string("cbc: ").append(text));
  return 0;
}

CoinMessageHandler* CbcLogHandler::clone() const {
  return new CbcLogHandler(*this);
}

}  // namespace vertisim::plugins::planner
