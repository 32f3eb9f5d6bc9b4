// See curve.hpp.
#include "mbd/curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <stdexcept>

namespace abreast::mbd {

Curve::Curve(std::vector<std::pair<double, double>> points) {
  if (points.size() < 2) throw std::invalid_argument("a curve needs at least two points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points[i].first) || !std::isfinite(points[i].second))
      throw std::invalid_argument("curve point " + std::to_string(i) + " is not finite");
    if (i > 0 && !(points[i].first > points[i - 1].first))
      throw std::invalid_argument("curve abscissae must increase strictly (point " + std::to_string(i) + ")");
    x_.push_back(points[i].first);
    y_.push_back(points[i].second);
  }
}

std::size_t Curve::segment(double x) const {
  // Index i of the segment [x_i, x_{i+1}] used for x (end segments extrapolate).
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  std::size_t i = it == x_.begin() ? 0 : static_cast<std::size_t>(it - x_.begin()) - 1;
  return std::min(i, x_.size() - 2);
}

double Curve::slope(double x) const {
  const std::size_t i = segment(x);
  return (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
}

double Curve::value(double x) const {
  const std::size_t i = segment(x);
  return y_[i] + slope(x) * (x - x_[i]);
}

double Curve::integral(double x) const {
  // Trapezoids are exact on a piecewise-linear function; integrate from 0 to x over the
  // breakpoints between them.
  const double lo = std::min(0.0, x), hi = std::max(0.0, x);
  double sum = 0.0, a = lo;
  while (a < hi) {
    const std::size_t i = segment(a);
    double b = hi;
    if (i + 1 < x_.size() - 1 && x_[i + 1] > a) b = std::min(hi, x_[i + 1]);
    if (b <= a) b = hi;
    sum += 0.5 * (value(a) + value(b)) * (b - a);
    a = b;
  }
  return x >= 0.0 ? sum : -sum;
}

double Curve::inverse(double target) const {
  // Segments from x = 0 on (the first one holding 0, then each breakpoint), the last extended.
  double a = 0.0;
  for (;;) {
    const std::size_t i = segment(a);
    const bool last = i + 2 >= x_.size();
    const double b = last ? std::numeric_limits<double>::infinity() : x_[i + 1];
    const double ya = value(a), k = slope(a);
    if (ya == target) return a;
    if (k > 0.0 && target > ya && (last || target <= value(b))) return a + (target - ya) / k;
    if (last) break;
    a = b;
  }
  throw std::invalid_argument("the curve does not reach " + std::to_string(target) + " at any x >= 0");
}

}  // namespace abreast::mbd
