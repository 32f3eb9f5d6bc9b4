// Narrow-band Gaussian records for the post-processing tests: the random-phase synthesis of
// src/waves (waves::WaveComponents, random frequency in each bin) of a flat spectrum S0 on
// [ω_lo, ω_hi], sampled at (0, 0) every dt over [0, T]. Its moments are exact:
//   m_n = S0 (ω_hi^{n+1} − ω_lo^{n+1}) / (n + 1),  σ² = m0,  ν0 = √(m2/m0) / (2π)  (Rice).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "waves/spectrum.hpp"
#include "waves/synthesis.hpp"

namespace abreast::test {

struct NarrowBand {
  double lo, hi, s0;
  double moment(int n) const { return s0 * (std::pow(hi, n + 1) - std::pow(lo, n + 1)) / (n + 1); }
  double sigma() const { return std::sqrt(moment(0)); }
  double nu0() const { return std::sqrt(moment(2) / moment(0)) / (2.0 * std::numbers::pi); }
  /// One record: samples at t = 0, dt, …, T (and their times in `t`).
  std::vector<double> record(int components, std::uint64_t seed, double dt, double duration, std::vector<double>& t) const {
    const waves::TabulatedSpectrum s({lo, hi}, {s0, s0});
    const auto c = waves::WaveComponents::from_spectrum(s, {lo, hi}, components, 0.0, seed);
    const long n = std::lround(duration / dt);
    std::vector<double> x(static_cast<std::size_t>(n + 1));
    t.resize(x.size());
    for (long i = 0; i <= n; ++i) {
      t[static_cast<std::size_t>(i)] = i * dt;
      x[static_cast<std::size_t>(i)] = c.elevation(0.0, 0.0, i * dt);
    }
    return x;
  }
};

}  // namespace abreast::test
