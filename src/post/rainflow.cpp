// See rainflow.hpp.
#include "post/rainflow.hpp"

#include <cmath>

namespace abreast::post {

std::vector<double> reversals(std::span<const double> x) {
  std::vector<double> r;
  if (x.empty()) return r;
  r.push_back(x[0]);
  int direction = 0;  // sign of the last nonzero slope
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double d = x[i] - r.back();
    if (d == 0.0) continue;  // a plateau: nothing new
    const int s = d > 0.0 ? 1 : -1;
    if (direction == 0 || s == direction) {
      // Still going the same way (or the first move): the running extreme moves on, except
      // that the first point stays (it is a reversal by definition).
      if (direction != 0 && r.size() > 1) r.back() = x[i];
      else r.push_back(x[i]);
    } else {
      r.push_back(x[i]);  // the slope changed sign: the previous point was a reversal
    }
    direction = s;
  }
  return r;
}

std::vector<Cycle> rainflow(std::span<const double> x) {
  const std::vector<double> rev = reversals(x);
  std::vector<Cycle> cycles;
  std::vector<double> stack;  // points read and not discarded; stack[0] is the starting point S
  stack.reserve(rev.size());
  for (const double p : rev) {                           // (1)
    stack.push_back(p);
    while (stack.size() >= 3) {                          // (2)
      const std::size_t n = stack.size();
      const double X = std::abs(stack[n - 1] - stack[n - 2]);
      const double Y = std::abs(stack[n - 2] - stack[n - 3]);
      if (X < Y) break;                                  // (3)
      const double a = stack[n - 3], b = stack[n - 2];
      if (n == 3) {                                      // (4) → (5): Y contains S
        cycles.push_back({Y, 0.5 * (a + b), 0.5});
        stack.erase(stack.begin());
      } else {                                           // (4): one cycle, discard Y's points
        cycles.push_back({Y, 0.5 * (a + b), 1.0});
        stack.erase(stack.end() - 3, stack.end() - 1);
      }
    }
  }
  for (std::size_t i = 1; i < stack.size(); ++i)         // (6)
    cycles.push_back({std::abs(stack[i] - stack[i - 1]), 0.5 * (stack[i] + stack[i - 1]), 0.5});
  return cycles;
}

}  // namespace abreast::post
