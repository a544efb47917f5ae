#pragma once
// Where the host looks for plugin libraries, in order:
//   1. --plugin-path folders from the command line
//   2. VERTISIM_PLUGIN_PATH (folders separated by ':')
//   3. plugins.path of the scenario (relative to the scenario file)
//   4. the build tree's plugin folder (when this binary was built there and it exists)
//   5. <install prefix>/lib/vertisim/plugins
// A folder listed twice is searched once, at its first place.

#include <filesystem>
#include <string>
#include <vector>

namespace vertisim::plugin {

struct SearchFolder {
  std::filesystem::path folder;
  std::string origin;  // "--plugin-path", "VERTISIM_PLUGIN_PATH", "scenario", "build tree",
                       // "install prefix"
};

struct SearchPathInputs {
  std::vector<std::filesystem::path> command_line;
  std::string environment;  // value of VERTISIM_PLUGIN_PATH ("" when unset)
  std::vector<std::filesystem::path> scenario;
  bool include_defaults = true;  // the build tree and install prefix
};

std::vector<SearchFolder> plugin_search_path(const SearchPathInputs& inputs);

// The build-tree and install-prefix folders compiled into this binary.
std::filesystem::path build_tree_plugin_folder();
std::filesystem::path installed_plugin_folder();

}  // namespace vertisim::plugin
