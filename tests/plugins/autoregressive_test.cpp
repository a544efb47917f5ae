#include "autoregressive.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "plugin_test_support.hpp"

namespace vertisim::plugins {
namespace {

using test::configure;
using test::maps_list;
using test::network;
using test::params_list;
using test::params_map;

constexpr double kDay = 86400.0;
constexpr double kHour = 3600.0;

std::vector<sdk::PassengerRequest> run(const sdk::ParamNode& params, std::uint64_t seed,
                                       const sdk::NetworkInfo& net, double horizon = kDay) {
  AutoregressiveDemand demand;
  configure(demand, params, seed);
  return demand.generate(net, horizon);
}

int count(const std::vector<sdk::PassengerRequest>& out, int origin, int destination) {
  return static_cast<int>(std::count_if(out.begin(), out.end(), [&](const auto& r) {
    return r.origin == origin && r.destination == destination;
  }));
}

// Arrivals per hour of one direction over `hours` hours.
std::vector<double> hourly_counts(const std::vector<sdk::PassengerRequest>& out, int origin,
                                  int destination, int hours) {
  std::vector<double> counts(static_cast<std::size_t>(hours), 0.0);
  for (const auto& r : out) {
    if (r.origin != origin || r.destination != destination) continue;
    counts[static_cast<std::size_t>(r.arrival_time_s / kHour)] += 1.0;
  }
  return counts;
}

std::vector<double> builtin_profile() {
  std::vector<double> w(AutoregressiveDemand::kAirportBanks.begin(),
                        AutoregressiveDemand::kAirportBanks.end());
  for (double& x : w) x /= 100.0;
  return w;
}

sdk::ParamNode with(sdk::ParamNode params, const std::string& key, sdk::ParamNode value) {
  params.set(key, std::move(value));
  return params;
}

sdk::ParamNode numbers_list(const std::vector<double>& values) {
  sdk::ParamNode node = sdk::ParamNode::make_sequence();
  for (double v : values) node.items.push_back(sdk::ParamNode::make_scalar(std::to_string(v)));
  return node;
}

std::string config_error(const sdk::ParamNode& params) {
  try {
    AutoregressiveDemand demand;
    configure(demand, params);
  } catch (const sdk::ParamError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ParamError";
  return {};
}

TEST(AutoregressiveDemand, BuiltInProfileIsAnAirportBankDay) {
  const auto& w = AutoregressiveDemand::kAirportBanks;
  EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 100.0, 1e-9);
  // Night low, morning bank 07-09, midday dip, evening bank 17-19.
  const double night = *std::max_element(w.begin(), w.begin() + 5);
  const double morning = *std::max_element(w.begin() + 7, w.begin() + 10);
  const double midday = *std::min_element(w.begin() + 11, w.begin() + 15);
  const double evening = *std::max_element(w.begin() + 17, w.begin() + 20);
  EXPECT_LT(night, 0.5);
  EXPECT_GT(morning, 1.5 * midday);
  EXPECT_GT(evening, 1.5 * midday);
  EXPECT_GT(midday, 5 * night);
  AutoregressiveDemand demand;
  configure(demand, params_map());
  EXPECT_EQ(demand.passengers_per_day(), 500.0);
  EXPECT_EQ(demand.alpha(), 0.0);
  for (std::size_t h = 0; h < 24; ++h) EXPECT_DOUBLE_EQ(demand.profile()[h], w[h] / 100.0);
}

TEST(AutoregressiveDemand, PoissonSamplerHasTheRightMeanAndVariance) {
  for (double mean : {0.5, 3.0, 50.0, 1234.5}) {
    std::mt19937_64 engine(17);
    constexpr int kDraws = 40000;
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < kDraws; ++i) {
      const double x = static_cast<double>(AutoregressiveDemand::poisson(engine, mean));
      sum += x;
      sum2 += x * x;
    }
    const double m = sum / kDraws;
    const double var = sum2 / kDraws - m * m;
    EXPECT_NEAR(m, mean, 4.0 * std::sqrt(mean / kDraws)) << mean;
    EXPECT_NEAR(var / mean, 1.0, 0.04) << mean;
  }
  std::mt19937_64 engine(1);
  EXPECT_EQ(AutoregressiveDemand::poisson(engine, 0.0), 0);
  EXPECT_EQ(AutoregressiveDemand::poisson(engine, -3.0), 0);
}

TEST(AutoregressiveDemand, MeanDailyCountPerDirectionIsTheAdd) {
  const auto net = network({"A", "B"});
  constexpr int kSeeds = 40;
  for (const char* alpha : {"0", "0.5"}) {
    // With alpha, hourly surprises persist: the variance of a day's count is about
    // (1 + alpha) / (1 - alpha) times the Poisson variance.
    const double a = std::stod(alpha);
    const double sigma = std::sqrt(500.0 * (1 + a) / (1 - a));
    for (int o = 0; o < 2; ++o) {
      double total = 0.0;
      for (int s = 1; s <= kSeeds; ++s) {
        const int n = count(run(params_map({{"alpha", alpha}}), s * 7919ULL, net), o, 1 - o);
        EXPECT_NEAR(n, 500.0, 5.0 * sigma) << "seed " << s;
        total += n;
      }
      EXPECT_NEAR(total / kSeeds, 500.0, 3.5 * sigma / std::sqrt(kSeeds)) << "alpha " << alpha;
    }
  }
  // Another ADD.
  double total = 0.0;
  for (int s = 1; s <= 10; ++s)
    total += static_cast<double>(
        run(params_map({{"passengers_per_direction_per_day", "2000"}}), s, net).size());
  EXPECT_NEAR(total / 10, 4000.0, 3.0 * std::sqrt(4000.0 / 10));
}

TEST(AutoregressiveDemand, HourlyShapeFollowsTheProfile) {
  const auto net = network({"A", "B"});
  const std::vector<double> w = builtin_profile();
  constexpr int kSeeds = 50;
  std::vector<double> observed(24, 0.0);
  for (int s = 1; s <= kSeeds; ++s) {
    const auto out = run(params_map(), s, net);
    for (int o = 0; o < 2; ++o) {
      const auto c = hourly_counts(out, o, 1 - o, 24);
      for (int h = 0; h < 24; ++h) observed[h] += c[h];
    }
  }
  // Chi-square against the expected counts: 24 degrees of freedom, 99.9 % quantile 51.18.
  double chi2 = 0.0;
  for (int h = 0; h < 24; ++h) {
    const double expected = kSeeds * 2 * 500.0 * w[h];
    chi2 += (observed[h] - expected) * (observed[h] - expected) / expected;
    EXPECT_NEAR(observed[h], expected, 5.0 * std::sqrt(expected)) << "hour " << h;
  }
  EXPECT_LT(chi2, 51.18);
}

TEST(AutoregressiveDemand, CustomProfileIsNormalisedAndZeroHoursStayEmpty) {
  const auto net = network({"A", "B"});
  std::vector<double> weights(24, 0.0);
  weights[6] = 1.0;
  weights[7] = 3.0;  // 3/4 of the day's passengers arrive 07-08, 1/4 at 06-07
  AutoregressiveDemand demand;
  configure(demand, with(params_map(), "hourly_profile", numbers_list(weights)));
  EXPECT_DOUBLE_EQ(demand.profile()[7], 0.75);
  double early = 0.0, late = 0.0;
  for (int s = 1; s <= 10; ++s) {
    const auto out = run(with(params_map(), "hourly_profile", numbers_list(weights)), s, net);
    for (const auto& r : out) {
      ASSERT_GE(r.arrival_time_s, 6 * kHour);
      ASSERT_LT(r.arrival_time_s, 8 * kHour);
      (r.arrival_time_s < 7 * kHour ? early : late) += 1.0;
    }
  }
  EXPECT_NEAR(early / 10, 250.0, 3.0 * std::sqrt(25.0));
  EXPECT_NEAR(late / 10, 750.0, 3.0 * std::sqrt(75.0));
  // `flat` spreads the day evenly.
  AutoregressiveDemand flat;
  configure(flat, params_map({{"hourly_profile", "flat"}}));
  for (double x : flat.profile()) EXPECT_DOUBLE_EQ(x, 1.0 / 24.0);
}

// Lag-1 correlation of the residuals x_h - lambda_h, pooled over directions and seeds.
double residual_correlation(const sdk::ParamNode& params, const std::vector<double>& lambda,
                            int days, int seeds) {
  const auto net = network({"A", "B"});
  double sxy = 0.0, sxx = 0.0, syy = 0.0, sx = 0.0, sy = 0.0, n = 0.0;
  for (int s = 1; s <= seeds; ++s) {
    const auto out = run(params, 1000 + s, net, days * kDay);
    for (int o = 0; o < 2; ++o) {
      const auto c = hourly_counts(out, o, 1 - o, days * 24);
      for (std::size_t h = 1; h < c.size(); ++h) {
        const double x = c[h - 1] - lambda[(h - 1) % 24];
        const double y = c[h] - lambda[h % 24];
        sx += x;
        sy += y;
        sxx += x * x;
        syy += y * y;
        sxy += x * y;
        n += 1.0;
      }
    }
  }
  const double cov = sxy / n - (sx / n) * (sy / n);
  return cov / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
}

TEST(AutoregressiveDemand, AlphaGivesTheLagOneCorrelationOfAnArProcess) {
  // Flat profile, 20 passengers an hour: r_h = alpha r_{h-1} + noise, so corr = alpha.
  const std::vector<double> lambda(24, 20.0);
  for (const char* alpha : {"0", "0.3", "0.6"}) {
    const sdk::ParamNode params = params_map({{"alpha", alpha},
                                              {"hourly_profile", "flat"},
                                              {"passengers_per_direction_per_day", "480"}});
    const double rho = residual_correlation(params, lambda, 20, 10);
    EXPECT_NEAR(rho, std::stod(alpha), 0.04) << "alpha " << alpha;
  }
}

TEST(AutoregressiveDemand, AlphaScalesTheCarriedResidualByTheProfileRatio) {
  // With a varying profile the recursion gives E[r_h | r_{h-1}] = alpha r_{h-1} q_h,
  // q_h = lambda_h / lambda_{h-1}: the regression slope of r_h on q_h r_{h-1} is alpha.
  const auto net = network({"A", "B"});
  const std::vector<double> w = builtin_profile();
  constexpr double kAdd = 2000.0;
  for (double alpha : {0.0, 0.5}) {
    double sxy = 0.0, sxx = 0.0;
    for (int s = 1; s <= 10; ++s) {
      const auto out = run(params_map({{"alpha", std::to_string(alpha)},
                                       {"passengers_per_direction_per_day", std::to_string(kAdd)}}),
                           500 + s, net, 10 * kDay);
      for (int o = 0; o < 2; ++o) {
        const auto c = hourly_counts(out, o, 1 - o, 240);
        for (std::size_t h = 1; h < c.size(); ++h) {
          const double previous = kAdd * w[(h - 1) % 24];
          const double current = kAdd * w[h % 24];
          const double x = (c[h - 1] - previous) * current / previous;
          const double y = c[h] - current;
          sxy += x * y;
          sxx += x * x;
        }
      }
    }
    EXPECT_NEAR(sxy / sxx, alpha, 0.05) << "alpha " << alpha;
  }
}

TEST(AutoregressiveDemand, SameSeedSameArrivalsOtherSeedOthers) {
  const auto net = network({"A", "B", "C"});
  const auto params = params_map({{"alpha", "0.4"}});
  const auto a = run(params, 42, net);
  const auto b = run(params, 42, net);
  const auto c = run(params, 43, net);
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

// A horizon of 1e300 s used to reach integer casts (undefined behaviour, no passengers).
TEST(AutoregressiveDemand, HorizonBeyondTenYearsIsRefused) {
  const auto net = network({"A", "B"});
  AutoregressiveDemand demand;
  configure(demand, params_map({}), 1);
  for (double horizon : {1e300, std::numeric_limits<double>::infinity(), 3661.0 * 86400.0}) {
    try {
      demand.generate(net, horizon);
      ADD_FAILURE() << horizon;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("(10 years)"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(demand.generate(net, std::numeric_limits<double>::quiet_NaN()).empty());
}

TEST(AutoregressiveDemand, SortedWellFormedAndShorterHorizonsArePrefixes) {
  const auto net = network({"A", "B", "C"});
  const auto day = run(params_map({{"alpha", "0.3"}}), 5, net);
  ASSERT_FALSE(day.empty());
  EXPECT_TRUE(std::is_sorted(day.begin(), day.end(), [](const auto& a, const auto& b) {
    return std::tie(a.arrival_time_s, a.origin, a.destination) <
           std::tie(b.arrival_time_s, b.origin, b.destination);
  }));
  for (const auto& r : day) {
    EXPECT_GE(r.arrival_time_s, 0.0);
    EXPECT_LT(r.arrival_time_s, kDay);
    EXPECT_NE(r.origin, r.destination);
  }
  for (int o = 0; o < 3; ++o) {
    for (int d = 0; d < 3; ++d) {
      if (o != d) {
        EXPECT_GT(count(day, o, d), 300) << o << "->" << d;
      }
    }
  }
  // 10.5 h: exactly the day's arrivals before 10.5 h.
  const double horizon = 10.5 * kHour;
  const auto part = run(params_map({{"alpha", "0.3"}}), 5, net, horizon);
  std::vector<sdk::PassengerRequest> expected;
  std::copy_if(day.begin(), day.end(), std::back_inserter(expected),
               [&](const auto& r) { return r.arrival_time_s < horizon; });
  ASSERT_EQ(part.size(), expected.size());
  for (std::size_t i = 0; i < part.size(); ++i)
    EXPECT_EQ(part[i].arrival_time_s, expected[i].arrival_time_s);
  EXPECT_TRUE(run(params_map(), 5, net, 0.0).empty());
  EXPECT_TRUE(run(params_map({{"passengers_per_direction_per_day", "0"}}), 5, net).empty());
}

TEST(AutoregressiveDemand, MultiDayHorizonsRepeatTheProfile) {
  const auto net = network({"A", "B"});
  const std::vector<double> w = builtin_profile();
  constexpr int kDays = 3;
  std::vector<double> per_day(kDays, 0.0);
  std::vector<std::vector<double>> hours(kDays, std::vector<double>(24, 0.0));
  constexpr int kSeeds = 20;
  for (int s = 1; s <= kSeeds; ++s) {
    const auto out = run(params_map({{"alpha", "0.2"}}), s, net, kDays * kDay);
    for (const auto& r : out) {
      const int hour = static_cast<int>(r.arrival_time_s / kHour);
      per_day[hour / 24] += 1.0;
      hours[hour / 24][hour % 24] += 1.0;
    }
  }
  for (int d = 0; d < kDays; ++d) {
    EXPECT_NEAR(per_day[d] / kSeeds, 1000.0, 4.0 * std::sqrt(1000.0 * 1.5 / kSeeds)) << d;
    for (int h = 0; h < 24; ++h) {
      const double expected = kSeeds * 1000.0 * w[h];
      EXPECT_NEAR(hours[d][h], expected, 5.0 * std::sqrt(expected * 1.5) + 2) << d << " " << h;
    }
  }
}

TEST(AutoregressiveDemand, DirectionOverrides) {
  const auto net = network({"A", "B", "C"});
  sdk::ParamNode params = params_map({{"passengers_per_direction_per_day", "300"}});
  params.set("directions",
             maps_list({params_map({{"from", "A"}, {"to", "B"}, {"passengers_per_day", "100"}}),
                        params_map({{"from", "C"}, {"to", "A"}, {"hourly_profile", "flat"}}),
                        params_map({{"from", "B"}, {"to", "C"}, {"passengers_per_day", "0"}})}));
  double ab = 0.0, ba = 0.0, ca_night = 0.0, ac_night = 0.0;
  constexpr int kSeeds = 20;
  for (int s = 1; s <= kSeeds; ++s) {
    const auto out = run(params, s, net);
    ab += count(out, 0, 1);
    ba += count(out, 1, 0);
    EXPECT_EQ(count(out, 1, 2), 0);
    for (const auto& r : out) {
      if (r.arrival_time_s >= 6 * kHour) continue;
      if (r.origin == 2 && r.destination == 0) ca_night += 1.0;
      if (r.origin == 0 && r.destination == 2) ac_night += 1.0;
    }
  }
  EXPECT_NEAR(ab / kSeeds, 100.0, 3.0 * std::sqrt(100.0 / kSeeds));
  EXPECT_NEAR(ba / kSeeds, 300.0, 3.0 * std::sqrt(300.0 / kSeeds));
  // Flat: a quarter of the day before 06:00; airport banks: 2.7 %.
  EXPECT_NEAR(ca_night / kSeeds, 75.0, 3.0 * std::sqrt(75.0 / kSeeds));
  EXPECT_NEAR(ac_night / kSeeds, 300.0 * 0.027, 3.0 * std::sqrt(8.1 / kSeeds));
}

TEST(AutoregressiveDemand, UnknownVertiportIdFailsWithASuggestion) {
  const auto net = network({"MRY", "SJC"});
  sdk::ParamNode params = params_map();
  params.set("directions", maps_list({params_map({{"from", "MRX"}, {"to", "SJC"}})}));
  AutoregressiveDemand demand;
  configure(demand, params);
  try {
    demand.generate(net, kDay);
    FAIL() << "expected a ParamError";
  } catch (const sdk::ParamError& e) {
    EXPECT_EQ(e.key_path(), "plugins.test.params.directions.0.from");
    EXPECT_NE(e.problem().find("unknown vertiport 'MRX'"), std::string::npos);
    EXPECT_NE(e.hint().find("did you mean 'MRY'?"), std::string::npos) << e.what();
    EXPECT_NE(e.hint().find("MRY, SJC"), std::string::npos);
  }
}

TEST(AutoregressiveDemand, RejectsBadParameters) {
  EXPECT_NE(config_error(params_map({{"alpha", "1"}})).find("alpha: must lie strictly between"),
            std::string::npos);
  EXPECT_NE(config_error(params_map({{"alpha", "-1.5"}})).find("alpha"), std::string::npos);
  EXPECT_NE(config_error(params_map({{"alpha", "lots"}})).find("expected a number"),
            std::string::npos);
  EXPECT_NE(
      config_error(params_map({{"passengers_per_direction_per_day", "-5"}})).find("out of range"),
      std::string::npos);
  EXPECT_NE(config_error(params_map({{"hourly_profile", "airport_bank"}}))
                .find("did you mean 'airport_banks'?"),
            std::string::npos);
  EXPECT_NE(config_error(with(params_map(), "hourly_profile", params_list({"1", "2", "3"})))
                .find("expected 24 hourly weights, found 3"),
            std::string::npos);
  std::vector<double> negative(24, 1.0);
  negative[5] = -1.0;
  EXPECT_NE(config_error(with(params_map(), "hourly_profile", numbers_list(negative)))
                .find("hourly_profile.5: hourly weight must not be negative"),
            std::string::npos);
  EXPECT_NE(
      config_error(with(params_map(), "hourly_profile", numbers_list(std::vector<double>(24, 0.0))))
          .find("add up to 0"),
      std::string::npos);
  const auto directions_error = [](std::initializer_list<sdk::ParamNode> items) {
    sdk::ParamNode list = sdk::ParamNode::make_sequence();
    for (const auto& i : items) list.items.push_back(i);
    return config_error(with(params_map(), "directions", list));
  };
  EXPECT_NE(directions_error({params_map({{"from", "A"}, {"to", "A"}})})
                .find("origin and destination are both 'A'"),
            std::string::npos);
  EXPECT_NE(directions_error({params_map({{"from", "A"}, {"to", "B"}}),
                              params_map({{"from", "A"}, {"to", "B"}})})
                .find("directions.1: direction A -> B is listed twice"),
            std::string::npos);
  EXPECT_NE(directions_error({params_map({{"from", "A"}})}).find("missing required key 'to'"),
            std::string::npos);
  EXPECT_NE(directions_error({params_map({{"from", "A"}, {"to", "B"}, {"passengers_pr_day", "5"}})})
                .find("did you mean 'passengers_per_day'?"),
            std::string::npos);
}

}  // namespace
}  // namespace vertisim::plugins
