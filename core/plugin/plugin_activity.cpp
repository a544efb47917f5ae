#include "plugin/plugin_activity.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace vertisim::plugin {
namespace {

thread_local const PluginActivity* innermost = nullptr;

// Async-signal-safe output: write(2) only.
void put(std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(STDERR_FILENO, text.data(), text.size());
    if (n <= 0) return;
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

void put_number(int value) {
  char digits[12];
  int n = 0;
  unsigned v = value < 0 ? 0u : static_cast<unsigned>(value);
  do {
    digits[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0 && n < 11);
  char out[12];
  for (int i = 0; i < n; ++i) out[i] = digits[n - 1 - i];
  put(std::string_view(out, static_cast<std::size_t>(n)));
}

std::string_view signal_name(int sig) {
  switch (sig) {
    case SIGSEGV: return "segmentation fault";
    case SIGBUS: return "bus error";
    case SIGILL: return "illegal instruction";
    case SIGFPE: return "arithmetic exception";
    case SIGABRT: return "aborted";
    default: return "fatal signal";
  }
}

void put_activity(const PluginActivity& a) {
  put("plugin ");
  put(a.plugin);
  if (!a.instance.empty()) {
    put(" (");
    put(a.instance);
    put(")");
  }
  put(" during ");
  put(a.operation);
}

void on_fatal_signal(int sig) {
  put("vertisim: fatal: signal ");
  put_number(sig);
  put(" (");
  put(signal_name(sig));
  put(") ");
  if (const PluginActivity* a = innermost) {
    put("in ");
    put_activity(*a);
  } else {
    put("outside plugin code");
  }
  put("\n");
  // SA_RESETHAND restored the default action: the signal now ends the process as it would
  // have (core dump, wait status), re-raised for the signals a return would not repeat.
  ::raise(sig);
}

void on_exit() {
  if (const PluginActivity* a = innermost) {
    put("vertisim: fatal: ");
    put_activity(*a);
    put(" called exit()\n");
    ::_exit(kPluginExitStatus);
  }
}

bool installed = false;

}  // namespace

PluginActivity::PluginActivity(std::string_view p, std::string_view i, std::string_view o) noexcept
    : plugin(p), instance(i), operation(o), previous_(innermost) {
  innermost = this;
}

PluginActivity::~PluginActivity() {
  innermost = previous_;
}

const PluginActivity* PluginActivity::current() noexcept {
  return innermost;
}

void install_fatal_reports() {
  if (installed) return;
  installed = true;
  // An alternate stack for the main thread, so that a stack overflow can still be reported.
  static char alternate[64 * 1024];
  stack_t stack{};
  stack.ss_sp = alternate;
  stack.ss_size = sizeof alternate;
  ::sigaltstack(&stack, nullptr);
  struct sigaction action {};
  action.sa_handler = on_fatal_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_ONSTACK | SA_NODEFER;
  for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT}) ::sigaction(sig, &action, nullptr);
  std::atexit(on_exit);
}

}  // namespace vertisim::plugin
