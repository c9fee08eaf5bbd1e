// The Lagrangian kernel's two paths (ice_lagrangian.cpp) must do the same arithmetic: one material
// runs fused cell by cell (in pairs of cells where the patch has no blocked cells), several run in
// passes over each row. A gas split into two identical materials, each with half the volume of
// every cell (same EOS, density, energy and velocity; no momentum or heat exchange, so that
// nothing couples them but the common pressure), is the same flow as the gas alone: the split
// run's materials must follow the single-material run cell by cell, step by step (the same dt).
// Swirl, a pressure blob, gravity and walls give every term of the Lagrangian values (forces,
// p dV work, gravity work, the time-centred levels where the flow expands) a non-zero value;
// 2D, 3D, r-z with the axis, blocked cells (the fused path without pairs), time_centred on and off.
#include "../unit/mpmice_ice_test_gases.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace bcf::mpmice;

struct Problem {
  int dimension = 2;
  int cells = 24;
  Coordinates coordinates = Coordinates::cartesian;
  bool time_centred = true;
  bool blocked = false;
  int steps = 10;
};

struct Fields {
  std::vector<double> pressure;
  std::vector<std::vector<double>> fraction, bulk_density, specific_energy;  // [material][cell]
  std::vector<std::vector<double>> velocity[3];                              // [axis][material][cell]
};

GridGeometry problem_grid(const Problem& p) {
  return test_gases::cube_grid(p.dimension, p.cells, 1.0 / p.cells, p.coordinates);
}

IceSolver make_solver(const Problem& p, std::size_t materials) {
  const GridGeometry grid = problem_grid(p);
  IceOptions options;
  options.time_centred = p.time_centred;
  options.patch_cells = {p.cells / 2, p.cells / 2, p.cells / 2};  // several patches: the ghost exchange too
  options.gravity = {2e4, -3e4, p.dimension == 3 ? 1e4 : 0.0};   // Δu = g Δt ≈ 0.5 m/s a step beside 30 m/s
  if (p.coordinates == Coordinates::axisymmetric) options.boundaries[0] = {BoundaryKind::axis, BoundaryKind::wall};
  std::vector<MaterialSpec> specs;
  for (std::size_t m = 0; m < materials; ++m) specs.push_back(test_gases::gas("air" + std::to_string(m), 1.4));
  if (materials == 2) options.momentum_exchange = {0.0};  // nothing but the pressure couples the halves
  std::vector<std::uint8_t> blocked;
  if (p.blocked) {
    blocked.assign(std::size_t(grid.cell_count()), 0);
    for (int k = 0; k < grid.cells[2]; ++k)
      for (int j = 0; j < grid.cells[1]; ++j)
        for (int i = 0; i < grid.cells[0]; ++i)
          if (grid.centre(0, i) > 0.62 && grid.centre(0, i) < 0.75 && grid.centre(1, j) > 0.2 && grid.centre(1, j) < 0.55)
            blocked[std::size_t(grid.index(i, j, k))] = 1;
  }
  IceSolver solver(grid, std::move(specs), options, blocked);
  InitialState s = test_gases::empty_state(materials, grid.cell_count());
  const double pi = 3.141592653589793;
  const double share = 1.0 / double(materials);  // 1 or 0.5: exact, so ρ_m = ρ / 2 exactly
  for (int k = 0; k < grid.cells[2]; ++k)
    for (int j = 0; j < grid.cells[1]; ++j)
      for (int i = 0; i < grid.cells[0]; ++i) {
        const double x = grid.centre(0, i), y = grid.centre(1, j), z = p.dimension == 3 ? grid.centre(2, k) : 0.5;
        const double cx = p.coordinates == Coordinates::axisymmetric ? 0.0 : 0.4;
        const double r2 = (x - cx) * (x - cx) + (y - 0.45) * (y - 0.45) + (z - 0.5) * (z - 0.5);
        const double pressure = r2 < 0.2 * 0.2 ? 1e6 : 1e5, rho = r2 < 0.2 * 0.2 ? 5.0 : 1.2;
        const auto c = std::size_t(grid.index(i, j, k));
        for (std::size_t m = 0; m < materials; ++m) {
          s.volume_fraction[m][c] = share;
          s.density[m][c] = rho;
          s.specific_energy[m][c] = pressure / (0.4 * rho);
          s.velocity[m][0][c] = 30.0 * std::sin(pi * x) * std::cos(pi * y);
          s.velocity[m][1][c] = -30.0 * std::cos(pi * x) * std::sin(pi * y);
          if (p.dimension == 3) s.velocity[m][2][c] = 10.0 * std::sin(pi * z);
        }
      }
  solver.initialize(s);
  return solver;
}

Fields gather(const IceSolver& solver, std::size_t materials) {
  Fields f;
  solver.gather(CellQuantity::pressure, 0, f.pressure);
  f.fraction.resize(materials);
  f.bulk_density.resize(materials);
  f.specific_energy.resize(materials);
  for (auto& v : f.velocity) v.resize(materials);
  for (std::size_t m = 0; m < materials; ++m) {
    solver.gather(CellQuantity::volume_fraction, int(m), f.fraction[m]);
    solver.gather(CellQuantity::bulk_density, int(m), f.bulk_density[m]);
    solver.gather(CellQuantity::specific_energy, int(m), f.specific_energy[m]);
    const CellQuantity axes[3] = {CellQuantity::velocity_x, CellQuantity::velocity_y, CellQuantity::velocity_z};
    for (int a = 0; a < 3; ++a) solver.gather(axes[a], int(m), f.velocity[a][m]);
  }
  return f;
}

// max |split − single| / max |single| over the cells: `split` scaled by `factor` first.
double relative_difference(const std::vector<double>& single, const std::vector<double>& split, double factor) {
  double scale = 0.0, worst = 0.0;
  for (std::size_t c = 0; c < single.size(); ++c) {
    scale = std::max(scale, std::abs(single[c]));
    worst = std::max(worst, std::abs(factor * split[c] - single[c]));
  }
  return scale > 0.0 ? worst / scale : worst;
}

// The largest relative difference of the split run from the single run over the steps.
double worst_split_difference(const Problem& p) {
  IceSolver single = make_solver(p, 1), split = make_solver(p, 2);
  double worst = 0.0;
  for (int n = 0; n < p.steps; ++n) {
    const double dt = single.stable_time_step();
    single.advance(dt);
    split.advance(dt);
    const Fields a = gather(single, 1), b = gather(split, 2);
    worst = std::max(worst, relative_difference(a.pressure, b.pressure, 1.0));
    for (std::size_t m = 0; m < 2; ++m) {
      worst = std::max(worst, relative_difference(a.bulk_density[0], b.bulk_density[m], 2.0));
      worst = std::max(worst, relative_difference(a.specific_energy[0], b.specific_energy[m], 1.0));
      worst = std::max(worst, relative_difference(a.fraction[0], b.fraction[m], 2.0));
      for (int axis = 0; axis < p.dimension; ++axis)
        worst = std::max(worst, relative_difference(a.velocity[axis][0], b.velocity[axis][m], 1.0));
    }
  }
  std::printf("worst relative difference of the split run: %.3g\n", worst);
  return worst;
}

// Tolerance: the split run differs from the single run only by its pressure equilibration (a
// Newton solve to |Σθ − 1| <= 1e-12 against the single material's direct EOS call) and the round-off
// of the exchange pass: measured 1.0e-12 in every problem here, the fractions' 2θ − 1 at the
// equilibration's tolerance. A term evaluated differently in one path shows at the size of the
// term: the gravity work dt·g·(mu) left out of the one-material path only (tried) moves the
// fields by 4.0e-3 to 4.7e-3 relative in all five problems. 1e-10 sits 100 times above the
// round-off and far below any such term.
constexpr double split_tolerance = 1e-10;

TEST(MpmiceIcePaths, SplitGasMatchesSingle2D) { EXPECT_LT(worst_split_difference({}), split_tolerance); }

TEST(MpmiceIcePaths, SplitGasMatchesSingle2DUintahLevels) {
  Problem p;
  p.time_centred = false;
  EXPECT_LT(worst_split_difference(p), split_tolerance);
}

TEST(MpmiceIcePaths, SplitGasMatchesSingleAxisymmetric) {
  Problem p;
  p.coordinates = Coordinates::axisymmetric;
  EXPECT_LT(worst_split_difference(p), split_tolerance);
}

TEST(MpmiceIcePaths, SplitGasMatchesSingleBlocked) {
  Problem p;
  p.blocked = true;
  EXPECT_LT(worst_split_difference(p), split_tolerance);
}

TEST(MpmiceIcePaths, SplitGasMatchesSingle3D) {
  Problem p;
  p.dimension = 3;
  p.cells = 12;
  p.steps = 6;
  EXPECT_LT(worst_split_difference(p), split_tolerance);
}

}  // namespace
