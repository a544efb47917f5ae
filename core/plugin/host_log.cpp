#include "plugin/host_log.hpp"

#include <spdlog/spdlog.h>

namespace vertisim::plugin {
namespace {

spdlog::level::level_enum to_spdlog(sdk::LogLevel level) {
  switch (level) {
    case sdk::LogLevel::trace:
      return spdlog::level::trace;
    case sdk::LogLevel::debug:
      return spdlog::level::debug;
    case sdk::LogLevel::info:
      return spdlog::level::info;
    case sdk::LogLevel::warn:
      return spdlog::level::warn;
    case sdk::LogLevel::error:
      return spdlog::level::err;
  }
  return spdlog::level::info;
}

sdk::LogLevel from_spdlog(spdlog::level::level_enum level) {
  switch (level) {
    case spdlog::level::trace:
      return sdk::LogLevel::trace;
    case spdlog::level::debug:
      return sdk::LogLevel::debug;
    case spdlog::level::info:
      return sdk::LogLevel::info;
    case spdlog::level::warn:
      return sdk::LogLevel::warn;
    default:
      return sdk::LogLevel::error;
  }
}

void write(void* context, sdk::LogLevel level, std::string_view message) {
  static_cast<spdlog::logger*>(context)->log(to_spdlog(level), "{}", message);
}

}  // namespace

std::shared_ptr<spdlog::logger> make_plugin_logger(const std::string& instance) {
  auto base = spdlog::default_logger();
  auto logger =
      std::make_shared<spdlog::logger>(instance, base->sinks().begin(), base->sinks().end());
  logger->set_level(base->level());
  return logger;
}

sdk::Log make_plugin_log(spdlog::logger& logger) {
  return sdk::Log(&write, &logger, from_spdlog(logger.level()));
}

}  // namespace vertisim::plugin
