#include "poisson.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "plugin_test_support.hpp"

namespace vertisim::plugins {
namespace {

using test::configure;
using test::network;
using test::params_list;
using test::params_map;

constexpr double kDay = 86400.0;

std::vector<sdk::PassengerRequest> run(const sdk::ParamNode& params, std::uint64_t seed,
                                       const sdk::NetworkInfo& net, double horizon = kDay) {
  PoissonDemand demand;
  configure(demand, params, seed);
  return demand.generate(net, horizon);
}

int count(const std::vector<sdk::PassengerRequest>& out, int origin, int destination) {
  return static_cast<int>(std::count_if(out.begin(), out.end(), [&](const auto& r) {
    return r.origin == origin && r.destination == destination;
  }));
}

sdk::ParamNode with_pairs(std::initializer_list<std::pair<std::string, std::string>> pairs) {
  sdk::ParamNode node = params_map();
  sdk::ParamNode list = sdk::ParamNode::make_sequence();
  for (const auto& [a, b] : pairs) list.items.push_back(params_list({a, b}));
  node.set("pairs", std::move(list));
  return node;
}

TEST(PoissonDemand, MeanCountPerDirectionIsTheRate) {
  const auto net = network({"A", "B"});
  constexpr int kSeeds = 20;
  constexpr double kMean = 500.0;
  for (int o = 0; o < 2; ++o) {
    double total = 0.0;
    for (int s = 1; s <= kSeeds; ++s) {
      const auto out = run(params_map(), static_cast<std::uint64_t>(s) * 7919, net);
      const int n = count(out, o, 1 - o);
      EXPECT_NEAR(n, kMean, 4.0 * std::sqrt(kMean)) << "seed " << s;
      total += n;
    }
    // The mean of kSeeds Poisson(500) counts lies within 3 sigma of 500.
    EXPECT_NEAR(total / kSeeds, kMean, 3.0 * std::sqrt(kMean / kSeeds));
  }
}

TEST(PoissonDemand, HourlyRateAndShortHorizon) {
  const auto net = network({"A", "B"});
  double total = 0.0;
  for (int s = 1; s <= 10; ++s)
    total += run(params_map({{"passengers_per_hour", "60"}}), s, net, 7200.0).size();
  // 60/h for 2 h in 2 directions: mean 240 per seed.
  EXPECT_NEAR(total / 10, 240.0, 3.0 * std::sqrt(240.0 / 10));
  EXPECT_TRUE(run(params_map({{"passengers_per_day", "0"}}), 1, net).empty());
  EXPECT_TRUE(run(params_map(), 1, net, 0.0).empty());
  EXPECT_THROW(
      run(params_map({{"passengers_per_day", "10"}, {"passengers_per_hour", "1"}}), 1, net),
      sdk::ParamError);
  EXPECT_THROW(run(params_map({{"passengers_per_day", "-1"}}), 1, net), sdk::ParamError);
}

TEST(PoissonDemand, SortedWithinTheHorizonAndWellFormed) {
  const auto net = network({"A", "B", "C"});
  const double horizon = 6 * 3600.0;
  const auto out = run(params_map({{"passengers_per_day", "2000"}}), 3, net, horizon);
  ASSERT_FALSE(out.empty());
  EXPECT_TRUE(std::is_sorted(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return std::tie(a.arrival_time_s, a.origin, a.destination) <
           std::tie(b.arrival_time_s, b.origin, b.destination);
  }));
  for (const auto& r : out) {
    EXPECT_GE(r.arrival_time_s, 0.0);
    EXPECT_LT(r.arrival_time_s, horizon);
    EXPECT_NE(r.origin, r.destination);
    EXPECT_GE(r.origin, 0);
    EXPECT_LT(r.destination, 3);
  }
  for (int o = 0; o < 3; ++o) {
    for (int d = 0; d < 3; ++d) {
      if (o != d) {
        EXPECT_GT(count(out, o, d), 0) << o << "->" << d;
      }
    }
  }
}

TEST(PoissonDemand, SameSeedSameArrivalsOtherSeedOthers) {
  const auto net = network({"A", "B"});
  const auto a = run(params_map(), 42, net);
  const auto b = run(params_map(), 42, net);
  const auto c = run(params_map(), 43, net);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].arrival_time_s, b[i].arrival_time_s);
    EXPECT_EQ(a[i].origin, b[i].origin);
    EXPECT_EQ(a[i].destination, b[i].destination);
  }
  const bool differs = a.size() != c.size() ||
                       !std::equal(a.begin(), a.end(), c.begin(), [](const auto& x, const auto& y) {
                         return x.arrival_time_s == y.arrival_time_s;
                       });
  EXPECT_TRUE(differs);
}

TEST(PoissonDemand, PairsRestrictDirectionsWithoutShiftingTheOthers) {
  const auto net = network({"A", "B", "C"});
  const auto all = run(params_map(), 9, net);
  const auto only = run(with_pairs({{"C", "A"}, {"A", "B"}}), 9, net);
  EXPECT_EQ(count(only, 0, 2) + count(only, 1, 0) + count(only, 1, 2) + count(only, 2, 1), 0);
  EXPECT_GT(count(only, 0, 1), 0);
  EXPECT_GT(count(only, 2, 0), 0);
  // Each direction has its own random stream: the remaining ones are unchanged.
  std::vector<sdk::PassengerRequest> expected;
  std::copy_if(all.begin(), all.end(), std::back_inserter(expected), [](const auto& r) {
    return (r.origin == 0 && r.destination == 1) || (r.origin == 2 && r.destination == 0);
  });
  ASSERT_EQ(only.size(), expected.size());
  for (std::size_t i = 0; i < only.size(); ++i)
    EXPECT_EQ(only[i].arrival_time_s, expected[i].arrival_time_s);
}

TEST(PoissonDemand, UnknownVertiportIdFailsWithASuggestion) {
  const auto net = network({"MRY", "SJC"});
  PoissonDemand demand;
  configure(demand, with_pairs({{"MRY", "SJC"}, {"SJC", "MRX"}}));
  try {
    demand.generate(net, kDay);
    FAIL() << "expected a ParamError";
  } catch (const sdk::ParamError& e) {
    EXPECT_EQ(e.key_path(), "plugins.test.params.pairs.1.1");
    EXPECT_NE(e.problem().find("unknown vertiport 'MRX'"), std::string::npos);
    EXPECT_NE(e.hint().find("did you mean 'MRY'?"), std::string::npos) << e.what();
    EXPECT_NE(e.hint().find("MRY, SJC"), std::string::npos);
  }
}

TEST(PoissonDemand, MalformedPairsFailInConfigure) {
  PoissonDemand demand;
  EXPECT_THROW(configure(demand, with_pairs({{"A", "A"}})), sdk::ParamError);
  EXPECT_THROW(configure(demand, with_pairs({{"A", "B"}, {"A", "B"}})), sdk::ParamError);
  sdk::ParamNode flat = params_map();
  flat.set("pairs", params_list({"A", "B"}));
  EXPECT_THROW(configure(demand, flat), sdk::ParamError);
  sdk::ParamNode empty = params_map();
  empty.set("pairs", sdk::ParamNode::make_sequence());
  EXPECT_THROW(configure(demand, empty), sdk::ParamError);
}

}  // namespace
}  // namespace vertisim::plugins
