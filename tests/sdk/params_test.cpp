#include "vertisim/sdk/params.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

namespace vertisim::sdk {
namespace {

// Trees are built by hand, with marks as a YAML parser would set them.
const std::string kFile = "p.yaml";

SourceMark at(int line, int column) {
  return SourceMark{kFile, line, column};
}

ParamNode S(std::string text, int line = 1, int column = 1) {
  return ParamNode::make_scalar(std::move(text), at(line, column));
}

ParamNode Null(int line = 1, int column = 1) {
  ParamNode n;
  n.mark = at(line, column);
  return n;
}

struct KV {
  std::string key;
  ParamNode value;
};

// A map whose keys sit where "key: value" would put them: on the value's line, before it.
ParamNode M(std::vector<KV> entries, int line = 1, int column = 1) {
  ParamNode map = ParamNode::make_map(at(line, column));
  for (auto& e : entries) {
    const int key_column = std::max(1, e.value.mark.column - static_cast<int>(e.key.size()) - 2);
    const SourceMark key_mark = at(e.value.mark.line, key_column);
    map.entries.push_back(ParamEntry{e.key, std::move(e.value), key_mark});
  }
  return map;
}

ParamNode L(std::vector<ParamNode> items, int line = 1, int column = 1) {
  ParamNode list = ParamNode::make_sequence(at(line, column));
  list.items = std::move(items);
  return list;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ParamError& e) {
    return e.what();
  }
  return "no error";
}

constexpr double kMph = 0.44704;
constexpr double kFoot = 0.3048;

// ---------------------------------------------------------------- ParamNode, ParamError

TEST(ParamNode, FactoriesFindAndSet) {
  const ParamNode s = ParamNode::make_scalar("3 mph", at(2, 5));
  EXPECT_EQ(s.type, ParamNode::Type::scalar);
  EXPECT_EQ(s.scalar, "3 mph");
  EXPECT_EQ(s.mark.line, 2);
  EXPECT_EQ(s.mark.column, 5);
  EXPECT_EQ(ParamNode::make_sequence().type, ParamNode::Type::sequence);
  EXPECT_EQ(ParamNode{}.type, ParamNode::Type::null);

  ParamNode map = ParamNode::make_map(at(1, 1));
  EXPECT_EQ(map.find("a"), nullptr);
  map.set("a", S("1"));
  map.set("b", S("2"));
  map.set("a", S("3"));  // replaces, keeps the position
  ASSERT_EQ(map.entries.size(), 2u);
  EXPECT_EQ(map.entries[0].key, "a");
  EXPECT_EQ(map.entries[0].value.scalar, "3");
  ASSERT_NE(map.find("b"), nullptr);
  EXPECT_EQ(map.find("b")->scalar, "2");
  const ParamNode& const_map = map;
  EXPECT_EQ(const_map.find("a")->scalar, "3");
  EXPECT_EQ(const_map.find("zz"), nullptr);
}

TEST(ParamNode, TypeNames) {
  EXPECT_STREQ(to_string(ParamNode::Type::null), "nothing");
  EXPECT_STREQ(to_string(ParamNode::Type::scalar), "a scalar");
  EXPECT_STREQ(to_string(ParamNode::Type::sequence), "a list");
  EXPECT_STREQ(to_string(ParamNode::Type::map), "a map");
}

TEST(ParamError, FormatsFileLineColumnPathProblemAndHint) {
  const ParamError e(SourceMark{"s.yaml", 3, 7}, "fleet.size", "value 0 is out of range",
                     "expected at least 1");
  EXPECT_STREQ(e.what(), "s.yaml:3:7: fleet.size: value 0 is out of range; expected at least 1");
  EXPECT_EQ(e.mark().line, 3);
  EXPECT_EQ(e.mark().column, 7);
  EXPECT_EQ(e.mark().file, "s.yaml");
  EXPECT_EQ(e.key_path(), "fleet.size");
  EXPECT_EQ(e.problem(), "value 0 is out of range");
  EXPECT_EQ(e.hint(), "expected at least 1");

  EXPECT_STREQ(ParamError(SourceMark{"s.yaml", 0, 0}, "name", "bad").what(), "s.yaml: name: bad");
  EXPECT_STREQ(ParamError(SourceMark{}, "", "bad").what(), "<input>: bad");
  EXPECT_STREQ(ParamError(SourceMark{"--set", 1, 4}, "", "bad", "why").what(),
               "--set:1:4: bad; why");
}

TEST(ClosestMatch, SuggestsTyposOnly) {
  EXPECT_EQ(closest_match("sped", {"speed", "direction"}), "speed");
  EXPECT_EQ(closest_match("nmae", {"name", "seed", "start"}), "name");
  EXPECT_EQ(closest_match("drection", {"speed", "direction"}), "direction");
  EXPECT_EQ(closest_match("xyzzy", {"speed", "direction"}), std::nullopt);
  EXPECT_EQ(closest_match("speed", {}), std::nullopt);
}

// ---------------------------------------------------------------- views and paths

TEST(Params, PathsAndMarks) {
  const ParamNode root = M({{"gust", M({{"speed", S("5 mph", 3, 12)}}, 3, 5)}}, 2, 3);
  const Params v(root, "plugins.wind.params");
  EXPECT_EQ(v.path(), "plugins.wind.params");
  EXPECT_EQ(v.path_of("speed"), "plugins.wind.params.speed");
  EXPECT_EQ(v.path_of(""), "plugins.wind.params");
  EXPECT_EQ(&v.node(), &root);
  EXPECT_EQ(v.mark().line, 2);
  const Params top(root, "");
  EXPECT_EQ(top.path_of("gust"), "gust");
  const Params gust = v.child("gust");
  EXPECT_EQ(gust.path(), "plugins.wind.params.gust");
  EXPECT_EQ(gust.mark().line, 3);
  EXPECT_EQ(error_of([&] {
              gust.quantity("speed", "1 mph", {0.0, 1.0});
            }),
            "p.yaml:3:12: plugins.wind.params.gust.speed: value 5 mph is out of range; "
            "expected between 0 and 2.23694 mph (0 and 1 m/s)");
}

TEST(Params, ViewOfANonMapIsAnError) {
  const ParamNode s = S("calm", 4, 9);
  EXPECT_EQ(error_of([&] { Params(s, "plugins.wind.params"); }),
            "p.yaml:4:9: plugins.wind.params: expected a map of parameters, found 'calm'");
  const ParamNode l = L({}, 2, 2);
  EXPECT_EQ(error_of([&] { Params(l, "x"); }),
            "p.yaml:2:2: x: expected a map of parameters, found a list");
  // A null node is an empty map: nothing is set.
  const ParamNode null = Null();
  const Params v(null, "x");
  EXPECT_FALSE(v.has("a"));
  EXPECT_EQ(v.number("a", 4.0), 4.0);
  EXPECT_NO_THROW(v.check_no_unknown_keys());
}

// ---------------------------------------------------------------- scalars

TEST(Params, String) {
  const ParamNode root = M({{"name", S("calm", 1, 7)},
                            {"nested", M({{"x", S("1", 3, 6)}}, 3, 3)},
                            {"empty", Null(4, 1)}});
  const Params v(root, "x");
  EXPECT_EQ(v.string("name", "other"), "calm");
  EXPECT_EQ(v.require_string("name"), "calm");
  EXPECT_EQ(v.string("absent", "default"), "default");
  // A null value is the same as an absent key.
  EXPECT_EQ(v.string("empty", "default"), "default");
  EXPECT_FALSE(v.has("empty"));
  EXPECT_TRUE(v.has("name"));
  EXPECT_EQ(error_of([&] { v.string("nested", ""); }),
            "p.yaml:3:3: x.nested: expected a string, found a map");
  EXPECT_EQ(error_of([&] { v.require_string("absent"); }),
            "p.yaml:1:1: x.absent: missing required key 'absent'; expected a string");
}

TEST(Params, Choice) {
  const ParamNode root =
      M({{"mode", S("fsat", 2, 7)}, {"other", S("zzzzzz", 3, 8)}, {"ok", S("slow", 4, 5)}});
  const Params v(root, "x");
  EXPECT_EQ(v.choice("ok", {"fast", "slow"}, "fast"), "slow");
  EXPECT_EQ(v.choice("absent", {"fast", "slow"}, "fast"), "fast");
  EXPECT_EQ(error_of([&] {
              v.choice("mode", {"fast", "slow"}, "fast");
            }),
            "p.yaml:2:7: x.mode: expected one of fast, slow, found 'fsat'; did you mean 'fast'?");
  EXPECT_EQ(error_of([&] {
              v.choice("other", {"fast", "slow"}, "fast");
            }),
            "p.yaml:3:8: x.other: expected one of fast, slow, found 'zzzzzz'");
}

TEST(Params, Number) {
  const ParamNode root = M({{"x", S("2.5", 1, 4)},
                            {"neg", S("-3", 2, 6)},
                            {"plus", S("+4", 3, 7)},
                            {"word", S("abc", 4, 7)},
                            {"twice", S("+-1", 5, 8)},
                            {"map", M({}, 6, 6)},
                            {"unit", S("5 m", 7, 7)}});
  const Params v(root, "a");
  EXPECT_EQ(v.number("x", 0.0), 2.5);
  EXPECT_EQ(v.number("neg", 0.0), -3.0);
  EXPECT_EQ(v.number("plus", 0.0), 4.0);
  EXPECT_EQ(v.number("absent", 7.0), 7.0);
  EXPECT_EQ(v.require_number("x", {0.0, 3.0}), 2.5);
  EXPECT_EQ(error_of([&] {
              v.number("x", 0.0, {0.0, 1.0});
            }),
            "p.yaml:1:4: a.x: value 2.5 is out of range; expected between 0 and 1");
  EXPECT_EQ(error_of([&] { v.number("x", 0.0, {3.0}); }),
            "p.yaml:1:4: a.x: value 2.5 is out of range; expected at least 3");
  EXPECT_EQ(error_of([&] {
              v.number("neg", 0.0, {-1e300, -4.0});
            }),
            "p.yaml:2:6: a.neg: value -3 is out of range; expected between -1e+300 and -4");
  EXPECT_EQ(error_of([&] {
              v.number("neg", 0.0, {-std::numeric_limits<double>::infinity(), -4.0});
            }),
            "p.yaml:2:6: a.neg: value -3 is out of range; expected at most -4");
  EXPECT_EQ(error_of([&] { v.number("word", 0.0); }),
            "p.yaml:4:7: a.word: expected a number, found 'abc'");
  EXPECT_EQ(error_of([&] { v.number("twice", 0.0); }),
            "p.yaml:5:8: a.twice: expected a number, found '+-1'");
  EXPECT_EQ(error_of([&] { v.number("map", 0.0); }),
            "p.yaml:6:6: a.map: expected a number, found a map");
  EXPECT_EQ(error_of([&] { v.number("unit", 0.0); }),
            "p.yaml:7:7: a.unit: expected a number, found '5 m'");
  EXPECT_EQ(error_of([&] { v.require_number("absent"); }),
            "p.yaml:1:1: a.absent: missing required key 'absent'; expected a number");
}

TEST(Params, Integer) {
  const ParamNode root = M({{"n", S("8", 1, 4)},
                            {"plus", S("+3", 2, 7)},
                            {"neg", S("-2", 3, 6)},
                            {"frac", S("8.5", 4, 7)},
                            {"twice", S("+-3", 5, 8)},
                            {"huge", S("99999999999999999999", 6, 7)},
                            {"sci", S("1e3", 7, 6)}});
  const Params v(root, "a");
  EXPECT_EQ(v.integer("n", 0), 8);
  EXPECT_EQ(v.integer("plus", 0), 3);
  EXPECT_EQ(v.integer("neg", 0), -2);
  EXPECT_EQ(v.integer("absent", 5), 5);
  EXPECT_EQ(v.require_integer("n", {1, 10}), 8);
  EXPECT_EQ(error_of([&] { v.integer("frac", 0); }),
            "p.yaml:4:7: a.frac: expected an integer, found '8.5'");
  EXPECT_EQ(error_of([&] { v.integer("twice", 0); }),
            "p.yaml:5:8: a.twice: expected an integer, found '+-3'");
  EXPECT_EQ(error_of([&] { v.integer("huge", 0); }),
            "p.yaml:6:7: a.huge: expected an integer, found '99999999999999999999'");
  EXPECT_EQ(error_of([&] { v.integer("sci", 0); }),
            "p.yaml:7:6: a.sci: expected an integer, found '1e3'");
  EXPECT_EQ(error_of([&] {
              v.require_integer("n", {1, 4});
            }),
            "p.yaml:1:4: a.n: value 8 is out of range; expected between 1 and 4");
  EXPECT_EQ(error_of([&] { v.require_integer("absent"); }),
            "p.yaml:1:1: a.absent: missing required key 'absent'; expected an integer");
}

TEST(Params, Boolean) {
  const ParamNode root = M({{"t1", S("true")},
                            {"t2", S("yes")},
                            {"t3", S("on")},
                            {"t4", S("True")},
                            {"t5", S("TRUE")},
                            {"f1", S("false")},
                            {"f2", S("no")},
                            {"f3", S("off")},
                            {"f4", S("False")},
                            {"f5", S("FALSE")},
                            {"bad", S("maybe", 12, 6)}});
  const Params v(root, "a");
  for (const char* key : {"t1", "t2", "t3", "t4", "t5"}) EXPECT_TRUE(v.boolean(key, false)) << key;
  for (const char* key : {"f1", "f2", "f3", "f4", "f5"}) EXPECT_FALSE(v.boolean(key, true)) << key;
  EXPECT_TRUE(v.boolean("absent", true));
  EXPECT_EQ(error_of([&] { v.boolean("bad", false); }),
            "p.yaml:12:6: a.bad: expected true or false, found 'maybe'");
}

TEST(Params, QuantityWithUnits) {
  const ParamNode root = M({{"speed", S("25 mph", 2, 8)},
                            {"alt", S("1500", 3, 6)},
                            {"fast", S("20 m/s", 4, 7)},
                            {"bad", S("25 furlongs/h", 5, 6)},
                            {"dist", S("80 mph", 6, 7)},
                            {"word", S("fast", 7, 7)},
                            {"list", L({}, 8, 7)}});
  const Params v(root, "x");
  EXPECT_DOUBLE_EQ(v.quantity("speed", "150 mph"), 25 * kMph);
  // Absent: the fallback, in SI.
  EXPECT_DOUBLE_EQ(v.quantity("cruise", "150 mph"), 67.056);
  EXPECT_DOUBLE_EQ(v.quantity("hover", "10 s"), 10.0);
  // A plain number is read in the fallback's unit.
  EXPECT_DOUBLE_EQ(v.quantity("alt", "50 ft"), 1500 * kFoot);
  EXPECT_DOUBLE_EQ(v.quantity("alt", "50ft"), 1500 * kFoot);
  EXPECT_DOUBLE_EQ(v.quantity("alt", "1 km"), 1.5e6);

  EXPECT_EQ(error_of([&] {
              v.quantity("fast", "1 m/s", {0.0, 10.0});
            }),
            "p.yaml:4:7: x.fast: value 20 m/s is out of range; expected between 0 and 10 m/s");
  EXPECT_EQ(error_of([&] { v.quantity("bad", "150 mph"); }),
            "p.yaml:5:6: x.bad: expected a speed such as '1 mph', found '25 furlongs/h'; unknown "
            "unit 'furlongs/h' for a speed (known: m/s, km/h, kph, mph, kt, kn, ft/s, ft/min, "
            "fpm, m/min)");
  EXPECT_EQ(error_of([&] { v.quantity("dist", "10 mi"); }),
            "p.yaml:6:7: x.dist: expected a length such as '1 mi', found '80 mph'; 'mph' is a "
            "unit of speed, expected a length (m, km, ft, mi, nmi, NM)");
  EXPECT_EQ(error_of([&] { v.quantity("word", "1 mph"); }),
            "p.yaml:7:7: x.word: expected a speed such as '1 mph', found 'fast'; 'fast' does not "
            "start with a number");
  EXPECT_EQ(error_of([&] { v.quantity("list", "1 mph"); }),
            "p.yaml:8:7: x.list: expected a speed such as '1 mph', found a list");
  // A fallback without a known unit is the plugin's bug, reported as such.
  EXPECT_EQ(error_of([&] { v.quantity("alt", "12"); }),
            "p.yaml:1:1: x.alt: plugin default '12' has no known unit");
  EXPECT_EQ(error_of([&] { v.quantity("alt", "12 furlongs"); }),
            "p.yaml:1:1: x.alt: plugin default '12 furlongs' has no known unit");
}

TEST(Params, RequireQuantity) {
  const ParamNode root = M({{"alt", S("1500", 1, 6)},
                            {"course", S("13 deg", 2, 9)},
                            {"factor", S("1.03", 3, 9)},
                            {"short", S("0.5 km", 4, 8)}});
  const Params v(root, "x");
  EXPECT_DOUBLE_EQ(v.require_quantity("alt", Dimension::length, "ft"), 1500 * kFoot);
  EXPECT_DOUBLE_EQ(v.require_quantity("course", Dimension::angle, "deg"),
                   13.0 * std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(v.require_quantity("factor", Dimension::dimensionless, ""), 1.03);
  EXPECT_EQ(error_of([&] { v.require_quantity("short", Dimension::length, "m", {1000.0}); }),
            "p.yaml:4:8: x.short: value 0.5 km is out of range; expected at least 1 km (1000 m)");
  EXPECT_EQ(error_of([&] { v.require_quantity("battery", Dimension::energy, "kWh"); }),
            "p.yaml:1:1: x.battery: missing required key 'battery'; expected an energy");
  EXPECT_EQ(error_of([&] { v.require_quantity("distance", Dimension::length, "m"); }),
            "p.yaml:1:1: x.distance: missing required key 'distance'; expected a length");
  EXPECT_EQ(error_of([&] { v.require_quantity("course", Dimension::dimensionless, ""); }),
            "p.yaml:2:9: x.course: expected a number, found '13 deg'; 'deg' is a unit of angle, "
            "expected a number ()");
}

TEST(Params, Fraction) {
  const ParamNode root = M({{"pct", S("20 %", 1, 6)},
                            {"plain", S("0.2", 2, 8)},
                            {"tight", S("20%", 3, 8)},
                            {"over", S("120 %", 4, 7)},
                            {"twenty", S("20", 5, 9)},
                            {"miles", S("20 mi", 6, 8)},
                            {"half", S("150 %", 7, 7)}});
  const Params v(root, "x");
  EXPECT_DOUBLE_EQ(v.fraction("pct", 1.0), 0.2);
  EXPECT_DOUBLE_EQ(v.fraction("plain", 1.0), 0.2);
  EXPECT_DOUBLE_EQ(v.fraction("tight", 1.0), 0.2);
  EXPECT_DOUBLE_EQ(v.fraction("absent", 0.8), 0.8);
  EXPECT_DOUBLE_EQ(v.fraction("half", 1.0, {0.0, 2.0}), 1.5);
  EXPECT_EQ(error_of([&] { v.fraction("over", 1.0); }),
            "p.yaml:4:7: x.over: value 120 % is out of range; expected between 0 and 100 % (0 and "
            "1)");
  // A plain number is the fraction itself, not percent.
  EXPECT_EQ(error_of([&] { v.fraction("twenty", 1.0); }),
            "p.yaml:5:9: x.twenty: value 20 is out of range; expected between 0 and 1");
  EXPECT_EQ(error_of([&] { v.fraction("miles", 1.0); }),
            "p.yaml:6:8: x.miles: expected a fraction such as 0.2 or '20 %', found '20 mi'; 'mi' "
            "is a unit of length, expected a fraction (%)");
}

// A range error gives the range in the unit the value was written in (a plain number: the unit
// it is read in), and in SI when that unit is not SI.
TEST(Params, RangeErrorsSpeakTheUnitTheValueWasWrittenIn) {
  const ParamNode root = M({{"wait", S("1500 min", 1, 7)},
                            {"plain_wait", S("1500", 2, 13)},
                            {"wait_s", S("90000 s", 3, 9)},
                            {"slow", S("500 ft/min", 4, 7)},
                            {"tiny", S("0 h", 5, 7)},
                            {"soc", S("-5 %", 6, 6)}});
  const Params v(root, "plugins.dispatch.params");
  EXPECT_EQ(error_of([&] {
              v.quantity("wait", "5 min", {0.0, 86400.0});
            }),
            "p.yaml:1:7: plugins.dispatch.params.wait: value 1500 min is out of range; expected "
            "between 0 and 1440 min (0 and 86400 s)");
  EXPECT_EQ(error_of([&] {
              v.quantity("plain_wait", "5 min", {0.0, 86400.0});
            }),
            "p.yaml:2:13: plugins.dispatch.params.plain_wait: value 1500 is out of range; "
            "expected between 0 and 1440 min (0 and 86400 s)");
  EXPECT_EQ(error_of([&] {
              v.quantity("wait_s", "5 min", {0.0, 86400.0});
            }),
            "p.yaml:3:9: plugins.dispatch.params.wait_s: value 90000 s is out of range; expected "
            "between 0 and 86400 s");
  EXPECT_EQ(error_of([&] { v.require_quantity("slow", Dimension::speed, "ft/min", {5.08}); }),
            "p.yaml:4:7: plugins.dispatch.params.slow: value 500 ft/min is out of range; expected "
            "at least 1000 ft/min (5.08 m/s)");
  EXPECT_EQ(error_of([&] { v.quantity("tiny", "1 h", {1e-3}); }),
            "p.yaml:5:7: plugins.dispatch.params.tiny: value 0 h is out of range; expected at "
            "least 2.77778e-07 h (0.001 s)");
  EXPECT_EQ(error_of([&] {
              v.fraction("soc", 0.5, {0.0, 0.9});
            }),
            "p.yaml:6:6: plugins.dispatch.params.soc: value -5 % is out of range; expected "
            "between 0 and 90 % (0 and 0.9)");
}

// ---------------------------------------------------------------- lists and children

TEST(Params, ListsOfScalars) {
  const ParamNode root = M({{"xs", L({S("1"), S("2.5")}, 1, 5)},
                            {"bad", L({S("1"), S("two", 2, 12)}, 2, 6)},
                            {"one", S("3", 3, 6)},
                            {"names", L({S("a"), S("b")}, 4, 8)},
                            {"mixed", L({S("a"), M({}, 5, 13)}, 5, 8)},
                            {"alts", L({S("100"), S("1 km")}, 6, 7)},
                            {"badalts", L({S("100"), S("1 kg", 7, 17)}, 7, 10)}});
  const Params v(root, "a");
  EXPECT_EQ(v.numbers("xs"), (std::vector<double>{1.0, 2.5}));
  EXPECT_TRUE(v.numbers("absent").empty());
  EXPECT_EQ(error_of([&] { v.numbers("bad"); }),
            "p.yaml:2:12: a.bad.1: expected a number, found 'two'");
  EXPECT_EQ(error_of([&] { v.numbers("one"); }),
            "p.yaml:3:6: a.one: expected a list of numbers, found '3'");

  EXPECT_EQ(v.strings("names"), (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(v.strings("absent").empty());
  EXPECT_EQ(error_of([&] { v.strings("mixed"); }),
            "p.yaml:5:13: a.mixed.1: expected a string, found a map");
  EXPECT_EQ(error_of([&] { v.strings("one"); }),
            "p.yaml:3:6: a.one: expected a list of strings, found '3'");

  const auto alts = v.quantities("alts", Dimension::length, "ft");
  ASSERT_EQ(alts.size(), 2u);
  EXPECT_DOUBLE_EQ(alts[0], 100 * kFoot);
  EXPECT_DOUBLE_EQ(alts[1], 1000.0);
  EXPECT_TRUE(v.quantities("absent", Dimension::length, "ft").empty());
  EXPECT_EQ(error_of([&] { v.quantities("one", Dimension::length, "ft"); }),
            "p.yaml:3:6: a.one: expected a list of length values, found '3'");
  EXPECT_EQ(error_of([&] { v.quantities("badalts", Dimension::length, "ft"); }),
            "p.yaml:7:17: a.badalts.1: expected a length such as '1 ft', found '1 kg'; 'kg' is "
            "a unit of mass, expected a length (m, km, ft, mi, nmi, NM)");
}

TEST(Params, Children) {
  const ParamNode root = M(
      {{"gust", M({{"speed", S("5 mph", 3, 12)}, {"deep", M({{"z", S("q", 4, 10)}}, 4, 7)}}, 3, 5)},
       {"scalar", S("5", 5, 9)},
       {"empty", Null(6, 1)}},
      2, 3);
  const Params v(root, "plugins.wind.params");
  const Params gust = v.child("gust");
  EXPECT_DOUBLE_EQ(gust.quantity("speed", "1 mph"), 5 * kMph);
  const Params deep = gust.child("deep");
  EXPECT_EQ(deep.path(), "plugins.wind.params.gust.deep");
  EXPECT_EQ(error_of([&] { deep.number("z", 0.0); }),
            "p.yaml:4:10: plugins.wind.params.gust.deep.z: expected a number, found 'q'");
  EXPECT_EQ(error_of([&] { v.child("absent"); }),
            "p.yaml:2:3: plugins.wind.params.absent: missing required key 'absent'; expected a "
            "map");
  EXPECT_EQ(error_of([&] { v.child("scalar"); }),
            "p.yaml:5:9: plugins.wind.params.scalar: expected a map of parameters, found '5'");
  EXPECT_EQ(error_of([&] { v.child("empty"); }),
            "p.yaml:2:3: plugins.wind.params.empty: missing required key 'empty'; expected a "
            "map");
  EXPECT_FALSE(v.optional_child("absent").has_value());
  EXPECT_FALSE(v.optional_child("empty").has_value());
  const auto opt = v.optional_child("gust");
  ASSERT_TRUE(opt.has_value());
  EXPECT_EQ(opt->path(), "plugins.wind.params.gust");
  EXPECT_EQ(error_of([&] { v.optional_child("scalar"); }),
            "p.yaml:5:9: plugins.wind.params.scalar: expected a map of parameters, found '5'");
}

TEST(Params, ListOfMaps) {
  const ParamNode root =
      M({{"legs", L({M({{"d", S("1 mi", 2, 8)}}, 2, 5), M({{"e", S("2", 3, 8)}}, 3, 5)}, 2, 3)},
         {"scalars", L({S("3", 4, 14)}, 4, 12)},
         {"map", M({}, 5, 6)}});
  const Params v(root, "x");
  const std::vector<Params> legs = v.list("legs");
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_EQ(legs[0].path(), "x.legs.0");
  EXPECT_EQ(legs[1].path(), "x.legs.1");
  EXPECT_DOUBLE_EQ(legs[0].require_quantity("d", Dimension::length, "m"), 1609.344);
  EXPECT_EQ(error_of([&] { legs[1].require_number("d"); }),
            "p.yaml:3:5: x.legs.1.d: missing required key 'd'; expected a number");
  EXPECT_TRUE(v.list("absent").empty());
  EXPECT_EQ(error_of([&] { v.list("scalars"); }),
            "p.yaml:4:14: x.scalars.0: expected a map of parameters, found '3'");
  EXPECT_EQ(error_of([&] { v.list("map"); }), "p.yaml:5:6: x.map: expected a list, found a map");
}

// ---------------------------------------------------------------- unknown keys

TEST(Params, UnknownKeyWithSuggestionAndKnownKeys) {
  const ParamNode root = M({{"speed", S("3 mph", 1, 8)}, {"drection", S("226 deg", 2, 11)}});
  const Params v(root, "plugins.wind.params");
  v.quantity("speed", "1 mph");
  v.quantity("direction", "0 deg");
  EXPECT_EQ(error_of([&] { v.check_no_unknown_keys(); }),
            "p.yaml:2:1: plugins.wind.params.drection: unknown key 'drection'; did you mean "
            "'direction'? (known keys: direction, speed)");
}

TEST(Params, UnknownKeyWithoutAClosestMatch) {
  const ParamNode root = M({{"speed", S("3", 1, 8)}, {"xyzzy", S("1", 2, 8)}});
  const Params v(root, "x");
  v.number("speed", 0.0);
  EXPECT_EQ(error_of([&] { v.check_no_unknown_keys(); }),
            "p.yaml:2:1: x.xyzzy: unknown key 'xyzzy'; (known keys: speed)");
  // Nothing read at all: the map takes no keys.
  const Params fresh(root, "y");
  EXPECT_EQ(error_of([&] { fresh.check_no_unknown_keys(); }),
            "p.yaml:1:1: y.speed: unknown key 'speed'; this map takes no keys");
}

TEST(Params, UnknownKeyInANestedChild) {
  const ParamNode root = M({{"gust", M({{"spede", S("5", 3, 12)}}, 3, 5)}}, 2, 3);
  const Params v(root, "x");
  v.child("gust").number("speed", 0.0);
  EXPECT_EQ(error_of([&] { v.check_no_unknown_keys(); }),
            "p.yaml:3:5: x.gust.spede: unknown key 'spede'; did you mean 'speed'? (known keys: "
            "speed)");
}

TEST(Params, UnknownKeyInAListItem) {
  const ParamNode root = M(
      {{"legs", L({M({{"distance", S("1", 2, 15)}}, 2, 5), M({{"distanse", S("2", 3, 15)}}, 3, 5)},
                  2, 3)}});
  const Params v(root, "x");
  for (const Params& leg : v.list("legs")) leg.number("distance", 0.0);
  EXPECT_EQ(error_of([&] { v.check_no_unknown_keys(); }),
            "p.yaml:3:5: x.legs.1.distanse: unknown key 'distanse'; did you mean 'distance'? "
            "(known keys: distance)");
}

TEST(Params, KnownKeysByGetterHasOrAllow) {
  const ParamNode root = M(
      {{"a", S("1")}, {"b", S("2")}, {"c", S("3")}, {"free", M({{"anything", S("goes")}}, 5, 7)}});
  const Params v(root, "x");
  v.number("a", 0.0);
  EXPECT_TRUE(v.has("b"));
  v.allow({"c", "free"});
  // `free` is known but no view was opened on it: its content stays free-form.
  EXPECT_NO_THROW(v.check_no_unknown_keys());
}

TEST(Params, CheckOnAChildCoversOnlyItsSubtree) {
  const ParamNode root = M({{"gust", M({{"speed", S("5")}}, 3, 5)}, {"stray", S("1", 4, 8)}});
  const Params v(root, "x");
  const Params gust = v.child("gust");
  gust.number("speed", 0.0);
  EXPECT_NO_THROW(gust.check_no_unknown_keys());
  EXPECT_EQ(error_of([&] { v.check_no_unknown_keys(); }),
            "p.yaml:4:1: x.stray: unknown key 'stray'; (known keys: gust)");
}

TEST(Params, UnknownKeyWithoutKeyMarkUsesTheValueMark) {
  ParamNode root = ParamNode::make_map(at(1, 1));
  root.entries.push_back(ParamEntry{"sped", S("3", 7, 9), SourceMark{}});
  const Params v(root, "x");
  v.number("speed", 0.0);
  EXPECT_EQ(error_of([&] { v.check_no_unknown_keys(); }),
            "p.yaml:7:9: x.sped: unknown key 'sped'; did you mean 'speed'? (known keys: speed)");
}

// ---------------------------------------------------------------- fail()

TEST(Params, FailLocatesOnTheKeyOrTheMap) {
  const ParamNode root = M({{"speed", S("30 m/s", 2, 8)}}, 1, 3);
  const Params v(root, "plugins.wind.params");
  try {
    v.fail("speed", "too fast for a hover", "at most 10 m/s");
    FAIL() << "fail() returned";
  } catch (const ParamError& e) {
    EXPECT_STREQ(e.what(),
                 "p.yaml:2:8: plugins.wind.params.speed: too fast for a hover; at most 10 m/s");
    EXPECT_EQ(e.key_path(), "plugins.wind.params.speed");
    EXPECT_EQ(e.problem(), "too fast for a hover");
    EXPECT_EQ(e.hint(), "at most 10 m/s");
    EXPECT_EQ(e.mark().line, 2);
  }
  EXPECT_EQ(error_of([&] { v.fail("", "inconsistent parameters"); }),
            "p.yaml:1:3: plugins.wind.params: inconsistent parameters");
  EXPECT_EQ(error_of([&] { v.fail("absent", "needed with speed"); }),
            "p.yaml:1:3: plugins.wind.params.absent: needed with speed");
}

}  // namespace
}  // namespace vertisim::sdk
