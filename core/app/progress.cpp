#include "app/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace vertisim::app {

Progress::Progress(std::string label, std::size_t total)
    : label_(std::move(label)),
      total_(total),
      enabled_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  finish();
}

void Progress::update(std::size_t done, const std::string& note) {
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_draw_ < std::chrono::milliseconds(100))
    return;  // ~10 redraws a second
  last_draw_ = now;
  const double fraction =
      total_ == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total_);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "\r%s %5.1f%% (%zu/%zu)%s%s %.1fs elapsed, ~%.1fs left ", label_.c_str(),
               100.0 * fraction, done, total_, note.empty() ? "" : " ", note.c_str(), elapsed,
               eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  std::fprintf(stderr, "\r\033[K");  // clear the line
  std::fflush(stderr);
}

}  // namespace vertisim::app
