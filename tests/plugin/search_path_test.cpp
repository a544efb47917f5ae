#include "plugin/search_path.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace vertisim::plugin {
namespace {

TEST(SearchPath, OrderIsCommandLineEnvironmentScenario) {
  SearchPathInputs in;
  in.command_line = {"/cli/a", "/cli/b"};
  in.environment = "/env/a:/env/b";
  in.scenario = {"/scenario/a"};
  in.include_defaults = false;
  const auto path = plugin_search_path(in);
  ASSERT_EQ(path.size(), 5u);
  EXPECT_EQ(path[0].folder, "/cli/a");
  EXPECT_EQ(path[0].origin, "--plugin-path");
  EXPECT_EQ(path[1].folder, "/cli/b");
  EXPECT_EQ(path[2].folder, "/env/a");
  EXPECT_EQ(path[2].origin, "VERTISIM_PLUGIN_PATH");
  EXPECT_EQ(path[3].folder, "/env/b");
  EXPECT_EQ(path[4].folder, "/scenario/a");
  EXPECT_EQ(path[4].origin, "scenario");
}

TEST(SearchPath, RepeatedFolderKeepsItsFirstPlaceAndEmptyPartsAreSkipped) {
  SearchPathInputs in;
  in.command_line = {"/x"};
  in.environment = "::/y:/x/./:";
  in.scenario = {"/y"};
  in.include_defaults = false;
  const auto path = plugin_search_path(in);
  ASSERT_EQ(path.size(), 2u);
  EXPECT_EQ(path[0].folder, "/x");
  EXPECT_EQ(path[1].folder, "/y");
  EXPECT_EQ(path[1].origin, "VERTISIM_PLUGIN_PATH");
}

TEST(SearchPath, DefaultsEndWithTheBuildTreeWhenItExists) {
  SearchPathInputs in;
  in.command_line = {"/cli"};
  const auto path = plugin_search_path(in);
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path[0].folder, "/cli");
  EXPECT_EQ(path[1].origin, "build tree");
  EXPECT_EQ(path[1].folder, build_tree_plugin_folder().lexically_normal());
}

TEST(SearchPath, ABinaryInTheBuildTreeSearchesTheBuildTreeOnly) {
  SearchPathInputs in;
  in.executable = build_tree_plugin_folder().parent_path() / "bin" / "vertisim";
  ASSERT_TRUE(in_build_tree(in.executable));
  const auto path = plugin_search_path(in);
  ASSERT_EQ(path.size(), 1u);
  EXPECT_EQ(path[0].origin, "build tree");
  EXPECT_EQ(path[0].folder, build_tree_plugin_folder().lexically_normal());
}

TEST(SearchPath, AnInstalledBinarySearchesItsOwnPrefixEvenWhenTheFolderIsMissing) {
  SearchPathInputs in;
  in.command_line = {"/cli"};
  in.executable = "/nonexistent/moved/prefix/bin/vertisim";
  EXPECT_FALSE(in_build_tree(in.executable));
  const auto path = plugin_search_path(in);
  ASSERT_EQ(path.size(), 2u);
  EXPECT_EQ(path[0].folder, "/cli");
  EXPECT_EQ(path[1].origin, "install prefix");
  EXPECT_EQ(path[1].folder, installed_plugin_folder(in.executable));
  EXPECT_EQ(path[1].folder.string().rfind("/nonexistent/moved/prefix/", 0), 0u) << path[1].folder;
}

TEST(SearchPath, APrefixInstalledInsideTheBuildTreeSearchesThePrefix) {
  namespace fs = std::filesystem;
  const fs::path prefix =
      build_tree_plugin_folder().parent_path() / "tests" / "plugin" / "prefix-in-build-tree";
  fs::remove_all(prefix);
  SearchPathInputs in;
  in.executable = prefix / "bin" / "vertisim";
  fs::create_directories(installed_plugin_folder(in.executable));
  const auto path = plugin_search_path(in);
  fs::remove_all(prefix);
  ASSERT_EQ(path.size(), 1u);
  EXPECT_EQ(path[0].origin, "install prefix");
  EXPECT_EQ(path[0].folder, installed_plugin_folder(in.executable));
}

TEST(SearchPath, RunningExecutableIsThisTestBinary) {
  const std::filesystem::path self = running_executable();
  EXPECT_TRUE(self.is_absolute()) << self;
  EXPECT_TRUE(std::filesystem::is_regular_file(self)) << self;
  EXPECT_EQ(self.filename(), "plugin_test");
}

}  // namespace
}  // namespace vertisim::plugin
