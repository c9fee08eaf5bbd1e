#pragma once
// What the two advection paths share (ice_step.cpp step 7): the donor slab of a face, i.e. the
// upwind cell's values at the centre of the slab A_f |u_f| Δt that crosses the face in Δt, and
// the fluxes that slab carries. ice_advect.cpp sweeps the face-normal slabs (1D, 3D, 2D by
// default); ice_advect_corners.cpp adds the corner pieces of 2D corner transport and falls back on
// the same slab wherever a face has none.
#include "ice/ice_storage.hpp"
#include "ice/limiter.hpp"

#include <cmath>
#include <cstdint>

namespace bcf::mpmice {

// A cell's ρ and the specific values carried with its mass (e without the kinetic part), or
// differences of them.
template <int Dim>
struct CellValues {
  double rho, e, v;
  double u[Dim];
};

// The Lagrangian ρ and specific values of one material (the advection's input, ghosts filled).
template <int Dim>
struct LagrangianValues {
  const double* rho;
  const double* esp;
  const double* vsp;
  const double* vel[Dim];
};

// What crosses a face towards +axis: mass, total energy, m v and momentum.
template <int Dim>
struct FaceFlux {
  double mass, energy, volume, momentum[Dim];
};

// The slab of face f (cells f - s and f along the axis of stride s) with face velocity uf and donor
// d (f - s for uf > 0, else f): first order the donor's values; second order those values plus
// the monotonized-central limited differences along the normal (returned in `slope`, zero where
// not reconstructed) times the offset of the slab's centre, ±(1 − |uf| Δt/Δx)/2 cells. Not
// across a blocked cell (Blocked: the patch has some, so their flags are read); specific values
// only between cells that hold the material.
template <int Dim, bool SecondOrder, bool Blocked>
[[gnu::always_inline]] inline CellValues<Dim> donor_slab(const LagrangianValues<Dim>& q, const std::uint8_t* blocked, std::int64_t d,
                                                         std::int64_t s, double uf, double dt, double dx, CellValues<Dim>& slope) {
  const double rd = q.rho[d];
  CellValues<Dim> slab{rd, q.esp[d], q.vsp[d], {}};
  slope = CellValues<Dim>{0.0, 0.0, 0.0, {}};
  for (int b = 0; b < Dim; ++b) slab.u[b] = q.vel[b][d];
  if constexpr (SecondOrder) {
    if (!Blocked || (!blocked[d - s] && !blocked[d + s])) {
      const double offset = 0.5 * (1.0 - std::abs(uf) * dt / dx) * (uf > 0.0 ? 1.0 : -1.0);
      const double r_lo = q.rho[d - s], r_hi = q.rho[d + s];
      slope.rho = limited_difference(rd - r_lo, r_hi - rd);
      slab.rho += offset * slope.rho;
      if (r_lo > 0.0 && r_hi > 0.0) {
        slope.e = limited_difference(q.esp[d] - q.esp[d - s], q.esp[d + s] - q.esp[d]);
        slope.v = limited_difference(q.vsp[d] - q.vsp[d - s], q.vsp[d + s] - q.vsp[d]);
        slab.e += offset * slope.e;
        slab.v += offset * slope.v;
        for (int b = 0; b < Dim; ++b) {
          slope.u[b] = limited_difference(q.vel[b][d] - q.vel[b][d - s], q.vel[b][d + s] - q.vel[b][d]);
          slab.u[b] += offset * slope.u[b];
        }
      }
    }
  }
  return slab;
}

// The fluxes of a slab through a face of area `area`: mass F = ρ A u_f Δt and F (e + |u|²/2),
// F v, F u (compatible fluxes: VanderHeyden & Kashiwa 1998).
template <int Dim>
[[gnu::always_inline]] inline void slab_flux(const CellValues<Dim>& slab, double area, double uf, double dt, FaceFlux<Dim>& out) {
  double k_slab = 0.0;
  for (int b = 0; b < Dim; ++b) k_slab += slab.u[b] * slab.u[b];
  const double e_slab = slab.e + 0.5 * k_slab;
  const double flux = slab.rho * area * uf * dt;  // mass moving towards +axis
  out.mass = flux;
  out.energy = flux * e_slab;
  out.volume = flux * slab.v;
  for (int b = 0; b < Dim; ++b) out.momentum[b] = flux * slab.u[b];
}

// The 2D advection with corner transport of every material of a patch (ice_advect_corners.cpp).
void advect_corner_transport(const IceSolver::Impl& s, PatchData& patch, double dt);

}  // namespace bcf::mpmice
