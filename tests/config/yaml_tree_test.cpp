#include "config/yaml_tree.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace vertisim::config {
namespace {

using sdk::ParamNode;
using testing::error_of;
using testing::same_tree;

ParamNode parse(std::string_view text) {
  return parse_yaml(text, "s.yaml");
}

TEST(YamlTree, MarksAreOneBasedOnNodesAndKeys) {
  const ParamNode root = parse("name: x\nnetwork:\n  list: [a, {b: 1}]\n");
  ASSERT_EQ(root.type, ParamNode::Type::map);
  EXPECT_EQ(root.mark.file, "s.yaml");
  EXPECT_EQ(root.mark.line, 1);
  EXPECT_EQ(root.mark.column, 1);
  ASSERT_EQ(root.entries.size(), 2u);
  EXPECT_EQ(root.entries[0].key, "name");
  EXPECT_EQ(root.entries[0].key_mark.line, 1);
  EXPECT_EQ(root.entries[0].key_mark.column, 1);
  EXPECT_EQ(root.entries[0].value.mark.column, 7);
  const ParamNode& network = root.entries[1].value;
  EXPECT_EQ(root.entries[1].key_mark.line, 2);
  EXPECT_EQ(network.mark.line, 3);
  EXPECT_EQ(network.mark.column, 3);
  const ParamNode& list = network.entries[0].value;
  ASSERT_EQ(list.type, ParamNode::Type::sequence);
  EXPECT_EQ(list.mark.line, 3);
  EXPECT_EQ(list.mark.column, 9);
  ASSERT_EQ(list.items.size(), 2u);
  EXPECT_EQ(list.items[0].scalar, "a");
  EXPECT_EQ(list.items[0].mark.column, 10);
  EXPECT_EQ(list.items[1].type, ParamNode::Type::map);
  EXPECT_EQ(list.items[1].mark.column, 13);
  EXPECT_EQ(list.items[1].entries[0].key_mark.column, 14);
  EXPECT_EQ(list.items[1].entries[0].value.mark.column, 17);
}

TEST(YamlTree, ScalarsKeepTheirTextAndPlainNullsAreNull) {
  const ParamNode root = parse(
      "speed: 30 mph\nquoted: \"null\"\nsingle: '~'\ntilde: ~\nword: null\nempty:\n"
      "start: 2019-07-01T00:00:00Z\nnumber: 007\nflag: yes\nescaped: \"a\\tb\"\n"
      "typed: !!str 5\n");
  EXPECT_EQ(root.find("speed")->scalar, "30 mph");
  EXPECT_EQ(root.find("quoted")->type, ParamNode::Type::scalar);
  EXPECT_EQ(root.find("quoted")->scalar, "null");
  EXPECT_EQ(root.find("single")->scalar, "~");
  EXPECT_EQ(root.find("tilde")->type, ParamNode::Type::null);
  EXPECT_EQ(root.find("word")->type, ParamNode::Type::null);
  EXPECT_EQ(root.find("empty")->type, ParamNode::Type::null);
  // `empty:` carries the mark of its key, not of the next line.
  EXPECT_EQ(root.find("empty")->mark.line, 6);
  EXPECT_EQ(root.find("empty")->mark.column, 1);
  EXPECT_EQ(root.find("start")->scalar, "2019-07-01T00:00:00Z");
  EXPECT_EQ(root.find("number")->scalar, "007");
  EXPECT_EQ(root.find("flag")->scalar, "yes");
  EXPECT_EQ(root.find("escaped")->scalar, "a\tb");
  EXPECT_EQ(root.find("typed")->scalar, "5");
}

TEST(YamlTree, MapsKeepFileOrder) {
  const ParamNode root = parse("z: 1\na: 2\nm: 3\n");
  ASSERT_EQ(root.entries.size(), 3u);
  EXPECT_EQ(root.entries[0].key, "z");
  EXPECT_EQ(root.entries[1].key, "a");
  EXPECT_EQ(root.entries[2].key, "m");
}

TEST(YamlTree, EmptyTextIsNull) {
  EXPECT_EQ(parse("").type, ParamNode::Type::null);
  EXPECT_EQ(parse("# only a comment\n").type, ParamNode::Type::null);
}

TEST(YamlTree, SyntaxErrorsAreLocated) {
  // yaml-cpp's message and position, 1-based; the key path is the map or list being read.
  EXPECT_EQ(error_of([] { parse("name: x\nfleet: a: b\n"); }),
            "s.yaml:2:9: invalid YAML: illegal map value");
  EXPECT_EQ(error_of([] { parse("network:\n  vertiports: [1, 2\nfleet: 3\n"); }),
            "s.yaml:3:6: network.vertiports: invalid YAML: end of sequence flow not found");
  EXPECT_EQ(error_of([] { parse("plugins:\n  wind: {plugin: x\n"); }),
            "s.yaml:3:1: plugins.wind: invalid YAML: end of map flow not found");
  EXPECT_EQ(error_of([] { parse("a:\n  - 1\n  b: 2\n"); }),
            "s.yaml:3:3: invalid YAML: end of map not found");
  EXPECT_EQ(error_of([] { parse("key: value\n\tbad: tab\n"); }),
            "s.yaml:2:1: invalid YAML: illegal tab when looking for indentation");
}

TEST(YamlTree, DuplicateKeysAreAnError) {
  EXPECT_EQ(error_of([] { parse("name: a\nseed: 1\nname: b\n"); }),
            "s.yaml:3:1: name: duplicate key 'name'; first written at line 1, column 1; a key may "
            "appear only once in a map");
  EXPECT_EQ(error_of([] { parse("fleet:\n  placement: {A: 1, B: 2, A: 3}\n"); }),
            "s.yaml:2:27: fleet.placement.A: duplicate key 'A'; first written at line 2, column "
            "15; a key may appear only once in a map");
  // The same key in different maps is fine.
  EXPECT_NO_THROW(parse("a: {x: 1}\nb: {x: 2}\n"));
}

TEST(YamlTree, OnlyScalarKeys) {
  EXPECT_EQ(error_of([] { parse("[1, 2]: x\n"); }),
            "s.yaml:1:1: map keys must be scalars, found a list");
}

TEST(YamlTree, OneDocumentOnly) {
  EXPECT_EQ(error_of([] { parse("a: 1\n---\nb: 2\n"); }),
            "s.yaml:2:1: expected one YAML document, found a second one; remove the '---' "
            "separator and everything after it");
  // A leading document marker is fine.
  EXPECT_EQ(parse("---\na: 1\n").find("a")->scalar, "1");
}

TEST(YamlTree, AliasesAreResolvedCopies) {
  const ParamNode root = parse(
      "base: &params {speed: 30 mph, legs: [1, 2]}\n"
      "copy: *params\n"
      "name: &n hello\n"
      "again: *n\n");
  EXPECT_TRUE(same_tree(*root.find("base"), *root.find("copy")));
  EXPECT_EQ(root.find("copy")->find("speed")->scalar, "30 mph");
  EXPECT_EQ(root.find("again")->scalar, "hello");
  EXPECT_EQ(error_of([] { parse("a: *missing\n"); }),
            "s.yaml:1:4: invalid YAML: the referenced anchor is not defined");
}

TEST(YamlTree, MergeKeysCopyMissingEntries) {
  const ParamNode root = parse(
      "base: &base {speed: 30 mph, from: 226 deg}\n"
      "gusty: &gusty {gust: 10 mph}\n"
      "one:\n  <<: *base\n  speed: 40 mph\n"
      "two:\n  <<: [*gusty, *base]\n  from: 13 deg\n");
  const ParamNode& one = *root.find("one");
  ASSERT_EQ(one.entries.size(), 2u);
  EXPECT_EQ(one.find("speed")->scalar, "40 mph");  // the map's own key wins
  EXPECT_EQ(one.find("from")->scalar, "226 deg");
  EXPECT_EQ(one.find("<<"), nullptr);
  const ParamNode& two = *root.find("two");
  ASSERT_EQ(two.entries.size(), 3u);
  EXPECT_EQ(two.find("from")->scalar, "13 deg");
  EXPECT_EQ(two.find("gust")->scalar, "10 mph");
  EXPECT_EQ(two.find("speed")->scalar, "30 mph");
  EXPECT_EQ(error_of([] { parse("a:\n  <<: 3\n"); }),
            "s.yaml:2:7: a.<<: a merge key '<<' takes a map or a list of maps");
  // A quoted "<<" is an ordinary key.
  EXPECT_EQ(parse("\"<<\": 3\n").find("<<")->scalar, "3");
}

TEST(YamlTree, LoadFileErrorsNameTheFileAndTheReason) {
  EXPECT_EQ(error_of([] { load_yaml_file("/nonexistent/vertisim/scenario.yaml"); }),
            "/nonexistent/vertisim/scenario.yaml: cannot read file: No such file or directory");
  const testing::TempDir dir;
  EXPECT_EQ(error_of([&] { load_yaml_file(dir.path()); }),
            dir.path().string() + ": cannot read file: it is a directory; expected a YAML file");
  const auto file = dir.write("bad.yaml", "a: [1\n");
  EXPECT_EQ(error_of([&] { load_yaml_file(file); }),
            file.string() + ":2:1: a: invalid YAML: end of sequence flow not found");
  const auto good = dir.write("good.yaml", "a: 1\n");
  const ParamNode root = load_yaml_file(good);
  EXPECT_EQ(root.find("a")->mark.file, good.string());
}

// A device or a binary file is refused at its first NUL byte, a huge text at the size limit:
// neither is read to the end (`vertisim validate /dev/zero` used to read gigabytes).
TEST(YamlTree, LoadFileRefusesBinaryAndHugeFiles) {
  EXPECT_EQ(error_of([] { load_yaml_file("/dev/zero"); }),
            "/dev/zero:1:1: cannot read file: it contains a NUL byte (a binary file or a "
            "device?); expected a YAML text file");
  const testing::TempDir dir;
  const auto binary = dir.write("bin.yaml", std::string("a: 1\nb: x") + '\0' + "y\n");
  EXPECT_EQ(error_of([&] { load_yaml_file(binary); }),
            binary.string() +
                ":2:5: cannot read file: it contains a NUL byte (a binary file or a device?); "
                "expected a YAML text file");
  const auto huge = dir.write("huge.yaml", "a: '" + std::string(kMaxYamlFileBytes, 'x') + "'\n");
  EXPECT_EQ(error_of([&] { load_yaml_file(huge); }),
            huge.string() +
                ": cannot read file: it is larger than 16 MiB, the limit for a scenario or study "
                "file; expected a YAML file of a few kilobytes");
}

TEST(YamlTree, ToYamlRoundTrips) {
  const std::string text =
      "name: monterey\n"
      "position: {lat: 36.587, lon: -121.843}\n"
      "empty_map: {}\n"
      "empty_list: []\n"
      "nothing: ~\n"
      "tricky: ['null', '~', '', 'a: b', '#x', ' lead', 'trail ', '- x', '[x]', '{', '&a', "
      "'*a', '!x', '%x', '@x', '`x', \"'\", '\"', 30 mph, 100 %, yes, \"multi\\nline\", "
      "'key, with comma']\n"
      "nested:\n"
      "  - id: A\n"
      "    params: {deep: {deeper: [1, [2, 3]]}}\n"
      "  - {}\n"
      "'odd key: x': 1\n"
      "flow: ['a,b', '[x]', '{y}', 'k: v', 'null', '', ' s']\n"
      "flowmap: {'a,b': 'c]', '': '#'}\n"
      "long: [aaaaaaaaaa, bbbbbbbbbb, cccccccccc, dddddddddd, eeeeeeeeee, ffffffffff, gggg]\n";
  const ParamNode first = parse(text);
  const std::string emitted = to_yaml(first);
  const ParamNode second = parse_yaml(emitted, "emitted");
  EXPECT_TRUE(same_tree(first, second)) << emitted;
  // Short maps of scalars stay on one line.
  EXPECT_NE(emitted.find("position: {lat: 36.587, lon: -121.843}"), std::string::npos) << emitted;
  EXPECT_NE(emitted.find("flow: ["), std::string::npos) << emitted;
  EXPECT_NE(emitted.find("flowmap: {"), std::string::npos) << emitted;
  EXPECT_EQ(emitted.back(), '\n');
  EXPECT_TRUE(same_tree(parse(to_yaml(ParamNode{})), ParamNode{}));
}

}  // namespace
}  // namespace vertisim::config
