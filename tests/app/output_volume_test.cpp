// app::OutputVolume: a run's outputs projected from the simulated time reached, with a probe
// whose written and free bytes the test sets.
#include "app/output_volume.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using vertisim::app::OutputVolume;

struct FakeDisk {
  std::uintmax_t written = 0;
  std::uintmax_t free = UINTMAX_MAX;
  std::vector<std::string> lines;
  OutputVolume::Probe probe() {
    return {[this] { return written; }, [this] { return free; },
            [this](const std::string& l) { lines.push_back(l); }};
  }
};

// 4096 rows at `time_s`: one look at the folder.
void rows_at(OutputVolume& v, double time_s) {
  for (int i = 0; i < 4096; ++i) v.at(time_s);
}

TEST(OutputVolume, ASmallRunSaysNothing) {
  FakeDisk disk;
  OutputVolume v(disk.probe(), 86400);
  for (double t = 0; t <= 86400; t += 8640) {
    disk.written += 100'000;
    rows_at(v, t);
  }
  EXPECT_TRUE(disk.lines.empty());
}

TEST(OutputVolume, ARunProjectedPastAGigabyteIsAnnouncedAndReportsItsProgress) {
  FakeDisk disk;
  const double day = 3650 * 86400.0;
  OutputVolume v(disk.probe(), day);
  disk.written = 20'000'000;  // 20 MB at 1 % of ten years: 2 GB projected
  rows_at(v, day * 0.01);
  ASSERT_EQ(disk.lines.size(), 1u);
  EXPECT_NE(disk.lines[0].find("the outputs will take about 2.00 GB (20.0 MB written at 1 %"),
            std::string::npos)
      << disk.lines[0];
  for (int d = 1; d <= 10; ++d) {
    disk.written = static_cast<std::uintmax_t>(d) * 200'000'000;
    rows_at(v, day * d / 10.0);
  }
  ASSERT_EQ(disk.lines.size(), 10u);  // the announcement, then 10 % … 90 %
  EXPECT_NE(disk.lines[1].find("10 % of the simulated time, 200.0 MB written"), std::string::npos)
      << disk.lines[1];
  EXPECT_NE(disk.lines[9].find("90 %"), std::string::npos) << disk.lines[9];
}

TEST(OutputVolume, ARunThatWouldFillTheDiskIsStoppedEarly) {
  FakeDisk disk;
  OutputVolume v(disk.probe(), 1000);
  disk.written = 10'000'000;
  disk.free = 500'000'000;  // 1 GB projected at 1 %, 0.5 GB free
  rows_at(v, 5);            // 0.5 %: too early to project
  try {
    rows_at(v, 10);
    FAIL() << "not stopped";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("would fill the disk: about 1.00 GB projected (10.0 MB "
                                         "written at 1 % of the simulated time), 500.0 MB free"),
              std::string::npos)
        << e.what();
  }
}

TEST(OutputVolume, TheProbeOfAMissingFolderCountsNothingAndNeverStopsARun) {
  const auto probe = OutputVolume::Probe(OutputVolume::of_folder("/nonexistent-vertisim-folder"));
  EXPECT_EQ(probe.written_bytes(), 0u);
  EXPECT_EQ(probe.free_bytes(), UINTMAX_MAX);
}

}  // namespace
