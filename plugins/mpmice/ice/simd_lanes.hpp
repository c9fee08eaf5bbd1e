#pragma once
// One code for a pair of adjacent faces or cells (simd_pair.hpp's Pair) and for the odd one at a
// row's end (double): the kernels that use it (face velocities and pressure increment in
// ice_step.cpp, centring weights in ice_centring.cpp) are templates on the lane type T, so both
// widths do exactly the same IEEE operations. Comparisons give bool or PairMask; `mask ? x : y`
// selects in both.
#include "ice/simd_pair.hpp"

#include <cstdint>
#include <type_traits>

namespace bcf::mpmice {

template <class T>
inline T load_lanes(const double* p) {
  if constexpr (std::is_same_v<T, Pair>) return load_pair(p);
  else return *p;
}

inline void store_lanes(double* p, double v) { *p = v; }
inline void store_lanes(double* p, Pair v) { store_pair(p, v); }

template <class T>
inline T splat(double x) {
  if constexpr (std::is_same_v<T, Pair>) return Pair{x, x};
  else return x;
}

inline bool any_lane(bool b) { return b; }  // simd_pair.hpp has the PairMask form

}  // namespace bcf::mpmice
