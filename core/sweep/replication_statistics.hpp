#pragma once
// Statistics over replications (docs/sweep.md, "Statistics"): the mean of a metric over the
// seeds of a variant with its Student-t confidence interval, and the paired difference of two
// variants run on the same seeds (common random numbers). The one place `vertisim compare
// --replications` and the sweep report compute and print them.

#include <cstddef>
#include <span>
#include <string>

namespace vertisim::sweep {

// n values: their mean, sample standard deviation (n − 1; 0 for n < 2) and the confidence
// interval of the mean, mean ± t((1 + level) / 2, n − 1) · sd / √n. Without an interval
// (n < 2) half_width is 0, low = high = mean (NaN for n = 0) and has_interval is false.
struct Summary {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;
  double half_width = 0.0;  // of the interval at `level` (95 % by default)
  double low = 0.0;
  double high = 0.0;
  bool has_interval = false;
};

// Throws std::invalid_argument when level is not in (0, 1).
Summary summarise(std::span<const double> values, double level = 0.95);

// The differences variant[i] − baseline[i] (i is the seed's index) summarised; excludes_zero
// when the interval exists and 0 lies outside [low, high] (a difference with sd 0 and a mean
// other than 0 excludes zero; one of sd 0 and mean 0 does not).
struct PairedDifference {
  Summary difference;
  bool excludes_zero = false;
};

// Throws std::invalid_argument when the two are not the same length.
PairedDifference paired_difference(std::span<const double> variant,
                                   std::span<const double> baseline, double level = 0.95);

// "221.3 ± 4.1 s": the mean and the half width, each with 4 significant digits, or at least
// its integer digits, the half width at the mean's decimals; the unit after a space unless it is
// "1" or empty. Without an interval only the mean ("221.3 s"); "-" for n = 0.
std::string format_interval(const Summary& summary, const std::string& unit);

}  // namespace vertisim::sweep
