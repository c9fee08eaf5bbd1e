#pragma once
// The slope limiters of the second-order reconstruction, shared by the face volume fractions
// (ice_step.cpp) and the advection (ice_advect.hpp, ice_advect_corners.cpp).
#include <algorithm>
#include <cmath>

namespace bcf::mpmice {

// The monotonized-central limited difference across a cell from its two one-sided differences a
// and b (van Leer, JCP 23:276, 1977): minmod((a + b)/2, 2a, 2b). |result| <= 2 min(|a|, |b|), so
// the value at a half-cell offset stays within the neighbours' range.
inline double limited_difference(double a, double b) {
  if (a * b <= 0.0) return 0.0;
  const double c = 0.5 * (a + b);
  const double m = std::min(std::abs(c), 2.0 * std::min(std::abs(a), std::abs(b)));
  return a > 0.0 ? m : -m;
}

// The minmod limited difference (Roe 1986; LeVeque 2002 §6.11): the smaller one-sided difference
// when both have the same sign, else 0. With offsets of at most half a cell on two axes at once,
// q + ½ minmod_x + ½ minmod_y stays within the range of the cell and its four neighbours (each
// term is at most half the way to the neighbour it points to), which the monotonized-central
// slope (up to the full way on each axis) does not guarantee.
inline double minmod_difference(double a, double b) {
  if (a * b <= 0.0) return 0.0;
  return a > 0.0 ? std::min(a, b) : std::max(a, b);
}

}  // namespace bcf::mpmice
