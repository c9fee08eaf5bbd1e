// Conservation of the ICE step in a closed periodic box: three materials (two ideal gases of
// different γ and a stiffened gas) in blobs with different velocities, exchanging momentum and
// heat, on several patches. The continuous equations conserve the mass of each material, the
// total momentum and the total energy exactly; the discrete step is built so that every face flux
// and every exchange term cancels in pairs (ice_step.cpp), so only floating-point round-off may
// change the totals.
//
// Tolerance: 1e-12 relative after 100 steps. Each step adds round-off of order ε ≈ 1.1e-16 per
// operation to each cell total; summed over the ~1e3–1e4 cells with random signs over 100 steps
// this is a few 1e-14 relative, so 1e-12 leaves a wide margin while any non-conservative term
// (a flux used with different values on the two sides of a face, an exchange that is not
// antisymmetric, the plain internal-energy ICE form) gives errors of 1e-6 or more here.
#include "../unit/mpmice_ice_test_gases.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace bcf::mpmice;

struct Scale {
  double mass = 0, momentum = 0, energy = 0;
};

// time_centred: IceOptions::time_centred (t^{n+1/2} face velocities and forces between expanding cells).
void run_box(int dimension, int cells, int patch, int order, bool corner_transport = true, bool time_centred = false) {
  const GridGeometry grid = test_gases::cube_grid(dimension, cells, 1.0 / cells);
  IceOptions options;
  options.advection_order = order;
  options.corner_transport = corner_transport;  // 2D: corner pieces cross patch corners too
  options.time_centred = time_centred;
  options.cfl = 0.4;
  for (auto& b : options.boundaries) b = {BoundaryKind::periodic, BoundaryKind::periodic};
  options.patch_cells = {patch, patch, patch};
  options.threads = 2;
  // K: air–helium locked (1e15, Uintah's default), finite drag to the liquid-like material.
  options.momentum_exchange = {1e15, 1e3, 5e2};
  options.heat_exchange = {1e4, 1e3, 1e3};
  std::vector<MaterialSpec> materials = {test_gases::gas("air", 1.4, 0.0, 717.5), test_gases::gas("helium", 1.667, 0.0, 3116.0),
                                         test_gases::gas("stiff", 3.0, 2e5, 1500.0)};
  IceSolver solver(grid, materials, options);
  ASSERT_GT(solver.patch_count(), 1u);
  InitialState s = test_gases::empty_state(3, grid.cell_count());
  const double p0 = 1e5;
  for (int k = 0; k < grid.cells[2]; ++k)
    for (int j = 0; j < grid.cells[1]; ++j)
      for (int i = 0; i < grid.cells[0]; ++i) {
        const std::size_t c = std::size_t(grid.index(i, j, k));
        const double x = grid.centre(0, i), y = dimension > 1 ? grid.centre(1, j) : 0.5, z = dimension > 2 ? grid.centre(2, k) : 0.5;
        const double r1 = std::hypot(x - 0.3, y - 0.4, z - 0.5), r2 = std::hypot(x - 0.7, y - 0.6, z - 0.45);
        // Helium: a sharp disc (absent outside it); stiff material: a smooth blob everywhere.
        const double helium = r1 < 0.2 ? 0.8 : 0.0;
        const double stiff = 0.05 + 0.5 * std::exp(-std::pow(r2 / 0.15, 2));
        const double air = 1.0 - helium - stiff;
        const double theta[3] = {air, helium, stiff};
        const double rho[3] = {1.2, 0.17, 1000.0};
        const double p = p0 * (1.0 + 0.5 * std::exp(-std::pow(r1 / 0.1, 2)));  // a pressure pulse (not in equilibrium)
        const double gam[3] = {1.4, 1.667, 3.0}, pinf[3] = {0.0, 0.0, 2e5};
        for (std::size_t m = 0; m < 3; ++m) {
          s.volume_fraction[m][c] = theta[m];
          s.density[m][c] = rho[m];
          s.specific_energy[m][c] = (p + gam[m] * pinf[m]) / ((gam[m] - 1.0) * rho[m]);
          s.velocity[m][0][c] = 40.0 + 30.0 * double(m) + 20.0 * std::sin(6.283185307179586 * y);
          if (dimension > 1) s.velocity[m][1][c] = -25.0 + 10.0 * double(m);
          if (dimension > 2) s.velocity[m][2][c] = 15.0 * std::cos(6.283185307179586 * x);
        }
      }
  solver.initialize(s);
  const IceTotals before = solver.totals();
  const double energy_before = before.internal_energy + before.kinetic_energy;
  // Momentum scale: Σ m |u| (the total momentum itself could be small by cancellation).
  double momentum_scale = 0.0;
  {
    for (std::size_t m = 0; m < 3; ++m) {
      std::vector<double> rho, u[3];
      solver.gather(CellQuantity::bulk_density, int(m), rho);
      solver.gather(CellQuantity::velocity_x, int(m), u[0]);
      solver.gather(CellQuantity::velocity_y, int(m), u[1]);
      solver.gather(CellQuantity::velocity_z, int(m), u[2]);
      const double volume = grid.cell_volume(0);
      for (std::size_t c = 0; c < rho.size(); ++c) momentum_scale += rho[c] * volume * std::sqrt(u[0][c] * u[0][c] + u[1][c] * u[1][c] + u[2][c] * u[2][c]);
    }
  }
  for (int n = 0; n < 100; ++n) solver.advance(solver.stable_time_step());
  const IceTotals after = solver.totals();
  const double energy_after = after.internal_energy + after.kinetic_energy;
  double worst_mass = 0.0, worst_momentum = 0.0;
  for (std::size_t m = 0; m < 3; ++m) worst_mass = std::max(worst_mass, std::abs(after.mass[m] - before.mass[m]) / before.mass[m]);
  for (int a = 0; a < 3; ++a)
    worst_momentum = std::max(worst_momentum, std::abs(after.momentum[std::size_t(a)] - before.momentum[std::size_t(a)]) / momentum_scale);
  const double energy_error = std::abs(energy_after - energy_before) / energy_before;
  // The kinetic energy must really have changed (exchange and pressure work act; measured about
  // 6e-4 to 3e-3, against round-off of 1e-15): otherwise the test would not exercise the energy
  // bookkeeping.
  const double kinetic_change = std::abs(after.kinetic_energy - before.kinetic_energy) / before.kinetic_energy;
  std::printf("%dD %d^%d cells, %zu patches, order %d, t = %.3e s: mass %.2e, momentum %.2e, total energy %.2e "
              "(kinetic energy changed by %.2e, internal %.3e -> %.3e J)\n",
              dimension, cells, dimension, solver.patch_count(), order, solver.time(), worst_mass, worst_momentum, energy_error,
              kinetic_change, before.internal_energy, after.internal_energy);
  EXPECT_LT(worst_mass, 1e-12);
  EXPECT_LT(worst_momentum, 1e-12);
  EXPECT_LT(energy_error, 1e-12);
  EXPECT_GT(kinetic_change, 1e-5);
  // Volume fractions stay bounded (each in [0, 1], as equilibrated: bound 1e-12 for round-off).
  double lowest = 1.0, highest = 0.0;
  for (std::size_t m = 0; m < 3; ++m) {
    std::vector<double> theta;
    solver.gather(CellQuantity::volume_fraction, int(m), theta);
    for (double t : theta) lowest = std::min(lowest, t), highest = std::max(highest, t);
  }
  EXPECT_GE(lowest, -1e-12);
  EXPECT_LE(highest, 1.0 + 1e-12);
}

TEST(MpmiceIceConservation, PeriodicBox2DThreeMaterialsSecondOrder) { run_box(2, 32, 16, 2); }
TEST(MpmiceIceConservation, PeriodicBox2DThreeMaterialsFirstOrder) { run_box(2, 32, 12, 1); }
TEST(MpmiceIceConservation, PeriodicBox2DThreeMaterialsFaceNormalFluxes) { run_box(2, 32, 16, 2, false); }
TEST(MpmiceIceConservation, PeriodicBox3DThreeMaterials) { run_box(3, 12, 6, 2); }
// The time-centred Lagrangian phase keeps the same round-off conservation: the face work is still
// one number per face, whichever time level the face takes, and the choice is made alike on both
// sides of a patch boundary.
TEST(MpmiceIceConservation, PeriodicBox2DThreeMaterialsTimeCentred) { run_box(2, 32, 16, 2, false, true); }
TEST(MpmiceIceConservation, PeriodicBox3DThreeMaterialsTimeCentred) { run_box(3, 12, 6, 2, false, true); }

}  // namespace
