#pragma once
// Logging from a plugin into the host's logger. The host owns formatting, levels and sinks;
// a plugin holds a Log by value and calls it. No logging library crosses the ABI.

#include <string>
#include <string_view>

namespace vertisim::sdk {

enum class LogLevel : int { trace = 0, debug, info, warn, error };

class Log {
 public:
  // `context` is opaque to the plugin; the host passes its logger through it.
  using Sink = void (*)(void* context, LogLevel level, std::string_view message);

  Log() = default;
  Log(Sink sink, void* context, LogLevel threshold)
      : sink_(sink), context_(context), threshold_(threshold) {}

  // True when a message at `level` would be written: skip building costly messages otherwise.
  bool enabled(LogLevel level) const { return sink_ != nullptr && level >= threshold_; }

  void write(LogLevel level, std::string_view message) const {
    if (enabled(level)) sink_(context_, level, message);
  }
  void trace(std::string_view m) const { write(LogLevel::trace, m); }
  void debug(std::string_view m) const { write(LogLevel::debug, m); }
  void info(std::string_view m) const { write(LogLevel::info, m); }
  void warn(std::string_view m) const { write(LogLevel::warn, m); }
  void error(std::string_view m) const { write(LogLevel::error, m); }

 private:
  Sink sink_ = nullptr;
  void* context_ = nullptr;
  LogLevel threshold_ = LogLevel::info;
};

}  // namespace vertisim::sdk
