#include "plugin/search_path.hpp"

#include <algorithm>
#include <system_error>

namespace vertisim::plugin {
namespace {

std::filesystem::path normalised(const std::filesystem::path& p) {
  std::error_code ec;
  auto absolute = std::filesystem::absolute(p, ec);
  auto n = (ec ? p : absolute).lexically_normal();
  if (!n.has_filename() && n != n.root_path())
    n = n.parent_path();  // "/x/" and "/x" are one folder
  return n;
}

// The path with symbolic links resolved as far as it exists, normalised.
std::filesystem::path resolved(const std::filesystem::path& p) {
  std::error_code ec;
  auto r = std::filesystem::weakly_canonical(p, ec);
  return normalised(ec ? p : r);
}

}  // namespace

std::filesystem::path running_executable() {
  std::error_code ec;
  auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe;
}

std::filesystem::path build_tree_plugin_folder() {
  return VERTISIM_BUILD_PLUGIN_DIR;
}

bool in_build_tree(const std::filesystem::path& executable) {
  if (executable.empty()) return false;
  const auto rel = resolved(executable).lexically_relative(resolved(VERTISIM_BUILD_DIR));
  return !rel.empty() && *rel.begin() != "..";
}

std::filesystem::path installed_plugin_folder(const std::filesystem::path& executable) {
  // An absolute VERTISIM_PLUGIN_INSTALL_DIR replaces the executable's folder entirely.
  return normalised(executable.parent_path() / VERTISIM_PLUGIN_DIR_FROM_BINDIR);
}

std::vector<SearchFolder> plugin_search_path(const SearchPathInputs& inputs) {
  std::vector<SearchFolder> out;
  auto add = [&](const std::filesystem::path& folder, const char* origin) {
    if (folder.empty()) return;
    const auto n = normalised(folder);
    const bool seen =
        std::any_of(out.begin(), out.end(), [&](const SearchFolder& f) { return f.folder == n; });
    if (!seen) out.push_back({n, origin});
  };
  for (const auto& f : inputs.command_line) add(f, "--plugin-path");
  std::string_view env = inputs.environment;
  while (!env.empty()) {
    const auto colon = env.find(':');
    add(std::filesystem::path(std::string(env.substr(0, colon))), "VERTISIM_PLUGIN_PATH");
    if (colon == std::string_view::npos) break;
    env.remove_prefix(colon + 1);
  }
  for (const auto& f : inputs.scenario) add(f, "scenario");
  if (inputs.include_defaults) {
    const auto exe = inputs.executable.empty() ? running_executable() : inputs.executable;
    if (!exe.empty()) {
      // The install layout wins, so a prefix installed inside the build tree is still itself;
      // an installed binary's folder is listed even when missing, so errors name it.
      const auto installed = installed_plugin_folder(resolved(exe));
      std::error_code ec;
      if (std::filesystem::is_directory(installed, ec) || !in_build_tree(exe))
        add(installed, "install prefix");
      else
        add(build_tree_plugin_folder(), "build tree");
    }
  }
  return out;
}

}  // namespace vertisim::plugin
