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

// Mean, percentiles (sdk::quantile, the project's one definition) and maximum; all zero for an
// empty sample.
SampleStats sample_stats(std::vector<double> values);

}  // namespace vertisim::network
