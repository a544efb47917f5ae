// Statistics over replications (core/sweep/replication_statistics.hpp) against values computed
// by hand; the t quantiles are those of any table (t(0.975, 1) = 12.7062, t(0.975, 3) = 3.1824,
// t(0.975, 4) = 2.7764, t(0.95, 4) = 2.1318).
#include "sweep/replication_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using vertisim::sweep::format_interval;
using vertisim::sweep::paired_difference;
using vertisim::sweep::summarise;
using vertisim::sweep::Summary;

TEST(ReplicationStatistics, FiveValues) {
  // {1, 2, 3, 4, 5}: mean 3; squares of the deviations 4 + 1 + 0 + 1 + 4 = 10, sd = √(10 / 4)
  // = 1.58114; t(0.975, 4) = 2.77645; half width 2.77645 · 1.58114 / √5 = 1.96324.
  const std::vector<double> v{1, 2, 3, 4, 5};
  const Summary s = summarise(v);
  EXPECT_EQ(s.n, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_NEAR(s.sd, 1.5811388, 1e-6);
  EXPECT_NEAR(s.half_width, 1.9632432, 1e-6);
  EXPECT_NEAR(s.low, 3.0 - 1.9632432, 1e-6);
  EXPECT_NEAR(s.high, 3.0 + 1.9632432, 1e-6);
  EXPECT_TRUE(s.has_interval);
}

TEST(ReplicationStatistics, OtherLevel) {
  // The same values at 90 %: t(0.95, 4) = 2.131847; half width 2.131847 · 0.707107 = 1.507443.
  const std::vector<double> v{1, 2, 3, 4, 5};
  EXPECT_NEAR(summarise(v, 0.90).half_width, 1.5074433, 1e-6);
  EXPECT_THROW(summarise(v, 1.0), std::invalid_argument);
  EXPECT_THROW(summarise(v, 0.0), std::invalid_argument);
}

TEST(ReplicationStatistics, OneValueHasNoInterval) {
  const std::vector<double> v{7.5};
  const Summary s = summarise(v);
  EXPECT_EQ(s.n, 1u);
  EXPECT_DOUBLE_EQ(s.mean, 7.5);
  EXPECT_DOUBLE_EQ(s.sd, 0.0);
  EXPECT_DOUBLE_EQ(s.half_width, 0.0);
  EXPECT_DOUBLE_EQ(s.low, 7.5);
  EXPECT_DOUBLE_EQ(s.high, 7.5);
  EXPECT_FALSE(s.has_interval);
}

TEST(ReplicationStatistics, NoValues) {
  const Summary s = summarise(std::vector<double>{});
  EXPECT_EQ(s.n, 0u);
  EXPECT_TRUE(std::isnan(s.mean));
  EXPECT_FALSE(s.has_interval);
  EXPECT_EQ(format_interval(s, "s"), "-");
}

TEST(ReplicationStatistics, TwoValues) {
  // {10, 14}: mean 12; sd = √((4 + 4) / 1) = 2.82843; t(0.975, 1) = 12.70620; half width
  // 12.70620 · 2.82843 / √2 = 12.70620 · 2 = 25.41241.
  const std::vector<double> v{10, 14};
  const Summary s = summarise(v);
  EXPECT_EQ(s.n, 2u);
  EXPECT_DOUBLE_EQ(s.mean, 12.0);
  EXPECT_NEAR(s.sd, 2.8284271, 1e-6);
  EXPECT_NEAR(s.half_width, 25.412409, 1e-5);
  EXPECT_NEAR(s.low, 12.0 - 25.412409, 1e-5);
  EXPECT_TRUE(s.has_interval);
}

TEST(ReplicationStatistics, ConstantValuesHaveAZeroWidthInterval) {
  const std::vector<double> v{4, 4, 4};
  const Summary s = summarise(v);
  EXPECT_DOUBLE_EQ(s.mean, 4.0);
  EXPECT_DOUBLE_EQ(s.sd, 0.0);
  EXPECT_DOUBLE_EQ(s.half_width, 0.0);
  EXPECT_DOUBLE_EQ(s.low, 4.0);
  EXPECT_DOUBLE_EQ(s.high, 4.0);
  EXPECT_TRUE(s.has_interval);
  EXPECT_EQ(format_interval(s, "1"), "4 ± 0");
}

TEST(ReplicationStatistics, PairedDifferenceThatExcludesZero) {
  // variant {12, 15, 11, 14} − baseline {10, 12, 10, 11} = {2, 3, 1, 3}: mean 2.25; squares of
  // the deviations 0.0625 + 0.5625 + 1.5625 + 0.5625 = 2.75, sd = √(2.75 / 3) = 0.957427;
  // t(0.975, 3) = 3.18245; half width 3.182446 · 0.957427 / 2 = 1.523480: [0.726520, 3.773480].
  const std::vector<double> variant{12, 15, 11, 14}, baseline{10, 12, 10, 11};
  const auto p = paired_difference(variant, baseline);
  EXPECT_EQ(p.difference.n, 4u);
  EXPECT_DOUBLE_EQ(p.difference.mean, 2.25);
  EXPECT_NEAR(p.difference.sd, 0.9574271, 1e-6);
  EXPECT_NEAR(p.difference.half_width, 1.5234802, 1e-6);
  EXPECT_NEAR(p.difference.low, 0.7265198, 1e-6);
  EXPECT_TRUE(p.excludes_zero);
  // Swapped: the same interval, negative, still excluding zero.
  const auto q = paired_difference(baseline, variant);
  EXPECT_DOUBLE_EQ(q.difference.mean, -2.25);
  EXPECT_TRUE(q.excludes_zero);
}

TEST(ReplicationStatistics, PairedDifferenceThatDoesNotExcludeZero) {
  // {5, 3, 7, 1} − {4, 4, 5, 3} = {1, −1, 2, −2}: mean 0; sd = √((1 + 1 + 4 + 4) / 3) = 1.825742;
  // half width 3.182446 · 1.825742 / 2 = 2.905163.
  const std::vector<double> variant{5, 3, 7, 1}, baseline{4, 4, 5, 3};
  const auto p = paired_difference(variant, baseline);
  EXPECT_DOUBLE_EQ(p.difference.mean, 0.0);
  EXPECT_NEAR(p.difference.sd, 1.8257419, 1e-6);
  EXPECT_NEAR(p.difference.half_width, 2.9051627, 1e-6);
  EXPECT_FALSE(p.excludes_zero);
}

TEST(ReplicationStatistics, PairedDifferenceEdgeCases) {
  // A constant non-zero difference excludes zero; a constant zero one does not; one pair has
  // no interval and so excludes nothing.
  const std::vector<double> a{3, 4, 5}, b{1, 2, 3};
  EXPECT_TRUE(paired_difference(a, b).excludes_zero);
  EXPECT_FALSE(paired_difference(a, a).excludes_zero);
  const std::vector<double> one{3}, other{1};
  const auto p = paired_difference(one, other);
  EXPECT_DOUBLE_EQ(p.difference.mean, 2.0);
  EXPECT_FALSE(p.excludes_zero);
  EXPECT_THROW(paired_difference(a, one), std::invalid_argument);
}

TEST(ReplicationStatistics, FormatInterval) {
  Summary s;
  s.n = 5;
  s.mean = 221.3;
  s.half_width = 4.1;
  s.has_interval = true;
  EXPECT_EQ(format_interval(s, "s"), "221.3 ± 4.1 s");
  const std::vector<double> v{1, 2, 3, 4, 5};
  EXPECT_EQ(format_interval(summarise(v), "kWh"), "3.000 ± 1.963 kWh");
  EXPECT_EQ(format_interval(summarise(v), "1"), "3.000 ± 1.963");
  EXPECT_EQ(format_interval(summarise(v), ""), "3.000 ± 1.963");
  s.mean = 1234.56;
  s.half_width = 12.3;
  EXPECT_EQ(format_interval(s, "s"), "1235 ± 12 s");
  s.mean = -0.012346;
  s.half_width = 0.0004;
  EXPECT_EQ(format_interval(s, "1"), "-0.01235 ± 0.00040");
  // No interval: the mean alone.
  EXPECT_EQ(format_interval(summarise(std::vector<double>{7}), "s"), "7 s");
  EXPECT_EQ(format_interval(summarise(std::vector<double>{0.25}), "h"), "0.2500 h");
}

}  // namespace
