// Rankine panel integrals: Hess & Smith (1964), Newman (1986), solid angle by Van Oosterom &
// Strackee (1983). See rankine.hpp for the formulas and conventions.
#include "green/rankine.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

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
  auto& p = panel.plane_vertices;
  for (int i = 0; i < n; ++i) p[i] = panel.vertices[i] - (panel.vertices[i] - c).dot(nrm) * nrm;
  for (int i = 0; i < n; ++i) {
    const Vector3d e = p[(i + 1) % n] - p[i];
    const double s = e.norm();
    panel.edge_lengths[i] = s;
    panel.edge_normals[i] = s > 0.0 ? Vector3d(e.cross(nrm) * (1.0 / s)) : Vector3d::Zero();
  }
  // Few-point rule on the mean plane: triangle, 3-point degree-2 rule (Strang & Fix);
  // quadrilateral, 2 × 2 Gauss on the bilinear map, weights rescaled to the panel area.
  auto& q = panel.quad_points;
  auto& w = panel.quad_weights;
  if (n == 3) {
    for (int k = 0; k < 3; ++k) {
      q[k] = (4.0 * p[k] + p[(k + 1) % 3] + p[(k + 2) % 3]) / 6.0;
      w[k] = panel.area / 3.0;
    }
    q[3] = Vector3d::Zero();
    w[3] = 0.0;
    return;
  }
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

RankineIntegral rankine_panel_exact(const Vector3d& x, const FlatPanel& panel) {
  const int n = panel.n_vertices;
  const Vector3d& nrm = panel.normal;
  const double z = (x - panel.centroid).dot(nrm);
  const bool on_plane = std::abs(z) <= 1e-12 * panel.radius;

  // Vectors from the field point to the vertices projected on the mean plane.
  std::array<Vector3d, 4> R;
  std::array<double, 4> r;
  for (int i = 0; i < n; ++i) {
    R[i] = panel.plane_vertices[i] - x;
    r[i] = R[i].norm();
  }

  double value = 0.0;
  Vector3d grad = Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const double s = panel.edge_lengths[i];
    if (s == 0.0) continue;  // collapsed edge (degenerate quad used as a triangle)
    const Vector3d& m = panel.edge_normals[i];  // outward in-plane normal of the edge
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

  double omega = 0.0;
  if (!on_plane) {
    if (n == 4) {
      // Two triangles (R₀, R₁, R₂), (R₀, R₂, R₃): Ω/2 = arg(d₁ + i n₁) + arg(d₂ + i n₂). When
      // both d > 0 each argument is in (−π/2, π/2), so the sum is arg((d₁ + i n₁)(d₂ + i n₂))
      // exactly: one atan2 instead of two (the usual case outside the panel's own vicinity).
      const double n1 = R[0].dot(R[1].cross(R[2]));
      const double d1 = r[0] * r[1] * r[2] + R[0].dot(R[1]) * r[2] + R[0].dot(R[2]) * r[1] + R[1].dot(R[2]) * r[0];
      const double n2 = R[0].dot(R[2].cross(R[3]));
      const double d2 = r[0] * r[2] * r[3] + R[0].dot(R[2]) * r[3] + R[0].dot(R[3]) * r[2] + R[2].dot(R[3]) * r[0];
      if (d1 > 0.0 && d2 > 0.0) {
        omega = -2.0 * std::atan2(n1 * d2 + n2 * d1, d1 * d2 - n1 * n2);
      } else {
        omega = -2.0 * (std::atan2(n1, d1) + std::atan2(n2, d2));
      }
    } else {
      omega = -triangle_solid_angle(R[0], R[1], R[2], r[0], r[1], r[2]);
    }
  }
  value -= z * omega;
  grad -= omega * nrm;
  return {value, grad};
}

RankineIntegral rankine_panel_one_point(const Vector3d& x, const FlatPanel& panel) {
  const Vector3d dx = x - panel.centroid;
  const double inv = 1.0 / dx.norm();
  return {panel.area * inv, -panel.area * inv * inv * inv * dx};
}

RankineIntegral rankine_panel_far(const Vector3d& x, const FlatPanel& panel) {
  // The points and weights of finish_flat_panel (3 on a triangle, 2 × 2 Gauss on a quad).
  RankineIntegral out;
  for (int k = 0; k < panel.n_vertices; ++k) {
    const Vector3d dx = x - panel.quad_points[k];
    const double inv = 1.0 / dx.norm();
    out.value += panel.quad_weights[k] * inv;
    out.gradient -= (panel.quad_weights[k] * inv * inv * inv) * dx;
  }
  return out;
}

RankineIntegral rankine_panel_integral(const Vector3d& x, const FlatPanel& panel, double far_ratio) {
  const double lim = far_ratio * panel.radius;
  if ((x - panel.centroid).squaredNorm() > lim * lim) return rankine_panel_far(x, panel);
  return rankine_panel_exact(x, panel);
}

}  // namespace abreast::green
