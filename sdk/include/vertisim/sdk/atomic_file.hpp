#pragma once
// AtomicFile: write a file under a temporary name in the same folder, then rename it into
// place on commit(). Destroyed without commit(), it removes the temporary: readers never see a
// half-written file.

#include <filesystem>
#include <fstream>

#include "vertisim/sdk/abi.hpp"

namespace vertisim::sdk {

class VERTISIM_SDK_EXPORT AtomicFile {
 public:
  // Throws std::runtime_error naming the path when the temporary cannot be created.
  explicit AtomicFile(std::filesystem::path target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  std::ostream& stream() { return out_; }
  const std::filesystem::path& target() const { return target_; }
  // Flushes, closes and renames; throws std::runtime_error on any I/O failure.
  void commit();
  // Closes and removes the temporary.
  void discard();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::ofstream out_;
  bool done_ = false;
};

}  // namespace vertisim::sdk
