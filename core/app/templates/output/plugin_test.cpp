// Unit test of @NAME@: configured as the host configures it
// (vertisim/sdk/testing.hpp), then
// fed one run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "@MODEL@.hpp"
#include "vertisim/sdk/testing.hpp"

namespace {

namespace sdk = vertisim::sdk;
namespace kit = vertisim::sdk::testing;
using @MODEL@_plugin::@CLASS@;

std::filesystem::path scratch_dir() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() /
                   (std::string("@TARGET@_") + test->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(@CLASS@, WritesTheRowCountsAndMetricsOnFinish) {
  const auto dir = scratch_dir();
  @CLASS@ sink;
  kit::configure(sink);
  sdk::RunInfo run;
  run.scenario = kit::scenario();
  run.output_dir = dir.string();
  run.tables = {{"flights", {"id", "duration_s"}}, {"charges", {"id"}}};
  sink.begin(run);
  const sdk::Value values[] = {std::int64_t{1}, 1500.0};
  sink.row(0, values);
  sink.row(0, values);
  EXPECT_FALSE(std::filesystem::exists(dir / "@MODEL@.txt"));  // nothing before finish()
  sink.finish({{{"fleet.size", 4, "1"}}});
  std::ifstream in(dir / "@MODEL@.txt");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "table flights 2\ntable charges 0\nmetric fleet.size 4 1\n");
  std::filesystem::remove_all(dir);
}

TEST(@CLASS@, RejectsAPathAsFileName) {
  @CLASS@ sink;
  EXPECT_THROW(kit::configure(sink, kit::params({{"file", "a/b.txt"}})), sdk::ParamError);
}

}  // namespace
