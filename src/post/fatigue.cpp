// See fatigue.hpp.
#include "post/fatigue.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include <boost/math/special_functions/gamma.hpp>

#include "post/rainflow.hpp"

namespace abreast::post {

double TnCurve::K(double mean_ratio) const { return std::pow(10.0, log10_K - mean_slope * mean_ratio); }

bool TnCurve::preset(const std::string& name, TnCurve& out) {
  TnCurve c;
  c.name = name;
  if (name == "chain_studless") {
    c.M = 3.36, c.log10_K = std::log10(316.0), c.mean_slope = 0.0;
  } else if (name == "chain_stud") {
    c.M = 3.36, c.log10_K = std::log10(1000.0), c.mean_slope = 0.0;
  } else if (name == "wire_six_strand") {
    c.M = 4.09, c.log10_K = 3.20, c.mean_slope = 2.79;
  } else if (name == "wire_spiral") {
    c.M = 5.05, c.log10_K = 3.25, c.mean_slope = 3.43;
  } else {
    return false;
  }
  out = c;
  return true;
}

std::string TnCurve::preset_names() { return "chain_studless, chain_stud, wire_six_strand, wire_spiral"; }

TnCurve TnCurve::user(double M, double K) {
  if (!(M > 0.0) || !(K > 0.0) || !std::isfinite(M) || !std::isfinite(K))
    throw std::invalid_argument("TnCurve::user: M and K must be finite and > 0");
  TnCurve c;
  c.name = "user";
  c.M = M;
  c.log10_K = std::log10(K);
  c.mean_slope = 0.0;
  return c;
}

FatigueResult fatigue_damage(std::span<const double> tension, double duration, double rbs, const TnCurve& curve) {
  if (!(rbs > 0.0)) throw std::invalid_argument("fatigue_damage: the breaking strength must be > 0");
  FatigueResult r;
  r.duration = duration;
  if (tension.empty()) return r;
  const double mean = std::accumulate(tension.begin(), tension.end(), 0.0) / static_cast<double>(tension.size());
  r.mean_ratio = mean / rbs;
  r.K = curve.K(r.mean_ratio);
  for (const Cycle& c : rainflow(tension)) {
    r.cycles += c.count;
    r.damage += c.count * std::pow(c.range / rbs, curve.M);
  }
  r.damage /= r.K;
  r.damage_per_hour = duration > 0.0 ? r.damage * 3600.0 / duration : std::nan("");
  return r;
}

double rayleigh_damage(double sigma, double nu0, double duration, double rbs, double M, double K) {
  return nu0 * duration * std::pow(2.0 * std::sqrt(2.0) * sigma / rbs, M) * boost::math::tgamma(1.0 + 0.5 * M) / K;
}

}  // namespace abreast::post
