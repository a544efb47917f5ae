#pragma once
// A one-line progress indicator on stderr for long work (flight tables, sweeps). It draws only
// when stderr is a terminal, so logs, pipes and CI output stay clean.

#include <chrono>
#include <cstddef>
#include <string>

namespace vertisim::app {

class Progress {
 public:
  Progress(std::string label, std::size_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Thread-compatible: call from one thread (e.g. a progress callback that is serialised).
  // `note` is drawn after the counts ("2 failed").
  void update(std::size_t done, const std::string& note = {});
  void finish();
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  std::size_t total_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace vertisim::app
