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

}  // namespace

std::filesystem::path build_tree_plugin_folder() {
  return VERTISIM_BUILD_PLUGIN_DIR;
}
std::filesystem::path installed_plugin_folder() {
  return VERTISIM_INSTALLED_PLUGIN_DIR;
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
    std::error_code ec;
    if (std::filesystem::is_directory(build_tree_plugin_folder(), ec))
      add(build_tree_plugin_folder(), "build tree");
    if (std::filesystem::is_directory(installed_plugin_folder(), ec))
      add(installed_plugin_folder(), "install prefix");
  }
  return out;
}

}  // namespace vertisim::plugin
