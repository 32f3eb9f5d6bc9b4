// See statistics.hpp.
#include "post/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>
#include <limits>
#include <stdexcept>

namespace abreast::post {

double most_probable_maximum(double mean, double std, long n) {
  if (n < 1) return std::numeric_limits<double>::quiet_NaN();
  return mean + std * std::sqrt(2.0 * std::log(static_cast<double>(n)));
}

namespace {

// e^{−2πi m/n}, m = 0 … n − 1: the term of sample i at ω_j is w[(i j) mod n].
std::vector<std::complex<double>> twiddles(std::size_t n) {
  std::vector<std::complex<double>> w(n);
  for (std::size_t m = 0; m < n; ++m) w[m] = std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(m) / static_cast<double>(n));
  return w;
}

double spectral_average(std::span<const double> x, double mean, int frequencies, const std::vector<std::complex<double>>& w) {
  const std::size_t n = x.size();
  double sum = 0.0;
  for (std::size_t j = 1; j <= static_cast<std::size_t>(frequencies); ++j) {
    std::complex<double> a = 0.0;
    std::size_t m = 0;
    for (std::size_t i = 0; i < n; ++i) {
      a += (x[i] - mean) * w[m];
      m += j;
      if (m >= n) m -= n;
    }
    sum += std::norm(a) / static_cast<double>(n);
  }
  return sum / frequencies;
}

}  // namespace

double low_frequency_periodogram(std::span<const double> x, double mean, int frequencies) {
  if (frequencies < 1 || x.size() < 4 * static_cast<std::size_t>(frequencies)) return std::numeric_limits<double>::quiet_NaN();
  return spectral_average(x, mean, frequencies, twiddles(x.size()));
}

SamplingError sampling_error(std::span<const double> x, int frequencies) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = x.size();
  if (frequencies < 1 || n < 4 * static_cast<std::size_t>(frequencies)) return {nan, nan};
  double mean = 0.0;
  for (const double v : x) mean += v;
  mean /= static_cast<double>(n);
  std::vector<double> y(n);
  double var = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    y[i] = (x[i] - mean) * (x[i] - mean);
    var += y[i];
  }
  var /= static_cast<double>(n);
  const std::vector<std::complex<double>> w = twiddles(n);
  SamplingError e;
  e.mean = std::sqrt(spectral_average(x, mean, frequencies, w) / static_cast<double>(n));
  const double se_var = std::sqrt(spectral_average(y, var, frequencies, w) / static_cast<double>(n));
  e.std = var > 0.0 ? se_var / (2.0 * std::sqrt(var)) : 0.0;
  return e;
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
    s.mean = s.std = s.min = s.max = s.up_crossing_rate = s.mpm = s.mean_standard_error = s.std_standard_error = nan;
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
  std::vector<double> kept;
  kept.reserve(static_cast<std::size_t>(n));
  for (const double v : x)
    if (!std::isnan(v)) kept.push_back(v);
  const SamplingError e = sampling_error(kept);
  s.mean_standard_error = e.mean;
  s.std_standard_error = e.std;
  return s;
}

}  // namespace abreast::post
