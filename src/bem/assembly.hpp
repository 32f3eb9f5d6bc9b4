// Pair-symmetric assembly of the influence matrices S and K (source) or D (direct) over a
// panel set without symmetry blocks, deep water at finite frequency (docs/performance_bem.md).
//
// With the centroid rule the wave part of entry (i, j) is G_w(c_i, c_j) (× A_j), and the
// deep-water G_w depends on R and z + ζ only (deep_water.hpp), so one evaluation serves both
// (i, j) and (j, i): G_w(c_j, c_i) = G_w(c_i, c_j), ∇_x at (c_j, c_i) = (−∂x, −∂y, +∂z) of ∇_x
// at (c_i, c_j). Likewise the one-point Rankine rule beyond the tiers of influence.hpp shares
// |c_i − c_j| and |c_i − c̄_j| = |c_j − c̄_i| between the two entries. Everything else (exact
// Rankine near, the polar wave rule of close lid panels, the self terms, extra collocation
// rows) is computed entry by entry by bem::influence(), so the matrices equal the per-entry
// ones to round-off (tests/bem/test_bem_unit.cpp: PairSymmetricAssembly*).
// Work is split in tiles of kPairTile × kPairTile entries, tile (I, J) with I ≤ J filling
// (I, J) and its transpose (J, I), OpenMP dynamic over tiles; no storage besides S and K/D.
// Per tile column the wave parts come from one DeepWaterGreen::evaluate_wave_batch call, and
// the one-point pairs are computed 4 at a time in AVX2/FMA lanes when the CPU has them
// (run-time check; the build stays baseline x86-64): same formulas, FMA round-off only.
// ColumnInfluence does the same for the symmetric (block) assembly, one direction only.
// Depends on: influence.hpp, panels.hpp, linalg.hpp (CMatrix).
#pragma once

#include <complex>
#include <memory>

#include "bem/influence.hpp"
#include "bem/linalg.hpp"
#include "bem/panels.hpp"

namespace abreast::bem {

/// Whether the pair-symmetric fill applies to this Green function: deep water at finite
/// frequency (the wave part present and depending on R and z + ζ only). Other cases (ω = 0,
/// ∞, finite depth) use the per-entry path.
bool pair_symmetric_applies(const GreenSetup& g);

/// Fills single(i, j) = S and dn(i, j) = K (direct false) or D (direct true) without the
/// jump terms, for rows i < n_rows and columns j < n_cols ≤ n_rows of `set` (panel index =
/// row/column index). Panels [n_hull_panels, size) are lid panels (z = 0): between two of
/// them closer than kPolarWaveRatio radii the wave part uses the polar rule, as in the
/// per-entry assembly. The matrices are resized to n_rows × n_cols. Requires
/// pair_symmetric_applies(g).
template <class T>
void fill_pair_symmetric(const PanelSet& set, const GreenSetup& g, bool direct, int n_hull_panels, int n_rows,
                         int n_cols, CMatrix<T>& single, CMatrix<T>& dn);

/// S and K/D of one source panel at a batch of field points, deep water at finite frequency
/// (pair_symmetric_applies(g)): the per-entry kernel influence() for n ≤ kMaxBatch entries at
/// once, as the symmetric (block) assembly needs them. The wave parts come from one
/// evaluate_wave_batch call; the one-point pairs (beyond the Rankine tiers for the panel and
/// its image) run 4 at a time in AVX2/FMA lanes when the CPU has them; the others, and the
/// polar rule between close lid panels, go through influence(). Same numbers as influence()
/// entry by entry to round-off. Thread-safe (const, stack buffers only).
class ColumnInfluence {
 public:
  static constexpr int kMaxBatch = 32;
  ColumnInfluence(const PanelSet& set, const GreenSetup& g, bool direct, int n_hull_panels);
  ~ColumnInfluence();
  ColumnInfluence(const ColumnInfluence&) = delete;
  ColumnInfluence& operator=(const ColumnInfluence&) = delete;

  /// out_s[m], out_d[m]: S and K (source) or D (direct) at the centroid of panel field[m]
  /// (with its normal) of source panel k and its image, m < n ≤ kMaxBatch, without jump terms.
  void operator()(const int* field, int n, int k, std::complex<double>* out_s, std::complex<double>* out_d) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> im_;
};

}  // namespace abreast::bem
