// Deep-water wave part of the Green function: table build and evaluation. See deep_water.hpp.
//
// Derivation of the singular part subtracted before tabulating. From the identity
//   L(r, Z) = e^{Z} L(r, 0) − ∫₀^{a} e^{t−a}/√(r² + t²) dt,  a = −Z,  L(r, 0) = −(π/2)(H₀ + Y₀),
// expand e^{t} = Σ tⁿ/n!: the integrals Kₙ = ∫₀^a tⁿ/√(r² + t²) dt obey
// Kₙ = (a^{n−1} ρ − (n − 1) r² K_{n−2})/n with K₀ = ln(a + ρ) − ln r, K₁ = ρ − r. The
// coefficients of K₀ sum to Σ (−1)^m (r/2)^{2m}/(m!)² = J₀(r), so the ln r of Y₀
// ((2/π) ln r J₀) cancels and L = −e^{Z} J₀(r) ln(ρ − Z) − e^{Z} ρ (1 + a/4 + …) + analytic.
// After subtracting S₀ = −e^{Z}[J₀ ln(ρ − Z) + ρ] the remainder is C¹ at the origin, and the
// logarithmic grid (spacing ∝ distance to 0) resolves what is left.
// Far field: integrating by parts, ∫₀^a e^{t−a} f(t) dt = Σ_k (−1)^k [f^{(k)}(a) − e^{−a}
// f^{(k)}(0)], f = (r² + t²)^{−1/2}, f^{(k)}(a) = (−1)^k k! P_k(a/ρ)/ρ^{k+1}; the e^{−a} terms
// equal the asymptotic series of (π/2)(H₀ − Y₀), so L ≈ −π e^{Z} Y₀ − Σ k! P_k(a/ρ)/ρ^{k+1}.
#include "green/deep_water.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/bessel.hpp>
#include <boost/math/special_functions/expint.hpp>

#include "green/avx2_math.hpp"
#include "green/fast_log.hpp"
#include "green/special_functions.hpp"

namespace abreast::green {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kEulerGamma = std::numbers::egamma;

// Grid of the 2-D table, uniform in the coordinates
//   u(r) = kA ln(1 + r/kRc) + kCr r/(1 + r/kRm),   w(a) = kA ln(1 + a/kZc) + kCz a/(1 + a/kZm):
// logarithmic near 0 (kA points per e-fold, spacing kRc/kA at 0), plus about kCr points per
// unit where Y₀'s residual oscillation (1 − β) Y₀ and the e^{Z} factors still matter.
constexpr double kA = 16.0;
constexpr double kRc = 1e-6;
constexpr double kZc = 1e-6;
constexpr double kCr = 20.0, kRm = 3.0;
constexpr double kCz = 12.0, kZm = 4.0;
constexpr double kTableMax = 106.0;  // a little beyond kRhoAsym so stencils stay centred
// Beyond this ρ = √(r² + Z²) the asymptotic series is used (error < 1e-14 there).
constexpr double kRhoAsym = 100.0;
constexpr int kSeriesTerms = 8;
// 1-D tables (J₀, J₁, βY₀, (βY₀)'): uniform step, to kTableMax.
constexpr double kLineStep = 0.01;

// β(r) = r⁴/(r⁴ + c⁴), c = 1.5, removes Y₀'s oscillation for r ≳ 5 and vanishes like r⁴ at
// 0; gentle enough (a logistic of rate 4 in ln r) for the grid spacing near r = c.
constexpr double kBetaC4 = 1.5 * 1.5 * 1.5 * 1.5;
inline void beta_window(double r, double& b, double& b_r) {
  const double r3 = r * r * r, r4 = r3 * r;
  const double d = 1.0 / (r4 + kBetaC4);
  b = r4 * d;
  b_r = 4.0 * r3 * kBetaC4 * d * d;
}

// 4-point Lagrange weights on nodes −1, 0, 1, 2 at fraction t.
inline void lagrange4(double t, double w[4]) {
  const double tm1 = t - 1.0, tm2 = t - 2.0, tp1 = t + 1.0;
  w[0] = -t * tm1 * tm2 * (1.0 / 6.0);
  w[1] = tp1 * tm1 * tm2 * 0.5;
  w[2] = -tp1 * t * tm2 * 0.5;
  w[3] = tp1 * t * tm1 * (1.0 / 6.0);
}

// Stencil start and weights for the coordinate s (in node units) on n nodes.
inline int stencil(double s, int n, double w[4]) {
  int i = static_cast<int>(s) - 1;
  i = std::clamp(i, 0, n - 4);
  lagrange4(s - (i + 1), w);
  return i;
}

inline double coord_r(double r) { return kA * std::log1p(r * (1.0 / kRc)) + kCr * r / (1.0 + r * (1.0 / kRm)); }
inline double coord_a(double a) { return kA * std::log1p(a * (1.0 / kZc)) + kCz * a / (1.0 + a * (1.0 / kZm)); }

// The node x with coord(x) = s, by bisection (coord is increasing).
template <class C>
double invert_coord(C coord, double s) {
  double lo = 0.0, hi = 2.0 * kTableMax;
  for (int it = 0; it < 200 && hi - lo > 1e-17 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (coord(mid) < s ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Singular part S₀ = −e^{Z}[J₀ ln(ρ + a) + ρ], its r-derivative, and the window χ, χ_r.
struct Singular {
  double s, s_r, chi, chi_r;
};
inline Singular singular_part(double r, double a, double rho, double ez, double j0, double j1) {
  const double lg = std::log(rho + a);
  const double dr = (r > 0.0) ? r / rho : 0.0;           // ∂ρ/∂r
  const double dlg = (r > 0.0) ? dr / (rho + a) : 0.0;    // ∂ ln(ρ + a)/∂r
  Singular out;
  out.s = -ez * (j0 * lg + rho);
  out.s_r = -ez * (-j1 * lg + j0 * dlg + dr);
  const double q = 1.0 / (1.0 + rho * rho);
  out.chi = q * q;
  out.chi_r = -4.0 * r * q * q * q;
  return out;
}

// L and ∂L/∂r at (r, a) from the asymptotic series, given Y₀ and Y₁ at r.
inline void far_series(double r, double a, double rho, double ez, double y0, double y1, double& L,
                       double& L_r) {
  const double mu = a / rho, inv = 1.0 / rho;
  // Σ_k k! P_k(μ)/ρ^{k+1} and its r-derivative −Σ_k k! r P'_{k+1}(μ)/ρ^{k+3}, with
  // P_{k+1} = ((2k + 1) μ P_k − k P_{k−1})/(k + 1) and P'_{k+2} = P'_k + (2k + 3) P_{k+1}.
  double p_prev = 0.0, p = 1.0;   // P_{k−1}, P_k
  double dp = 0.0, dp1 = 1.0;     // P'_k, P'_{k+1}
  double fact = 1.0, pw = inv;    // k!, ρ^{−(k+1)}
  double sum = 0.0, sum_r = 0.0;
  for (int k = 0; k <= kSeriesTerms; ++k) {
    if (k > 0) fact *= k;
    sum += fact * p * pw;
    sum_r += fact * dp1 * pw;
    const double p_next = ((2.0 * k + 1.0) * mu * p - k * p_prev) / (k + 1.0);
    const double dp2 = dp + (2.0 * k + 3.0) * p_next;
    p_prev = p;
    p = p_next;
    dp = dp1;
    dp1 = dp2;
    pw *= inv;
  }
  sum_r *= r * inv * inv;
  L = -kPi * ez * y0 - sum;
  L_r = kPi * ez * y1 + sum_r;
}

}  // namespace

DeepWaterGreen::DeepWaterGreen() {
  n_r_ = static_cast<int>(std::ceil(coord_r(kTableMax))) + 1;
  n_z_ = static_cast<int>(std::ceil(coord_a(kTableMax))) + 1;
  table_.assign(static_cast<size_t>(n_r_) * n_z_, Node{0.0, 0.0});

  const int n_line = static_cast<int>(std::ceil(kTableMax / kLineStep)) + 4;
  line_.resize(n_line);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n_line; ++k) {
    const double r = k * kLineStep;
    LineNode& ln = line_[k];
    ln.j0 = boost::math::cyl_bessel_j(0, r);
    ln.j1 = boost::math::cyl_bessel_j(1, r);
    if (r == 0.0) {
      ln.b = ln.b_r = 0.0;
    } else {
      double b, b_r;
      beta_window(r, b, b_r);
      const double y0 = boost::math::cyl_neumann(0, r), y1 = boost::math::cyl_neumann(1, r);
      ln.b = b * y0;
      ln.b_r = b_r * y0 - b * y1;
    }
  }

  std::vector<double> a_nodes(n_z_), r_nodes(n_r_);
  for (int j = 0; j < n_z_; ++j) a_nodes[j] = j == 0 ? 0.0 : invert_coord(coord_a, j);
  for (int i = 0; i < n_r_; ++i) r_nodes[i] = i == 0 ? 0.0 : invert_coord(coord_r, i);

  using GL = boost::math::quadrature::gauss<double, 10>;
  const auto& gx = GL::abscissa();
  const auto& gw = GL::weights();

#pragma omp parallel for schedule(dynamic)
  for (int i = 0; i < n_r_; ++i) {
    const double r = r_nodes[i];
    if (i == 0) {
      // r = 0: L = −e^{Z} Ei(−Z) (closed form of the principal value), ∂L/∂r = 0.
      for (int j = 0; j < n_z_; ++j) {
        const double a = a_nodes[j];
        Node& nd = table_[static_cast<size_t>(j) * n_r_];
        if (j == 0) {
          nd = {std::numbers::ln2 - kEulerGamma, 0.0};  // limit at the origin
          continue;
        }
        const double ez = std::exp(-a);
        const double L = -ez * boost::math::expint(a);
        const Singular sg = singular_part(0.0, a, a, ez, 1.0, 0.0);
        nd = {L - sg.chi * sg.s, 0.0};
      }
      continue;
    }
    const double h0 = struve_h0(r), h1 = struve_h1(r);
    const double y0 = boost::math::cyl_neumann(0, r), y1 = boost::math::cyl_neumann(1, r);
    const double j0 = boost::math::cyl_bessel_j(0, r), j1 = boost::math::cyl_bessel_j(1, r);
    double b, b_r;
    beta_window(r, b, b_r);
    const double B = b * y0, B_r = b_r * y0 - b * y1;
    const double L0 = -0.5 * kPi * (h0 + y0);
    const double L0_r = -1.0 + 0.5 * kPi * (h1 + y1);
    // I(a) = ∫₀^a e^{t−a}/√(r² + t²) dt, I_r = ∂I/∂r, accumulated along the column with
    // t = r sinh u: I = ∫ e^{r sinh u − a} du, I_r = −(1/r) ∫ e^{r sinh u − a} sech²u du.
    double I = 0.0, I_r = 0.0;
    for (int j = 0; j < n_z_; ++j) {
      const double a = a_nodes[j];
      if (j > 0) {
        const double a0 = a_nodes[j - 1];
        const double decay = std::exp(a0 - a);
        I *= decay;
        I_r *= decay;
        const double u0 = std::asinh(a0 / r), u1 = std::asinh(a / r);
        const int pieces = 1 + static_cast<int>(std::max((a - a0) / 0.5, (u1 - u0) / 0.5));
        const double hu = (u1 - u0) / pieces;
        double si = 0.0, si_r = 0.0;
        for (int p = 0; p < pieces; ++p) {
          const double mid = u0 + (p + 0.5) * hu, half = 0.5 * hu;
          for (size_t q = 0; q < gx.size(); ++q) {
            for (int sgn = -1; sgn <= 1; sgn += 2) {
              if (gx[q] == 0.0 && sgn > 0) continue;
              const double u = mid + sgn * half * gx[q];
              const double f = std::exp(r * std::sinh(u) - a) * gw[q] * half;
              const double ch = std::cosh(u);
              si += f;
              si_r += f / (ch * ch);
            }
          }
        }
        I += si;
        I_r -= si_r / r;
      }
      const double ez = std::exp(-a);
      const double L = ez * L0 - I;
      const double L_r = ez * L0_r - I_r;
      const double rho = std::hypot(r, a);
      const Singular sg = singular_part(r, a, rho, ez, j0, j1);
      Node& nd = table_[static_cast<size_t>(j) * n_r_ + i];
      nd.T = L + kPi * ez * B - sg.chi * sg.s;
      nd.T_r = L_r + kPi * ez * B_r - sg.chi_r * sg.s - sg.chi * sg.s_r;
    }
  }
}

// The dimensionless kernel shared by wave_terms() and evaluate(): L, ∂L/∂r, e^{Z}, J₀, J₁
// at (r, a = −Z), ρ = √(r² + a²) > 0 given with 1/ρ. Cost per call (callgrind, near body
// scale): ≈ 250 instructions, no libm call (fast_log, fast_exp_neg below); the 1-D and 2-D
// stencils run on pairs of doubles (GCC vector extension, SSE2 on the baseline x86-64).
struct KernelOut {
  double L, L_r, ez, j0, j1;
};

namespace {

using v2d = double __attribute__((vector_size(16)));
inline v2d load2(const double* p) {
  v2d v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// e^{−a} for a ≥ 0, relative error ≤ 2e-16 (0 below 1e-300, where it multiplies nothing
// that matters): −a = k ln 2 + f, |f| ≤ ln2/2, Taylor to f¹³ (next term 3e-17).
inline double fast_exp_neg(double a) {
  if (a > 690.0) return 0.0;
  constexpr double kInvLn2 = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  // k = round(−a/ln 2) by the 1.5·2^52 trick (|a/ln 2| < 2^51; no libm call).
  constexpr double kRound = 6755399441055744.0;
  const double k = (-a * kInvLn2 + kRound) - kRound;
  const double f = (-a - k * kLn2Hi) - k * kLn2Lo;
  double p = 1.0 / 6227020800.0;  // 1/13!
  p = p * f + 1.0 / 479001600.0;
  p = p * f + 1.0 / 39916800.0;
  p = p * f + 1.0 / 3628800.0;
  p = p * f + 1.0 / 362880.0;
  p = p * f + 1.0 / 40320.0;
  p = p * f + 1.0 / 5040.0;
  p = p * f + 1.0 / 720.0;
  p = p * f + 1.0 / 120.0;
  p = p * f + 1.0 / 24.0;
  p = p * f + 1.0 / 6.0;
  p = p * f + 0.5;
  p = p * f + 1.0;
  p = p * f + 1.0;
  const std::int64_t ki = static_cast<std::int64_t>(k);
  return p * std::bit_cast<double>(static_cast<std::uint64_t>(ki + 1023) << 52);
}

// ln x in both lanes for x ≥ 1 (the grid coordinates' arguments), as fast_log.
#if defined(__SSE2__)
inline v2d fast_log_pair(v2d x) {
  const __m128i bits = _mm_castpd_si128(reinterpret_cast<__m128d>(x));
  const __m128i t = _mm_sub_epi64(bits, _mm_set1_epi64x(0x3FE6A09E667F3BCDll));
  const __m128i e = _mm_srli_epi64(t, 52);  // ≥ 0 since x ≥ 1
  const v2d m = reinterpret_cast<v2d>(_mm_castsi128_pd(_mm_sub_epi64(bits, _mm_slli_epi64(e, 52))));
  // e < 2^11 to double exactly: the bits of 2^52 + e, minus 2^52.
  const v2d de = reinterpret_cast<v2d>(_mm_castsi128_pd(_mm_or_si128(e, _mm_set1_epi64x(0x4330000000000000ll)))) -
                 4503599627370496.0;
  return log_of_reduced(m, de);
}
#else
inline v2d fast_log_pair(v2d x) { return v2d{fast_log(x[0]), fast_log(x[1])}; }
#endif

// Both grid coordinates (u(r), w(a)) with the fast logarithm (log1p is not needed: 1 + x is
// exact to 1e-16 relative, i.e. 2e-15 node units), and the stencils of the 2-D table:
// start indices and the 4-point Lagrange weights of both directions in pairs.
inline void table_stencils(double r, double a, int n_r, int n_z, int& i, int& j, v2d w[4]) {
  const v2d x = {r, a};
  const v2d num = v2d{kCr, kCz} * x;
  const v2d den = 1.0 + x * v2d{1.0 / kRm, 1.0 / kZm};
  const v2d c = kA * fast_log_pair(1.0 + x * (1.0 / kRc)) + num / den;
  i = std::clamp(static_cast<int>(c[0]) - 1, 0, n_r - 4);
  j = std::clamp(static_cast<int>(c[1]) - 1, 0, n_z - 4);
  const v2d t = c - v2d{double(i + 1), double(j + 1)};
  const v2d tm1 = t - 1.0, tm2 = t - 2.0, tp1 = t + 1.0;
  w[0] = -t * tm1 * tm2 * (1.0 / 6.0);
  w[1] = tp1 * tm1 * tm2 * 0.5;
  w[2] = -tp1 * t * tm2 * 0.5;
  w[3] = tp1 * t * tm1 * (1.0 / 6.0);
}

}  // namespace

[[gnu::always_inline]] inline KernelOut DeepWaterGreen::kernel(double r, double a, double rho, double inv_rho) const {
  KernelOut out;
  out.ez = fast_exp_neg(a);
  const double ez = out.ez;

  // 1-D quantities at r: (J₀, J₁) and (β Y₀, (β Y₀)') as pairs.
  double y0b, y0b_r;
  if (r < kRhoAsym) {
    double w[4];
    const int k = stencil(r * (1.0 / kLineStep), static_cast<int>(line_.size()), w);
    const double* ln = &line_[k].j0;
    v2d jj = w[0] * load2(ln) + w[1] * load2(ln + 4) + w[2] * load2(ln + 8) + w[3] * load2(ln + 12);
    v2d bb = w[0] * load2(ln + 2) + w[1] * load2(ln + 6) + w[2] * load2(ln + 10) + w[3] * load2(ln + 14);
    out.j0 = jj[0];
    out.j1 = jj[1];
    y0b = bb[0];
    y0b_r = bb[1];
  } else {
    const BesselJY jy = bessel_jy_asymptotic(r);
    out.j0 = jy.j0;
    out.j1 = jy.j1;
    y0b = jy.y0;
    y0b_r = -jy.y1;
  }

  if (rho >= kRhoAsym) {
    // Here β ≈ 1 wherever e^{Z} is not negligible, so β Y₀ stands for Y₀.
    far_series(r, a, rho, ez, y0b, -y0b_r, out.L, out.L_r);
    return out;
  }
  int i, j;
  v2d w[4];  // (r weight, a weight) per stencil node
  table_stencils(r, a, n_r_, n_z_, i, j, w);
  v2d acc = {0.0, 0.0};
  for (int q = 0; q < 4; ++q) {
    const double* row = &table_[static_cast<size_t>(j + q) * n_r_ + i].T;
    const v2d t = w[0][0] * load2(row) + w[1][0] * load2(row + 2) + w[2][0] * load2(row + 4) + w[3][0] * load2(row + 6);
    acc += w[q][1] * t;
  }
  // Singular part S₀ = −e^{Z}[J₀ ln(ρ + a) + ρ] and the window χ = (1 + ρ²)^{−2}, as in
  // singular_part() but with one reciprocal of (ρ + a)(1 + ρ²).
  const double lg = fast_log(rho + a);
  const double rpa = rho + a, opr = 1.0 + rho * rho;
  const double inv_prod = 1.0 / (rpa * opr);
  const double q = rpa * inv_prod;  // 1/(1 + ρ²)
  const double dr = r * inv_rho;    // ∂ρ/∂r
  const double dlg = dr * opr * inv_prod;
  const double s = -ez * (out.j0 * lg + rho);
  const double s_r = -ez * (-out.j1 * lg + out.j0 * dlg + dr);
  const double chi = q * q, chi_r = -4.0 * r * q * q * q;
  out.L = acc[0] - kPi * ez * y0b + chi * s;
  out.L_r = acc[1] - kPi * ez * y0b_r + chi_r * s + chi * s_r;
  return out;
}

WaveTerms DeepWaterGreen::wave_terms(double r, double Z) const {
  const double a = Z < 0.0 ? -Z : 0.0;
  const double rho = std::sqrt(r * r + a * a);
  WaveTerms out;
  if (rho == 0.0) {
    const double inf = std::numeric_limits<double>::infinity();
    out.L = out.dL_dZ = inf;
    out.dL_dr = -inf;
    out.im = out.dim_dZ = 2.0 * kPi;
    return out;
  }
  const double inv_rho = 1.0 / rho;
  const KernelOut k = kernel(r, a, rho, inv_rho);
  out.L = k.L;
  out.dL_dr = k.L_r;
  out.dL_dZ = k.L + inv_rho;
  out.im = 2.0 * kPi * k.ez * k.j0;
  out.dim_dr = -2.0 * kPi * k.ez * k.j1;
  out.dim_dZ = out.im;
  return out;
}

WaveGradient DeepWaterGreen::evaluate_wave(double dx, double dy, double zs, double nu) const {
  // G_w = f F, F = 2L + i 2π e^{Z} J₀, f = −ν/4π; ∇_x G_w = f ν (F_r dx/R, F_r dy/R, F_Z),
  // F_r = 2 L_r − i 2π e^{Z} J₁, F_Z = 2(L + 1/ρ) + i 2π e^{Z} J₀.
  const double R2 = dx * dx + dy * dy;
  const double a = zs < 0.0 ? -nu * zs : 0.0;
  const double r1 = std::sqrt(R2 + zs * zs);
  const double rho = nu * r1;
  WaveGradient g;
  if (rho == 0.0) {
    // The singular point (both on z = 0 at one place): infinite, as wave_terms says.
    const double inf = std::numeric_limits<double>::infinity();
    const double f = -nu / (4.0 * kPi);
    g.value = {-inf, f * 2.0 * kPi};
    g.h = 0.0;
    g.gz = {f * nu * inf, f * nu * 2.0 * kPi};
    return g;
  }
  const double R = std::sqrt(R2);
  const double r = nu * R;
  const double inv_rho = 1.0 / rho;
  const KernelOut k = kernel(r, a, rho, inv_rho);
  const double f = -nu * (1.0 / (4.0 * kPi)), f2 = f * nu;
  const double im = 2.0 * kPi * k.ez * k.j0;
  g.value = {2.0 * f * k.L, f * im};
  g.gz = {2.0 * f2 * (k.L + inv_rho), f2 * im};
  if (R > 0.0) {
    const double c = f2 / R;
    g.h = {2.0 * c * k.L_r, -2.0 * kPi * c * k.ez * k.j1};
  } else {
    g.h = 0.0;
  }
  return g;
}

#if defined(__x86_64__) && defined(__GNUC__)
namespace {

// The kernel of evaluate_wave() in four AVX2/FMA lanes (compiled for that target only in
// these functions; evaluate_wave_batch() calls them when the CPU reports avx2 and fma).
// Same formulas, grid and tables as kernel() and evaluate_wave(); the table stencils are
// loaded per lane (a 1-D node is (J₀, J₁, βY₀, (βY₀)') = one 256-bit load, a 2-D row of 4
// nodes (T, T_r) two loads) and transposed into lanes.
#define ABREAST_AVX2 __attribute__((target("avx2,fma"), always_inline)) inline

// Lagrange weights (lagrange4) of the fractions t in four lanes.
ABREAST_AVX2 void lagrange4_x4(__m256d t, __m256d w[4]) {
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d tm1 = _mm256_sub_pd(t, one), tm2 = _mm256_sub_pd(t, _mm256_set1_pd(2.0)), tp1 = _mm256_add_pd(t, one);
  const __m256d t_tm1 = _mm256_mul_pd(t, tm1), tp1_tm2 = _mm256_mul_pd(tp1, tm2);
  w[0] = _mm256_mul_pd(_mm256_mul_pd(t_tm1, tm2), _mm256_set1_pd(-1.0 / 6.0));
  w[1] = _mm256_mul_pd(_mm256_mul_pd(tp1_tm2, tm1), _mm256_set1_pd(0.5));
  w[2] = _mm256_mul_pd(_mm256_mul_pd(tp1_tm2, t), _mm256_set1_pd(-0.5));
  w[3] = _mm256_mul_pd(_mm256_mul_pd(t_tm1, tp1), _mm256_set1_pd(1.0 / 6.0));
}

// Stencil start (clamped to [0, n − 4]) and fraction of the node coordinate s ≥ 0.
ABREAST_AVX2 __m256d stencil_x4(__m256d s, int n, int start[4]) {
  const __m256d one = _mm256_set1_pd(1.0);
  __m256d i = _mm256_sub_pd(_mm256_floor_pd(s), one);
  i = _mm256_min_pd(_mm256_max_pd(i, _mm256_setzero_pd()), _mm256_set1_pd(double(n - 4)));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(start), _mm256_cvttpd_epi32(i));
  return _mm256_sub_pd(s, _mm256_add_pd(i, one));
}

struct TableView {
  const double* table;  // (T, T_r) nodes, n_z × n_r, r fastest
  int n_r, n_z;
  const double* line;   // (J₀, J₁, βY₀, (βY₀)') nodes
  int n_line;
};

// evaluate_wave()'s six parts of four pairs, in lanes.
struct Wave4 {
  __m256d v_re, v_im, h_re, h_im, gz_re, gz_im;
};

// Four pairs; false (nothing written) when a lane is outside the tabulated range 0 < ρ < 100.
__attribute__((target("avx2,fma"))) bool wave4_avx2(const TableView& tv, const double* dxp, const double* dyp,
                                                     const double* zsp, double nu, Wave4& out) {
  const __m256d dx = _mm256_loadu_pd(dxp), dy = _mm256_loadu_pd(dyp), zs = _mm256_loadu_pd(zsp);
  const __m256d vnu = _mm256_set1_pd(nu);
  const __m256d R2 = _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx));
  const __m256d a = _mm256_max_pd(_mm256_mul_pd(_mm256_sub_pd(_mm256_setzero_pd(), vnu), zs), _mm256_setzero_pd());
  const __m256d rho = _mm256_mul_pd(vnu, _mm256_sqrt_pd(_mm256_fmadd_pd(zs, zs, R2)));
  const __m256d inside = _mm256_and_pd(_mm256_cmp_pd(rho, _mm256_setzero_pd(), _CMP_GT_OQ),
                                       _mm256_cmp_pd(rho, _mm256_set1_pd(kRhoAsym), _CMP_LT_OQ));
  if (_mm256_movemask_pd(inside) != 0xF) return false;
  const __m256d R = _mm256_sqrt_pd(R2);
  const __m256d r = _mm256_mul_pd(vnu, R);
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d ez = exp_neg4(a);
  // The three logarithms (grid coordinates and the singular part) with one division.
  const __m256d rpa = _mm256_add_pd(rho, a);
  __m256d log_u, log_w, lg;
  log4x3(_mm256_fmadd_pd(r, _mm256_set1_pd(1.0 / kRc), one), _mm256_fmadd_pd(a, _mm256_set1_pd(1.0 / kZc), one), rpa,
         log_u, log_w, lg);
  // 1/ρ, 1/R and 1/((ρ + a)(1 + ρ²)) from one reciprocal (R = 0 replaced by 1: the 1/R
  // terms are masked there).
  const __m256d opr = _mm256_fmadd_pd(rho, rho, one);
  const __m256d R_pos = _mm256_cmp_pd(R, _mm256_setzero_pd(), _CMP_GT_OQ);
  const __m256d Rs = _mm256_blendv_pd(one, R, R_pos);
  const __m256d P = _mm256_mul_pd(rpa, opr), RsRho = _mm256_mul_pd(Rs, rho);
  const __m256d q_all = _mm256_div_pd(one, _mm256_mul_pd(P, RsRho));
  const __m256d inv_rho = _mm256_mul_pd(_mm256_mul_pd(P, Rs), q_all);
  const __m256d inv_R = _mm256_mul_pd(_mm256_mul_pd(P, rho), q_all);
  const __m256d inv_prod = _mm256_mul_pd(RsRho, q_all);

  // 1-D tables at r: per lane Σ w_q node_{k+q}, then transposed to (J₀, J₁, βY₀, (βY₀)').
  int k1[4];
  __m256d w1[4];
  lagrange4_x4(stencil_x4(_mm256_mul_pd(r, _mm256_set1_pd(1.0 / kLineStep)), tv.n_line, k1), w1);
  alignas(32) double w1s[4][4];
  for (int q = 0; q < 4; ++q) _mm256_store_pd(w1s[q], w1[q]);
  __m256d lane[4];
  for (int l = 0; l < 4; ++l) {
    const double* nd = tv.line + 4 * std::size_t(k1[l]);
    __m256d acc = _mm256_mul_pd(_mm256_set1_pd(w1s[0][l]), _mm256_loadu_pd(nd));
    acc = _mm256_fmadd_pd(_mm256_set1_pd(w1s[1][l]), _mm256_loadu_pd(nd + 4), acc);
    acc = _mm256_fmadd_pd(_mm256_set1_pd(w1s[2][l]), _mm256_loadu_pd(nd + 8), acc);
    lane[l] = _mm256_fmadd_pd(_mm256_set1_pd(w1s[3][l]), _mm256_loadu_pd(nd + 12), acc);
  }
  __m256d t0 = _mm256_unpacklo_pd(lane[0], lane[1]), t1 = _mm256_unpackhi_pd(lane[0], lane[1]);
  __m256d t2 = _mm256_unpacklo_pd(lane[2], lane[3]), t3 = _mm256_unpackhi_pd(lane[2], lane[3]);
  const __m256d j0 = _mm256_permute2f128_pd(t0, t2, 0x20), j1 = _mm256_permute2f128_pd(t1, t3, 0x20);
  const __m256d y0b = _mm256_permute2f128_pd(t0, t2, 0x31), y0b_r = _mm256_permute2f128_pd(t1, t3, 0x31);

  // 2-D table: grid coordinates u(r), w(a) (table_stencils), 4 × 4 stencil per lane.
  // kCr r/(1 + r/kRm) and kCz a/(1 + a/kZm) from one reciprocal.
  const __m256d den_u = _mm256_fmadd_pd(r, _mm256_set1_pd(1.0 / kRm), one);
  const __m256d den_w = _mm256_fmadd_pd(a, _mm256_set1_pd(1.0 / kZm), one);
  const __m256d q_uw = _mm256_div_pd(one, _mm256_mul_pd(den_u, den_w));
  const __m256d cu = _mm256_fmadd_pd(_mm256_set1_pd(kA), log_u,
                                     _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(kCr), r), _mm256_mul_pd(den_w, q_uw)));
  const __m256d cw = _mm256_fmadd_pd(_mm256_set1_pd(kA), log_w,
                                     _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(kCz), a), _mm256_mul_pd(den_u, q_uw)));
  int ir[4], iz[4];
  __m256d wr[4], wz[4];
  lagrange4_x4(stencil_x4(cu, tv.n_r, ir), wr);
  lagrange4_x4(stencil_x4(cw, tv.n_z, iz), wz);
  alignas(32) double wrs[4][4], wzs[4][4];
  for (int q = 0; q < 4; ++q) {
    _mm256_store_pd(wrs[q], wr[q]);
    _mm256_store_pd(wzs[q], wz[q]);
  }
  for (int l = 0; l < 4; ++l) {
    const __m256d w01 = _mm256_set_pd(wrs[1][l], wrs[1][l], wrs[0][l], wrs[0][l]);
    const __m256d w23 = _mm256_set_pd(wrs[3][l], wrs[3][l], wrs[2][l], wrs[2][l]);
    const double* row = tv.table + 2 * (std::size_t(iz[l]) * std::size_t(tv.n_r) + std::size_t(ir[l]));
    __m256d acc = _mm256_setzero_pd();
    for (int q = 0; q < 4; ++q) {
      const __m256d t = _mm256_fmadd_pd(_mm256_loadu_pd(row), w01, _mm256_mul_pd(_mm256_loadu_pd(row + 4), w23));
      acc = _mm256_fmadd_pd(_mm256_set1_pd(wzs[q][l]), t, acc);
      row += 2 * std::size_t(tv.n_r);
    }
    lane[l] = acc;  // (T, T_r) of nodes 0, 2 and of nodes 1, 3, summed below
  }
  t0 = _mm256_unpacklo_pd(lane[0], lane[1]);
  t1 = _mm256_unpackhi_pd(lane[0], lane[1]);
  t2 = _mm256_unpacklo_pd(lane[2], lane[3]);
  t3 = _mm256_unpackhi_pd(lane[2], lane[3]);
  const __m256d T = _mm256_add_pd(_mm256_permute2f128_pd(t0, t2, 0x20), _mm256_permute2f128_pd(t0, t2, 0x31));
  const __m256d T_r = _mm256_add_pd(_mm256_permute2f128_pd(t1, t3, 0x20), _mm256_permute2f128_pd(t1, t3, 0x31));

  // Singular part and window, as in kernel().
  const __m256d q = _mm256_mul_pd(rpa, inv_prod);
  const __m256d dr = _mm256_mul_pd(r, inv_rho);
  const __m256d dlg = _mm256_mul_pd(_mm256_mul_pd(dr, opr), inv_prod);
  const __m256d mez = _mm256_sub_pd(_mm256_setzero_pd(), ez);
  const __m256d s = _mm256_mul_pd(mez, _mm256_fmadd_pd(j0, lg, rho));
  const __m256d s_r = _mm256_mul_pd(mez, _mm256_fmadd_pd(j0, dlg, _mm256_fnmadd_pd(j1, lg, dr)));
  const __m256d chi = _mm256_mul_pd(q, q);
  const __m256d chi_r = _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(-4.0), r), _mm256_mul_pd(chi, q));
  const __m256d pez = _mm256_mul_pd(_mm256_set1_pd(kPi), ez);
  const __m256d L = _mm256_fmadd_pd(chi, s, _mm256_fnmadd_pd(pez, y0b, T));
  const __m256d L_r = _mm256_fmadd_pd(chi, s_r, _mm256_fmadd_pd(chi_r, s, _mm256_fnmadd_pd(pez, y0b_r, T_r)));

  // evaluate_wave()'s output.
  const double f = -nu * (1.0 / (4.0 * kPi)), f2 = f * nu;
  const __m256d vf2 = _mm256_set1_pd(f2);
  const __m256d im = _mm256_mul_pd(_mm256_set1_pd(2.0 * kPi), _mm256_mul_pd(ez, j0));
  const __m256d c = _mm256_and_pd(_mm256_mul_pd(vf2, inv_R), R_pos);
  out.v_re = _mm256_mul_pd(_mm256_set1_pd(2.0 * f), L);
  out.v_im = _mm256_mul_pd(_mm256_set1_pd(f), im);
  out.gz_re = _mm256_mul_pd(_mm256_set1_pd(2.0 * f2), _mm256_add_pd(L, inv_rho));
  out.gz_im = _mm256_mul_pd(vf2, im);
  out.h_re = _mm256_mul_pd(_mm256_add_pd(c, c), L_r);
  out.h_im = _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(-2.0 * kPi), c), _mm256_mul_pd(ez, j1));
  return true;
}

// The four pairs' Wave4 into WaveGradients (array of structs) or into a WaveBatch at k.
__attribute__((target("avx2,fma"))) void store_wave4(const Wave4& w, WaveGradient* out) {
  alignas(32) double v_re[4], v_im[4], gz_re[4], gz_im[4], h_re[4], h_im[4];
  _mm256_store_pd(v_re, w.v_re);
  _mm256_store_pd(v_im, w.v_im);
  _mm256_store_pd(gz_re, w.gz_re);
  _mm256_store_pd(gz_im, w.gz_im);
  _mm256_store_pd(h_re, w.h_re);
  _mm256_store_pd(h_im, w.h_im);
  for (int l = 0; l < 4; ++l) {
    out[l].value = {v_re[l], v_im[l]};
    out[l].h = {h_re[l], h_im[l]};
    out[l].gz = {gz_re[l], gz_im[l]};
  }
}
__attribute__((target("avx2,fma"))) void store_wave4(const Wave4& w, const WaveBatch& out, int k) {
  _mm256_storeu_pd(out.value_re + k, w.v_re);
  _mm256_storeu_pd(out.value_im + k, w.v_im);
  _mm256_storeu_pd(out.h_re + k, w.h_re);
  _mm256_storeu_pd(out.h_im + k, w.h_im);
  _mm256_storeu_pd(out.gz_re + k, w.gz_re);
  _mm256_storeu_pd(out.gz_im + k, w.gz_im);
}

#undef ABREAST_AVX2

}  // namespace
#endif

void DeepWaterGreen::evaluate_wave_batch(int n, const double* dx, const double* dy, const double* zs, double nu,
                                         WaveGradient* out) const {
  int k = 0;
#if defined(__x86_64__) && defined(__GNUC__)
  static_assert(sizeof(Node) == 2 * sizeof(double) && sizeof(LineNode) == 4 * sizeof(double));
  if (cpu_has_avx2_fma()) {
    const TableView tv{&table_.front().T, n_r_, n_z_, &line_.front().j0, static_cast<int>(line_.size())};
    Wave4 w;
    for (; k + 4 <= n; k += 4) {
      if (wave4_avx2(tv, dx + k, dy + k, zs + k, nu, w)) {
        store_wave4(w, out + k);
      } else {
        for (int l = k; l < k + 4; ++l) out[l] = evaluate_wave(dx[l], dy[l], zs[l], nu);
      }
    }
  }
#endif
  for (; k < n; ++k) out[k] = evaluate_wave(dx[k], dy[k], zs[k], nu);
}

void DeepWaterGreen::evaluate_wave_batch(int n, const double* dx, const double* dy, const double* zs, double nu,
                                         const WaveBatch& out) const {
  int k = 0;
#if defined(__x86_64__) && defined(__GNUC__)
  if (cpu_has_avx2_fma()) {
    const TableView tv{&table_.front().T, n_r_, n_z_, &line_.front().j0, static_cast<int>(line_.size())};
    Wave4 w;
    for (; k + 4 <= n; k += 4) {
      if (wave4_avx2(tv, dx + k, dy + k, zs + k, nu, w)) {
        store_wave4(w, out, k);
      } else {
        for (int l = k; l < k + 4; ++l) out.set(l, evaluate_wave(dx[l], dy[l], zs[l], nu));
      }
    }
  }
#endif
  for (; k < n; ++k) out.set(k, evaluate_wave(dx[k], dy[k], zs[k], nu));
}

GreenValue DeepWaterGreen::evaluate(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double nu) const {
  GreenValue g;
  if (nu == 0.0) return g;
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double zs = std::min(x.z() + xi.z(), 0.0);
  if (std::isinf(nu)) {
    // φ = 0 on z = 0: the wave part tends to −(−2/r₁)/(4π).
    const double r1 = std::sqrt(dx * dx + dy * dy + zs * zs);
    const double c = 1.0 / (2.0 * kPi * r1);
    g.value = c;
    const double c3 = -c / (r1 * r1);
    g.gradient = Eigen::Vector3cd(c3 * dx, c3 * dy, c3 * zs);
    return g;
  }
  const WaveGradient w = evaluate_wave(dx, dy, zs, nu);
  g.value = w.value;
  g.gradient = Eigen::Vector3cd(w.h * dx, w.h * dy, w.gz);
  return g;
}

GreenValue total_green(const DeepWaterGreen& green, const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                       double nu) {
  GreenValue g = green.evaluate(x, xi, nu);
  const Eigen::Vector3d d = x - xi;
  const Eigen::Vector3d d1(x.x() - xi.x(), x.y() - xi.y(), x.z() + xi.z());
  const double r = d.norm(), r1 = d1.norm();
  const double c = -1.0 / (4.0 * kPi);
  g.value += c * (1.0 / r + 1.0 / r1);
  const Eigen::Vector3d grad = -c * (d / (r * r * r) + d1 / (r1 * r1 * r1));
  g.gradient += grad.cast<std::complex<double>>();
  return g;
}

}  // namespace abreast::green
