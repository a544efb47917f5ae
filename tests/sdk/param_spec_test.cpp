// Declared parameters: the ParamSpec list, entry<T>() publishing it, and Params checked against
// it (a getter for an undeclared key is a bug in the plugin; unknown keys suggest declared ones).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "vertisim/sdk/params.hpp"
#include "vertisim/sdk/plugin.hpp"
#include "vertisim/sdk/testing.hpp"
#include "vertisim/sdk/wind_model.hpp"

namespace vertisim::sdk {
namespace {

class SpecWind final : public WindModel {
 public:
  static ParamSpecList parameters() {
    static constexpr ParamSpec specs[] = {
        {"speed", ParamKind::quantity, "mph", "20 mph", ">= 0", "wind speed"},
        {"direction", ParamKind::quantity, "deg", "226 deg", "", "where it blows from"},
        {"mode", ParamKind::choice, "", "steady", "steady, gusty", "how it varies"},
    };
    return param_list(specs);
  }
  void configure(const PluginContext& context) override {
    speed_ = context.params.quantity("speed", "20 mph");
    (void)context.params.quantity("direction", "226 deg");
    if (read_undeclared) (void)context.params.number("gust", 0.0);
  }
  WindVector wind(const WindQuery&) const override { return {speed_, 0.0}; }
  bool read_undeclared = false;

 private:
  double speed_ = 0.0;
};

class Undeclared final : public WindModel {
 public:
  WindVector wind(const WindQuery&) const override { return {}; }
};

ParamNode map_of(std::initializer_list<std::pair<std::string, std::string>> kv) {
  ParamNode m = ParamNode::make_map({"p.yaml", 1, 1});
  int line = 1;
  for (const auto& [k, v] : kv) {
    m.entries.push_back(
        ParamEntry{k, ParamNode::make_scalar(v, {"p.yaml", line, 10}), {"p.yaml", line, 3}});
    ++line;
  }
  return m;
}

TEST(ParamSpec, EntryPublishesTheDeclarationWithoutCreatingThePlugin) {
  constexpr PluginEntry e = entry<SpecWind>("wind.spec", "1.0.0", "spec");
  ASSERT_NE(e.parameters, nullptr);
  const ParamSpecList list = e.parameters();
  ASSERT_EQ(list.count, 3u);
  EXPECT_STREQ(list.items[0].name, "speed");
  EXPECT_EQ(list.items[0].kind, ParamKind::quantity);
  EXPECT_STREQ(list.items[0].unit, "mph");
  EXPECT_STREQ(list.items[0].fallback, "20 mph");
  EXPECT_STREQ(list.items[2].range, "steady, gusty");
  EXPECT_STREQ(to_string(list.items[2].kind), "choice");
  // A class without parameters() has none in its entry.
  constexpr PluginEntry u = entry<Undeclared>("wind.undeclared", "1.0.0", "none");
  EXPECT_EQ(u.parameters, nullptr);
}

TEST(ParamSpec, GetterForAnUndeclaredKeyIsAProgrammingErrorNamingThePluginAndTheKey) {
  const ParamNode root = map_of({});
  const Params p(root, "plugins.wind.params");
  p.declare("wind.spec", SpecWind::parameters());
  EXPECT_NO_THROW(p.quantity("speed", "20 mph"));
  try {
    (void)p.quantity("sped", "1 mph");
    FAIL() << "expected a logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(),
                 "plugin 'wind.spec' reads parameter 'sped' (plugins.wind.params.sped) that its "
                 "parameters() does not declare; did it mean 'speed'? (declare every key the "
                 "plugin reads)");
  }
  EXPECT_THROW((void)p.has("gust"), std::logic_error);
  EXPECT_THROW(p.allow({"gust"}), std::logic_error);
  EXPECT_THROW((void)p.boolean("gust", false), std::logic_error);
}

TEST(ParamSpec, ChildMapsAndListItemsAreNotCheckedAgainstTheDeclaration) {
  ParamNode root = map_of({});
  ParamNode child = ParamNode::make_map();
  child.set("anything", ParamNode::make_scalar("1"));
  root.set("mode", std::move(child));
  const Params p(root, "x");
  p.declare("wind.spec", SpecWind::parameters());
  const Params c = p.child("mode");
  EXPECT_EQ(c.number("anything", 0.0), 1.0);
  EXPECT_NO_THROW(p.check_no_unknown_keys());
}

TEST(ParamSpec, UnknownKeysAreCheckedAgainstTheDeclarationAndSuggestDeclaredNames) {
  const ParamNode root = map_of({{"speed", "3 mph"}, {"mdoe", "gusty"}});
  const Params p(root, "plugins.wind.params");
  p.declare("wind.spec", SpecWind::parameters());
  (void)p.quantity("speed", "20 mph");
  // 'mode' was never read but is declared: it is suggested, and all declared keys are listed in
  // declaration order.
  try {
    p.check_no_unknown_keys();
    FAIL() << "expected a ParamError";
  } catch (const ParamError& e) {
    EXPECT_STREQ(e.what(),
                 "p.yaml:2:3: plugins.wind.params.mdoe: unknown key 'mdoe'; did you mean 'mode'? "
                 "(known keys: speed, direction, mode)");
  }
  // A declared key that configure did not read is accepted.
  const ParamNode ok = map_of({{"speed", "3 mph"}, {"mode", "gusty"}});
  const Params q(ok, "plugins.wind.params");
  q.declare("wind.spec", SpecWind::parameters());
  (void)q.quantity("speed", "20 mph");
  EXPECT_NO_THROW(q.check_no_unknown_keys());
}

TEST(ParamSpec, UserErrorsKeepTheirFormatUnderADeclaration) {
  const ParamNode root = map_of({{"speed", "fast"}});
  const Params p(root, "plugins.wind.params");
  p.declare("wind.spec", SpecWind::parameters());
  try {
    (void)p.quantity("speed", "20 mph");
    FAIL() << "expected a ParamError";
  } catch (const ParamError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("p.yaml:1:10: plugins.wind.params.speed: expected a "
                                          "speed such as '1 mph', found 'fast'",
                                          0),
              0u)
        << e.what();
  }
}

TEST(ParamSpec, TheTestKitChecksADeclaringPluginLikeTheHost) {
  SpecWind ok;
  EXPECT_NO_THROW(testing::configure(ok, testing::params({{"speed", "10 mph"}})));
  SpecWind drifting;
  drifting.read_undeclared = true;
  EXPECT_THROW(testing::configure(drifting), std::logic_error);
}

}  // namespace
}  // namespace vertisim::sdk
