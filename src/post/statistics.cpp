// See statistics.hpp.
#include "post/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace abreast::post {

double most_probable_maximum(double mean, double std, long n) {
  if (n < 1) return std::numeric_limits<double>::quiet_NaN();
  return mean + std * std::sqrt(2.0 * std::log(static_cast<double>(n)));
}

SeriesStatistics statistics(std::span<const double> t, std::span<const double> x) {
  if (t.size() != x.size()) throw std::invalid_argument("post::statistics: t and x differ in size");
  SeriesStatistics s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  long n = 0;
  double t0 = nan, t1 = nan;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -s.min;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::isnan(x[i])) continue;
    if (std::isnan(t0)) t0 = t[i];
    t1 = t[i];
    sum += x[i];
    ++n;
    s.min = std::min(s.min, x[i]);
    s.max = std::max(s.max, x[i]);
  }
  if (n == 0) {
    s.mean = s.std = s.min = s.max = s.up_crossing_rate = s.mpm = nan;
    return s;
  }
  s.mean = sum / static_cast<double>(n);
  double ss = 0.0;
  double prev = nan;
  for (const double v : x) {
    if (std::isnan(v)) continue;
    const double d = v - s.mean;
    ss += d * d;
    if (!std::isnan(prev) && prev < 0.0 && d >= 0.0) ++s.up_crossings;
    prev = d;
  }
  s.std = std::sqrt(ss / static_cast<double>(n));
  s.duration = t1 - t0;
  s.up_crossing_rate = s.duration > 0.0 ? static_cast<double>(s.up_crossings) / s.duration : nan;
  s.mpm = most_probable_maximum(s.mean, s.std, s.up_crossings);
  return s;
}

}  // namespace abreast::post
