#pragma once
// The one percentile definition of VertiSim++: every pNN metric, the host's and the plugins',
// is the linear interpolation between order statistics at position q · (n − 1) (Hyndman & Fan's
// type 7, the default of R and NumPy). Header-only, standard library only.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace vertisim::sdk {

// The q-quantile (q in [0, 1]) of `sorted` (ascending); 0 for an empty sample.
inline double quantile_of_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = static_cast<std::size_t>(std::ceil(pos));
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - static_cast<double>(lo));
}

// The same for an unsorted sample (sorted here, a copy).
inline double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return quantile_of_sorted(values, q);
}

}  // namespace vertisim::sdk
