#include "app/host_files.hpp"

#include <cstdlib>
#include <stdexcept>

#include "plugin/search_path.hpp"

namespace vertisim::app {

namespace fs = std::filesystem;

fs::path this_executable() {
  fs::path exe = plugin::running_executable();
  if (exe.empty()) throw std::runtime_error("cannot read /proc/self/exe to start child processes");
  return exe;
}

fs::path python_module(const std::string& name) {
  const fs::path exe = this_executable();
  for (const fs::path& p : {exe.parent_path() / ".." / "share" / "vertisim" / name,
                            fs::path(VERTISIM_SOURCE_DIR) / "python" / name}) {
    if (fs::exists(p)) return p.lexically_normal();
  }
  return {};
}

std::string python_interpreter() {
  if (const char* env = std::getenv("VERTISIM_PYTHON")) return env;
  return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

}  // namespace vertisim::app
