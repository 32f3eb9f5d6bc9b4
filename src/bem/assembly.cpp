// Pair-symmetric influence-matrix fill (assembly.hpp).
#include "bem/assembly.hpp"

#include "green/avx2_math.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <type_traits>
#include <utility>
#include <vector>

namespace abreast::bem {

// The fill is only valid when G_w is the deep-water function of R and z + ζ. If GreenSetup
// gains members (e.g. a finite-depth part), pair_symmetric_applies() must be revisited so that
// it returns false for them; this assertion makes such a change visible at compile time.
static_assert(sizeof(GreenSetup) == 3 * sizeof(double) + 2 * sizeof(void*),
              "GreenSetup changed: make pair_symmetric_applies() exclude the new cases, then update this check");

// Finite depth stays on the per-entry path: its wave part depends on z − ζ as well (bed
// terms), so the (−∂x, −∂y, +∂z) transpose rule does not hold for it.
bool pair_symmetric_applies(const GreenSetup& g) {
  return g.wave != nullptr && !g.finite_depth() && g.nu > 0.0 && std::isfinite(g.nu);
}

namespace {

// Entries per tile side: a tile and its transpose (S and K/D, complex double) stay in L2.
constexpr int kPairTile = 32;

// Beyond this distance (× the larger radius) both entries of a pair use the one-point
// Rankine rule for the panel and its image (the outermost tier of influence.hpp).
constexpr double kOnePointTier = kOnePointRatio;

constexpr double kInv4Pi = 0.25 / std::numbers::pi;

template <class T>
struct Out {
  CMatrix<T>& single;
  CMatrix<T>& dn;
  void put(int i, int j, std::complex<double> s, std::complex<double> d) const {
    single(i, j) = std::complex<T>(s);
    dn(i, j) = std::complex<T>(d);
  }
};

struct Context {
  const PanelSet& set;
  const GreenSetup& g;
  GreenSetup rankine_only;  // g without the wave part
  bool direct;
  int n_hull_panels;
};

// One entry by the per-entry kernel (as the generic assembly does).
template <class T>
void entry_generic(const Context& c, const Out<T>& out, int i, int j) {
  const green::FlatPanel& field = c.set.panels[std::size_t(i)];
  const green::FlatPanel& src = c.set.panels[std::size_t(j)];
  const bool polar = i >= c.n_hull_panels && j >= c.n_hull_panels &&
                     (field.centroid - src.centroid).norm() < kPolarWaveRatio * src.radius;
  std::complex<double> s, d;
  influence(field.centroid, field.normal, src, c.set.images[std::size_t(j)], c.g, c.direct, s, d, polar);
  out.put(i, j, s, d);
}

// Whether the pair (i, j) of lid panels is close enough for the polar wave rule in one of
// its two entries (then both go through the per-entry kernel).
inline bool close_lid_pair(const Context& c, int i, int j) {
  if (i < c.n_hull_panels || j < c.n_hull_panels) return false;
  const green::FlatPanel& pi = c.set.panels[std::size_t(i)];
  const green::FlatPanel& pj = c.set.panels[std::size_t(j)];
  const double rmax = kPolarWaveRatio * std::max(pi.radius, pj.radius);
  return (pi.centroid - pj.centroid).squaredNorm() < rmax * rmax;
}

// Entries (i, j) and (j, i), i ≠ j, not a close lid pair, given the wave part
// w = evaluate_wave(c_i − c_j horizontally, min(z_i + z_j, 0)) (centroid rule).
template <class T>
void entry_pair(const Context& c, const Out<T>& out, int i, int j, const green::WaveGradient& w) {
  const green::FlatPanel& pi = c.set.panels[std::size_t(i)];
  const green::FlatPanel& pj = c.set.panels[std::size_t(j)];
  const Eigen::Vector3d& ci = pi.centroid;
  const Eigen::Vector3d& cj = pj.centroid;
  const double dx = ci.x() - cj.x(), dy = ci.y() - cj.y(), dz = ci.z() - cj.z(), dz1 = ci.z() + cj.z();
  const double R2 = dx * dx + dy * dy;
  const double d2 = R2 + dz * dz, d12 = R2 + dz1 * dz1;
  const green::FlatPanel& qi = c.set.images[std::size_t(i)];
  const green::FlatPanel& qj = c.set.images[std::size_t(j)];
  const Eigen::Vector3d& ni = pi.normal;
  const Eigen::Vector3d& nj = pj.normal;
  const double sgn = c.g.image_sign;

  // Rankine parts (real): s_ij, k_ij (n_i · ∇_x) or d_ij (double layer), and (j, i).
  double s_ij, dn_ij, s_ji, dn_ji;
  const double tier = kOnePointTier * std::max(pi.radius, pj.radius);
  if (d2 > tier * tier && d12 > tier * tier) {
    // One-point rule both ways: ∫_j dS/|x − ξ| ≈ A_j/r, ∇_x = −A_j (x − c_j)/r³.
    const double inv = 1.0 / std::sqrt(d2), inv1 = 1.0 / std::sqrt(d12);
    const double i3 = inv * inv * inv, i13 = inv1 * inv1 * inv1;
    const double Aj = pj.area, Ai = pi.area;
    s_ij = -kInv4Pi * Aj * (inv + sgn * inv1);
    s_ji = -kInv4Pi * Ai * (inv + sgn * inv1);
    // With u = (dx, dy, dz) i3 and u1 = (dx, dy, dz1) i13 (x = c_i):
    // K_ij = (A_j/4π) n_i·(u + s u1);  D_ij = −(A_j/4π)(n_j·u + s n̄_j·u1);
    // for (j, i) the horizontal components change sign (x = c_j, dz → −dz, dz1 unchanged).
    const double ux = dx * i3, uy = dy * i3, uz = dz * i3;
    const double vx = dx * i13, vy = dy * i13, vz = dz1 * i13;
    if (c.direct) {
      const Eigen::Vector3d& mj = qj.normal;
      const Eigen::Vector3d& mi = qi.normal;
      dn_ij = -kInv4Pi * Aj * ((nj.x() * ux + nj.y() * uy + nj.z() * uz) + sgn * (mj.x() * vx + mj.y() * vy + mj.z() * vz));
      dn_ji = -kInv4Pi * Ai * (-(ni.x() * ux + ni.y() * uy + ni.z() * uz) + sgn * (-mi.x() * vx - mi.y() * vy + mi.z() * vz));
    } else {
      dn_ij = kInv4Pi * Aj * (ni.x() * (ux + sgn * vx) + ni.y() * (uy + sgn * vy) + ni.z() * (uz + sgn * vz));
      dn_ji = kInv4Pi * Ai * (-nj.x() * (ux + sgn * vx) - nj.y() * (uy + sgn * vy) + nj.z() * (-uz + sgn * vz));
    }
  } else {
    std::complex<double> s, d;
    influence(ci, ni, pj, qj, c.rankine_only, c.direct, s, d);
    s_ij = s.real();
    dn_ij = d.real();
    influence(cj, nj, pi, qi, c.rankine_only, c.direct, s, d);
    s_ji = s.real();
    dn_ji = d.real();
  }

  // Wave part w: one evaluation for both entries.
  const std::complex<double> hx = w.h * dx, hy = w.h * dy;  // ∂x, ∂y of G_w at x = c_i
  std::complex<double> wdn_ij, wdn_ji;
  if (c.direct) {
    // ∇_ξ G_w = (−∂x, −∂y, ∂z): D_ij = A_j n_j·∇_ξ G_w(c_i, c_j), D_ji = A_i n_i·∇_ξ G_w(c_j, c_i).
    wdn_ij = -nj.x() * hx - nj.y() * hy + nj.z() * w.gz;
    wdn_ji = ni.x() * hx + ni.y() * hy + ni.z() * w.gz;
  } else {
    wdn_ij = ni.x() * hx + ni.y() * hy + ni.z() * w.gz;
    wdn_ji = -nj.x() * hx - nj.y() * hy + nj.z() * w.gz;
  }
  out.put(i, j, std::complex<double>(s_ij, 0.0) + pj.area * w.value, std::complex<double>(dn_ij, 0.0) + pj.area * wdn_ij);
  out.put(j, i, std::complex<double>(s_ji, 0.0) + pi.area * w.value, std::complex<double>(dn_ji, 0.0) + pi.area * wdn_ji);
}

// Panel data of the one-point pairs in arrays (struct of arrays) for the vector lanes below.
struct PanelArrays {
  std::vector<double> x, y, z, nx, ny, nz, mx, my, mz, area, radius;
  explicit PanelArrays(const PanelSet& set) {
    const std::size_t n = set.panels.size();
    for (auto* v : {&x, &y, &z, &nx, &ny, &nz, &mx, &my, &mz, &area, &radius}) v->resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const green::FlatPanel& p = set.panels[k];
      x[k] = p.centroid.x();
      y[k] = p.centroid.y();
      z[k] = p.centroid.z();
      nx[k] = p.normal.x();
      ny[k] = p.normal.y();
      nz[k] = p.normal.z();
      mx[k] = set.images[k].normal.x();
      my[k] = set.images[k].normal.y();
      mz[k] = set.images[k].normal.z();
      area[k] = p.area;
      radius[k] = p.radius;
    }
  }
};

// The two entries of the pairs (i0 + k, j), k < n, by the one-point rule both ways, in SoA
// results (what entry_pair() computes for such a pair, with the same formulas), and per group
// of 4 the lanes whose pair lies within the one-point tier (bit l: pair i0 + 4g + l is near;
// its entries are then recomputed by entry_pair()).
struct FarResults {
  double s_ij_re[kPairTile], s_ij_im[kPairTile], d_ij_re[kPairTile], d_ij_im[kPairTile];
  double s_ji_re[kPairTile], s_ji_im[kPairTile], d_ji_re[kPairTile], d_ji_im[kPairTile];
  int near_mask[kPairTile / 4];
};

#if defined(__x86_64__) && defined(__GNUC__)
// The one-point rule's geometry for 4 pairs from x − c_j = (dx, dy, dz) and dz1 = z + ζ_j
// (the image c̄_j): squared distances d2, d12, 1/r, 1/r₁ (one reciprocal for both),
// u = (x − c_j)/r³ and v = (x − c̄_j)/r₁³.
struct OnePoint4 {
  __m256d d2, d12, inv, inv1, ux, uy, uz, vx, vy, vz;
};
__attribute__((target("avx2,fma"), always_inline)) inline OnePoint4 one_point4(__m256d dx, __m256d dy, __m256d dz,
                                                                               __m256d dz1) {
  OnePoint4 o;
  const __m256d R2 = _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx));
  o.d2 = _mm256_fmadd_pd(dz, dz, R2);
  o.d12 = _mm256_fmadd_pd(dz1, dz1, R2);
  const __m256d t = _mm256_sqrt_pd(o.d2), t1 = _mm256_sqrt_pd(o.d12);
  const __m256d q = _mm256_div_pd(_mm256_set1_pd(1.0), _mm256_mul_pd(t, t1));
  o.inv = _mm256_mul_pd(t1, q);
  o.inv1 = _mm256_mul_pd(t, q);
  const __m256d i3 = _mm256_mul_pd(_mm256_mul_pd(o.inv, o.inv), o.inv);
  const __m256d i13 = _mm256_mul_pd(_mm256_mul_pd(o.inv1, o.inv1), o.inv1);
  o.ux = _mm256_mul_pd(dx, i3);
  o.uy = _mm256_mul_pd(dy, i3);
  o.uz = _mm256_mul_pd(dz, i3);
  o.vx = _mm256_mul_pd(dx, i13);
  o.vy = _mm256_mul_pd(dy, i13);
  o.vz = _mm256_mul_pd(dz1, i13);
  return o;
}

// Groups of 4 consecutive rows in AVX2/FMA lanes (n a multiple of 4); see entry_pair() for the
// formulas. w.get(k) is the wave part of pair (i0 + k, j).
__attribute__((target("avx2,fma"))) void far_pairs_avx2(const PanelArrays& pa, const Context& c, int i0, int j, int n,
                                                         const green::WaveBatch& w, FarResults& res) {
  const __m256d k4 = _mm256_set1_pd(kInv4Pi), sgn = _mm256_set1_pd(c.g.image_sign);
  const std::size_t uj = std::size_t(j);
  const __m256d cjx = _mm256_set1_pd(pa.x[uj]), cjy = _mm256_set1_pd(pa.y[uj]), cjz = _mm256_set1_pd(pa.z[uj]);
  const __m256d njx = _mm256_set1_pd(pa.nx[uj]), njy = _mm256_set1_pd(pa.ny[uj]), njz = _mm256_set1_pd(pa.nz[uj]);
  const __m256d mjx = _mm256_set1_pd(pa.mx[uj]), mjy = _mm256_set1_pd(pa.my[uj]), mjz = _mm256_set1_pd(pa.mz[uj]);
  const __m256d Aj = _mm256_set1_pd(pa.area[uj]), rj = _mm256_set1_pd(pa.radius[uj]);
  const __m256d ratio = _mm256_set1_pd(kOnePointTier);
  for (int k = 0; k < n; k += 4) {
    const std::size_t i = std::size_t(i0 + k);
    const __m256d cix = _mm256_loadu_pd(&pa.x[i]), ciy = _mm256_loadu_pd(&pa.y[i]);
    const __m256d ciz = _mm256_loadu_pd(&pa.z[i]);
    const __m256d nix = _mm256_loadu_pd(&pa.nx[i]), niy = _mm256_loadu_pd(&pa.ny[i]);
    const __m256d niz = _mm256_loadu_pd(&pa.nz[i]);
    const __m256d Ai = _mm256_loadu_pd(&pa.area[i]);
    const __m256d v_re = _mm256_loadu_pd(w.value_re + k), v_im = _mm256_loadu_pd(w.value_im + k);
    const __m256d h_re = _mm256_loadu_pd(w.h_re + k), h_im = _mm256_loadu_pd(w.h_im + k);
    const __m256d gz_re = _mm256_loadu_pd(w.gz_re + k), gz_im = _mm256_loadu_pd(w.gz_im + k);

    const __m256d dx = _mm256_sub_pd(cix, cjx), dy = _mm256_sub_pd(ciy, cjy);
    const __m256d dz = _mm256_sub_pd(ciz, cjz), dz1 = _mm256_add_pd(ciz, cjz);
    const OnePoint4 o = one_point4(dx, dy, dz, dz1);
    // Near: within the tier (× the larger radius) of the panel or of its image.
    const __m256d tier = _mm256_mul_pd(ratio, _mm256_max_pd(rj, _mm256_loadu_pd(&pa.radius[i])));
    const __m256d tier2 = _mm256_mul_pd(tier, tier);
    res.near_mask[k / 4] = _mm256_movemask_pd(_mm256_or_pd(_mm256_cmp_pd(o.d2, tier2, _CMP_LE_OQ),
                                                           _mm256_cmp_pd(o.d12, tier2, _CMP_LE_OQ)));
    const __m256d sum = _mm256_fmadd_pd(sgn, o.inv1, o.inv);
    const __m256d mk = _mm256_sub_pd(_mm256_setzero_pd(), k4);
    const __m256d s_ij = _mm256_mul_pd(_mm256_mul_pd(mk, Aj), sum), s_ji = _mm256_mul_pd(_mm256_mul_pd(mk, Ai), sum);
    const __m256d ux = o.ux, uy = o.uy, uz = o.uz, vx = o.vx, vy = o.vy, vz = o.vz;
    const __m256d hx_re = _mm256_mul_pd(h_re, dx), hx_im = _mm256_mul_pd(h_im, dx);
    const __m256d hy_re = _mm256_mul_pd(h_re, dy), hy_im = _mm256_mul_pd(h_im, dy);
    // a·(hx, hy, gz) for a = n_i and a = (−n_x, −n_y, n_z) of n_j.
#define ABREAST_DOT_H(ax, ay, az, re, im)                                                 \
  re = _mm256_fmadd_pd(az, gz_re, _mm256_fmadd_pd(ay, hy_re, _mm256_mul_pd(ax, hx_re))); \
  im = _mm256_fmadd_pd(az, gz_im, _mm256_fmadd_pd(ay, hy_im, _mm256_mul_pd(ax, hx_im)))
    const __m256d zero = _mm256_setzero_pd();
    const __m256d mnjx = _mm256_sub_pd(zero, njx), mnjy = _mm256_sub_pd(zero, njy);
    __m256d dn_ij, dn_ji, wij_re, wij_im, wji_re, wji_im;
    if (c.direct) {
      const __m256d mix = _mm256_loadu_pd(&pa.mx[i]), miy = _mm256_loadu_pd(&pa.my[i]);
      const __m256d miz = _mm256_loadu_pd(&pa.mz[i]);
      const __m256d nju = _mm256_fmadd_pd(njz, uz, _mm256_fmadd_pd(njy, uy, _mm256_mul_pd(njx, ux)));
      const __m256d mjv = _mm256_fmadd_pd(mjz, vz, _mm256_fmadd_pd(mjy, vy, _mm256_mul_pd(mjx, vx)));
      dn_ij = _mm256_mul_pd(_mm256_mul_pd(mk, Aj), _mm256_fmadd_pd(sgn, mjv, nju));
      const __m256d niu = _mm256_fmadd_pd(niz, uz, _mm256_fmadd_pd(niy, uy, _mm256_mul_pd(nix, ux)));
      const __m256d miv = _mm256_fmsub_pd(miz, vz, _mm256_fmadd_pd(miy, vy, _mm256_mul_pd(mix, vx)));
      dn_ji = _mm256_mul_pd(_mm256_mul_pd(mk, Ai), _mm256_fmsub_pd(sgn, miv, niu));
      ABREAST_DOT_H(mnjx, mnjy, njz, wij_re, wij_im);
      ABREAST_DOT_H(nix, niy, niz, wji_re, wji_im);
    } else {
      const __m256d ax = _mm256_fmadd_pd(sgn, vx, ux), ay = _mm256_fmadd_pd(sgn, vy, uy);
      const __m256d az = _mm256_fmadd_pd(sgn, vz, uz), bz = _mm256_fmsub_pd(sgn, vz, uz);
      dn_ij = _mm256_mul_pd(_mm256_mul_pd(k4, Aj),
                            _mm256_fmadd_pd(niz, az, _mm256_fmadd_pd(niy, ay, _mm256_mul_pd(nix, ax))));
      dn_ji = _mm256_mul_pd(_mm256_mul_pd(k4, Ai),
                            _mm256_fmadd_pd(njz, bz, _mm256_fmadd_pd(mnjy, ay, _mm256_mul_pd(mnjx, ax))));
      ABREAST_DOT_H(nix, niy, niz, wij_re, wij_im);
      ABREAST_DOT_H(mnjx, mnjy, njz, wji_re, wji_im);
    }
    _mm256_storeu_pd(res.s_ij_re + k, _mm256_fmadd_pd(Aj, v_re, s_ij));
    _mm256_storeu_pd(res.s_ij_im + k, _mm256_mul_pd(Aj, v_im));
    _mm256_storeu_pd(res.d_ij_re + k, _mm256_fmadd_pd(Aj, wij_re, dn_ij));
    _mm256_storeu_pd(res.d_ij_im + k, _mm256_mul_pd(Aj, wij_im));
    _mm256_storeu_pd(res.s_ji_re + k, _mm256_fmadd_pd(Ai, v_re, s_ji));
    _mm256_storeu_pd(res.s_ji_im + k, _mm256_mul_pd(Ai, v_im));
    _mm256_storeu_pd(res.d_ji_re + k, _mm256_fmadd_pd(Ai, wji_re, dn_ji));
    _mm256_storeu_pd(res.d_ji_im + k, _mm256_mul_pd(Ai, wji_im));
  }
#undef ABREAST_DOT_H
}

// Column-major complex<double> stores of 4 lanes (re, im): to the 4 consecutive entries at
// `col` (one column, 2 × 256 bits) and to the entries at row[0], row[ld], row[2 ld], row[3 ld]
// (one row, 4 × 128 bits).
__attribute__((target("avx2,fma"), always_inline)) inline void store_column4(std::complex<double>* col, __m256d re,
                                                                             __m256d im) {
  const __m256d lo = _mm256_unpacklo_pd(re, im), hi = _mm256_unpackhi_pd(re, im);  // (0, 2), (1, 3)
  _mm256_storeu_pd(reinterpret_cast<double*>(col), _mm256_permute2f128_pd(lo, hi, 0x20));
  _mm256_storeu_pd(reinterpret_cast<double*>(col + 2), _mm256_permute2f128_pd(lo, hi, 0x31));
}
__attribute__((target("avx2,fma"), always_inline)) inline void store_row4(std::complex<double>* row, std::ptrdiff_t ld,
                                                                          __m256d re, __m256d im) {
  const __m256d lo = _mm256_unpacklo_pd(re, im), hi = _mm256_unpackhi_pd(re, im);
  _mm_storeu_pd(reinterpret_cast<double*>(row), _mm256_castpd256_pd128(lo));
  _mm_storeu_pd(reinterpret_cast<double*>(row + ld), _mm256_castpd256_pd128(hi));
  _mm_storeu_pd(reinterpret_cast<double*>(row + 2 * ld), _mm256_extractf128_pd(lo, 1));
  _mm_storeu_pd(reinterpret_cast<double*>(row + 3 * ld), _mm256_extractf128_pd(hi, 1));
}

// The far results of rows i0 … i0 + n − 1 of column j into (i, j) and (j, i) of both matrices.
template <class T>
__attribute__((target("avx2,fma"))) void store_far(const FarResults& far, const Out<T>& out, int i0, int j, int n) {
  if constexpr (std::is_same_v<T, double>) {
    const std::ptrdiff_t ld = out.single.rows();  // both matrices are n_rows × n_cols
    std::complex<double>* s_col = &out.single(i0, j);
    std::complex<double>* d_col = &out.dn(i0, j);
    std::complex<double>* s_row = &out.single(j, i0);
    std::complex<double>* d_row = &out.dn(j, i0);
    for (int k = 0; k < n; k += 4) {
      store_column4(s_col + k, _mm256_loadu_pd(far.s_ij_re + k), _mm256_loadu_pd(far.s_ij_im + k));
      store_column4(d_col + k, _mm256_loadu_pd(far.d_ij_re + k), _mm256_loadu_pd(far.d_ij_im + k));
      store_row4(s_row + k * ld, ld, _mm256_loadu_pd(far.s_ji_re + k), _mm256_loadu_pd(far.s_ji_im + k));
      store_row4(d_row + k * ld, ld, _mm256_loadu_pd(far.d_ji_re + k), _mm256_loadu_pd(far.d_ji_im + k));
    }
  } else {
    for (int k = 0; k < n; ++k) {
      out.put(i0 + k, j, {far.s_ij_re[k], far.s_ij_im[k]}, {far.d_ij_re[k], far.d_ij_im[k]});
      out.put(j, i0 + k, {far.s_ji_re[k], far.s_ji_im[k]}, {far.d_ji_re[k], far.d_ji_im[k]});
    }
  }
}

// One direction of far_pairs_avx2: the entries (field[m], k) of source panel k at the field
// points field[m], m < n (a multiple of 4), by the one-point rule, and per group of 4 the
// lanes within the tier of the panel or its image (bit l set: recompute by the near rule).
struct ColumnResults {
  double s_re[ColumnInfluence::kMaxBatch], s_im[ColumnInfluence::kMaxBatch];
  double d_re[ColumnInfluence::kMaxBatch], d_im[ColumnInfluence::kMaxBatch];
  int near_mask[ColumnInfluence::kMaxBatch / 4];
};

// v[r[0]], …, v[r[3]] in four lanes.
__attribute__((target("avx2,fma"), always_inline)) inline __m256d gather4(const std::vector<double>& v, const int* r) {
  return _mm256_setr_pd(v[std::size_t(r[0])], v[std::size_t(r[1])], v[std::size_t(r[2])], v[std::size_t(r[3])]);
}

__attribute__((target("avx2,fma"))) void far_column_avx2(const PanelArrays& pa, double image_sign, bool direct,
                                                          const int* field, int n, int k, const green::WaveBatch& w,
                                                          ColumnResults& res) {
  const __m256d k4 = _mm256_set1_pd(kInv4Pi), sgn = _mm256_set1_pd(image_sign);
  const std::size_t uk = std::size_t(k);
  const __m256d cjx = _mm256_set1_pd(pa.x[uk]), cjy = _mm256_set1_pd(pa.y[uk]), cjz = _mm256_set1_pd(pa.z[uk]);
  const __m256d njx = _mm256_set1_pd(pa.nx[uk]), njy = _mm256_set1_pd(pa.ny[uk]), njz = _mm256_set1_pd(pa.nz[uk]);
  const __m256d mjx = _mm256_set1_pd(pa.mx[uk]), mjy = _mm256_set1_pd(pa.my[uk]), mjz = _mm256_set1_pd(pa.mz[uk]);
  const __m256d Aj = _mm256_set1_pd(pa.area[uk]);
  const double tier = kOnePointTier * pa.radius[uk];
  const __m256d tier2 = _mm256_set1_pd(tier * tier);
  const __m256d mk = _mm256_set1_pd(-kInv4Pi);
  for (int m = 0; m < n; m += 4) {
    const int* r = field + m;
    const __m256d dx = _mm256_sub_pd(gather4(pa.x, r), cjx), dy = _mm256_sub_pd(gather4(pa.y, r), cjy);
    const __m256d ciz = gather4(pa.z, r);
    const __m256d dz = _mm256_sub_pd(ciz, cjz), dz1 = _mm256_add_pd(ciz, cjz);
    const OnePoint4 o = one_point4(dx, dy, dz, dz1);
    res.near_mask[m / 4] = _mm256_movemask_pd(_mm256_or_pd(_mm256_cmp_pd(o.d2, tier2, _CMP_LE_OQ),
                                                           _mm256_cmp_pd(o.d12, tier2, _CMP_LE_OQ)));
    const __m256d s_ij = _mm256_mul_pd(_mm256_mul_pd(mk, Aj), _mm256_fmadd_pd(sgn, o.inv1, o.inv));
    const __m256d ux = o.ux, uy = o.uy, uz = o.uz, vx = o.vx, vy = o.vy, vz = o.vz;
    const __m256d v_re = _mm256_loadu_pd(w.value_re + m), v_im = _mm256_loadu_pd(w.value_im + m);
    const __m256d h_re = _mm256_loadu_pd(w.h_re + m), h_im = _mm256_loadu_pd(w.h_im + m);
    const __m256d gz_re = _mm256_loadu_pd(w.gz_re + m), gz_im = _mm256_loadu_pd(w.gz_im + m);
    const __m256d hx_re = _mm256_mul_pd(h_re, dx), hx_im = _mm256_mul_pd(h_im, dx);
    const __m256d hy_re = _mm256_mul_pd(h_re, dy), hy_im = _mm256_mul_pd(h_im, dy);
    __m256d dn, w_re, w_im;
    if (direct) {
      const __m256d nju = _mm256_fmadd_pd(njz, uz, _mm256_fmadd_pd(njy, uy, _mm256_mul_pd(njx, ux)));
      const __m256d mjv = _mm256_fmadd_pd(mjz, vz, _mm256_fmadd_pd(mjy, vy, _mm256_mul_pd(mjx, vx)));
      dn = _mm256_mul_pd(_mm256_mul_pd(mk, Aj), _mm256_fmadd_pd(sgn, mjv, nju));
      // n_k · (−hx, −hy, gz)
      w_re = _mm256_fmadd_pd(njz, gz_re, _mm256_fnmadd_pd(njy, hy_re, _mm256_mul_pd(_mm256_sub_pd(_mm256_setzero_pd(), njx), hx_re)));
      w_im = _mm256_fmadd_pd(njz, gz_im, _mm256_fnmadd_pd(njy, hy_im, _mm256_mul_pd(_mm256_sub_pd(_mm256_setzero_pd(), njx), hx_im)));
    } else {
      const __m256d nix = gather4(pa.nx, r), niy = gather4(pa.ny, r), niz = gather4(pa.nz, r);
      const __m256d ax = _mm256_fmadd_pd(sgn, vx, ux), ay = _mm256_fmadd_pd(sgn, vy, uy);
      const __m256d az = _mm256_fmadd_pd(sgn, vz, uz);
      dn = _mm256_mul_pd(_mm256_mul_pd(k4, Aj), _mm256_fmadd_pd(niz, az, _mm256_fmadd_pd(niy, ay, _mm256_mul_pd(nix, ax))));
      w_re = _mm256_fmadd_pd(niz, gz_re, _mm256_fmadd_pd(niy, hy_re, _mm256_mul_pd(nix, hx_re)));
      w_im = _mm256_fmadd_pd(niz, gz_im, _mm256_fmadd_pd(niy, hy_im, _mm256_mul_pd(nix, hx_im)));
    }
    _mm256_storeu_pd(res.s_re + m, _mm256_fmadd_pd(Aj, v_re, s_ij));
    _mm256_storeu_pd(res.s_im + m, _mm256_mul_pd(Aj, v_im));
    _mm256_storeu_pd(res.d_re + m, _mm256_fmadd_pd(Aj, w_re, dn));
    _mm256_storeu_pd(res.d_im + m, _mm256_mul_pd(Aj, w_im));
  }
}
#endif

}  // namespace

template <class T>
void fill_pair_symmetric(const PanelSet& set, const GreenSetup& g, bool direct, int n_hull_panels, int n_rows,
                         int n_cols, CMatrix<T>& single, CMatrix<T>& dn) {
  single.resize(n_rows, n_cols);
  dn.resize(n_rows, n_cols);
  Context c{set, g, g, direct, n_hull_panels};
  c.rankine_only.wave = nullptr;
  const Out<T> out{single, dn};
  // Tiles (I, J), I ≤ J, of the square part [0, n_cols)²; tiles are listed by rows of
  // tiles so that a thread's consecutive tiles share their field panels.
  const int nt = (n_cols + kPairTile - 1) / kPairTile;
  std::vector<std::pair<int, int>> tiles;
  tiles.reserve(std::size_t(nt) * std::size_t(nt + 1) / 2);
  for (int I = 0; I < nt; ++I)
    for (int J = I; J < nt; ++J) tiles.emplace_back(I, J);
  const int n_tiles = int(tiles.size());
  // Rows beyond n_cols (direct formulation's lid rows) have no transposed partner.
  const int n_extra = n_rows - n_cols;
  // The one-point pairs in AVX2/FMA lanes when the CPU has them (checked at run time).
  const bool vector_lanes = green::cpu_has_avx2_fma();
  const PanelArrays arrays(set);
  // The pairs (i, j) within the one-point tier (and the rows left over from the groups of 4):
  // by entry_pair(), or both entries by the per-entry kernel for a close lid pair (polar wave rule).
  const auto near_pair = [&](int i, int j, const green::WaveGradient& w) {
    if (close_lid_pair(c, i, j)) {
      entry_generic(c, out, i, j);
      entry_generic(c, out, j, i);
    } else {
      entry_pair(c, out, i, j, w);
    }
  };
#pragma omp parallel
  {
    FarResults far;
#pragma omp for schedule(dynamic, 1) nowait
    for (int t = 0; t < n_tiles; ++t) {
      const int I = tiles[std::size_t(t)].first, J = tiles[std::size_t(t)].second;
      const int i0 = I * kPairTile, i1 = std::min(n_cols, i0 + kPairTile);
      const int j0 = J * kPairTile, j1 = std::min(n_cols, j0 + kPairTile);
      // Per column j: the wave parts of the rows i0 … i_end − 1 in one batch (vector lanes);
      // then groups of 4 rows in lanes by the one-point rule, stored, and the near pairs among
      // them (and the rows left over) recomputed by the near rule.
      double wdx[kPairTile], wdy[kPairTile], wzs[kPairTile];
      double wv[6][kPairTile];
      const green::WaveBatch wave{wv[0], wv[1], wv[2], wv[3], wv[4], wv[5]};
      for (int j = j0; j < j1; ++j) {
        const int i_end = I == J ? j : i1;
        const int n = i_end - i0;
        const std::size_t uj = std::size_t(j);
        const double* px = arrays.x.data() + i0;
        const double* py = arrays.y.data() + i0;
        const double* pz = arrays.z.data() + i0;
        for (int k = 0; k < n; ++k) {
          wdx[k] = px[k] - arrays.x[uj];
          wdy[k] = py[k] - arrays.y[uj];
          wzs[k] = std::min(pz[k] + arrays.z[uj], 0.0);
        }
        g.wave->evaluate_wave_batch(n, wdx, wdy, wzs, g.nu, wave);
        const int n4 = vector_lanes ? n - n % 4 : 0;
#if defined(__x86_64__) && defined(__GNUC__)
        if (n4 > 0) {
          far_pairs_avx2(arrays, c, i0, j, n4, wave, far);
          store_far<T>(far, out, i0, j, n4);
          for (int k = 0; k < n4; k += 4)
            for (int mask = far.near_mask[k / 4]; mask != 0; mask &= mask - 1) {
              const int l = k + __builtin_ctz(unsigned(mask));
              near_pair(i0 + l, j, wave.get(l));
            }
        }
#endif
        for (int k = n4; k < n; ++k) near_pair(i0 + k, j, wave.get(k));
        if (I == J) entry_generic(c, out, j, j);
      }
    }
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < n_extra; ++k)
      for (int j = 0; j < n_cols; ++j) entry_generic(c, out, n_cols + k, j);
  }
}

template void fill_pair_symmetric<double>(const PanelSet&, const GreenSetup&, bool, int, int, int, CMatrix<double>&,
                                          CMatrix<double>&);
template void fill_pair_symmetric<float>(const PanelSet&, const GreenSetup&, bool, int, int, int, CMatrix<float>&,
                                         CMatrix<float>&);

struct ColumnInfluence::Impl {
  Context c;
  PanelArrays arrays;
  bool vector_lanes;
  Impl(const PanelSet& set, const GreenSetup& g, bool direct, int n_hull_panels)
      : c{set, g, g, direct, n_hull_panels}, arrays(set), vector_lanes(green::cpu_has_avx2_fma()) {
    c.rankine_only.wave = nullptr;
  }
};

ColumnInfluence::ColumnInfluence(const PanelSet& set, const GreenSetup& g, bool direct, int n_hull_panels)
    : im_(std::make_unique<Impl>(set, g, direct, n_hull_panels)) {}
ColumnInfluence::~ColumnInfluence() = default;

void ColumnInfluence::operator()(const int* field, int n, int k, std::complex<double>* out_s,
                                 std::complex<double>* out_d) const {
  const Context& c = im_->c;
  const PanelArrays& pa = im_->arrays;
  const std::size_t uk = std::size_t(k);
  double wdx[kMaxBatch], wdy[kMaxBatch], wzs[kMaxBatch];
  double wv[6][kMaxBatch];
  const green::WaveBatch wave{wv[0], wv[1], wv[2], wv[3], wv[4], wv[5]};
  for (int m = 0; m < n; ++m) {
    const std::size_t f = std::size_t(field[m]);
    wdx[m] = pa.x[f] - pa.x[uk];
    wdy[m] = pa.y[f] - pa.y[uk];
    wzs[m] = std::min(pa.z[f] + pa.z[uk], 0.0);
  }
  c.g.wave->evaluate_wave_batch(n, wdx, wdy, wzs, c.g.nu, wave);
  const green::FlatPanel& src = c.set.panels[uk];
  const green::FlatPanel& img = c.set.images[uk];
  // The per-entry rule (influence() as assemble_per_entry calls it) for entry m.
  const auto near_entry = [&](int m) {
    const green::FlatPanel& fp = c.set.panels[std::size_t(field[m])];
    const bool polar = field[m] >= c.n_hull_panels && k >= c.n_hull_panels &&
                       (fp.centroid - src.centroid).norm() < kPolarWaveRatio * src.radius;
    if (polar) {
      influence(fp.centroid, fp.normal, src, img, c.g, c.direct, out_s[m], out_d[m], true);
      return;
    }
    std::complex<double> s, d;
    influence(fp.centroid, fp.normal, src, img, c.rankine_only, c.direct, s, d);
    const green::WaveGradient w = wave.get(m);
    const std::complex<double> hx = w.h * wdx[m], hy = w.h * wdy[m];
    const std::complex<double> wdn = c.direct ? -src.normal.x() * hx - src.normal.y() * hy + src.normal.z() * w.gz
                                              : fp.normal.x() * hx + fp.normal.y() * hy + fp.normal.z() * w.gz;
    out_s[m] = s + src.area * w.value;
    out_d[m] = d + src.area * wdn;
  };
  int n4 = 0;
#if defined(__x86_64__) && defined(__GNUC__)
  if (im_->vector_lanes) {
    n4 = n - n % 4;
    ColumnResults res;
    far_column_avx2(pa, c.g.image_sign, c.direct, field, n4, k, wave, res);
    for (int m = 0; m < n4; ++m) {
      out_s[m] = {res.s_re[m], res.s_im[m]};
      out_d[m] = {res.d_re[m], res.d_im[m]};
    }
    for (int m = 0; m < n4; m += 4)
      for (int mask = res.near_mask[m / 4]; mask != 0; mask &= mask - 1) near_entry(m + __builtin_ctz(unsigned(mask)));
  }
#endif
  for (int m = n4; m < n; ++m) near_entry(m);
}

}  // namespace abreast::bem
