#pragma once
// Two doubles in one SSE2 register (GCC/Clang vector extensions), for the kernels that compute two
// adjacent faces or cells at once: each lane does exactly the scalar IEEE operations, comparisons
// give lane masks and `mask ? x : y` selects, so a paired loop is bitwise its scalar form. Shared
// by the advection (ice_advect.cpp) and the Lagrangian phase (ice_lagrangian.cpp).
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace bcf::mpmice {

using Pair = double __attribute__((vector_size(16)));
using PairMask = std::int64_t __attribute__((vector_size(16)));

// Unaligned loads and stores through a vector-of-double type of alignment 8, which may alias
// doubles only: a memcpy store counts as a write to any object, after which GCC reloads every
// array pointer of a kernel from memory (the Lagrangian kernel's share of a 2D step, perf: 28.5-34.3 %
// with memcpy stores, 23.7-25.7 % with these).
using UnalignedPair = double __attribute__((vector_size(16), aligned(8)));

inline Pair load_pair(const double* p) { return *reinterpret_cast<const UnalignedPair*>(p); }

inline void store_pair(double* p, Pair v) { *reinterpret_cast<UnalignedPair*>(p) = v; }

// std::sqrt lane by lane (IEEE square root, correctly rounded either way).
inline Pair sqrt_pair(Pair x) {
#if defined(__SSE2__)
  return __builtin_ia32_sqrtpd(x);
#else
  return Pair{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}

// Either lane set.
inline bool any_lane(PairMask m) { return (m[0] | m[1]) != 0; }

inline Pair abs_pair(Pair x) {  // std::abs: the sign bit cleared
  PairMask bits;
  std::memcpy(&bits, &x, sizeof x);
  bits &= PairMask{INT64_MAX, INT64_MAX};
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

// limited_difference() lane by lane: the same operations, its branches as selects
// (std::min(x, y) is y < x ? y : x).
inline Pair limited_difference_pair(Pair a, Pair b) {
  const Pair zero = {0.0, 0.0};
  const Pair c = abs_pair(0.5 * (a + b)), abs_a = abs_pair(a), abs_b = abs_pair(b);
  const Pair smaller = abs_b < abs_a ? abs_b : abs_a;
  const Pair twice = 2.0 * smaller;
  const Pair m = twice < c ? twice : c;
  // a > 0 ? m : -m as a sign flip where a is not positive (negation flips the sign bit, whatever m
  // is): one mask operation instead of a select between m and -m.
  const PairMask flip = ~(a > zero) & PairMask{INT64_MIN, INT64_MIN};
  const Pair signed_m = std::bit_cast<Pair>(std::bit_cast<PairMask>(m) ^ flip);
  return a * b <= zero ? zero : signed_m;
}

// Both lanes of a pair set to x.
inline Pair splat_pair(double x) { return Pair{x, x}; }

// std::isfinite lane by lane: |x| <= DBL_MAX (the compiler's __DBL_MAX__) is false for ±inf and NaN.
inline PairMask finite_pair(Pair x) { return abs_pair(x) <= splat_pair(__DBL_MAX__); }

// Whether every lane of a mask is set (a comparison's lanes are all ones or all zeros).
inline bool all_lanes(PairMask m) { return (m[0] & m[1]) != 0; }

}  // namespace bcf::mpmice
