// Piecewise-linear curve y(x) for nonlinear force elements (hawser elongation → tension,
// fender deflection → reaction). Linear extrapolation with the end slopes beyond the table.
#pragma once

#include <utility>
#include <vector>

namespace abreast::mbd {

class Curve {
 public:
  Curve() = default;
  /// @param points (x, y) pairs with strictly increasing x; at least two.
  /// @throws std::invalid_argument otherwise.
  explicit Curve(std::vector<std::pair<double, double>> points);

  bool empty() const { return x_.empty(); }
  /// y(x), N or m.
  double value(double x) const;
  /// dy/dx at x (the slope of the segment holding x).
  double slope(double x) const;
  /// ∫_0^x y dx' (the energy stored by an element with this curve), J.
  double integral(double x) const;
  /// The smallest x ≥ 0 with y(x) = target on a segment that rises through it (the last
  /// segment extrapolated when it rises): the elongation or deflection of a given tension or
  /// reaction (hawser pretension, fender preload). Exact on the piecewise-linear curve.
  /// @throws std::invalid_argument when no x ≥ 0 reaches it.
  double inverse(double target) const;
  /// The table's last abscissa (the end of the range the curve was given for).
  double x_max() const { return x_.back(); }

 private:
  std::size_t segment(double x) const;
  std::vector<double> x_, y_;
};

}  // namespace abreast::mbd
