// See state_space.hpp.
#include "timedomain/state_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <fmt/format.h>
#include <unsupported/Eigen/MatrixFunctions>

namespace abreast::timedomain {
namespace {

// K_ij and K_ji are one kernel when they agree to this relative L2 difference (BEM
// reciprocity holds to round-off in B; a visible asymmetry gets its own fit).
constexpr double kSymmetric = 1e-9;

double l2(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

struct EntrySamples {
  std::vector<double> full;  // K_ij(k dt), k = 0 … N
  std::vector<double> fit;   // every stride-th sample
  double dt = 0, dt_fit = 0;
  int stride = 1;
};

double mode_value(const KernelMode& m, double t) {
  const double e = std::exp(m.sigma * t);
  return m.beta == 0.0 ? m.a * e : e * (m.a * std::cos(m.beta * t) + m.b * std::sin(m.beta * t));
}

std::complex<double> mode_transfer(const KernelMode& m, double omega) {
  const std::complex<double> s(-m.sigma, omega);  // s − σ at s = iω
  if (m.beta == 0.0) return m.a / s;
  const std::complex<double> d = s * s + m.beta * m.beta;
  return (m.a * s + m.b * m.beta) / d;
}

// Residues by least squares for fixed poles; returns the fitted modes.
std::vector<KernelMode> fit_residues(std::vector<KernelMode> modes, const EntrySamples& s) {
  int cols = 0;
  for (const auto& m : modes) cols += m.beta == 0.0 ? 1 : 2;
  const int rows = static_cast<int>(s.fit.size());
  Eigen::MatrixXd P(rows, cols);
  Eigen::VectorXd h(rows);
  for (int k = 0; k < rows; ++k) {
    const double t = k * s.dt_fit;
    h(k) = s.fit[k];
    int c = 0;
    for (const auto& m : modes) {
      const double e = std::exp(m.sigma * t);
      if (m.beta == 0.0) {
        P(k, c++) = e;
      } else {
        P(k, c++) = e * std::cos(m.beta * t);
        P(k, c++) = e * std::sin(m.beta * t);
      }
    }
  }
  const Eigen::VectorXd x = P.completeOrthogonalDecomposition().solve(h);
  int c = 0;
  for (auto& m : modes) {
    m.a = x(c++);
    if (m.beta != 0.0) m.b = x(c++);
  }
  return modes;
}

double entry_error(const std::vector<KernelMode>& modes, const EntrySamples& s, double norm) {
  double e2 = 0;
  for (size_t k = 0; k < s.full.size(); ++k) {
    double f = 0;
    for (const auto& m : modes) f += mode_value(m, k * s.dt);
    e2 += (f - s.full[k]) * (f - s.full[k]);
  }
  return std::sqrt(e2) / norm;
}

// min over ω of Re K_fit(iω) relative to its max (≥ 0: passive SISO diagonal entry).
double diagonal_margin(const std::vector<KernelMode>& modes, const std::vector<double>& grid) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (double w : grid) {
    double re = 0;
    for (const auto& m : modes) re += mode_transfer(m, w).real();
    lo = std::min(lo, re);
    hi = std::max(hi, re);
  }
  return hi > 0 ? lo / hi : -1.0;
}

KernelEntryFit fit_entry(int i, int j, const EntrySamples& s, double norm, double memory, const StateSpaceOptions& opt,
                         const std::vector<double>& grid) {
  const int nf = static_cast<int>(s.fit.size());
  const int L = (nf - 1) / 2;
  Eigen::MatrixXd H0(L, L), H1(L, L);
  for (int a = 0; a < L; ++a)
    for (int b = 0; b < L; ++b) {
      H0(a, b) = s.fit[a + b];
      H1(a, b) = s.fit[a + b + 1];
    }
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(H0, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& S = svd.singularValues();
  const double sigma_floor = 1.0 / (100.0 * memory);
  KernelEntryFit best;
  best.row = i;
  best.col = j;
  best.error = std::numeric_limits<double>::infinity();
  const int r_max = std::min(opt.max_order, L - 1);
  for (int r = 1; r <= r_max; ++r) {
    if (S(r - 1) <= S(0) * 1e-13) break;
    const Eigen::VectorXd isq = S.head(r).cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd Ad = isq.asDiagonal() * (svd.matrixU().leftCols(r).transpose() * H1 * svd.matrixV().leftCols(r)) *
                               isq.asDiagonal();
    const Eigen::EigenSolver<Eigen::MatrixXd> es(Ad, false);
    std::vector<KernelMode> modes;
    int reflected = 0;
    for (int q = 0; q < r; ++q) {
      const std::complex<double> lam = es.eigenvalues()(q);
      if (std::abs(lam) == 0.0) continue;
      const bool real = std::abs(lam.imag()) <= 1e-12 * std::abs(lam);
      if (real && lam.real() < 0) continue;  // Nyquist oscillation of the sampling: dropped
      if (!real && lam.imag() < 0) continue;  // the conjugate of a pair already taken
      const std::complex<double> p = std::log(lam) / s.dt_fit;
      KernelMode m;
      m.sigma = p.real();
      m.beta = real ? 0.0 : p.imag();
      if (m.sigma >= 0) ++reflected;
      m.sigma = -std::max(std::abs(m.sigma), sigma_floor);
      modes.push_back(m);
    }
    if (modes.empty()) continue;
    modes = fit_residues(std::move(modes), s);
    const double err = entry_error(modes, s, norm);
    const bool passive_ok = i != j || diagonal_margin(modes, grid) >= -opt.passivity_tolerance;
    const bool ok = err <= opt.tolerance && passive_ok;
    if (ok || (err < best.error && !best.converged)) {
      best.modes = modes;
      best.error = err;
      best.converged = ok;
      best.reflected = reflected;
    }
    if (ok) break;
  }
  return best;
}

}  // namespace

void StateSpaceOptions::validate() const {
  if (!(tolerance > 0 && tolerance < 1))
    throw std::invalid_argument(fmt::format("timedomain: state-space tolerance = {}, expected a value in (0, 1)", tolerance));
  if (max_order < 1) throw std::invalid_argument(fmt::format("timedomain: max_order = {}, expected ≥ 1", max_order));
  if (fit_samples < 8) throw std::invalid_argument(fmt::format("timedomain: fit_samples = {}, expected ≥ 8", fit_samples));
  if (!(negligible >= 0 && negligible < 1))
    throw std::invalid_argument(fmt::format("timedomain: negligible = {}, expected a value in [0, 1)", negligible));
  if (!(passivity_tolerance >= 0 && passivity_tolerance < 1))
    throw std::invalid_argument(fmt::format("timedomain: passivity_tolerance = {}, expected a value in [0, 1)", passivity_tolerance));
  if (passivity_points < 10)
    throw std::invalid_argument(fmt::format("timedomain: passivity_points = {}, expected ≥ 10", passivity_points));
}

int KernelEntryFit::states() const {
  int s = 0;
  for (const auto& m : modes) s += m.beta == 0.0 ? 1 : 2;
  return s;
}

double KernelEntryFit::kernel(double t) const {
  double k = 0;
  for (const auto& m : modes) k += mode_value(m, t);
  return k;
}

std::complex<double> KernelEntryFit::transfer(double omega) const {
  std::complex<double> k = 0;
  for (const auto& m : modes) k += mode_transfer(m, omega);
  return k;
}

Eigen::MatrixXcd StateSpaceFit::transfer(double omega) const {
  Eigen::MatrixXcd T = Eigen::MatrixXcd::Zero(n_dofs, n_dofs);
  for (const auto& e : entries) T(e.row, e.col) += e.transfer(omega);
  return T;
}

Eigen::MatrixXd StateSpaceFit::kernel(double t) const {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n_dofs, n_dofs);
  for (const auto& e : entries) K(e.row, e.col) += e.kernel(t);
  return K;
}

StateSpaceFit fit_state_space(const RetardationKernels& k, const StateSpaceOptions& opt) {
  opt.validate();
  if (k.n_samples() < 8)
    throw std::invalid_argument(fmt::format("timedomain: {} kernel samples for a state-space fit, expected ≥ 8", k.n_samples()));
  const int n = k.n_dofs(), N = k.n_samples();
  StateSpaceFit fit;
  fit.n_dofs = n;
  const int stride = std::max(1, (N + opt.fit_samples - 1) / opt.fit_samples);
  auto samples = [&](int i, int j) {
    EntrySamples s;
    s.dt = k.time_step;
    s.stride = stride;
    s.dt_fit = stride * k.time_step;
    s.full.resize(N);
    for (int q = 0; q < N; ++q) s.full[q] = k.K[q](i, j);
    for (int q = 0; q < N; q += stride) s.fit.push_back(s.full[q]);
    return s;
  };
  Eigen::MatrixXd norms(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) norms(i, j) = l2(samples(i, j).full);

  // Passivity grid: uniform up to 3 × the last band frequency and past every mode found so
  // far is not known yet; use the band and the sampling Nyquist frequency of the fit.
  const double w_hi = std::max(3.0 * k.band_omega.back(), 0.0);
  std::vector<double> grid(opt.passivity_points);
  for (int q = 0; q < opt.passivity_points; ++q) grid[q] = w_hi * q / (opt.passivity_points - 1);

  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) {
      const double scale = std::sqrt(norms(i, i) * norms(j, j));
      const bool fit_ij = norms(i, j) > opt.negligible * scale && norms(i, j) > 0;
      const bool fit_ji = i != j && norms(j, i) > opt.negligible * scale && norms(j, i) > 0;
      if (!fit_ij && !fit_ji) continue;
      const double floor = opt.negligible * scale;
      if (fit_ij) {
        const EntrySamples s = samples(i, j);
        fit.entries.push_back(fit_entry(i, j, s, std::max(norms(i, j), floor), k.memory, opt, grid));
      }
      if (fit_ji) {
        EntrySamples sji = samples(j, i);
        double diff = 0;
        if (fit_ij) {
          std::vector<double> d(N);
          const EntrySamples sij = samples(i, j);
          for (int q = 0; q < N; ++q) d[q] = sji.full[q] - sij.full[q];
          diff = l2(d) / norms(i, j);
        }
        if (fit_ij && diff <= kSymmetric) {
          KernelEntryFit e = fit.entries.back();
          std::swap(e.row, e.col);
          fit.entries.push_back(std::move(e));
        } else {
          fit.entries.push_back(fit_entry(j, i, sji, std::max(norms(j, i), floor), k.memory, opt, grid));
        }
      }
    }
  }

  fit.max_sigma = -std::numeric_limits<double>::infinity();
  int unconverged = 0, reflected = 0;
  for (const auto& e : fit.entries) {
    fit.states += e.states();
    fit.max_error = std::max(fit.max_error, e.error);
    for (const auto& m : e.modes) fit.max_sigma = std::max(fit.max_sigma, m.sigma);
    if (!e.converged) ++unconverged;
    reflected += e.reflected;
  }
  fit.stable = fit.entries.empty() || fit.max_sigma < 0;
  if (unconverged > 0)
    fit.warnings.push_back(fmt::format("state space: {} of {} kernel entries did not reach the tolerance {:.3g} "
                                       "by order {} (worst error {:.3g})",
                                       unconverged, fit.entries.size(), opt.tolerance, opt.max_order, fit.max_error));
  if (reflected > 0)
    fit.warnings.push_back(fmt::format("state space: {} unstable poles reflected into the left half plane", reflected));

  // Passivity of the n × n system: Re K_fit(iω) (its Hermitian part when K_fit is symmetric)
  // positive semi-definite on the grid, refined by every mode's own frequency.
  std::vector<double> check = grid;
  for (const auto& e : fit.entries)
    for (const auto& m : e.modes) check.push_back(m.beta);
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (double w : check) {
    const Eigen::MatrixXcd T = fit.transfer(w);
    const Eigen::MatrixXcd H = 0.5 * (T + T.adjoint());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(H, Eigen::EigenvaluesOnly);
    if (es.eigenvalues()(0) < lo) {
      lo = es.eigenvalues()(0);
      fit.passivity_omega = w;
    }
    hi = std::max(hi, es.eigenvalues()(n - 1));
  }
  fit.passivity_margin = hi > 0 ? lo / hi : 0.0;
  fit.passive = fit.passivity_margin >= -opt.passivity_tolerance;
  if (!fit.passive)
    fit.warnings.push_back(fmt::format("state space: not passive: Re K_fit(iω) has an eigenvalue {:.3g} of its largest "
                                       "at ω = {:.4g} rad/s (the fit would create energy there)",
                                       fit.passivity_margin, fit.passivity_omega));

  // The fit against the BEM's B over the band (includes the kernel's own error).
  Eigen::MatrixXd bmax = Eigen::MatrixXd::Zero(n, n);
  for (const auto& B : k.band_damping) bmax = bmax.cwiseMax(B.cwiseAbs());
  for (size_t q = 0; q < k.band_omega.size(); ++q) {
    const Eigen::MatrixXd Bf = fit.transfer(k.band_omega[q]).real();
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double s = dof_scale(bmax, i, j);
        if (s > 0) fit.band_error = std::max(fit.band_error, std::abs(Bf(i, j) - k.band_damping[q](i, j)) / s);
      }
  }
  return fit;
}

StateSpaceMemory::StateSpaceMemory(const StateSpaceFit& fit, double dt) : n_(fit.n_dofs), dt_(dt) {
  if (!std::isfinite(dt) || dt <= 0)
    throw std::invalid_argument(fmt::format("timedomain: state-space step dt = {}, expected a finite step > 0 s", dt));
  gain_ = Eigen::MatrixXd::Zero(n_, n_);
  history_ = Eigen::VectorXd::Zero(n_);
  last_ = Eigen::VectorXd::Zero(n_);
  for (const auto& e : fit.entries) {
    for (const auto& m : e.modes) {
      const int s = m.beta == 0.0 ? 1 : 2;
      Eigen::MatrixXd E = Eigen::MatrixXd::Zero(s + 2, s + 2);
      Eigen::VectorXd b(s), c(s);
      if (s == 1) {
        E(0, 0) = m.sigma;
        b << 1.0;
        c << m.a;
      } else {
        E.topLeftCorner(2, 2) << m.sigma, m.beta, -m.beta, m.sigma;
        b << 0.0, 1.0;  // e^{At}b = e^{σt}(sin βt, cos βt)
        c << m.b, m.a;
      }
      E.block(0, s, s, 1) = b;
      E(s, s + 1) = 1.0 / dt;
      const Eigen::MatrixXd X = (E * dt).exp();
      const Eigen::VectorXd g1 = X.block(0, s + 1, s, 1);
      const Eigen::VectorXd g0 = X.block(0, s, s, 1) - g1;
      ModeStep q{};
      q.in = e.col;
      q.out = e.row;
      q.p00 = X(0, 0);
      q.g0a = g0(0);
      q.g1a = g1(0);
      q.ca = c(0);
      if (s == 2) {
        q.p01 = X(0, 1), q.p10 = X(1, 0), q.p11 = X(1, 1);
        q.g0b = g0(1), q.g1b = g1(1), q.cb = c(1);
      }
      gain_(q.out, q.in) += q.ca * q.g1a + q.cb * q.g1b;
      modes_.push_back(q);
    }
  }
}

void StateSpaceMemory::push(const Eigen::Ref<const Eigen::VectorXd>& v) {
  history_.setZero();
  for (auto& q : modes_) {
    const double u0 = last_(q.in), u1 = v(q.in);
    const double za = q.p00 * q.za + q.p01 * q.zb + q.g0a * u0 + q.g1a * u1;
    const double zb = q.p10 * q.za + q.p11 * q.zb + q.g0b * u0 + q.g1b * u1;
    q.za = za;
    q.zb = zb;
    // The next step's μ without its own velocity: c(Φ z + Γ0 ẋ_now).
    history_(q.out) += q.ca * (q.p00 * za + q.p01 * zb + q.g0a * u1) + q.cb * (q.p10 * za + q.p11 * zb + q.g0b * u1);
  }
  last_ = v;
}

void StateSpaceMemory::reset() {
  for (auto& q : modes_) q.za = q.zb = 0.0;
  last_.setZero();
  history_.setZero();
}

void StateSpaceMemory::save_state(std::vector<double>& out) const {
  for (const auto& q : modes_) out.insert(out.end(), {q.za, q.zb});
  out.insert(out.end(), last_.data(), last_.data() + n_);
  out.insert(out.end(), history_.data(), history_.data() + n_);
}

void StateSpaceMemory::load_state(std::span<const double>& in) {
  for (auto& q : modes_) {
    take_memory_state(in, &q.za, 1);
    take_memory_state(in, &q.zb, 1);
  }
  take_memory_state(in, last_.data(), static_cast<std::size_t>(n_));
  take_memory_state(in, history_.data(), static_cast<std::size_t>(n_));
}

}  // namespace abreast::timedomain
