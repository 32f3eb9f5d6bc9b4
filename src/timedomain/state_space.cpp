// See state_space.hpp.
#include "timedomain/state_space.hpp"

#include "timedomain/lanes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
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

// e^{(σ + iβ) k dt} for k = 0 … count − 1 into out (re, im interleaved per k), by the
// recurrence w_{k+1} = w_k e^{(σ + iβ)dt}, re-anchored with exp/cos/sin every kAnchor samples
// so that the rounding of the recurrence stays below ~kAnchor·1e-16 relative (it replaces one
// exp and one sincos per sample and mode, which were most of the fit's time).
constexpr int kAnchor = 64;
void mode_samples(const KernelMode& m, double dt, int count, std::vector<std::complex<double>>& out) {
  out.resize(static_cast<std::size_t>(count));
  const std::complex<double> z = std::exp(std::complex<double>(m.sigma * dt, m.beta * dt));
  std::complex<double> w = 1.0;
  for (int k = 0; k < count; ++k) {
    if (k % kAnchor == 0) w = std::exp(std::complex<double>(m.sigma * k * dt, m.beta * k * dt));
    out[static_cast<std::size_t>(k)] = w;
    w *= z;
  }
}

// Residues by least squares for fixed poles; returns the fitted modes.
std::vector<KernelMode> fit_residues(std::vector<KernelMode> modes, const EntrySamples& s) {
  int cols = 0;
  for (const auto& m : modes) cols += m.beta == 0.0 ? 1 : 2;
  const int rows = static_cast<int>(s.fit.size());
  Eigen::MatrixXd P(rows, cols);
  const Eigen::VectorXd h = Eigen::Map<const Eigen::VectorXd>(s.fit.data(), rows);
  std::vector<std::complex<double>> w;
  int c = 0;
  for (const auto& m : modes) {
    mode_samples(m, s.dt_fit, rows, w);
    for (int k = 0; k < rows; ++k) P(k, c) = w[static_cast<std::size_t>(k)].real();
    ++c;
    if (m.beta != 0.0) {
      for (int k = 0; k < rows; ++k) P(k, c) = w[static_cast<std::size_t>(k)].imag();
      ++c;
    }
  }
  const Eigen::VectorXd x = P.completeOrthogonalDecomposition().solve(h);
  c = 0;
  for (auto& m : modes) {
    m.a = x(c++);
    if (m.beta != 0.0) m.b = x(c++);
  }
  return modes;
}

double entry_error(const std::vector<KernelMode>& modes, const EntrySamples& s, double norm) {
  const int count = static_cast<int>(s.full.size());
  std::vector<double> f(s.full.size(), 0.0);
  std::vector<std::complex<double>> w;
  for (const auto& m : modes) {
    mode_samples(m, s.dt, count, w);
    for (int k = 0; k < count; ++k) {
      const std::complex<double> q = w[static_cast<std::size_t>(k)];
      f[static_cast<std::size_t>(k)] += m.a * q.real() + (m.beta == 0.0 ? 0.0 : m.b * q.imag());
    }
  }
  double e2 = 0;
  for (int k = 0; k < count; ++k) {
    const double d = f[static_cast<std::size_t>(k)] - s.full[static_cast<std::size_t>(k)];
    e2 += d * d;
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
  // Uᵀ H1 V once for the largest order: each order's A_d is its leading r × r block, scaled.
  const Eigen::MatrixXd UHV = svd.matrixU().leftCols(r_max).transpose() * H1 * svd.matrixV().leftCols(r_max);
  for (int r = 1; r <= r_max; ++r) {
    if (S(r - 1) <= S(0) * 1e-13) break;
    const Eigen::VectorXd isq = S.head(r).cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd Ad = isq.asDiagonal() * UHV.topLeftCorner(r, r) * isq.asDiagonal();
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

namespace {

bool same_options(const StateSpaceOptions& a, const StateSpaceOptions& b) {
  return a.tolerance == b.tolerance && a.max_order == b.max_order && a.fit_samples == b.fit_samples &&
         a.negligible == b.negligible && a.passivity_tolerance == b.passivity_tolerance &&
         a.passivity_points == b.passivity_points;
}

bool same_matrices(const std::vector<Eigen::MatrixXd>& a, const std::vector<Eigen::MatrixXd>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t q = 0; q < a.size(); ++q)
    if (a[q].rows() != b[q].rows() || a[q].cols() != b[q].cols() || a[q] != b[q]) return false;
  return true;
}

// What a fit reads (state_space.hpp, fit_state_space): these members of the kernels, and every
// option; equal inputs give the same fit.
struct FitInputs {
  double time_step = 0, memory = 0;
  std::vector<Eigen::MatrixXd> K, band_damping;
  std::vector<double> band_omega;
  StateSpaceOptions options;

  FitInputs() = default;
  FitInputs(const RetardationKernels& k, const StateSpaceOptions& o)
      : time_step(k.time_step), memory(k.memory), K(k.K), band_damping(k.band_damping), band_omega(k.band_omega),
        options(o) {}
  bool same(const RetardationKernels& k, const StateSpaceOptions& o) const {
    return time_step == k.time_step && memory == k.memory && same_options(options, o) && band_omega == k.band_omega &&
           same_matrices(K, k.K) && same_matrices(band_damping, k.band_damping);
  }
};

// The last fit and what it was made from.
struct LastFit {
  std::mutex mutex;
  bool valid = false;
  FitInputs inputs;
  StateSpaceFit fit;
};
LastFit& last_fit() {
  static LastFit last;
  return last;
}

StateSpaceFit compute_fit(const RetardationKernels& k, const StateSpaceOptions& opt);

}  // namespace

StateSpaceFit fit_state_space(const RetardationKernels& k, const StateSpaceOptions& opt) {
  opt.validate();
  LastFit& last = last_fit();
  {
    const std::lock_guard<std::mutex> lock(last.mutex);
    if (last.valid && last.inputs.same(k, opt)) {
      StateSpaceFit fit = last.fit;
      fit.reused = true;
      return fit;
    }
  }
  StateSpaceFit fit = compute_fit(k, opt);  // outside the lock: fits of other kernels run in parallel
  FitInputs inputs(k, opt);
  const std::lock_guard<std::mutex> lock(last.mutex);
  last.valid = true;
  last.inputs = std::move(inputs);
  last.fit = fit;
  return fit;
}

namespace {

StateSpaceFit compute_fit(const RetardationKernels& k, const StateSpaceOptions& opt) {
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

// One step of the modes' lanes (state_space.hpp, StateSpaceMemory's private comment): per
// group of 4 lanes P ← λ P + CΓ u, u = v(in) per lane, and the output's history Σ Re P.
__attribute__((always_inline)) inline void step_modes_body(int n, const int* group_begin, const int* in,
                                                           const double* coef, double* state, const double* v,
                                                           double* history) {
  using lanes::v4d;
  for (int o = 0; o < n; ++o) {
    v4d acc = lanes::broadcast(0.0);
    for (int g = group_begin[o]; g < group_begin[o + 1]; ++g) {
      const double* c = coef + 16 * g;
      double* p = state + 8 * g;
      const int* j = in + 4 * g;
      const v4d u = {v[j[0]], v[j[1]], v[j[2]], v[j[3]]};
      const v4d alpha = lanes::load(c), beta = lanes::load(c + 4), ga = lanes::load(c + 8), gb = lanes::load(c + 12);
      const v4d pa = lanes::load(p), pb = lanes::load(p + 4);
      const v4d na = alpha * pa + beta * pb + ga * u;
      const v4d nb = alpha * pb - beta * pa + gb * u;
      lanes::store(p, na);
      lanes::store(p + 4, nb);
      acc += na;
    }
    history[o] = lanes::sum(acc);
  }
}
ABREAST_LANES_DISPATCH(step_modes, step_modes_body,
                       (int n, const int* group_begin, const int* in, const double* coef, double* state,
                        const double* v, double* history),
                       (n, group_begin, in, coef, state, v, history))

}  // namespace

StateSpaceMemory::StateSpaceMemory(const StateSpaceFit& fit, double dt) : n_(fit.n_dofs), dt_(dt) {
  if (!std::isfinite(dt) || dt <= 0)
    throw std::invalid_argument(fmt::format("timedomain: state-space step dt = {}, expected a finite step > 0 s", dt));
  gain_ = Eigen::MatrixXd::Zero(n_, n_);
  history_ = Eigen::VectorXd::Zero(n_);
  // Per output DOF its modes: input, α, β, Re CΓ, Im CΓ.
  struct Lane {
    int in;
    double alpha, beta, ga, gb;
  };
  std::vector<std::vector<Lane>> by_output(static_cast<std::size_t>(std::max(n_, 0)));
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
      const Eigen::MatrixXd Phi = X.topLeftCorner(s, s);
      const Eigen::VectorXd g1 = X.block(0, s + 1, s, 1);
      const Eigen::VectorXd g0 = X.block(0, s, s, 1) - g1;
      gain_(e.row, e.col) += c.dot(g1);
      // p_{k+1} = Φ p_k + Γ ẋ_{k+1}, Γ = Φ Γ1 + Γ0; scaled by C = c_a − i c_b (header).
      const Eigen::VectorXd G = Phi * g1 + g0;
      Lane q{e.col, Phi(0, 0), 0.0, c(0) * G(0), 0.0};
      if (s == 2) {
        // Φ = e^{σh}[[cos βh, sin βh], [−sin βh, cos βh]]: its two numbers, averaged over
        // the exponential's entries (equal to rounding).
        q.alpha = 0.5 * (Phi(0, 0) + Phi(1, 1));
        q.beta = 0.5 * (Phi(0, 1) - Phi(1, 0));
        q.ga = c(0) * G(0) + c(1) * G(1);
        q.gb = c(0) * G(1) - c(1) * G(0);
      }
      by_output[static_cast<std::size_t>(e.row)].push_back(q);
      ++modes_;
    }
  }
  group_begin_.assign(1, 0);
  for (const auto& lanes_of : by_output) {
    const int groups = static_cast<int>((lanes_of.size() + 3) / 4);
    for (int g = 0; g < groups; ++g) {
      double block[16] = {};
      for (int l = 0; l < 4; ++l) {
        const std::size_t k = static_cast<std::size_t>(4 * g + l);
        const Lane q = k < lanes_of.size() ? lanes_of[k] : Lane{0, 0.0, 0.0, 0.0, 0.0};  // padding: a zero mode
        in_.push_back(q.in);
        block[l] = q.alpha, block[4 + l] = q.beta, block[8 + l] = q.ga, block[12 + l] = q.gb;
      }
      coef_.insert(coef_.end(), block, block + 16);
    }
    group_begin_.push_back(group_begin_.back() + groups);
  }
  state_.assign(2 * coef_.size() / 4, 0.0);
}

void StateSpaceMemory::push(const Eigen::Ref<const Eigen::VectorXd>& v) {
  step_modes(n_, group_begin_.data(), in_.data(), coef_.data(), state_.data(), v.data(), history_.data());
}

void StateSpaceMemory::reset() {
  std::fill(state_.begin(), state_.end(), 0.0);
  history_.setZero();
}

void StateSpaceMemory::save_state(std::vector<double>& out) const {
  out.insert(out.end(), state_.begin(), state_.end());
  out.insert(out.end(), history_.data(), history_.data() + n_);
}

void StateSpaceMemory::load_state(std::span<const double>& in) {
  take_memory_state(in, state_.data(), state_.size());
  take_memory_state(in, history_.data(), static_cast<std::size_t>(n_));
}

}  // namespace abreast::timedomain
