// Four-double lanes for the per-step kernels of the time domain (the state-space memory's
// modes, state_space.cpp; the wave sums' phasors and weights, hydro_forces.cpp): GCC vector
// extensions, so one kernel body compiles twice, for AVX2 + FMA (ymm registers, fused
// multiply-add) and for baseline x86-64 (two SSE2 halves per lane operation). A kernel is an
// always-inlined body taking pointers only, instantiated by ABREAST_LANES_DISPATCH into a
// target("avx2,fma") function and a baseline one; the caller picks the first when the CPU
// has AVX2 and FMA (green::cpu_has_avx2_fma, checked once), as the Green-function kernels
// do. The two differ only by rounding (a fused a·b + c rounds once), and a run uses one of
// them throughout, so a checkpoint continues bit for bit on the same machine.
// Loads and stores go through memcpy (unaligned vmovupd / movupd).
// Internal to src/timedomain (not installed). Depends on: green/avx2_math.hpp (the CPU check).
#pragma once

#include <cstring>

#include "green/avx2_math.hpp"

// The lane type's ABI note (a 32-byte vector passed without AVX) does not apply: every lane
// function is inlined into its kernel. Off for the rest of the including .cpp (GCC reports it
// where the kernels use the lanes).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace abreast::timedomain::lanes {

using v4d = double __attribute__((vector_size(32)));

__attribute__((always_inline)) inline v4d load(const double* p) {
  v4d v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
__attribute__((always_inline)) inline void store(double* p, const v4d& v) { std::memcpy(p, &v, sizeof v); }
__attribute__((always_inline)) inline v4d broadcast(double x) { return v4d{x, x, x, x}; }
__attribute__((always_inline)) inline double sum(const v4d& v) { return (v[0] + v[1]) + (v[2] + v[3]); }

inline bool avx2() { return green::cpu_has_avx2_fma(); }

}  // namespace abreast::timedomain::lanes

// Defines NAME(args) that runs BODY (an always_inline function of the same arguments)
// compiled for AVX2 + FMA when the CPU has them, else for baseline x86-64 (other
// architectures: the baseline body only).
#if defined(__x86_64__) && defined(__GNUC__)
#define ABREAST_LANES_DISPATCH(NAME, BODY, PARAMS, ARGS)                              \
  __attribute__((target("avx2,fma"))) inline void NAME##_avx2 PARAMS { BODY ARGS; } \
  inline void NAME##_baseline PARAMS { BODY ARGS; }                                 \
  inline void NAME PARAMS {                                                         \
    if (::abreast::timedomain::lanes::avx2())                                       \
      NAME##_avx2 ARGS;                                                             \
    else                                                                            \
      NAME##_baseline ARGS;                                                         \
  }
#else
#define ABREAST_LANES_DISPATCH(NAME, BODY, PARAMS, ARGS) \
  inline void NAME PARAMS { BODY ARGS; }
#endif
