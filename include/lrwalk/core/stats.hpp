// Small statistics shared by the terrain statistics, the trial summaries and the generation
// records: the one way lrwalk computes a mean and a standard deviation.
#pragma once

#include <cmath>
#include <limits>
#include <span>

namespace lrwalk {

/// Mean and sample standard deviation (n - 1 in the denominator) of some values.
struct MeanSd {
  int n = 0;                                                ///< values used
  double mean = std::numeric_limits<double>::quiet_NaN();  ///< NaN when n == 0
  double sd = std::numeric_limits<double>::quiet_NaN();    ///< 0 when n == 1, NaN when n == 0
};

/// MeanSd of the values x for which keep(x) is true, in two passes in order: mean = sum / n,
/// sd = sqrt(sum (x - mean)^2 / (n - 1)).
template <class Keep>
MeanSd mean_sd_if(std::span<const double> x, Keep keep) {
  MeanSd s;
  double sum = 0.0;
  for (double v : x)
    if (keep(v)) {
      sum += v;
      ++s.n;
    }
  if (s.n == 0) return s;
  s.mean = sum / static_cast<double>(s.n);
  double ss = 0.0;
  for (double v : x)
    if (keep(v)) ss += (v - s.mean) * (v - s.mean);
  s.sd = s.n > 1 ? std::sqrt(ss / static_cast<double>(s.n - 1)) : 0.0;
  return s;
}

/// MeanSd of all values.
inline MeanSd mean_sd(std::span<const double> x) {
  return mean_sd_if(x, [](double) { return true; });
}

/// Sample standard deviation (n - 1 in the denominator); 0 for fewer than two values.
inline double sample_sd(std::span<const double> x) { return x.size() < 2 ? 0.0 : mean_sd(x).sd; }

}  // namespace lrwalk
