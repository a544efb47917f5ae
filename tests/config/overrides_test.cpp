#include "config/overrides.hpp"

#include <gtest/gtest.h>

#include "config/yaml_tree.hpp"
#include "test_util.hpp"

namespace vertisim::config {
namespace {

using sdk::ParamNode;
using testing::error_of;

const char* const kTree =
    "name: x\n"
    "network:\n"
    "  vertiports:\n"
    "    - {id: A, position: {lat: 1, lon: 2}}\n"
    "    - {id: B, from: {vertiport: A, course: 13 deg, distance: 80 mi}}\n"
    "fleet:\n"
    "  size: 8\n"
    "plugins:\n"
    "  wind: {plugin: wind.constant}\n"
    "  empty:\n";

ParamNode tree() {
  return parse_yaml(kTree, "s.yaml");
}

TEST(Overrides, SetsAScalar) {
  ParamNode root = tree();
  apply_override(root, "fleet.size=10");
  const ParamNode* size = root.find("fleet")->find("size");
  ASSERT_NE(size, nullptr);
  EXPECT_EQ(size->scalar, "10");
  // The value's mark points into the assignment.
  EXPECT_EQ(size->mark.file, "--set");
  EXPECT_EQ(size->mark.line, 1);
  EXPECT_EQ(size->mark.column, 12);
  // Other entries are untouched, in order.
  EXPECT_EQ(root.entries[0].key, "name");
  EXPECT_EQ(root.entries[1].key, "network");
}

TEST(Overrides, ValueIsYaml) {
  ParamNode root = tree();
  apply_override(root, "plugins.wind.params.speed=30 mph");
  const ParamNode* wind = root.find("plugins")->find("wind");
  // `params` did not exist: created as a map.
  ASSERT_NE(wind->find("params"), nullptr);
  EXPECT_EQ(wind->find("params")->type, ParamNode::Type::map);
  EXPECT_EQ(wind->find("params")->find("speed")->scalar, "30 mph");

  apply_override(root, "fleet.placement={A: 3, B: 5}");
  const ParamNode* placement = root.find("fleet")->find("placement");
  ASSERT_EQ(placement->type, ParamNode::Type::map);
  ASSERT_EQ(placement->entries.size(), 2u);
  EXPECT_EQ(placement->entries[0].key, "A");
  EXPECT_EQ(placement->entries[0].value.scalar, "3");
  EXPECT_EQ(placement->entries[1].value.scalar, "5");
  EXPECT_EQ(placement->entries[1].key_mark.column, 24);

  apply_override(root, "plugins.path=[a, b]");
  EXPECT_EQ(root.find("plugins")->find("path")->items.size(), 2u);
  apply_override(root, "description=\"a: quoted string\"");
  EXPECT_EQ(root.find("description")->scalar, "a: quoted string");
  // Blanks around the path are fine.
  apply_override(root, " seed = 7");
  EXPECT_EQ(root.find("seed")->scalar, "7");
  // Only the first '=' separates.
  apply_override(root, "description=a=b");
  EXPECT_EQ(root.find("description")->scalar, "a=b");
}

TEST(Overrides, EmptyValueIsNull) {
  ParamNode root = tree();
  apply_override(root, "fleet.size=");
  EXPECT_EQ(root.find("fleet")->find("size")->type, ParamNode::Type::null);
}

TEST(Overrides, IndexesLists) {
  ParamNode root = tree();
  apply_override(root, "network.vertiports.1.from.distance=100 mi");
  const ParamNode& b = root.find("network")->find("vertiports")->items[1];
  EXPECT_EQ(b.find("from")->find("distance")->scalar, "100 mi");
  EXPECT_EQ(b.find("from")->find("course")->scalar, "13 deg");
  apply_override(root, "network.vertiports.0={id: Z, position: {lat: 3, lon: 4}}");
  EXPECT_EQ(root.find("network")->find("vertiports")->items[0].find("id")->scalar, "Z");
  // The list's size appends.
  apply_override(root, "network.vertiports.2={id: C}");
  EXPECT_EQ(root.find("network")->find("vertiports")->items.size(), 3u);
}

TEST(Overrides, CreatesMissingKeysAndNullMaps) {
  ParamNode root = tree();
  apply_override(root, "plugins.empty.plugin=wind.calm");
  EXPECT_EQ(root.find("plugins")->find("empty")->find("plugin")->scalar, "wind.calm");
  apply_override(root, "fleet.sizee=3");
  const ParamNode& fleet = *root.find("fleet");
  ASSERT_EQ(fleet.entries.size(), 2u);
  EXPECT_EQ(fleet.entries[1].key, "sizee");
  EXPECT_EQ(fleet.entries[1].key_mark.file, "--set");
  EXPECT_EQ(fleet.entries[1].key_mark.column, 7);
  // Also on an empty document.
  ParamNode empty;
  apply_override(empty, "a.b=1");
  EXPECT_EQ(empty.find("a")->find("b")->scalar, "1");
}

TEST(Overrides, Errors) {
  ParamNode root = tree();
  // A key path that is not UTF-8 (the value is parse_yaml's to refuse): the tree would have no
  // YAML form.
  EXPECT_EQ(error_of([&] { apply_override(root, "fleet.si\xe9ze=3"); }),
            "--set:1:9: not valid UTF-8 (byte 0xe9); the scenario's keys and values are UTF-8 "
            "text");
  EXPECT_TRUE(testing::same_tree(root, tree()));
  EXPECT_EQ(error_of([&] { apply_override(root, "fleet.size"); }),
            "--set:1:1: expected key.path=value, found no '='; in --set 'fleet.size'");
  EXPECT_EQ(error_of([&] { apply_override(root, "=3"); }),
            "--set:1:1: empty key path before '='; in --set '=3'");
  EXPECT_EQ(error_of([&] { apply_override(root, "fleet..size=3"); }),
            "--set:1:7: fleet: empty component in key path; in --set 'fleet..size=3'");
  EXPECT_EQ(error_of([&] { apply_override(root, "fleet.=3"); }),
            "--set:1:7: fleet: empty component in key path; in --set 'fleet.=3'");
  EXPECT_EQ(error_of([&] { apply_override(root, "network.vertiports.5.id=C"); }),
            "--set:1:20: network.vertiports.5: index 5 is out of range: the list has 2 items; in "
            "--set 'network.vertiports.5.id=C'");
  EXPECT_EQ(error_of([&] { apply_override(root, "network.vertiports.2.id=C"); }),
            "--set:1:20: network.vertiports.2: index 2 is out of range: the list has 2 items; in "
            "--set 'network.vertiports.2.id=C'");
  EXPECT_EQ(error_of([&] { apply_override(root, "network.vertiports.first.id=C"); }),
            "--set:1:20: network.vertiports.first: 'first' indexes a list: expected a number "
            "0..2; in --set 'network.vertiports.first.id=C'");
  EXPECT_EQ(error_of([&] { apply_override(root, "name.first=x"); }),
            "--set:1:6: name.first: cannot set a key inside name, which is the scalar 'x'; in "
            "--set 'name.first=x'");
  EXPECT_EQ(error_of([&] { apply_override(root, "fleet.placement={A: 3"); }),
            "--set:1:17: fleet.placement: invalid YAML: end of map flow not found; in --set "
            "'fleet.placement={A: 3'");
  // A failed override leaves the tree as it was.
  EXPECT_TRUE(testing::same_tree(root, tree()));
}

}  // namespace
}  // namespace vertisim::config
