// Rainflow cycle counting of a load history, ASTM E1049-85 (Reapproved 2017), "Standard
// Practices for Cycle Counting in Fatigue Analysis", §5.4.4 (the three-point rainflow
// counting of a history that is not rearranged), after reducing the history to its
// reversals (§3.1.5–3.1.6: peaks and valleys, the points where the slope changes sign).
//
// reversals(x): the first and last samples and every interior sample where the slope
// changes sign; a run of equal values (a plateau) counts once, and a plateau that does not
// reverse the slope is no reversal.
//
// rainflow(x), §5.4.4 with X = the range of the most recent pair of reversals not yet
// discarded and Y = the range of the pair before it, S = the starting point:
//   (1) read the next reversal; none left: go to (6);
//   (2) fewer than three points: go to (1); else form X and Y;
//   (3) X < Y: go to (1);
//   (4) Y contains S: go to (5); else count Y as one cycle, discard its two points, go to (2);
//   (5) count Y as one half cycle, discard its first point, S moves to its second; go to (2);
//   (6) count every range not yet counted as one half cycle.
// Each cycle carries its range |Δx|, its mean (x_a + x_b)/2 and its count (1 or 0.5).
// Verified against the standard's own example (Fig. 6, the history −2, 1, −3, 5, −1, 3, −4,
// 4, −2): ranges 3 (½), 4 (1½), 6 (½), 8 (1), 9 (½) — tests/post/test_rainflow.cpp.
// O(n) time; the stack holds the not-yet-closed reversals only.
// Depends on: nothing (std only).
#pragma once

#include <span>
#include <vector>

namespace abreast::post {

/// The reversals (peaks and valleys) of x, with its first and last points (see above).
std::vector<double> reversals(std::span<const double> x);

struct Cycle {
  double range = 0.0;  ///< |x_b − x_a|
  double mean = 0.0;   ///< (x_a + x_b) / 2
  double count = 0.0;  ///< 1 (a full cycle) or 0.5 (a half cycle)
};

/// ASTM E1049-85 §5.4.4 rainflow cycles of the history x (reversals are taken first), in
/// the order they are counted: the cycles closed while reading, then the residue's halves.
std::vector<Cycle> rainflow(std::span<const double> x);

}  // namespace abreast::post
