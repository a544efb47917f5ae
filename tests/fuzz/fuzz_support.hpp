#pragma once
// Shared by the fuzz entry points (tests/fuzz/*_fuzz.cpp). Each entry point is one
// LLVMFuzzerTestOneInput that feeds its bytes to one reader of hostile input, built two ways
// (tests/fuzz/CMakeLists.txt): with libFuzzer by scripts/fuzz.sh, and with the normal compiler
// and replay_main.cpp as the CTest test fuzz.<target>.replay, which replays the seed corpus and
// the regressions of tests/fuzz/<target>/.
//
// What counts as a finding: a crash, a sanitizer report, a timeout or memory blow-up, a broken
// invariant (check()), or an exception other than std::runtime_error escaping the reader.
// std::runtime_error (sdk::ParamError is one) is how every reader rejects bad input, and the
// command line turns it into an error line and exit 2 (ParamError) or 1; anything else (a
// std::logic_error such as std::out_of_range or std::invalid_argument from a library call,
// std::bad_alloc) is the reader failing to check its input, so it propagates and aborts.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

namespace vertisim::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A broken invariant: print it and abort, which libFuzzer and the replay both report as a crash.
inline void check(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

// Runs `read`; a std::runtime_error is the reader rejecting its input, anything else escapes.
template <class Fn>
void expect_accept_or_reject(Fn&& read) {
  try {
    read();
  } catch (const std::runtime_error&) {
  }
}

// For readers that take a path: one file per process (libFuzzer's -fork/-jobs workers are
// processes), rewritten with each input and removed at exit.
class InputFile {
 public:
  explicit InputFile(const std::string& name)
      : dir_(std::filesystem::temp_directory_path() /
             ("vertisim-fuzz-" + std::to_string(::getpid()))),
        path_(dir_ / name) {
    std::filesystem::create_directories(dir_);
  }
  ~InputFile() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  const std::filesystem::path& write(std::string_view bytes) const {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    check(static_cast<bool>(out), "cannot write the fuzz input file");
    return path_;
  }

 private:
  std::filesystem::path dir_;
  std::filesystem::path path_;
};

}  // namespace vertisim::fuzz
