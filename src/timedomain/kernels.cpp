// See kernels.hpp.
#include "timedomain/kernels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "timedomain/trig_quadrature.hpp"

namespace abreast::timedomain {
namespace {

// Tail exponent range: p ≤ 1 has no finite ∫B (K(0) infinite); 12 is far beyond any
// exponent a hull shows and keeps Ω_end ≥ Ω·10^{3/11} ≈ 1.9 Ω.
constexpr double kTailPMin = 1.5;
constexpr double kTailPMax = 12.0;
// Exponent assumed where the last values change sign or do not decrease (no fit possible).
constexpr double kTailPAssumed = 3.0;
// Geometric ratio of the tabulated tail: linear interpolation of ω^{−p} between ω and
// 1.04 ω is in error by ≤ p(p+1)(0.04)²/8 = 0.12 % of the local value at p = 2.
constexpr double kTailRatio = 1.04;
// Ω_end: the dropped part (Ω/Ω_end)^{p−1} of the tail ≤ 1e-3 of it, at most 1000 Ω.
constexpr double kTailDroppedFraction = 1e-3;
constexpr double kTailMaxExtent = 1000.0;
// Warning: a tail carrying more than this share of K_ii(0) means the band stops too early.
constexpr double kTailWarnShare = 0.05;
// Negative diagonal damping beyond round-off of the BEM: below −1e-6 of max |B_ii|.
constexpr double kNegativeDampingFloor = 1e-6;
// The auto-memory search samples K at most this many times (then K at the real step).
constexpr int kMaxSearchSamples = 4000;

std::string shape(const Eigen::MatrixXd& m) { return fmt::format("{} x {}", m.rows(), m.cols()); }

void check_matrix(const Eigen::MatrixXd& m, int n, const std::string& what) {
  if (m.rows() != n || m.cols() != n) {
    throw std::invalid_argument(fmt::format("timedomain: {} is {}, expected {} x {} (as damping[0])", what, shape(m), n, n));
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (!std::isfinite(m(i, j)))
        throw std::invalid_argument(fmt::format("timedomain: {}({}, {}) is {}, expected a finite number", what, i, j, m(i, j)));
}

// The piecewise-linear B over [0, Ω_end]: nodes w[g] with values B[g].
struct LinearSpectrum {
  std::vector<double> w;
  std::vector<Eigen::MatrixXd> B;
};

struct TailInfo {
  Eigen::MatrixXd p, weight, bound;
  Eigen::MatrixXi fitted;
};

LinearSpectrum build_spectrum(const RadiationData& data, const KernelOptions& opt, TailInfo* info) {
  const int n = data.n_dofs();
  const int M = static_cast<int>(data.omega.size());
  LinearSpectrum s;
  s.w.reserve(M + 300);
  s.w.push_back(0.0);
  s.B.push_back(Eigen::MatrixXd::Zero(n, n));
  for (int k = 0; k < M; ++k) {
    s.w.push_back(data.omega[k]);
    s.B.push_back(data.damping[k]);
  }
  const double W = data.omega.back();
  const Eigen::MatrixXd& BW = data.damping.back();
  TailInfo t;
  t.p = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::quiet_NaN());
  t.fitted = Eigen::MatrixXi::Zero(n, n);
  t.weight = Eigen::MatrixXd::Zero(n, n);
  t.bound = Eigen::MatrixXd::Zero(n, n);
  const int m = std::min(opt.tail_fit_points, M);
  double p_min = kTailPMax;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      // Log-log least squares over the last m values, when they share a sign and decrease.
      bool fit_ok = true;
      for (int k = M - m; k < M; ++k) {
        const double b = data.damping[k](i, j);
        if (b == 0.0 || (b > 0) != (BW(i, j) > 0)) fit_ok = false;
        if (k > M - m && std::abs(b) >= std::abs(data.damping[k - 1](i, j))) fit_ok = false;
      }
      double p = kTailPAssumed;
      if (fit_ok) {
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (int k = M - m; k < M; ++k) {
          const double x = std::log(data.omega[k]), y = std::log(std::abs(data.damping[k](i, j)));
          sx += x, sy += y, sxx += x * x, sxy += x * y;
        }
        const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
        p = std::clamp(-slope, kTailPMin, kTailPMax);
        t.fitted(i, j) = 1;
      }
      t.p(i, j) = p;
      t.weight(i, j) = (2.0 / std::numbers::pi) * std::abs(BW(i, j)) * W / (p - 1.0);
      if (BW(i, j) != 0.0) p_min = std::min(p_min, p);
    }
  }
  if (opt.tail == TailModel::power_law) {
    const double extent = std::min(kTailMaxExtent, std::pow(kTailDroppedFraction, -1.0 / (p_min - 1.0)));
    const int steps = static_cast<int>(std::ceil(std::log(extent) / std::log(kTailRatio)));
    const double ratio = std::pow(extent, 1.0 / steps);
    for (int g = 1; g <= steps; ++g) {
      const double w = W * std::pow(ratio, g);
      Eigen::MatrixXd b(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) b(i, j) = BW(i, j) * std::pow(W / w, t.p(i, j));
      s.w.push_back(w);
      s.B.push_back(std::move(b));
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) t.bound(i, j) = t.weight(i, j) * std::pow(1.0 / extent, t.p(i, j) - 1.0);
  } else {
    t.p.setConstant(std::numeric_limits<double>::quiet_NaN());
    t.bound = t.weight;
  }
  if (info) *info = std::move(t);
  return s;
}

// K(t) = (2/π) Σ_g W_g(t) B_g; `weights` is scratch of the spectrum's size.
void kernel_into(const LinearSpectrum& s, double t, std::vector<double>& weights, Eigen::MatrixXd& K) {
  std::fill(weights.begin(), weights.end(), 0.0);
  for (size_t g = 0; g + 1 < s.w.size(); ++g) {
    double wl, wr;
    internal::cos_segment_weights(s.w[g], s.w[g + 1], t, wl, wr);
    weights[g] += wl;
    weights[g + 1] += wr;
  }
  K.setZero();
  for (size_t g = 1; g < s.w.size(); ++g) K.noalias() += weights[g] * s.B[g];  // B(0) = 0
  K *= 2.0 / std::numbers::pi;
}

// ∫₀^T K(t) trig(ωt) dt with K linear between samples.
template <bool kCosine>
std::vector<Eigen::MatrixXd> transform(const RetardationKernels& k, const std::vector<double>& omega) {
  const int n = k.n_dofs(), N = k.n_samples();
  std::vector<Eigen::MatrixXd> out;
  out.reserve(omega.size());
  std::vector<double> w(N);
  for (double om : omega) {
    if (!std::isfinite(om) || om < 0)
      throw std::invalid_argument(fmt::format("timedomain: transform at ω = {}, expected a finite ω ≥ 0", om));
    std::fill(w.begin(), w.end(), 0.0);
    for (int s = 0; s + 1 < N; ++s) {
      double wl, wr;
      if constexpr (kCosine)
        internal::cos_segment_weights(s * k.time_step, (s + 1) * k.time_step, om, wl, wr);
      else
        internal::sin_segment_weights(s * k.time_step, (s + 1) * k.time_step, om, wl, wr);
      w[s] += wl;
      w[s + 1] += wr;
    }
    Eigen::MatrixXd r = Eigen::MatrixXd::Zero(n, n);
    for (int s = 0; s < N; ++s) r.noalias() += w[s] * k.K[s];
    out.push_back(std::move(r));
  }
  return out;
}

// One warning per DOF and kind (the worst frequency named, the count and range given), so
// that a badly resolved band reads as a few lines, not one per frequency.
void data_warnings(const RadiationData& data, const KernelOptions& opt, std::vector<std::string>& warnings) {
  const int n = data.n_dofs(), M = static_cast<int>(data.omega.size());
  for (int i = 0; i < n; ++i) {
    double bmax = 0;
    for (int k = 0; k < M; ++k) bmax = std::max(bmax, std::abs(data.damping[k](i, i)));
    if (bmax == 0) continue;
    int negative = 0, worst_neg = -1;
    double w_lo = 0, w_hi = 0;
    for (int k = 0; k < M; ++k) {
      const double b = data.damping[k](i, i);
      if (b < -kNegativeDampingFloor * bmax) {
        if (negative == 0) w_lo = data.omega[k];
        w_hi = data.omega[k];
        ++negative;
        if (worst_neg < 0 || b < data.damping[worst_neg](i, i)) worst_neg = k;
      }
    }
    if (negative > 0) {
      warnings.push_back(fmt::format("negative radiation damping B({0}, {0}) = {1:.4g} at ω = {2:.4g} rad/s "
                                     "({3:.2g} % of its maximum; {4} frequenc{5} between {6:.4g} and {7:.4g} rad/s): "
                                     "not passive; check the BEM result (mesh fine enough for these ω?)",
                                     i, data.damping[worst_neg](i, i), data.omega[worst_neg],
                                     100.0 * data.damping[worst_neg](i, i) / bmax, negative, negative == 1 ? "y" : "ies",
                                     w_lo, w_hi));
    }
    int jumps = 0, worst = -1;
    double worst_jump = 0, worst_line = 0;
    for (int k = 1; k + 1 < M; ++k) {
      const double w0 = data.omega[k - 1], w1 = data.omega[k], w2 = data.omega[k + 1];
      const double b0 = data.damping[k - 1](i, i), b1 = data.damping[k](i, i), b2 = data.damping[k + 1](i, i);
      const double line = b0 + (b2 - b0) * (w1 - w0) / (w2 - w0);
      const double jump = std::abs(b1 - line);
      if (jump > opt.spike_threshold * bmax) {
        ++jumps;
        if (jump > worst_jump) worst_jump = jump, worst = k, worst_line = line;
      }
    }
    if (jumps > 0) {
      warnings.push_back(fmt::format("B({0}, {0}) jumps at ω = {1:.4g} rad/s to {2:.4g} from its neighbours' "
                                     "{3:.4g} ({4:.3g} % of its maximum{5}): an irregular frequency (use a "
                                     "waterplane lid, or drop this frequency) or a peak the frequency step "
                                     "does not resolve",
                                     i, data.omega[worst], data.damping[worst](i, i), worst_line,
                                     100.0 * worst_jump / bmax,
                                     jumps > 1 ? fmt::format("; {} such frequencies", jumps) : std::string()));
    }
  }
}

}  // namespace

void RadiationData::validate() const {
  const int M = static_cast<int>(omega.size());
  if (M < 2) throw std::invalid_argument(fmt::format("timedomain: {} frequencies, expected at least 2", M));
  for (int k = 0; k < M; ++k) {
    if (!std::isfinite(omega[k]) || omega[k] <= 0)
      throw std::invalid_argument(fmt::format("timedomain: omega[{}] = {}, expected a finite frequency > 0 rad/s", k, omega[k]));
    if (k > 0 && omega[k] <= omega[k - 1])
      throw std::invalid_argument(fmt::format("timedomain: omega[{}] = {} after omega[{}] = {}, expected strictly increasing frequencies",
                                              k, omega[k], k - 1, omega[k - 1]));
  }
  if (static_cast<int>(damping.size()) != M || static_cast<int>(added_mass.size()) != M)
    throw std::invalid_argument(fmt::format("timedomain: {} added-mass and {} damping matrices for {} frequencies, expected {} of each",
                                            added_mass.size(), damping.size(), M, M));
  const int n = static_cast<int>(damping.front().rows());
  if (n < 1) throw std::invalid_argument("timedomain: damping[0] is empty, expected n x n with n ≥ 1");
  for (int k = 0; k < M; ++k) {
    check_matrix(added_mass[k], n, fmt::format("added_mass[{}]", k));
    check_matrix(damping[k], n, fmt::format("damping[{}]", k));
  }
  if (added_mass_infinite) check_matrix(*added_mass_infinite, n, "added_mass_infinite");
  if (added_mass_zero) check_matrix(*added_mass_zero, n, "added_mass_zero");
}

void KernelOptions::validate() const {
  if (!std::isfinite(time_step) || time_step <= 0)
    throw std::invalid_argument(fmt::format("timedomain: time_step = {}, expected a finite step > 0 s", time_step));
  if (!std::isfinite(memory) || memory < 0)
    throw std::invalid_argument(fmt::format("timedomain: memory = {}, expected a finite length ≥ 0 s (0: from the decay of K)", memory));
  if (memory > 0 && memory < time_step)
    throw std::invalid_argument(fmt::format("timedomain: memory = {} s shorter than time_step = {} s, expected memory ≥ one step", memory, time_step));
  if (!(decay_tolerance > 0 && decay_tolerance < 1))
    throw std::invalid_argument(fmt::format("timedomain: decay_tolerance = {}, expected a value in (0, 1)", decay_tolerance));
  if (tail_fit_points < 2)
    throw std::invalid_argument(fmt::format("timedomain: tail_fit_points = {}, expected ≥ 2", tail_fit_points));
  if (!(spike_threshold > 0) || !std::isfinite(spike_threshold))
    throw std::invalid_argument(fmt::format("timedomain: spike_threshold = {}, expected a finite value > 0", spike_threshold));
}

double dof_scale(const Eigen::MatrixXd& m, int i, int j) { return std::sqrt(std::abs(m(i, i) * m(j, j))); }

std::vector<Eigen::MatrixXd> kernel_at(const RadiationData& data, const std::vector<double>& times,
                                       const KernelOptions& options) {
  data.validate();
  options.validate();
  const LinearSpectrum s = build_spectrum(data, options, nullptr);
  std::vector<double> w(s.w.size());
  std::vector<Eigen::MatrixXd> out;
  Eigen::MatrixXd K(data.n_dofs(), data.n_dofs());
  for (double t : times) {
    if (!std::isfinite(t) || t < 0) throw std::invalid_argument(fmt::format("timedomain: kernel at t = {}, expected a finite t ≥ 0 s", t));
    kernel_into(s, t, w, K);
    out.push_back(K);
  }
  return out;
}

RetardationKernels compute_kernels(const RadiationData& data, const KernelOptions& opt) {
  data.validate();
  opt.validate();
  const int n = data.n_dofs(), M = static_cast<int>(data.omega.size());
  RetardationKernels r;
  r.time_step = opt.time_step;
  r.band_omega = data.omega;
  r.band_damping = data.damping;
  TailInfo tail;
  const LinearSpectrum s = build_spectrum(data, opt, &tail);
  r.tail_exponent = tail.p;
  r.tail_fitted = tail.fitted;
  r.tail_weight = tail.weight;
  r.tail_truncation_bound = tail.bound;
  double dw_max = data.omega.front();  // the first interval is [0, ω_1]
  for (int k = 1; k < M; ++k) dw_max = std::max(dw_max, data.omega[k] - data.omega[k - 1]);
  r.resolved_time = std::numbers::pi / dw_max;
  data_warnings(data, opt, r.warnings);

  std::vector<double> w(s.w.size());
  Eigen::MatrixXd K(n, n);
  double memory = opt.memory;
  if (memory <= 0) {
    // Decay criterion on [0, 2π/Δω_max], sampled at most kMaxSearchSamples times.
    const double t_search = 2.0 * r.resolved_time;
    const double dts = std::max(opt.time_step, t_search / kMaxSearchSamples);
    const int ns = static_cast<int>(std::ceil(t_search / dts)) + 1;
    std::vector<Eigen::MatrixXd> ks;
    ks.reserve(ns);
    Eigen::MatrixXd kmax = Eigen::MatrixXd::Zero(n, n);
    for (int q = 0; q < ns; ++q) {
      kernel_into(s, q * dts, w, K);
      kmax = kmax.cwiseMax(K.cwiseAbs());
      ks.push_back(K);
    }
    int last_above = -1;
    for (int q = 0; q < ns; ++q)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const double scale = dof_scale(kmax, i, j);
          if (scale > 0 && std::abs(ks[q](i, j)) > opt.decay_tolerance * scale) last_above = q;
        }
    if (last_above >= ns - 1) {
      r.warnings.push_back(fmt::format("K(t) has not decayed to {:.2g} of its scale by t = 2π/Δω_max = {:.4g} s: "
                                       "the memory is cut there (refine the frequency step)",
                                       opt.decay_tolerance, t_search));
    }
    memory = std::max(opt.time_step, std::min(t_search, (last_above + 1) * dts));
    r.memory_from_decay = true;
  }
  const int N = static_cast<int>(std::ceil(memory / opt.time_step - 1e-9));
  r.memory = N * opt.time_step;
  r.K.reserve(N + 1);
  for (int q = 0; q <= N; ++q) {
    kernel_into(s, q * opt.time_step, w, K);
    r.K.push_back(K);
  }
  if (r.memory > r.resolved_time) {
    r.warnings.push_back(fmt::format("memory {:.4g} s exceeds π/Δω_max = {:.4g} s (Δω_max = {:.4g} rad/s): the "
                                     "frequency step is too coarse to resolve K(t) that long",
                                     r.memory, r.resolved_time, dw_max));
  }
  for (int i = 0; i < n; ++i) {
    const double k0 = std::abs(r.K.front()(i, i));
    if (k0 > 0 && r.tail_weight(i, i) > kTailWarnShare * k0) {
      r.warnings.push_back(fmt::format("the tail beyond ω = {0:.4g} rad/s carries {1:.3g} % of K({2}, {2}) at t = 0 "
                                       "(exponent {3:.3g}{4}): extend the band",
                                       data.omega.back(), 100.0 * r.tail_weight(i, i) / k0, i, tail.p(i, i),
                                       tail.fitted(i, i) ? ", fitted" : ", assumed"));
    }
  }
  return r;
}

std::vector<Eigen::MatrixXd> cosine_transform(const RetardationKernels& kernels, const std::vector<double>& omega) {
  return transform<true>(kernels, omega);
}

std::vector<Eigen::MatrixXd> sine_transform(const RetardationKernels& kernels, const std::vector<double>& omega) {
  return transform<false>(kernels, omega);
}

InfiniteFrequencyAddedMass infinite_frequency_added_mass(const RadiationData& data, const RetardationKernels& kernels) {
  data.validate();
  const int n = data.n_dofs(), M = static_cast<int>(data.omega.size());
  if (kernels.n_dofs() != n || kernels.n_samples() < 2)
    throw std::invalid_argument(fmt::format("timedomain: kernels of {} DOFs and {} samples for data of {} DOFs, expected the same DOFs and ≥ 2 samples",
                                            kernels.n_dofs(), kernels.n_samples(), n));
  InfiniteFrequencyAddedMass a;
  const auto S = sine_transform(kernels, data.omega);
  a.ogilvie.reserve(M);
  a.ogilvie_mean = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < M; ++k) {
    a.ogilvie.push_back(data.added_mass[k] + S[k] / data.omega[k]);
    a.ogilvie_mean += a.ogilvie.back();
  }
  a.ogilvie_mean /= M;
  a.ogilvie_spread = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < M; ++k) a.ogilvie_spread = a.ogilvie_spread.cwiseMax((a.ogilvie[k] - a.ogilvie_mean).cwiseAbs());
  auto relative = [n](const Eigen::MatrixXd& d, const Eigen::MatrixXd& ref) {
    double worst = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double s = dof_scale(ref, i, j);
        if (s > 0) worst = std::max(worst, std::abs(d(i, j)) / s);
      }
    return worst;
  };
  a.relative_spread = relative(a.ogilvie_spread, a.ogilvie_mean);
  if (data.added_mass_infinite) {
    a.value = *data.added_mass_infinite;
    a.from_bem = true;
    a.difference = a.ogilvie_mean - *data.added_mass_infinite;
    a.relative_difference = relative(a.difference, *data.added_mass_infinite);
  } else {
    a.value = a.ogilvie_mean;
    a.warnings.push_back(fmt::format("A(∞) not computed by the BEM: Ogilvie's relation averaged over {} frequencies "
                                     "({:.4g}-{:.4g} rad/s), spread {:.3g} % of the DOF scale",
                                     M, data.omega.front(), data.omega.back(), 100.0 * a.relative_spread));
  }
  if (data.added_mass_zero) {
    // ω → 0 in Ogilvie's relation: A(0) = A∞ − ∫₀^∞ t K(t) dt (K linear between samples).
    Eigen::MatrixXd m1 = Eigen::MatrixXd::Zero(n, n);
    const double h = kernels.time_step;
    for (int s = 0; s + 1 < kernels.n_samples(); ++s) {
      const double t0 = s * h;
      // ∫ t·(linear K) over [t0, t0 + h]: weights h(t0/2 + h/6) and h(t0/2 + h/3).
      m1 += h * (t0 / 2 + h / 6) * kernels.K[s] + h * (t0 / 2 + h / 3) * kernels.K[s + 1];
    }
    a.from_zero_frequency = *data.added_mass_zero + m1;
  }
  return a;
}

InfiniteFrequencyAddedMass infinite_frequency_added_mass(const RadiationData& data, const KernelOptions& options) {
  data.validate();
  options.validate();
  double dw_max = data.omega.front();
  for (size_t k = 1; k < data.omega.size(); ++k) dw_max = std::max(dw_max, data.omega[k] - data.omega[k - 1]);
  KernelOptions o = options;
  o.memory = std::max(std::floor(std::numbers::pi / dw_max / o.time_step) * o.time_step, 2 * o.time_step);
  return infinite_frequency_added_mass(data, compute_kernels(data, o));
}

}  // namespace abreast::timedomain
