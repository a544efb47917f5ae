// sdk::quantile, the one percentile definition (linear interpolation at q · (n − 1)).
#include "vertisim/sdk/statistics.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace vertisim::sdk {
namespace {

TEST(Statistics, QuantileInterpolatesBetweenOrderStatistics) {
  // Ten values 1..10: p50 sits halfway between 5 and 6, p95 at 9 + 0.55, p0 / p100 at the ends.
  const std::vector<double> v = {7, 2, 10, 4, 1, 9, 3, 8, 6, 5};
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 5.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.95), 9.55);
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 10.0);
  // Nearest rank would give 10 for p95 of this sample: the definitions differ here.
  EXPECT_NE(quantile(v, 0.95), 10.0);
}

TEST(Statistics, QuantileOfSmallSamples) {
  EXPECT_EQ(quantile({}, 0.95), 0.0);
  EXPECT_EQ(quantile({42.0}, 0.95), 42.0);
  EXPECT_DOUBLE_EQ(quantile({0.0, 20.0}, 0.95), 19.0);
  EXPECT_DOUBLE_EQ(quantile_of_sorted({1.0, 2.0, 4.0}, 0.75), 3.0);
}

}  // namespace
}  // namespace vertisim::sdk
