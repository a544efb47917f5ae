#pragma once
// What the process is doing in plugin code, so that a plugin that crashes the process (a
// segmentation fault, abort(), a stack overflow) or ends it (exit()) is named on the way out:
//
//   vertisim: fatal: signal 11 (segmentation fault) in plugin wind.crashing (plugins.wind) during
//   wind vertisim: fatal: plugin wind.crashing (plugins.wind) called exit() during wind
//
// guarded_call and library loading mark their activity with a PluginActivity scope; main()
// calls install_fatal_reports() once. The marks are thread-local (flight tables call plugins
// from several threads) and hold views of strings that outlive the scope: three pointer stores,
// cheap enough for every call.
//
// Global state, deliberately: signal handlers and atexit cannot be handed an object. What is
// global is the handler installation and, per thread, the innermost activity.

#include <string_view>

namespace vertisim::plugin {

class PluginActivity {
 public:
  // `plugin` is a plugin name or a library path; `instance` may be empty. The views must stay
  // valid for the scope's lifetime.
  PluginActivity(std::string_view plugin, std::string_view instance,
                 std::string_view operation) noexcept;
  ~PluginActivity();
  PluginActivity(const PluginActivity&) = delete;
  PluginActivity& operator=(const PluginActivity&) = delete;

  // The innermost activity of this thread, or nullptr.
  static const PluginActivity* current() noexcept;

  std::string_view plugin, instance, operation;

 private:
  const PluginActivity* previous_;
};

// Installs handlers for SIGSEGV, SIGBUS, SIGILL, SIGFPE and SIGABRT (on an alternate stack, so a
// stack overflow is reported too) that write one line naming the activity, then let the signal
// end the process as it would have; and an exit handler that turns an exit() called inside
// plugin code into exit status 70 with one line naming the plugin. Idempotent.
void install_fatal_reports();

// The exit status of a process whose plugin called exit() (EX_SOFTWARE).
inline constexpr int kPluginExitStatus = 70;

}  // namespace vertisim::plugin
