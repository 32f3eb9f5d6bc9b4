// Free decay of floating bodies (issue 11, "Done when" 2): heave, roll and pitch released
// from rest at the equilibrium with an initial velocity (a floating body may not start
// displaced), no waves, the external springs and dampers of tests/timedomain/data as in
// test_floating.cpp, with the direct convolution and with the state-space memory; the barge of
// td_barge.yaml, strongly damped by radiation, and the spar of td_spar.yaml, lightly damped.
//
// Measured: the damped frequency ω_d from the zero crossings (linear interpolation between
// steps; π/ω_d = the slope of crossing time against crossing number, least squares) and the
// decay rate σ from the extrema (parabolic interpolation; −σ = the slope of ln|x| against
// time), over 6 periods starting at the 3rd crossing: the first period and a half carry the
// start-up of the memory (the velocity jumps at t = 0; the kernel's non-oscillating part),
// which changes the first half-periods of heave by ±5 %.
//
// Reference 1 (both bodies): the free oscillation of the frequency-domain equation is the zero
// ω* = ω_d − iσ of det Z(ω), Z = C + C_ext − ω²(M + A(ω)) − iω(B(ω) + B_ext) (time factor
// e^{−iωt}; the zero lies below the real axis), on the DOFs coupled with the one released: by
// the bodies' symmetry about x = 0 and y = 0, {heave}, {sway, roll}, {surge, pitch}. A(ω) and
// B(ω) are continued off the real axis by a least-squares polynomial of degree 6 in ω over the
// database frequencies within ±1.6 rad/s of the undamped root (17 points, every 0.2 rad/s);
// Newton's method on det Z from the single-DOF zero. The continuation's uncertainty, from the
// spread over windows ±1.0/±2.0 rad/s and degrees 4/8: 0.01 % (roll), 0.3 % (heave), 0.4 %
// (pitch) of |ω*| on the barge, ≤ 0.004 % on the spar. Criterion: |ω_TD − ω*| ≤ 1 % of |ω*|
// (the 1 %, which bounds the period 2π/ω_d and the decay rate together).
//
// Reference 2 (the wording, "C − ω²(M + A(ω)) singular"): the undamped natural
// frequency, the real root of det[C + C_ext − ω²(M + A(ω))] on the same group. Asserted for the
// spar (ζ ≤ 5 %: the damped zero then lies within ζ²/2 ≤ 0.13 % of it, plus what A(ω)'s slope
// adds), printed for the barge, where it is not the frequency a decay shows: radiation damps
// heave and pitch strongly (ζ ≈ 0.17 and 0.14) and A(ω) falls steeply there, so the zero of
// the damped equation lies 3-5 % above ω_n (heave ω_n = 5.72, ω* = 5.91 − 1.04i rad/s; pitch
// 5.97 vs 6.29 − 0.86i; roll 5.93 vs 5.83 − 0.70i): neither ω_d nor ITTC's √(ω_d² + σ²) is
// within 1 % of ω_n for any of the three DOFs of the barge. On the spar the single-DOF root
// would be wrong by 9 % in roll and pitch (they couple with sway and surge: the spar turns about
// a point below its COG); the group's root is the right one.
// Measured (h = 5 ms), |ω_TD − ω*|/|ω*| (period error; σ error): barge, convolution heave
// 0.28 % (0.26 %; 0.7 %), roll 0.01 % (0.01 %; 0.05 %), pitch 0.38 % (0.13 %; 2.7 %); state space
// heave 0.88 % (0.85 %; 1.3 %), roll 0.12 %, pitch 0.29 %; against ω_n: ω_d/ω_n − 1 = +3.6 %
// (heave), −1.8 % (roll), +5.2 % (pitch). Spar (ζ = 0.005, 0.029, 0.015), both methods:
// |ω_TD − ω*|/|ω*| ≤ 0.035 %; ω_d against the undamped root: heave +0.004 %, roll −0.19 %,
// pitch −0.09 %.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "timedomain/floating_support.hpp"

namespace {

using abreast::test::database_dir;
using cd = std::complex<double>;

constexpr double kDt = 0.005;          // s: as test_floating.cpp (≈ 35 steps per period)
constexpr double kDuration = 12.0;     // s: the window below ends before 9 s
constexpr int kSkipCrossings = 2;      // start at the 3rd crossing (file header)
constexpr int kPeriods = 6;            // window length
constexpr double kTolerance = 0.01;    // of |ω*|: the 1 %
constexpr double kHalfWindow = 1.6;    // rad/s: continuation window (file header)
constexpr int kDegree = 6;
constexpr double kSparDuration = 22.0;  // s: the spar's heave period is 2.35 s (7.5 periods by 18 s)
constexpr int kRootGrid = 200;          // sign changes of the undamped determinant: 0.02 rad/s apart
constexpr double kLightDamping = 0.05;  // ζ below which the damped zero is within ζ²/2 ≤ 0.13 % of ω_n

struct Measured {
  double omega_d = 0, sigma = 0;
  int crossings = 0, peaks = 0;
};

// ω_d and σ of dof over the window (file header).
Measured measure(const abreast::test::Record& r, int dof) {
  std::vector<double> tc;
  const auto x = [&](std::size_t i) { return r.x[i][dof]; };
  for (std::size_t i = 1; i < r.t.size(); ++i)
    if ((x(i - 1) < 0) != (x(i) < 0) && x(i - 1) != 0)
      tc.push_back(r.t[i - 1] + (r.t[i] - r.t[i - 1]) * x(i - 1) / (x(i - 1) - x(i)));
  Measured m;
  const std::size_t first = kSkipCrossings, last = kSkipCrossings + 2 * kPeriods;
  if (tc.size() <= last) return m;
  // Crossing times: t_j = t_0 + j π/ω_d.
  Eigen::MatrixXd A(static_cast<Eigen::Index>(last - first + 1), 2);
  Eigen::VectorXd y(A.rows());
  for (std::size_t j = first; j <= last; ++j) {
    A(static_cast<Eigen::Index>(j - first), 0) = 1.0;
    A(static_cast<Eigen::Index>(j - first), 1) = static_cast<double>(j);
    y[static_cast<Eigen::Index>(j - first)] = tc[j];
  }
  m.omega_d = M_PI / A.colPivHouseholderQr().solve(y)[1];
  m.crossings = static_cast<int>(A.rows());
  // Extrema between the window's first and last crossings: ln|x| = c − σ t.
  std::vector<double> tp, lp;
  for (std::size_t i = 1; i + 1 < r.t.size(); ++i) {
    if (r.t[i] < tc[first] || r.t[i] > tc[last]) continue;
    const double a = x(i - 1), b = x(i), c = x(i + 1);
    if (std::abs(b) >= std::abs(a) && std::abs(b) > std::abs(c) && (a > 0) == (b > 0) && (c > 0) == (b > 0)) {
      const double d = 0.5 * (a - c) / (a - 2 * b + c);  // vertex offset, steps
      tp.push_back(r.t[i] + d * (r.t[i] - r.t[i - 1]));
      lp.push_back(std::log(std::abs(b - 0.25 * (a - c) * d)));
    }
  }
  Eigen::MatrixXd P(static_cast<Eigen::Index>(tp.size()), 2);
  Eigen::VectorXd z(P.rows());
  for (Eigen::Index k = 0; k < P.rows(); ++k) {
    P(k, 0) = 1.0;
    P(k, 1) = tp[static_cast<std::size_t>(k)];
    z[k] = lp[static_cast<std::size_t>(k)];
  }
  m.sigma = -P.colPivHouseholderQr().solve(z)[1];
  m.peaks = static_cast<int>(P.rows());
  return m;
}

// The DOFs of the frequency-domain equation: database matrices (6 DOFs of the barge) and the
// scenario's external springs and dampers.
struct FrequencyDomain {
  abreast::io::Dataset d;
  Eigen::MatrixXd K, M, Bext;
  explicit FrequencyDomain(const abreast::io::Dataset& db) : d(db) {
    K = d.hydrostatic_stiffness;
    M = d.inertia_matrix;
    Bext = Eigen::MatrixXd::Zero(6, 6);
    for (int k = 0; k < 6; ++k) K(k, k) += abreast::test::kExternalStiffness[k], Bext(k, k) = abreast::test::kExternalDamping[k];
  }
  // Undamped root of det[C + C_ext − ω²(M + A(ω))] on the DOFs `dofs` (one DOF: the issue's
  // "C − ω²(M + A(ω)) singular" restricted to it), by bisection on [lo, hi] (one sign change).
  double determinant(const std::vector<int>& dofs, double w) const {
    const Eigen::MatrixXd A = abreast::test::interpolate(d, d.added_mass, w);
    const auto n = static_cast<Eigen::Index>(dofs.size());
    Eigen::MatrixXd z(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) {
        const int a = dofs[static_cast<std::size_t>(i)], b = dofs[static_cast<std::size_t>(j)];
        z(i, j) = K(a, b) - w * w * (M(a, b) + A(a, b));
      }
    return z.determinant();
  }
  double undamped(const std::vector<int>& dofs, double lo, double hi) const {
    const auto f = [&](double w) { return determinant(dofs, w); };
    double flo = f(lo);
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi), fm = f(mid);
      if ((fm < 0) == (flo < 0)) lo = mid, flo = fm;
      else hi = mid;
    }
    return 0.5 * (lo + hi);
  }
};

// A(ω), B(ω) continued into the complex plane by least-squares polynomials over the database
// frequencies within ±half of ω_c (file header).
class Continuation {
 public:
  Continuation(const abreast::io::Dataset& d, double omega_c, double half, int degree) : wc_(omega_c), half_(half) {
    std::vector<std::size_t> idx;
    for (std::size_t w = 0; w < d.omegas.size(); ++w)
      if (std::isfinite(d.omegas[w]) && std::abs(d.omegas[w] - omega_c) <= half + 1e-9) idx.push_back(w);
    const auto n = static_cast<Eigen::Index>(idx.size());
    Eigen::MatrixXd V(n, degree + 1);
    for (Eigen::Index i = 0; i < n; ++i)
      for (int p = 0; p <= degree; ++p) V(i, p) = std::pow((d.omegas[idx[static_cast<std::size_t>(i)]] - wc_) / half_, p);
    const auto qr = V.colPivHouseholderQr();
    for (int e = 0; e < 36; ++e) {
      Eigen::VectorXd ya(n), yb(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        ya[i] = d.added_mass[idx[static_cast<std::size_t>(i)]](e / 6, e % 6);
        yb[i] = d.radiation_damping[idx[static_cast<std::size_t>(i)]](e / 6, e % 6);
      }
      ca_.push_back(qr.solve(ya));
      cb_.push_back(qr.solve(yb));
    }
    points_ = static_cast<int>(n);
  }
  // Z(ω) on the DOFs `dofs`.
  Eigen::MatrixXcd Z(const FrequencyDomain& fd, cd w, const std::vector<int>& dofs) const {
    const auto n = static_cast<Eigen::Index>(dofs.size());
    Eigen::MatrixXcd z(n, n);
    const cd x = (w - wc_) / half_;
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) {
        const int a = dofs[static_cast<std::size_t>(i)], b = dofs[static_cast<std::size_t>(j)];
        const Eigen::VectorXd& pa = ca_[static_cast<std::size_t>(6 * a + b)];
        const Eigen::VectorXd& pb = cb_[static_cast<std::size_t>(6 * a + b)];
        cd A = 0, B = 0;
        for (Eigen::Index p = pa.size() - 1; p >= 0; --p) A = A * x + pa[p], B = B * x + pb[p];
        z(i, j) = fd.K(a, b) - w * w * (fd.M(a, b) + A) - cd(0, 1) * w * (B + fd.Bext(a, b));
      }
    return z;
  }
  int points() const { return points_; }

 private:
  double wc_, half_;
  std::vector<Eigen::VectorXd> ca_, cb_;
  int points_ = 0;
};

// Newton's method on det Z over dofs from w0 (derivative by central differences).
cd zero_of(const Continuation& c, const FrequencyDomain& fd, const std::vector<int>& dofs, cd w) {
  const auto det = [&](cd v) { return c.Z(fd, v, dofs).determinant(); };
  for (int it = 0; it < 100; ++it) {
    constexpr double h = 1e-6;
    const cd step = det(w) / ((det(w + h) - det(w - h)) / (2 * h));
    w -= step;
    if (std::abs(step) < 1e-13 * std::abs(w)) break;
  }
  return w;
}

// The frequency-domain zero near dof's undamped root with the given continuation: first the
// single-DOF zero (start: ω_n − iζω_n), then the coupled group's from there.
cd frequency_domain_zero(const FrequencyDomain& fd, int dof, const std::vector<int>& group, double omega_n, double half,
                         int degree) {
  const Continuation c(fd.d, omega_n, half, degree);
  const Eigen::MatrixXd B = abreast::test::interpolate(fd.d, fd.d.radiation_damping, omega_n);
  const Eigen::MatrixXd A = abreast::test::interpolate(fd.d, fd.d.added_mass, omega_n);
  const double zeta = (B(dof, dof) + fd.Bext(dof, dof)) / (2 * omega_n * (fd.M(dof, dof) + A(dof, dof)));
  const cd single = zero_of(c, fd, {dof}, cd(omega_n, -zeta * omega_n));
  return zero_of(c, fd, group, single);
}

struct Case {
  int dof;
  const char* name;
  const char* initial;  // body key
  std::vector<int> group;
};

// A floating body of the fixture's databases and how its decays are judged.
struct Body {
  const char* database;
  const char* name;
  double duration;         // s: the window's 7 periods and the start-up
  double lo, hi;           // rad/s: the bracket of the undamped roots of the released DOFs
  bool lightly_damped;     // the undamped root asserted as well (file header)
};

const Body kBarge{"td_barge.nc", "barge", kDuration, 3.0, 9.0, false};
const Body kSpar{"td_spar.nc", "spar", kSparDuration, 1.5, 6.0, true};

// The root of det[C + C_ext − ω²(M + A(ω))] on the group nearest Re ω* (sign changes on a
// grid of kRootGrid over [lo, hi], then bisection).
double undamped_group_root(const FrequencyDomain& fd, const Body& body, const std::vector<int>& group, double near) {
  double best = std::numeric_limits<double>::quiet_NaN();
  const double step = (body.hi - body.lo) / kRootGrid;
  for (int k = 0; k < kRootGrid; ++k) {
    const double a = body.lo + k * step, b = a + step;
    const double fa = fd.determinant(group, a), fb = fd.determinant(group, b);
    if ((fa < 0) == (fb < 0)) continue;
    const double r = fd.undamped(group, a, b);
    if (!(std::abs(r - near) >= std::abs(best - near))) best = r;
  }
  return best;
}

void decay(const Body& body, const Case& cs, const std::string& radiation) {
  const abreast::io::Dataset d = abreast::io::read_netcdf(database_dir() / body.database);
  ASSERT_EQ(d.n_dofs(), 6);
  const FrequencyDomain fd(d);
  const double omega_n = fd.undamped({cs.dof}, body.lo, body.hi);
  const cd ref = frequency_domain_zero(fd, cs.dof, cs.group, omega_n, kHalfWindow, kDegree);
  double spread = 0;  // of the continuation (file header)
  for (const auto& [half, degree] : std::vector<std::pair<double, int>>{{1.0, 4}, {2.0, 8}})
    spread = std::max(spread, std::abs(frequency_domain_zero(fd, cs.dof, cs.group, omega_n, half, degree) - ref) / std::abs(ref));
  ASSERT_LT(ref.imag(), 0) << "the zero of the damped equation lies below the real axis";
  const double omega_group = undamped_group_root(fd, body, cs.group, ref.real());
  ASSERT_TRUE(std::isfinite(omega_group)) << "C − ω²(M + A(ω)) is singular on the group in the bracket";

  const auto sc = abreast::io::parse_scenario(
      abreast::test::floating_scenario(body.database, {body.name}, radiation, kDt, body.duration, "", {cs.initial}),
      "decay.yaml");
  const abreast::test::Record r = abreast::test::run(sc, 0.0);
  const Measured m = measure(r, cs.dof);
  ASSERT_EQ(m.crossings, 2 * kPeriods + 1) << "the record has the window's zero crossings";
  ASSERT_GE(m.peaks, 2 * kPeriods - 1);
  const cd td(m.omega_d, -m.sigma);
  const double err = std::abs(td - ref) / std::abs(ref);
  const double zeta = -ref.imag() / std::abs(ref);
  const double undamped_err = m.omega_d / omega_group - 1;
  std::printf("%s %s, %s: TD ω_d = %.4f σ = %.4f rad/s; FD zero %.4f − %.4fi (ζ = %.3g; continuation spread %.2g %%): "
              "|Δω|/|ω*| = %.3g %% (period %.3g %%, σ %.3g %%); undamped root of the DOF ω_n = %.4f, of its group %.4f "
              "(ω_d/ω_n − 1 = %.3g %%, against the group's %.3g %%)\n",
              body.name, cs.name, radiation.c_str(), m.omega_d, m.sigma, ref.real(), -ref.imag(), zeta, 100 * spread,
              100 * err, 100 * (ref.real() / m.omega_d - 1), 100 * (m.sigma / -ref.imag() - 1), omega_n, omega_group,
              100 * (m.omega_d / omega_n - 1), 100 * undamped_err);
  EXPECT_LE(spread, 0.5 * kTolerance) << "the reference is known better than the criterion";
  EXPECT_LE(err, kTolerance) << cs.name << " " << radiation << ": TD " << td << ", frequency domain " << ref;
  if (body.lightly_damped) {
    EXPECT_LE(zeta, kLightDamping) << "the body is lightly damped, as its case file says";
    EXPECT_LE(std::abs(undamped_err), kTolerance)
        << cs.name << " " << radiation << ": the decay's ω_d " << m.omega_d << " against the undamped root " << omega_group;
  }
}

// The groups: the DOFs the released one couples with, by the bodies' symmetry about x = 0 and
// y = 0 (parities of surge … yaw under x → −x: −, +, +, +, −, −; under y → −y: +, −, +, −, +, −).
const Case kHeave{2, "heave", "velocity: [0, 0, 0.01]", {2}};
const Case kRoll{3, "roll", "angular_velocity: [0.01, 0, 0]", {1, 3}};
const Case kPitch{4, "pitch", "angular_velocity: [0, 0.01, 0]", {0, 4}};

TEST(FloatingDecay, HeaveDecaysAtTheFrequencyDomainZeroWithConvolution) { decay(kBarge, kHeave, "convolution"); }
TEST(FloatingDecay, HeaveDecaysAtTheFrequencyDomainZeroWithStateSpace) { decay(kBarge, kHeave, "state_space"); }
TEST(FloatingDecay, RollDecaysAtTheFrequencyDomainZeroWithConvolution) { decay(kBarge, kRoll, "convolution"); }
TEST(FloatingDecay, RollDecaysAtTheFrequencyDomainZeroWithStateSpace) { decay(kBarge, kRoll, "state_space"); }
TEST(FloatingDecay, PitchDecaysAtTheFrequencyDomainZeroWithConvolution) { decay(kBarge, kPitch, "convolution"); }
TEST(FloatingDecay, PitchDecaysAtTheFrequencyDomainZeroWithStateSpace) { decay(kBarge, kPitch, "state_space"); }

// The lightly damped spar: the decay at the undamped natural frequency (the wording) too.
TEST(FloatingDecay, SparHeaveDecaysAtTheUndampedNaturalFrequencyWithConvolution) { decay(kSpar, kHeave, "convolution"); }
TEST(FloatingDecay, SparHeaveDecaysAtTheUndampedNaturalFrequencyWithStateSpace) { decay(kSpar, kHeave, "state_space"); }
TEST(FloatingDecay, SparRollDecaysAtTheUndampedNaturalFrequencyWithConvolution) { decay(kSpar, kRoll, "convolution"); }
TEST(FloatingDecay, SparRollDecaysAtTheUndampedNaturalFrequencyWithStateSpace) { decay(kSpar, kRoll, "state_space"); }
TEST(FloatingDecay, SparPitchDecaysAtTheUndampedNaturalFrequencyWithConvolution) { decay(kSpar, kPitch, "convolution"); }
TEST(FloatingDecay, SparPitchDecaysAtTheUndampedNaturalFrequencyWithStateSpace) { decay(kSpar, kPitch, "state_space"); }

}  // namespace
