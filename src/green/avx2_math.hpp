// ln x and e^{−a} in four AVX2/FMA lanes, for the vectorised Green-function kernels
// (deep_water.cpp, rankine.cpp), and the run-time check that chooses them (also the BEM
// assembly's, bem/assembly.cpp): the same reductions and series as fast_log.hpp's scalar
// logarithm (2 ulp) and deep_water.cpp's e^{−a}. The functions carry target("avx2,fma") and are
// always inlined, so they may only be called from functions compiled for that target, which
// the callers choose at run time (__builtin_cpu_supports); the build stays baseline x86-64.
// Not for 0, subnormals, infinity or NaN (callers guard).
#pragma once

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

namespace abreast::green {

/// Whether this CPU runs AVX2 and FMA (checked once): the vector-lane code paths are taken
/// only then; other CPUs run the scalar ones.
inline bool cpu_has_avx2_fma() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return yes;
#else
  return false;
#endif
}

}  // namespace abreast::green

#if defined(__x86_64__) && defined(__GNUC__)
namespace abreast::green {

#define ABREAST_AVX2 __attribute__((target("avx2,fma"), always_inline)) inline

// x = m 2^e with m ∈ [√½, √2): m and e (as a double) for normal x > 0. The exponent is read
// from the bits of x − √½·2^e shifted by the bias (AVX2 has no 64-bit arithmetic shift):
// eb = e + 1023 ≥ 0.
ABREAST_AVX2 void log_reduce4(__m256d x, __m256d& m, __m256d& e) {
  const __m256i bits = _mm256_castpd_si256(x);
  const __m256i bias = _mm256_set1_epi64x(1023ll << 52);
  const __m256i t = _mm256_add_epi64(_mm256_sub_epi64(bits, _mm256_set1_epi64x(0x3FE6A09E667F3BCDll)), bias);
  const __m256i eb = _mm256_srli_epi64(t, 52);
  m = _mm256_castsi256_pd(_mm256_add_epi64(_mm256_sub_epi64(bits, _mm256_slli_epi64(eb, 52)), bias));
  e = _mm256_sub_pd(_mm256_castsi256_pd(_mm256_or_si256(eb, _mm256_set1_epi64x(0x4330000000000000ll))),
                    _mm256_set1_pd(4503599627370496.0 + 1023.0));
}

// ln(m 2^e) from s = (m − 1)/(m + 1) and e: 2 atanh(s) by its series to s¹⁷ + e ln 2
// (fast_log.hpp's log_of_reduced in lanes).
ABREAST_AVX2 __m256d log_series4(__m256d s, __m256d e) {
  const __m256d s2 = _mm256_mul_pd(s, s);
  __m256d p = _mm256_fmadd_pd(s2, _mm256_set1_pd(1.0 / 17.0), _mm256_set1_pd(1.0 / 15.0));
  p = _mm256_fmadd_pd(p, s2, _mm256_set1_pd(1.0 / 13.0));
  p = _mm256_fmadd_pd(p, s2, _mm256_set1_pd(1.0 / 11.0));
  p = _mm256_fmadd_pd(p, s2, _mm256_set1_pd(1.0 / 9.0));
  p = _mm256_fmadd_pd(p, s2, _mm256_set1_pd(1.0 / 7.0));
  p = _mm256_fmadd_pd(p, s2, _mm256_set1_pd(1.0 / 5.0));
  p = _mm256_fmadd_pd(p, s2, _mm256_set1_pd(1.0 / 3.0));
  p = _mm256_fmadd_pd(p, s2, _mm256_set1_pd(1.0));
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  const __m256d lo = _mm256_fmadd_pd(e, _mm256_set1_pd(kLn2Lo), _mm256_mul_pd(_mm256_add_pd(s, s), p));
  return _mm256_fmadd_pd(e, _mm256_set1_pd(kLn2Hi), lo);
}

// ln x for normal x > 0, as fast_log().
ABREAST_AVX2 __m256d log4(__m256d x) {
  __m256d m, e;
  log_reduce4(x, m, e);
  const __m256d one = _mm256_set1_pd(1.0);
  return log_series4(_mm256_div_pd(_mm256_sub_pd(m, one), _mm256_add_pd(m, one)), e);
}

// ln x, ln y, ln z with one division for the three reductions s = (m − 1)/(m + 1): with
// p = m + 1, 1/(p_x p_y p_z) gives each s by two products (p ∈ [1.7, 2.5]: no overflow).
// Same series as log4; the shared reciprocal changes the result by a few ulp.
ABREAST_AVX2 void log4x3(__m256d x, __m256d y, __m256d z, __m256d& lx, __m256d& ly, __m256d& lz) {
  const __m256d one = _mm256_set1_pd(1.0);
  __m256d mx, ex, my, ey, mz, ez;
  log_reduce4(x, mx, ex);
  log_reduce4(y, my, ey);
  log_reduce4(z, mz, ez);
  const __m256d px = _mm256_add_pd(mx, one), py = _mm256_add_pd(my, one), pz = _mm256_add_pd(mz, one);
  const __m256d pyz = _mm256_mul_pd(py, pz);
  const __m256d q = _mm256_div_pd(one, _mm256_mul_pd(px, pyz));
  lx = log_series4(_mm256_mul_pd(_mm256_sub_pd(mx, one), _mm256_mul_pd(pyz, q)), ex);
  ly = log_series4(_mm256_mul_pd(_mm256_sub_pd(my, one), _mm256_mul_pd(_mm256_mul_pd(px, pz), q)), ey);
  lz = log_series4(_mm256_mul_pd(_mm256_sub_pd(mz, one), _mm256_mul_pd(_mm256_mul_pd(px, py), q)), ez);
}

// e^{−a} for a ≥ 0, as fast_exp_neg(): k = round(−a/ln 2) by the 1.5·2^52 trick, whose low
// bits also give 2^k's exponent field.
ABREAST_AVX2 __m256d exp_neg4(__m256d a) {
  constexpr double kInvLn2 = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  const __m256d round = _mm256_set1_pd(6755399441055744.0);
  const __m256d kd = _mm256_fnmadd_pd(a, _mm256_set1_pd(kInvLn2), round);
  const __m256d k = _mm256_sub_pd(kd, round);
  __m256d f = _mm256_fnmadd_pd(k, _mm256_set1_pd(kLn2Hi), _mm256_sub_pd(_mm256_setzero_pd(), a));
  f = _mm256_fnmadd_pd(k, _mm256_set1_pd(kLn2Lo), f);
  __m256d p = _mm256_fmadd_pd(_mm256_set1_pd(1.0 / 6227020800.0), f, _mm256_set1_pd(1.0 / 479001600.0));
  p = _mm256_fmadd_pd(p, f, _mm256_set1_pd(1.0 / 39916800.0));
  p = _mm256_fmadd_pd(p, f, _mm256_set1_pd(1.0 / 3628800.0));
  p = _mm256_fmadd_pd(p, f, _mm256_set1_pd(1.0 / 362880.0));
  p = _mm256_fmadd_pd(p, f, _mm256_set1_pd(1.0 / 40320.0));
  p = _mm256_fmadd_pd(p, f, _mm256_set1_pd(1.0 / 5040.0));
  p = _mm256_fmadd_pd(p, f, _mm256_set1_pd(1.0 / 720.0));
  p = _mm256_fmadd_pd(p, f, _mm256_set1_pd(1.0 / 120.0));
  p = _mm256_fmadd_pd(p, f, _mm256_set1_pd(1.0 / 24.0));
  p = _mm256_fmadd_pd(p, f, _mm256_set1_pd(1.0 / 6.0));
  p = _mm256_fmadd_pd(p, f, _mm256_set1_pd(0.5));
  p = _mm256_fmadd_pd(p, f, _mm256_set1_pd(1.0));
  p = _mm256_fmadd_pd(p, f, _mm256_set1_pd(1.0));
  const __m256d scale = _mm256_castsi256_pd(
      _mm256_slli_epi64(_mm256_add_epi64(_mm256_castpd_si256(kd), _mm256_set1_epi64x(1023)), 52));
  const __m256d e = _mm256_mul_pd(p, scale);
  return _mm256_and_pd(e, _mm256_cmp_pd(a, _mm256_set1_pd(690.0), _CMP_LE_OQ));
}

#undef ABREAST_AVX2

}  // namespace abreast::green
#endif
