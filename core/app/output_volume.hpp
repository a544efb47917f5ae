#pragma once
// OutputVolume: how much a run writes, watched while it runs. The bytes in the run's staging
// folder are projected from the simulated time reached to the end of the day (horizon plus
// drain). A run projected past a gigabyte says so and reports its progress; one projected past
// the free space of its disk is stopped with an error before it fills the disk (its staging
// folder is then dropped, docs/architecture.md §6.2).

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace vertisim::app {

class OutputVolume {
 public:
  struct Probe {
    std::function<std::uintmax_t()> written_bytes;   // bytes the run has written so far
    std::function<std::uintmax_t()> free_bytes;      // free space left for it on the disk
    std::function<void(const std::string&)> report;  // one progress line
  };

  static constexpr std::uintmax_t kLargeBytes = std::uintmax_t{1} << 30;  // announced above this
  static constexpr double kFirstProjection = 0.01;  // of the day simulated before projecting

  // The probe of a staging folder on a real disk (file sizes, statvfs, the host's log).
  static Probe of_folder(const std::filesystem::path& staging);

  OutputVolume(Probe probe, double day_s) : probe_(std::move(probe)), day_s_(day_s) {}

  // The simulated time reached (s); looks at the folder every 4096 calls. Throws
  // std::runtime_error when the projected outputs exceed the free space.
  void at(double time_s);

 private:
  void look(double time_s);

  Probe probe_;
  double day_s_;
  std::uint64_t calls_ = 0;
  bool announced_ = false;
  int next_decile_ = 1;
};

}  // namespace vertisim::app
