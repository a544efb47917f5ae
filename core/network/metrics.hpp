#pragma once
// Summary statistics of a sample (passenger wait and trip times, ...).

#include <vector>

namespace vertisim::network {

struct SampleStats {
  std::size_t count = 0;
  double mean = 0.0;
  double p50 = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};

// Mean, linear-interpolated percentiles (p = q·(n−1) between order statistics) and maximum; all
// zero for an empty sample.
SampleStats sample_stats(std::vector<double> values);

// The q-quantile (0..1) of `sorted` (ascending), interpolating linearly; 0 when empty.
double quantile(const std::vector<double>& sorted, double q);

}  // namespace vertisim::network
