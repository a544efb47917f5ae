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

// The layout of to_yaml is yaml-cpp's emitter's with an indent of 2, which to_yaml used before
// it wrote YAML itself: the scenario and study texts it records keep their bytes.
TEST(YamlTree, ToYamlLayoutIsUnchanged) {
  const std::string text =
      "name: bay-area\n"
      "seed: 7\n"
      "position: {lat: 36.587, lon: -121.843}\n"
      "network:\n"
      "  vertiports:\n"
      "    - id: SFO\n"
      "      chargers: [1, 2]\n"
      "      notes: \"first line\\nsecond: line\"\n"
      "    -\n"
      "      - nested\n"
      "      - [a, b]\n"
      "      - {}\n"
      "    - ~\n"
      "  \"key: with colon\": [\"- x\", \"a,b\", \"#c\", \"\", \"null\", yes]\n"
      "  tab: \"a\\tb\"\n"
      "  quote: \"\\\"hi\\\" \\\\o/\"\n"
      "  plain: say \"hi\" \\o/\n"
      "  ...: x\n"
      "  ---: y\n";
  EXPECT_EQ(to_yaml(parse(text)), text);
  // A key longer than 1024 bytes gets a line of its own; its value follows ": ".
  ParamNode root = ParamNode::make_map();
  const std::string key(1100, 'k');
  root.set(key,
           parse("[a, {b: c, d: [e, f, g, h, i, j, k, l, m, n, o, p, q, r, s, t, u, v, w, x]}]"));
  EXPECT_EQ(to_yaml(root),
            "? " + key +
                "\n"
                ": - a\n"
                "  - b: c\n"
                "    d: [e, f, g, h, i, j, k, l, m, n, o, p, q, r, s, t, u, v, w, x]\n");
}

// What parse_yaml() would misread if written plain: document markers at the start of a line,
// the merge key, keys whose quoted form is longer than the 1024 bytes a key may have on the
// line of its value.
TEST(YamlTree, ToYamlQuotesWhatWouldReadOtherwise) {
  ParamNode root = ParamNode::make_map();
  root.set("--- a", ParamNode::make_scalar("1"));
  root.set("<<", ParamNode::make_scalar("2"));
  const std::string quoted_key(1023, '#');  // 1025 bytes quoted
  root.set(quoted_key, ParamNode::make_scalar("3"));
  const std::string emitted = to_yaml(root);
  EXPECT_EQ(emitted, "\"--- a\": 1\n\"<<\": 2\n? \"" + quoted_key + "\"\n: 3\n");
  EXPECT_TRUE(same_tree(parse(emitted), root)) << emitted;
  EXPECT_EQ(to_yaml(ParamNode::make_scalar("...")), "\"...\"\n");
  EXPECT_EQ(to_yaml(ParamNode::make_scalar("--- x")), "\"--- x\"\n");
  EXPECT_EQ(to_yaml(parse("[---, ...]")), "[---, ...]\n");  // not at the start of a line
}

// Every string reads back as itself, and writing it again gives the same text.
void expect_round_trip(const ParamNode& tree) {
  const std::string emitted = to_yaml(tree);
  const ParamNode back = parse_yaml(emitted, "emitted");
  EXPECT_TRUE(same_tree(back, tree)) << emitted;
  EXPECT_EQ(to_yaml(back), emitted);
}

// A tree holding `s` as a root scalar, as keys and values of block and flow maps, and as items
// of block and flow lists, nested.
ParamNode everywhere(const std::string& s) {
  ParamNode flow_list = ParamNode::make_sequence();
  flow_list.items = {ParamNode::make_scalar(s), ParamNode{}};
  ParamNode flow_map = ParamNode::make_map();
  flow_map.set(s, ParamNode::make_scalar(s));
  ParamNode inner = ParamNode::make_map();
  inner.set(s, flow_list);
  inner.set("nested " + s, flow_map);
  ParamNode list = ParamNode::make_sequence();
  list.items = {ParamNode::make_scalar(s), inner, flow_list};
  ParamNode root = ParamNode::make_map();
  root.set(s, list);
  root.set("x" + s, ParamNode::make_scalar("text " + s + " more"));
  return root;
}

TEST(YamlTree, ToYamlEscapesControlCharacters) {
  // yaml-cpp's emitter wrote a lone "\r" plain, which reads back as null; raw control characters
  // are no YAML (and 0x04 ends yaml-cpp's input).
  EXPECT_EQ(to_yaml(ParamNode::make_scalar("\r")), "\"\\r\"\n");
  EXPECT_EQ(to_yaml(ParamNode::make_scalar(std::string("a\0b", 3))), "\"a\\0b\"\n");
  EXPECT_EQ(to_yaml(ParamNode::make_scalar("\a\b\t\n\v\f\r\x1b")),
            "\"\\a\\b\\t\\n\\v\\f\\r\\e\"\n");
  EXPECT_EQ(to_yaml(ParamNode::make_scalar("\x01\x04\x1f\x7f")), "\"\\x01\\x04\\x1f\\x7f\"\n");
  // C1 controls (NEL), the byte order mark, the line and paragraph separators.
  EXPECT_EQ(to_yaml(ParamNode::make_scalar("\xc2\x85\xc2\x9f\xef\xbb\xbf\xe2\x80\xa8\xe2\x80\xa9")),
            "\"\\x85\\x9f\\ufeff\\u2028\\u2029\"\n");
  ParamNode key = ParamNode::make_map();
  key.set("a\rb", ParamNode::make_scalar("\x7f"));
  EXPECT_EQ(to_yaml(key), "{\"a\\rb\": \"\\x7f\"}\n");

  for (int c = 0; c < 0x20; ++c) {
    SCOPED_TRACE("character " + std::to_string(c));
    expect_round_trip(everywhere(std::string(1, static_cast<char>(c))));
  }
  for (const std::string& s :
       {std::string("\x7f"), std::string("\r\n"), std::string("a\rb"), std::string("\0\0", 2),
        std::string("\xc2\x80"), std::string("\xc2\x85"),
        std::string("\xef\xbb\xbf"
                    "x"),
        std::string("\xe2\x80\xa8"), std::string(" \r "), std::string("-\r"),
        std::string("\"\\\r'")}) {
    SCOPED_TRACE("string '" + s + "'");
    expect_round_trip(everywhere(s));
  }
}

TEST(YamlTree, ToYamlKeepsUtf8Text) {
  // Written as it is, quoted only where an ASCII string would be.
  EXPECT_EQ(to_yaml(parse("name: Zürich\nnote: 'Zürich: 5 km'\nlist: [Zürich, 東京, 🚁]\n")),
            "name: Zürich\nnote: \"Zürich: 5 km\"\nlist: [Zürich, 東京, 🚁]\n");
  for (const std::string& s :
       {std::string("Zürich"), std::string("\xc2\xa0"), std::string("\xef\xbf\xbe\xef\xbf\xbf"),
        std::string("\xf4\x8f\xbf\xbf"), std::string("\xed\x9f\xbf\xee\x80\x80"),
        std::string("Zü\rrich")}) {
    SCOPED_TRACE("string '" + s + "'");
    expect_round_trip(everywhere(s));
  }
}

// No escape gives back a byte that is not UTF-8 ("\xe9" reads as U+00E9, the bytes c3 a9), so
// such text is refused where it is read, and to_yaml refuses a tree built with it.
TEST(YamlTree, InvalidUtf8IsRefused) {
  const std::string hint =
      "; YAML text is UTF-8 (convert a file saved as Latin-1 with iconv -f latin1 -t utf-8)";
  EXPECT_EQ(error_of([] { parse("name: Z\xfcrich\n"); }),
            "s.yaml:1:8: not valid UTF-8 (byte 0xfc)" + hint);
  EXPECT_EQ(error_of([] { parse("a: 1\n# caf\xe9\n"); }),
            "s.yaml:2:6: not valid UTF-8 (byte 0xe9)" + hint);
  EXPECT_EQ(error_of([] { parse("a: \"\xc3\"\n"); }),
            "s.yaml:1:5: not valid UTF-8 (byte 0xc3)" + hint);
  EXPECT_EQ(error_of([] { parse("a: b\xc3"); }), "s.yaml:1:5: not valid UTF-8 (byte 0xc3)" + hint);
  EXPECT_EQ(error_of([] { parse("\xc0\xaf: 1\n"); }),  // overlong '/'
            "s.yaml:1:1: not valid UTF-8 (byte 0xc0)" + hint);
  EXPECT_EQ(error_of([] { parse("- \xed\xa0\x80\n"); }),  // a surrogate
            "s.yaml:1:3: not valid UTF-8 (byte 0xed)" + hint);
  EXPECT_EQ(error_of([] { parse("- \xf4\x90\x80\x80\n"); }),  // above U+10FFFF
            "s.yaml:1:3: not valid UTF-8 (byte 0xf4)" + hint);
  // yaml-cpp reads a text starting with zero bytes as UTF-32 and decodes it without checking:
  // here U+110000, past Unicode.
  const std::string utf32("\0\0\0a\0\0\0:\0\0\0 \0\x11\0\0", 16);
  EXPECT_EQ(error_of([&] { parse(utf32); }),
            "s.yaml:1:4: a: not valid UTF-8 (a code point outside Unicode)" + hint);

  const testing::TempDir dir;
  const auto file = dir.write("latin1.yaml", "name: x\ndescription: caf\xe9\n");
  EXPECT_EQ(error_of([&] { load_yaml_file(file); }),
            file.string() + ":2:17: not valid UTF-8 (byte 0xe9)" + hint);

  ParamNode root = ParamNode::make_map(sdk::SourceMark{"built", 1, 1});
  ParamNode& params = root.set("params", ParamNode::make_map());
  params.entries.push_back(
      sdk::ParamEntry{"caf\xe9", ParamNode::make_scalar("1"), sdk::SourceMark{"--set", 1, 8}});
  EXPECT_EQ(error_of([&] { to_yaml(root); }),
            "--set:1:8: params: a key is not valid UTF-8 (byte 0xe9 at offset 3), so it cannot be "
            "written as YAML");
  params.entries.clear();
  root.set("name", ParamNode::make_scalar("\xff", sdk::SourceMark{"--set", 1, 6}));
  EXPECT_EQ(error_of([&] { to_yaml(root); }),
            "--set:1:6: name: the value is not valid UTF-8 (byte 0xff at offset 0), so it cannot "
            "be written as YAML");
}

}  // namespace
}  // namespace vertisim::config
