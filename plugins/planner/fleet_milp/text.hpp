#pragma once
// How the planner's messages write numbers, steps and routes (header only).

#include <cmath>
#include <cstdio>
#include <string>

#include "vertisim/sdk/fleet_planner.hpp"

namespace vertisim::plugins::planner {

// `v` through printf's `format` (one double conversion), e.g. fmt("%.3f s", 1.5) = "1.500 s".
inline std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// Step t with its clock time from the start of the day: "step 37 (03:05)".
inline std::string at_step(const sdk::PlanningInputs& in, int t) {
  const double s = static_cast<double>(t) * in.step_s;
  const int hh = static_cast<int>(s / 3600.0);
  const int mm = static_cast<int>(std::fmod(s, 3600.0) / 60.0);
  char buf[48];
  std::snprintf(buf, sizeof buf, "step %d (%02d:%02d)", t, hh, mm);
  return buf;
}

// Vertiport indices i -> j: "0->1".
inline std::string route(int i, int j) {
  return std::to_string(i) + "->" + std::to_string(j);
}

}  // namespace vertisim::plugins::planner
