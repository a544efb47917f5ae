#include "app/output_volume.hpp"

#include <spdlog/spdlog.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace vertisim::app {
namespace {

std::string gigabytes(double bytes) {
  char text[32];
  if (bytes < 1e9)
    std::snprintf(text, sizeof text, "%.1f MB", bytes / 1e6);
  else
    std::snprintf(text, sizeof text, "%.2f GB", bytes / 1e9);
  return text;
}

}  // namespace

OutputVolume::Probe OutputVolume::of_folder(const std::filesystem::path& staging) {
  Probe p;
  p.written_bytes = [staging] {
    std::uintmax_t total = 0;
    std::error_code ec;
    for (const auto& e : std::filesystem::recursive_directory_iterator(staging, ec)) {
      std::error_code size_ec;
      if (e.is_regular_file(size_ec)) total += e.file_size(size_ec);
    }
    return total;
  };
  p.free_bytes = [staging] {
    struct statvfs s {};
    if (::statvfs(staging.c_str(), &s) != 0) return UINTMAX_MAX;  // unknown: never stop a run
    return static_cast<std::uintmax_t>(s.f_bavail) * s.f_frsize;
  };
  p.report = [](const std::string& line) { spdlog::warn("{}", line); };
  return p;
}

void OutputVolume::at(double time_s) {
  if ((++calls_ & 4095) == 0) look(time_s);
}

void OutputVolume::look(double time_s) {
  const double share = day_s_ > 0 ? time_s / day_s_ : 1.0;
  if (!(share >= kFirstProjection)) return;
  const double written = static_cast<double>(probe_.written_bytes());
  const double projected = written / std::min(share, 1.0);
  const double still_to_write = projected - written;
  const double free = static_cast<double>(probe_.free_bytes());
  if (still_to_write > free) {
    throw std::runtime_error(
        "the run's outputs would fill the disk: about " + gigabytes(projected) + " projected (" +
        gigabytes(written) + " written at " + std::to_string(static_cast<int>(share * 100)) +
        " % of the simulated time), " + gigabytes(free) +
        " free; stopped before writing more (--no-outputs, a shorter horizon, or fewer tables: "
        "output.csv's `tables`)");
  }
  if (projected < static_cast<double>(kLargeBytes)) return;
  if (!announced_) {
    announced_ = true;
    probe_.report("run: the outputs will take about " + gigabytes(projected) + " (" +
                  gigabytes(written) + " written at " +
                  std::to_string(static_cast<int>(share * 100)) +
                  " % of the simulated time); --no-outputs or a shorter horizon avoid that");
  }
  while (next_decile_ <= 9 && share * 10 >= next_decile_) {
    probe_.report("run: " + std::to_string(next_decile_ * 10) + " % of the simulated time, " +
                  gigabytes(written) + " written");
    ++next_decile_;
  }
}

}  // namespace vertisim::app
