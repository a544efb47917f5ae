#include "vertisim/sdk/atomic_file.hpp"

#include <random>
#include <stdexcept>
#include <system_error>

namespace vertisim::sdk {

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  // A random suffix keeps two runs writing the same output folder from sharing a temporary.
  std::random_device entropy;
  temporary_ = target_;
  temporary_ += ".tmp-" + std::to_string(entropy());
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_)
    throw std::runtime_error("cannot write '" + temporary_.string() +
                             "' (is the folder writable?)");
}

AtomicFile::~AtomicFile() {
  if (!done_) discard();
}

void AtomicFile::commit() {
  if (done_)
    throw std::logic_error("AtomicFile::commit called twice for '" + target_.string() + "'");
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) {
    discard();
    throw std::runtime_error("error while writing '" + target_.string() + "'");
  }
  std::error_code ec;
  std::filesystem::rename(temporary_, target_, ec);
  if (ec) {
    discard();
    throw std::runtime_error("cannot rename into '" + target_.string() + "': " + ec.message());
  }
  done_ = true;
}

void AtomicFile::discard() {
  if (out_.is_open()) out_.close();
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
  done_ = true;
}

}  // namespace vertisim::sdk
