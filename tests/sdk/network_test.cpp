#include "vertisim/sdk/network.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace vertisim::sdk {
namespace {

NetworkInfo network(const std::vector<std::string>& ids) {
  NetworkInfo n;
  for (const auto& id : ids) n.vertiports.push_back(VertiportInfo{id, id + " port", {}});
  return n;
}

// The ParamError require_vertiport throws for `id`.
ParamError error(const NetworkInfo& n, const std::string& id) {
  try {
    require_vertiport(n, id, SourceMark{"s.yaml", 3, 7}, "plugins.demand.params.pairs.0.0");
  } catch (const ParamError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ParamError for " << id;
  return ParamError({}, "", "");
}

TEST(Network, FindVertiport) {
  const NetworkInfo n = network({"A", "SNS", "MRY"});
  EXPECT_EQ(find_vertiport(n, "A"), 0);
  EXPECT_EQ(find_vertiport(n, "SNS"), 1);
  EXPECT_EQ(find_vertiport(n, "MRY"), 2);
  EXPECT_EQ(find_vertiport(n, "mry"), -1);  // ids are case-sensitive
  EXPECT_EQ(find_vertiport(n, "SN"), -1);
  EXPECT_EQ(find_vertiport(n, ""), -1);
  EXPECT_EQ(find_vertiport(NetworkInfo{}, "A"), -1);
  // The first of duplicate ids (a validated scenario has none).
  EXPECT_EQ(find_vertiport(network({"A", "B", "A"}), "A"), 0);
}

TEST(Network, RequireVertiportReturnsTheIndex) {
  const NetworkInfo n = network({"A", "B", "C"});
  EXPECT_EQ(require_vertiport(n, "A", {}, "x"), 0);
  EXPECT_EQ(require_vertiport(n, "C", {}, "x"), 2);
}

TEST(Network, RequireVertiportNamesTheUnknownIdAndSuggests) {
  const NetworkInfo n = network({"A", "B", "C"});
  const ParamError close = error(n, "D");
  EXPECT_STREQ(close.what(),
               "s.yaml:3:7: plugins.demand.params.pairs.0.0: unknown vertiport 'D'; did you mean "
               "'A'? (vertiports: A, B, C)");
  EXPECT_EQ(close.mark().file, "s.yaml");
  EXPECT_EQ(close.mark().line, 3);
  EXPECT_EQ(close.mark().column, 7);
  EXPECT_EQ(close.key_path(), "plugins.demand.params.pairs.0.0");
  EXPECT_EQ(close.problem(), "unknown vertiport 'D'");
  EXPECT_EQ(close.hint(), "did you mean 'A'? (vertiports: A, B, C)");

  EXPECT_EQ(error(network({"MRY", "SNS"}), "SNZ").hint(),
            "did you mean 'SNS'? (vertiports: MRY, SNS)");
  // Nothing close: only the list.
  EXPECT_EQ(error(n, "MRX").hint(), "(vertiports: A, B, C)");
  EXPECT_EQ(error(NetworkInfo{}, "A").hint(), "(there are no vertiports)");
}

TEST(Network, RequireVertiportWithoutAFilePosition) {
  // The host's `vertisim fly --from X`: a command-line option as the "file", no key path.
  try {
    require_vertiport(network({"A", "B"}), "b", {"--from/--to", 0, 0}, "");
    FAIL() << "expected a ParamError";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.problem(), "unknown vertiport 'b'");
    EXPECT_EQ(e.hint(), "did you mean 'A'? (vertiports: A, B)");
    EXPECT_NE(std::string(e.what()).find("--from/--to"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vertisim::sdk
