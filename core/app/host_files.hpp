#pragma once
// Where the running `vertisim` finds itself and its Python modules: the binary that child
// processes re-run (study planners, sweep runs) and the plotting/report modules, installed
// under <prefix>/share/vertisim or, in a build tree, in the source tree's python/.

#include <filesystem>
#include <string>

namespace vertisim::app {

// This binary (plugin::running_executable). Throws std::runtime_error when /proc/self/exe
// cannot be read. If it was replaced on disk while running, Linux reports the old path with
// " (deleted)" appended.
std::filesystem::path this_executable();

// The Python module `name` ("vertisim_figures.py"): the installed copy next to the executable's
// prefix first, then the source tree's; empty when neither exists.
std::filesystem::path python_module(const std::string& name);

// $VERTISIM_PYTHON, else /usr/bin/python3 (Debian's, with matplotlib), else python3 on PATH.
std::string python_interpreter();

}  // namespace vertisim::app
