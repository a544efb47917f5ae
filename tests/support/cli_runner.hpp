#pragma once
// Runs the real `vertisim` binary as a user would, for the command-line tests.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace cli_support {

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// `program arguments 2>&1` through the shell; the exit code, or -1 when it did not exit.
inline CliResult run_cli(const std::string& program, const std::string& arguments) {
  const std::string command = program + " " + arguments + " 2>&1";
  CliResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace cli_support
