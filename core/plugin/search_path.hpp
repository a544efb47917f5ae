#pragma once
// Where the host looks for plugin libraries, in order:
//   1. --plugin-path folders from the command line
//   2. VERTISIM_PLUGIN_PATH (folders separated by ':')
//   3. plugins.path of the scenario (relative to the scenario file)
//   4. the running binary's own plugin folder, one of:
//      - the install prefix's: <dir of the executable>/../lib/vertisim/plugins (the install
//        layout, so a prefix can be moved or copied anywhere), when that folder exists or the
//        binary is not in the build tree;
//      - the build tree's plugin folder, for a binary inside the build tree it was built in.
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
  bool include_defaults = true;  // the binary's own plugin folder (install prefix or build tree)
  std::filesystem::path executable;  // the binary the defaults are for; "" = this process
};

std::vector<SearchFolder> plugin_search_path(const SearchPathInputs& inputs);

// The running executable (/proc/self/exe); empty when it cannot be read.
std::filesystem::path running_executable();
// The build tree's plugin folder, compiled into this binary.
std::filesystem::path build_tree_plugin_folder();
// Whether `executable` lies inside the build tree this code was built in.
bool in_build_tree(const std::filesystem::path& executable);
// The plugin folder of the install prefix `executable` belongs to:
// <dir of executable>/../lib/vertisim/plugins (the relative path from the install's bin folder to
// its plugin folder, fixed at configure time).
std::filesystem::path installed_plugin_folder(const std::filesystem::path& executable);

}  // namespace vertisim::plugin
