#include "vertisim/sdk/fleet_planner.hpp"

#include <algorithm>
#include <cmath>

namespace vertisim::sdk {

int PlanningInputs::charge_steps(int from_level, int to_level) const {
  if (from_level < 0 || to_level > soc_levels || from_level >= to_level ||
      static_cast<int>(charge_time_s.size()) < soc_levels || !(step_s > 0.0))
    return -1;
  double sum = 0.0;
  for (int k = from_level + 1; k <= to_level; ++k)
    sum += charge_time_s[static_cast<std::size_t>(k - 1)];
  if (!std::isfinite(sum)) return -1;
  const double q = sum / step_s;
  // A relative epsilon so that 600 s on 300 s steps is 2 steps, not 3 after rounding noise.
  return std::max(1, static_cast<int>(std::ceil(q - 1e-9 * std::max(1.0, q))));
}

}  // namespace vertisim::sdk
