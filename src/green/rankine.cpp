// Rankine panel integrals: Hess & Smith (1964), Newman (1986), solid angle by Van Oosterom &
// Strackee (1983). See rankine.hpp for the formulas and conventions.
#include "green/rankine.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "green/avx2_math.hpp"
#include "green/fast_log.hpp"

namespace abreast::green {

using Eigen::Vector3d;

FlatPanel make_flat_panel(const Vector3d* v, int n) {
  if (n != 3 && n != 4) {
    throw std::invalid_argument("make_flat_panel: n_vertices = " + std::to_string(n) +
                                " (expected 3 or 4)");
  }
  FlatPanel p;
  p.n_vertices = n;
  for (int i = 0; i < n; ++i) p.vertices[i] = v[i];
  Vector3d cross;
  if (n == 3) {
    cross = (v[1] - v[0]).cross(v[2] - v[0]);
    p.centroid = (v[0] + v[1] + v[2]) / 3.0;
  } else {
    cross = (v[2] - v[0]).cross(v[3] - v[1]);
    const double a1 = 0.5 * (v[1] - v[0]).cross(v[2] - v[0]).dot(cross.normalized());
    const double a2 = 0.5 * (v[2] - v[0]).cross(v[3] - v[0]).dot(cross.normalized());
    p.centroid = (a1 * (v[0] + v[1] + v[2]) + a2 * (v[0] + v[2] + v[3])) / (3.0 * (a1 + a2));
  }
  const double norm = cross.norm();
  if (!(norm > 0.0)) throw std::invalid_argument("make_flat_panel: panel of zero area");
  p.normal = cross / norm;
  p.area = 0.5 * norm;
  for (int i = 0; i < n; ++i) p.radius = std::max(p.radius, (v[i] - p.centroid).norm());
  finish_flat_panel(p);
  return p;
}

void finish_flat_panel(FlatPanel& panel) {
  const int n = panel.n_vertices;
  const Vector3d& nrm = panel.normal;
  const Vector3d& c = panel.centroid;
  std::array<Vector3d, 4> p;
  p.fill(c);
  for (int i = 0; i < n; ++i) p[i] = panel.vertices[i] - (panel.vertices[i] - c).dot(nrm) * nrm;
  if (n == 3) p[3] = p[0];
  for (int i = 0; i < 4; ++i) {
    panel.plane_x[i] = p[i].x();
    panel.plane_y[i] = p[i].y();
    panel.plane_z[i] = p[i].z();
    const Vector3d e = p[(i + 1) % 4] - p[i];  // triangle: edge 2 → 3 is 2 → 0, edge 3 has length 0
    const double s = i < n ? e.norm() : 0.0;
    const Vector3d m = s > 0.0 ? Vector3d(e.cross(nrm) * (1.0 / s)) : Vector3d::Zero();
    panel.edge_length[i] = s;
    panel.edge_nx[i] = m.x();
    panel.edge_ny[i] = m.y();
    panel.edge_nz[i] = m.z();
  }
  // Few-point rule on the mean plane: triangle, 3-point degree-2 rule (Strang & Fix);
  // quadrilateral, 2 × 2 Gauss on the bilinear map, weights rescaled to the panel area.
  std::array<Vector3d, 4> q;
  std::array<double, 4> w;
  if (n == 3) {
    for (int k = 0; k < 3; ++k) {
      q[k] = (4.0 * p[k] + p[(k + 1) % 3] + p[(k + 2) % 3]) / 6.0;
      w[k] = panel.area / 3.0;
    }
    q[3] = c;  // weight 0, at a point no field point of the few-point tier comes near
    w[3] = 0.0;
  } else {
    const double g = 0.5 / std::sqrt(3.0);
    const double st[2] = {0.5 - g, 0.5 + g};
    double wsum = 0.0;
    int m = 0;
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        const double s = st[i], t = st[j];
        q[m] = (1 - s) * (1 - t) * p[0] + s * (1 - t) * p[1] + s * t * p[2] + (1 - s) * t * p[3];
        const Vector3d ds = (1 - t) * (p[1] - p[0]) + t * (p[2] - p[3]);
        const Vector3d dt = (1 - s) * (p[3] - p[0]) + s * (p[2] - p[1]);
        w[m] = ds.cross(dt).norm();
        wsum += w[m];
        ++m;
      }
    }
    for (int k = 0; k < 4; ++k) w[k] *= panel.area / wsum;
  }
  for (int k = 0; k < 4; ++k) {
    panel.quad_x[k] = q[k].x();
    panel.quad_y[k] = q[k].y();
    panel.quad_z[k] = q[k].z();
    panel.quad_w[k] = w[k];
  }
}

FlatPanel mirror_in_free_surface(const FlatPanel& panel) {
  FlatPanel m = panel;
  const auto flip = [](const Vector3d& a) { return Vector3d(a.x(), a.y(), -a.z()); };
  for (int i = 0; i < panel.n_vertices; ++i) {
    m.vertices[i] = flip(panel.vertices[panel.n_vertices - 1 - i]);
  }
  m.normal = flip(panel.normal);
  m.centroid = flip(panel.centroid);
  finish_flat_panel(m);
  return m;
}

namespace {

// Solid angle of the triangle (a, b, c) seen from the origin of the vectors a, b, c (the
// field point), Van Oosterom & Strackee (1983): tan(Ω/2) = a·(b×c) / (|a||b||c| + (a·b)|c| +
// (a·c)|b| + (b·c)|a|); atan2 keeps the full range (−2π, 2π).
double triangle_solid_angle(const Vector3d& a, const Vector3d& b, const Vector3d& c, double ra,
                            double rb, double rc) {
  const double num = a.dot(b.cross(c));
  const double den = ra * rb * rc + a.dot(b) * rc + a.dot(c) * rb + b.dot(c) * ra;
  return 2.0 * std::atan2(num, den);
}

}  // namespace

namespace {

// The solid angle Ω of the panel seen from x (signed like z, 0 on the plane), from the vectors
// R_i from x to the projected vertices and their lengths r_i.
double panel_solid_angle(const FlatPanel& panel, const std::array<Vector3d, 4>& R, const std::array<double, 4>& r,
                         bool on_plane) {
  if (on_plane) return 0.0;
  if (panel.n_vertices == 4) {
    // Two triangles (R₀, R₁, R₂), (R₀, R₂, R₃): Ω/2 = arg(d₁ + i n₁) + arg(d₂ + i n₂). When
    // both d > 0 each argument is in (−π/2, π/2), so the sum is arg((d₁ + i n₁)(d₂ + i n₂))
    // exactly: one atan2 instead of two (the usual case outside the panel's own vicinity).
    const double n1 = R[0].dot(R[1].cross(R[2]));
    const double d1 = r[0] * r[1] * r[2] + R[0].dot(R[1]) * r[2] + R[0].dot(R[2]) * r[1] + R[1].dot(R[2]) * r[0];
    const double n2 = R[0].dot(R[2].cross(R[3]));
    const double d2 = r[0] * r[2] * r[3] + R[0].dot(R[2]) * r[3] + R[0].dot(R[3]) * r[2] + R[2].dot(R[3]) * r[0];
    if (d1 > 0.0 && d2 > 0.0) return -2.0 * std::atan2(n1 * d2 + n2 * d1, d1 * d2 - n1 * n2);
    return -2.0 * (std::atan2(n1, d1) + std::atan2(n2, d2));
  }
  return -triangle_solid_angle(R[0], R[1], R[2], r[0], r[1], r[2]);
}

}  // namespace

RankineIntegral rankine_panel_exact_scalar(const Vector3d& x, const FlatPanel& panel) {
  const int n = panel.n_vertices;
  const Vector3d& nrm = panel.normal;
  const double z = (x - panel.centroid).dot(nrm);
  const bool on_plane = std::abs(z) <= 1e-12 * panel.radius;

  // Vectors from the field point to the vertices projected on the mean plane.
  std::array<Vector3d, 4> R;
  std::array<double, 4> r;
  for (int i = 0; i < 4; ++i) {
    R[i] = Vector3d(panel.plane_x[i], panel.plane_y[i], panel.plane_z[i]) - x;
    r[i] = R[i].norm();
  }

  double value = 0.0;
  Vector3d grad = Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const double s = panel.edge_length[i];
    if (s == 0.0) continue;  // collapsed edge (degenerate quad used as a triangle)
    const Vector3d m(panel.edge_nx[i], panel.edge_ny[i], panel.edge_nz[i]);  // outward in-plane normal
    const double d = R[i].dot(m);
    const double sum = r[i] + r[j];
    // (r_i + r_j)² − s² = 2 (r_i r_j + R_i·R_j): no cancellation away from the edge line.
    const double den = 2.0 * (r[i] * r[j] + R[i].dot(R[j]));
    if (den <= 0.0) continue;  // x on the edge itself: d = 0, the gradient is unbounded
    // The argument is ≥ 1 ((r_i + r_j + s)² ≥ (r_i + r_j)² − s²); libm only if it overflowed.
    const double arg = (sum + s) * (sum + s) / den;
    const double Q = arg < std::numeric_limits<double>::max() ? fast_log(arg) : std::log(arg);
    value += d * Q;
    grad -= Q * m;
  }

  const double omega = panel_solid_angle(panel, R, r, on_plane);
  value -= z * omega;
  grad -= omega * nrm;
  return {value, grad};
}

RankineIntegral rankine_panel_one_point(const Vector3d& x, const FlatPanel& panel) {
  const Vector3d dx = x - panel.centroid;
  const double inv = 1.0 / dx.norm();
  return {panel.area * inv, -panel.area * inv * inv * inv * dx};
}

RankineIntegral rankine_panel_far_scalar(const Vector3d& x, const FlatPanel& panel) {
  // The points and weights of finish_flat_panel (3 on a triangle, 2 × 2 Gauss on a quad).
  RankineIntegral out;
  for (int k = 0; k < panel.n_vertices; ++k) {
    const Vector3d dx = x - Vector3d(panel.quad_x[k], panel.quad_y[k], panel.quad_z[k]);
    const double inv = 1.0 / dx.norm();
    out.value += panel.quad_w[k] * inv;
    out.gradient -= (panel.quad_w[k] * inv * inv * inv) * dx;
  }
  return out;
}

#if defined(__x86_64__) && defined(__GNUC__)
namespace {

// (Σ a, Σ b, Σ c, Σ d) over the four lanes of each.
__attribute__((target("avx2,fma"), always_inline)) inline __m256d lane_sums(__m256d a, __m256d b, __m256d c,
                                                                            __m256d d) {
  const __m256d ab = _mm256_hadd_pd(a, b), cd = _mm256_hadd_pd(c, d);  // (a01, b01, a23, b23), (c01, …)
  return _mm256_add_pd(_mm256_permute2f128_pd(ab, cd, 0x20), _mm256_permute2f128_pd(ab, cd, 0x31));
}

// rankine_panel_exact_scalar with the four vertices and edges in lanes (same formulas): the
// distances, the logarithms Q_i and the sums Σ d_i Q_i, Σ Q_i m_i; the solid angle as before.
// Returns false (nothing computed) when an argument overflowed (the scalar path uses libm).
__attribute__((target("avx2,fma"))) bool rankine_exact_avx2(const Vector3d& x, const FlatPanel& panel,
                                                             RankineIntegral& out) {
  const Vector3d& nrm = panel.normal;
  const double z = (x - panel.centroid).dot(nrm);
  const bool on_plane = std::abs(z) <= 1e-12 * panel.radius;
  const __m256d Rx = _mm256_sub_pd(_mm256_loadu_pd(panel.plane_x.data()), _mm256_set1_pd(x.x()));
  const __m256d Ry = _mm256_sub_pd(_mm256_loadu_pd(panel.plane_y.data()), _mm256_set1_pd(x.y()));
  const __m256d Rz = _mm256_sub_pd(_mm256_loadu_pd(panel.plane_z.data()), _mm256_set1_pd(x.z()));
  const __m256d r = _mm256_sqrt_pd(_mm256_fmadd_pd(Rz, Rz, _mm256_fmadd_pd(Ry, Ry, _mm256_mul_pd(Rx, Rx))));
  // Lane i + 1 into lane i (a triangle's lane 3 repeats vertex 0, so lane 2 meets vertex 0).
  constexpr int kNext = _MM_SHUFFLE(0, 3, 2, 1);
  const __m256d Rx1 = _mm256_permute4x64_pd(Rx, kNext), Ry1 = _mm256_permute4x64_pd(Ry, kNext);
  const __m256d Rz1 = _mm256_permute4x64_pd(Rz, kNext), r1 = _mm256_permute4x64_pd(r, kNext);
  const __m256d mx = _mm256_loadu_pd(panel.edge_nx.data()), my = _mm256_loadu_pd(panel.edge_ny.data());
  const __m256d mz = _mm256_loadu_pd(panel.edge_nz.data()), s = _mm256_loadu_pd(panel.edge_length.data());
  const __m256d d = _mm256_fmadd_pd(Rz, mz, _mm256_fmadd_pd(Ry, my, _mm256_mul_pd(Rx, mx)));
  const __m256d dot = _mm256_fmadd_pd(Rz, Rz1, _mm256_fmadd_pd(Ry, Ry1, _mm256_mul_pd(Rx, Rx1)));
  const __m256d den = _mm256_mul_pd(_mm256_set1_pd(2.0), _mm256_fmadd_pd(r, r1, dot));
  const __m256d zero = _mm256_setzero_pd();
  // Skipped edges (as the scalar path): collapsed (s = 0) or x on the edge (den ≤ 0): Q = 0.
  const __m256d use = _mm256_and_pd(_mm256_cmp_pd(s, zero, _CMP_GT_OQ), _mm256_cmp_pd(den, zero, _CMP_GT_OQ));
  const __m256d sum = _mm256_add_pd(_mm256_add_pd(r, r1), s);
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d arg = _mm256_blendv_pd(one, _mm256_div_pd(_mm256_mul_pd(sum, sum), den), use);
  if (_mm256_movemask_pd(_mm256_cmp_pd(arg, _mm256_set1_pd(std::numeric_limits<double>::max()), _CMP_NLT_UQ)) != 0)
    return false;
  const __m256d Q = _mm256_and_pd(log4(arg), use);
  alignas(32) double sums[4];
  _mm256_store_pd(sums, lane_sums(_mm256_mul_pd(d, Q), _mm256_mul_pd(Q, mx), _mm256_mul_pd(Q, my),
                                  _mm256_mul_pd(Q, mz)));
  alignas(32) double ax[4], ay[4], az[4], ar[4];
  _mm256_store_pd(ax, Rx);
  _mm256_store_pd(ay, Ry);
  _mm256_store_pd(az, Rz);
  _mm256_store_pd(ar, r);
  std::array<Vector3d, 4> R;
  std::array<double, 4> rr;
  for (int i = 0; i < 4; ++i) {
    R[i] = Vector3d(ax[i], ay[i], az[i]);
    rr[i] = ar[i];
  }
  const double omega = panel_solid_angle(panel, R, rr, on_plane);
  out.value = sums[0] - z * omega;
  out.gradient = Vector3d(-sums[1], -sums[2], -sums[3]) - omega * nrm;
  return true;
}

// rankine_panel_far_scalar with the four points in lanes (a triangle's fourth has weight 0).
__attribute__((target("avx2,fma"))) RankineIntegral rankine_far_avx2(const Vector3d& x, const FlatPanel& panel) {
  const __m256d dx = _mm256_sub_pd(_mm256_set1_pd(x.x()), _mm256_loadu_pd(panel.quad_x.data()));
  const __m256d dy = _mm256_sub_pd(_mm256_set1_pd(x.y()), _mm256_loadu_pd(panel.quad_y.data()));
  const __m256d dz = _mm256_sub_pd(_mm256_set1_pd(x.z()), _mm256_loadu_pd(panel.quad_z.data()));
  const __m256d d2 = _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx)));
  const __m256d inv = _mm256_div_pd(_mm256_set1_pd(1.0), _mm256_sqrt_pd(d2));
  const __m256d wi = _mm256_mul_pd(_mm256_loadu_pd(panel.quad_w.data()), inv);
  const __m256d wi3 = _mm256_mul_pd(wi, _mm256_mul_pd(inv, inv));
  alignas(32) double sums[4];
  _mm256_store_pd(sums, lane_sums(wi, _mm256_mul_pd(wi3, dx), _mm256_mul_pd(wi3, dy), _mm256_mul_pd(wi3, dz)));
  RankineIntegral out;
  out.value = sums[0];
  out.gradient = Vector3d(-sums[1], -sums[2], -sums[3]);
  return out;
}

}  // namespace
#endif

RankineIntegral rankine_panel_exact(const Vector3d& x, const FlatPanel& panel) {
#if defined(__x86_64__) && defined(__GNUC__)
  RankineIntegral out;
  if (cpu_has_avx2_fma() && rankine_exact_avx2(x, panel, out)) return out;
#endif
  return rankine_panel_exact_scalar(x, panel);
}

RankineIntegral rankine_panel_far(const Vector3d& x, const FlatPanel& panel) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (cpu_has_avx2_fma()) return rankine_far_avx2(x, panel);
#endif
  return rankine_panel_far_scalar(x, panel);
}

RankineIntegral rankine_panel_integral(const Vector3d& x, const FlatPanel& panel, double far_ratio) {
  const double lim = far_ratio * panel.radius;
  if ((x - panel.centroid).squaredNorm() > lim * lim) return rankine_panel_far(x, panel);
  return rankine_panel_exact(x, panel);
}

}  // namespace abreast::green
