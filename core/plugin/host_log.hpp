#pragma once
// Routes a plugin's sdk::Log into an spdlog logger of the host.

#include <spdlog/logger.h>

#include <memory>
#include <string>

#include "vertisim/sdk/log.hpp"

namespace vertisim::plugin {

// A logger named after the plugin instance ("plugins.wind"), sharing the default logger's
// sinks and level. Keep it alive as long as the plugin may log.
std::shared_ptr<spdlog::logger> make_plugin_logger(const std::string& instance);

// The sdk::Log that writes into `logger` (which must outlive it).
sdk::Log make_plugin_log(spdlog::logger& logger);

}  // namespace vertisim::plugin
