#include "sweep/replication_statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

namespace vertisim::sweep {

Summary summarise(std::span<const double> values, double level) {
  if (!(level > 0.0 && level < 1.0))
    throw std::invalid_argument("confidence level " + std::to_string(level) + " is not in (0, 1)");
  Summary s;
  s.n = values.size();
  if (s.n == 0) {
    s.mean = s.low = s.high = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  s.low = s.high = s.mean;
  if (s.n < 2) return s;
  double squares = 0.0;  // two passes: no cancellation for values far from 0
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(squares / static_cast<double>(s.n - 1));
  const boost::math::students_t t(static_cast<double>(s.n - 1));
  const double quantile = boost::math::quantile(t, 0.5 + level / 2.0);
  s.half_width = quantile * s.sd / std::sqrt(static_cast<double>(s.n));
  s.low = s.mean - s.half_width;
  s.high = s.mean + s.half_width;
  s.has_interval = true;
  return s;
}

PairedDifference paired_difference(std::span<const double> variant,
                                   std::span<const double> baseline, double level) {
  if (variant.size() != baseline.size())
    throw std::invalid_argument("paired difference of " + std::to_string(variant.size()) + " and " +
                                std::to_string(baseline.size()) + " values");
  std::vector<double> d(variant.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = variant[i] - baseline[i];
  PairedDifference p;
  p.difference = summarise(d, level);
  p.excludes_zero =
      p.difference.has_interval && (p.difference.low > 0.0 || p.difference.high < 0.0);
  return p;
}

namespace {

// Decimals that give `x` 4 significant digits (0 from 1000 on, at most 12).
int decimals_for(double x) {
  x = std::abs(x);
  if (x == 0.0 || !std::isfinite(x)) return 0;
  const int d = 3 - static_cast<int>(std::floor(std::log10(x)));
  return d < 0 ? 0 : (d > 12 ? 12 : d);
}

std::string fixed(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  std::string s = buf;
  if (s == "-0" || s.find_first_not_of("-0.") == std::string::npos) s.erase(0, s[0] == '-');
  return s;
}

}  // namespace

std::string format_interval(const Summary& summary, const std::string& unit) {
  if (summary.n == 0) return "-";
  const std::string suffix = unit.empty() || unit == "1" ? "" : " " + unit;
  const bool integral = summary.mean == std::floor(summary.mean) &&
                        summary.half_width == std::floor(summary.half_width);
  const double scale = std::max(std::abs(summary.mean), summary.half_width);
  const int decimals = integral && scale < 1e15 ? 0 : decimals_for(scale);
  std::string text = fixed(summary.mean, decimals);
  if (summary.has_interval) text += " ± " + fixed(summary.half_width, decimals);
  return text + suffix;
}

}  // namespace vertisim::sweep
