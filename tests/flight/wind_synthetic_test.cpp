#include "synthetic_wind.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <thread>
#include <vector>

#include "test_support.hpp"

namespace vertisim::plugins {
namespace {

using test::kDeg;
using test::kMph;
using test::map;
using test::scalar;

struct Stats {
  double mean_speed = 0, speed_std = 0, mean_from = 0, circular_std = 0;
};

// Speed and from-direction statistics over every record of the given nodes.
Stats stats(const windfield::WindField& f, const std::vector<std::size_t>& nodes) {
  double s1 = 0, s2 = 0, c = 0, s = 0;
  std::size_t n = 0;
  for (std::size_t t = 0; t < f.records(); ++t) {
    for (std::size_t h : nodes) {
      const sdk::WindVector w = f.at(t, 0, h);
      const double speed = std::hypot(w.east, w.north);
      // From-direction: opposite of where the air moves.
      const double from = std::atan2(-w.east, -w.north);
      s1 += speed;
      s2 += speed * speed;
      c += std::cos(from);
      s += std::sin(from);
      ++n;
    }
  }
  Stats out;
  out.mean_speed = s1 / n;
  out.speed_std = std::sqrt(s2 / n - out.mean_speed * out.mean_speed);
  out.mean_from = std::atan2(s / n, c / n);
  if (out.mean_from < 0) out.mean_from += 2 * std::numbers::pi;
  out.circular_std = std::sqrt(-2.0 * std::log(std::hypot(c / n, s / n)));
  return out;
}

SyntheticWindParams small(std::uint64_t seed) {
  SyntheticWindParams p;
  p.years = 0.25;
  p.seed = seed;
  p.south_deg = 36.5;
  p.north_deg = 37.0;
  p.west_deg = -122.0;
  p.east_deg = -121.5;
  return p;
}

TEST(WindSynthetic, BitIdenticalForTheSameSeed) {
  const SyntheticWind a(small(5)), b(small(5)), c(small(6));
  const std::size_t n = a.field().records() * a.field().locations();
  ASSERT_GT(n, 1000u);
  ASSERT_EQ(n, b.field().records() * b.field().locations());
  bool same_as_b = true, same_as_c = true;
  for (std::size_t t = 0; t < a.field().records(); ++t) {
    for (std::size_t h = 0; h < a.field().locations(); ++h) {
      const auto x = a.field().at(t, 0, h), y = b.field().at(t, 0, h), z = c.field().at(t, 0, h);
      same_as_b = same_as_b && std::memcmp(&x, &y, sizeof x) == 0;
      same_as_c = same_as_c && x.east == z.east && x.north == z.north;
    }
  }
  EXPECT_TRUE(same_as_b);
  EXPECT_FALSE(same_as_c);
}

TEST(WindSynthetic, SeedComesFromThePluginContext) {
  const auto params = map({{"years", scalar("0.01")},
                           {"bounds", map({{"south", scalar("36.5")},
                                           {"north", scalar("36.7")},
                                           {"west", scalar("-122")},
                                           {"east", scalar("-121.8")}})}});
  SyntheticWind a, b, c;
  test::configure(a, params, 77);
  test::configure(b, params, 77);
  test::configure(c, params, 78);
  sdk::WindQuery q;
  q.position = {36.6, -121.9};
  q.altitude_m = 457;
  q.time_s = 5000;
  EXPECT_EQ(a.wind(q).east, b.wind(q).east);
  EXPECT_NE(a.wind(q).east, c.wind(q).east);
}

TEST(WindSynthetic, ReproducesConfiguredStatistics) {
  SyntheticWind w;
  // Weakly correlated so five years give tight estimates.
  test::configure(w,
                  map({{"mean_speed", scalar("20 mph")},
                       {"speed_std", scalar("8 mph")},
                       {"direction", scalar("300 deg")},
                       {"direction_std", scalar("60 deg")},
                       {"hourly_correlation", scalar("0.5")},
                       {"correlation_length", scalar("2 mi")},
                       {"years", scalar("5")},
                       {"bounds", map({{"south", scalar("36.5")},
                                       {"north", scalar("36.8")},
                                       {"west", scalar("-122")},
                                       {"east", scalar("-121.7")}})}}),
                  3);
  std::vector<std::size_t> all(w.field().locations());
  for (std::size_t h = 0; h < all.size(); ++h) all[h] = h;
  const Stats s = stats(w.field(), all);
  EXPECT_NEAR(s.mean_speed / kMph, 20.0, 0.2);
  EXPECT_NEAR(s.speed_std / kMph, 8.0, 0.2);
  EXPECT_NEAR(s.mean_from / kDeg, 300.0, 1.5);
  EXPECT_NEAR(s.circular_std / kDeg, 60.0, 1.0);
}

TEST(WindSynthetic, PaperDefaults) {
  SyntheticWind w;
  test::configure(w, sdk::ParamNode::make_map(), 2024);
  EXPECT_EQ(w.field().records(), 43830u);        // 5 years, hourly
  EXPECT_NEAR(w.weibull_shape(), 1.693, 0.002);  // CV 15.5 / 25.5
  // The corridor's nodes, all years.
  std::vector<std::size_t> nodes;
  for (std::size_t h = 0; h < w.field().locations(); h += 7) nodes.push_back(h);
  const Stats s = stats(w.field(), nodes);
  // Strong space-time correlation (φ = 0.95, L = 100 mi): wider sampling error.
  EXPECT_NEAR(s.mean_speed / kMph, 25.5, 1.5);
  EXPECT_NEAR(s.speed_std / kMph, 15.5, 1.5);
  EXPECT_NEAR(s.mean_from / kDeg, 226.0, 15.0);
  EXPECT_NEAR(s.circular_std / kDeg, 98.0, 6.0);
  std::cout << "wind.synthetic defaults, seed 2024: mean " << s.mean_speed / kMph << " mph, std "
            << s.speed_std / kMph << " mph, from " << s.mean_from / kDeg << " deg, circular std "
            << s.circular_std / kDeg << " deg\n";
}

TEST(WindSynthetic, CorrelatedInTimeAndAlongTheRoute) {
  SyntheticWindParams p;
  p.years = 1.0;
  p.seed = 9;
  const SyntheticWind w(p);
  const windfield::WindField& f = w.field();
  const std::size_t lon = f.lons().size() / 2;
  const std::size_t near_h = f.grid_index(2, lon), next_h = f.grid_index(3, lon),
                    far_h = f.grid_index(f.lats().size() - 1, lon);
  const auto corr = [&](std::size_t h1, std::size_t h2, std::size_t lag) {
    double a = 0, b = 0, ab = 0, aa = 0, bb = 0;
    const std::size_t n = f.records() - lag;
    for (std::size_t t = 0; t < n; ++t) {
      const double x = f.at(t, 0, h1).east, y = f.at(t + lag, 0, h2).east;
      a += x, b += y, ab += x * y, aa += x * x, bb += y * y;
    }
    const double cov = ab / n - a / n * b / n;
    return cov / std::sqrt((aa / n - a / n * a / n) * (bb / n - b / n * b / n));
  };
  std::cout << "u correlation: lag 1 h " << corr(near_h, near_h, 1) << ", 8 mi "
            << corr(near_h, next_h, 0) << ", " << (f.lats().size() - 3) * 8 << " mi "
            << corr(near_h, far_h, 0) << "\n";
  EXPECT_GT(corr(near_h, near_h, 1), 0.9);   // hour to hour
  EXPECT_GT(corr(near_h, next_h, 0), 0.85);  // 8 miles apart
  EXPECT_LT(corr(near_h, far_h, 0), 0.5);    // ~150 miles apart
}

TEST(WindSynthetic, PeriodicBeyondTheSpanAndThreadSafe) {
  const SyntheticWind w(small(4));
  const double span = 3600.0 * w.field().records();
  sdk::WindQuery q;
  q.position = {36.7, -121.8};
  q.altitude_m = 457.2;
  std::vector<sdk::WindQuery> queries;
  for (int i = 0; i < 2000; ++i) {
    q.time_s = 1234.5 * i;
    q.position.lat_deg = 36.5 + 0.00025 * i;
    queries.push_back(q);
  }
  q.time_s = 7200.0;
  const auto a = w.wind(q);
  q.time_s = 7200.0 + span;
  const auto b = w.wind(q);
  EXPECT_NEAR(a.east, b.east, 1e-9);
  std::vector<sdk::WindVector> serial(queries.size()), p1(queries.size()), p2(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i) serial[i] = w.wind(queries[i]);
  {
    std::jthread t1([&] {
      for (std::size_t i = 0; i < queries.size(); ++i) p1[i] = w.wind(queries[i]);
    });
    std::jthread t2([&] {
      for (std::size_t i = 0; i < queries.size(); ++i) p2[i] = w.wind(queries[i]);
    });
  }
  for (std::size_t i = 0; i < queries.size(); ++i) {
    EXPECT_EQ(serial[i].east, p1[i].east);
    EXPECT_EQ(serial[i].north, p2[i].north);
  }
}

TEST(WindSynthetic, BadParameters) {
  SyntheticWind w;
  EXPECT_THROW(test::configure(w, map({{"mean_speed", scalar("10 kg")}})), sdk::ParamError);
  EXPECT_THROW(test::configure(w, map({{"hourly_correlation", scalar("1.5")}})), sdk::ParamError);
  EXPECT_THROW(test::configure(w, map({{"speed_std", scalar("500 mph")},
                                       {"mean_speed", scalar("1 mph")},
                                       {"years", scalar("0.01")}})),
               sdk::ParamError);
}

}  // namespace
}  // namespace vertisim::plugins
