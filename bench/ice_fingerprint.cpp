// ice_fingerprint: a hash of the ICE solver's complete state after a few steps of 26 small
// problems, one line per problem, so that two builds (compiler flags, a refactoring, a kernel
// rewritten for speed) can be shown to compute bitwise the same thing:
//   diff <(build/release/bin/ice_fingerprint) <(other-build/bin/ice_fingerprint)
// A changed hash says only that something changed; the tests say whether it is still right.
//
// Each problem is a blob (radius 0.15 m, 100 bar, 12 kg/m³) in air (1 bar, 1.2 kg/m³) under a
// Taylor-Green-like vortex with a per-material drift, so that every face carries flow and the
// materials' velocities differ (exchange at work), on the paths the solver specialises: 1-3
// dimensions' kernels (2D and 3D here), 1-3 ideal gases (absent ones as 1e-6 volume traces),
// first and second order, corner transport on and off, walls, outflow, periodic, the r-z axis,
// blocked cells (a rigid box), time-centred Lagrangian phase on (the default) and off. Patches of
// 16² or 8³ cells, so that every problem crosses patch boundaries. The hash (FNV-1a, 64 bit)
// covers each step's stable time step, the saved state (every array of every patch, ghosts
// included: IceSolver::save_state) and the energy floor's totals; a problem that throws prints
// its error instead.
#include "eos/ideal_gas.hpp"
#include "ice/ice_solver.hpp"

#include <bcf/sdk/parameters.hpp>
#include <bcf/sdk/state.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace bcf::mpmice;

struct Gas {
  const char* name;
  double gamma;
  double cv;  // [J/(kg K)]
};
// Air (γ 1.4), a products-like gas (γ 1.3), a monatomic gas (γ 5/3, helium's R = 2077 J/(kg K)):
// the values only need to differ (as in bench/ice_bench.cpp).
constexpr std::array<Gas, 3> kGases{{{"air", 1.4, 287.05 / 0.4}, {"products", 1.3, 287.05 / 0.3}, {"helium", 5.0 / 3.0, 2077.0 / (2.0 / 3.0)}}};

std::shared_ptr<IdealGas> ideal_gas(const Gas& gas) {
  auto eos = std::make_shared<IdealGas>();
  bcf::ParameterSet p;
  p.set("gamma", gas.gamma);
  p.set("cv", gas.cv);
  p.set("reference_density", 1.2);
  eos->configure(p);
  return eos;
}

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull, kFnvPrime = 1099511628211ull;

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * kFnvPrime;
  return hash;
}

struct Problem {
  const char* name;
  int dimension, cells, materials, order;
  bool corner_transport, axisymmetric, outflow, blocked, periodic, time_centred;
  int steps;
};

// The grid: `cells` along x (and z), 3/4 of it along y, in a unit box.
GridGeometry grid_of(const Problem& problem) {
  GridGeometry grid;
  grid.dimension = problem.dimension;
  if (problem.axisymmetric) grid.coordinates = Coordinates::axisymmetric;
  for (int a = 0; a < 3; ++a) {
    const bool used = a < problem.dimension;
    grid.cells[a] = used ? (a == 1 ? problem.cells * 3 / 4 : problem.cells) : 1;
    grid.spacing[a] = used ? 1.0 / problem.cells : 1.0;
  }
  return grid;
}

IceOptions options_of(const Problem& problem) {
  IceOptions options;
  options.threads = 1;
  options.advection_order = problem.order;
  options.corner_transport = problem.corner_transport;
  options.time_centred = problem.time_centred;
  options.patch_cells = problem.dimension == 2 ? std::array<int, 3>{16, 16, 1} : std::array<int, 3>{8, 8, 8};
  for (std::size_t a = 0; a < 3; ++a) {
    if (problem.outflow) options.boundaries[a][1] = BoundaryKind::outflow;
    if (problem.periodic && a == 1) options.boundaries[a] = {BoundaryKind::periodic, BoundaryKind::periodic};
  }
  if (problem.axisymmetric) options.boundaries[0][0] = BoundaryKind::axis;
  return options;
}

// A rigid box (0.62-0.72 m by 0.2-0.55 m, through z) in the blast's way.
std::vector<std::uint8_t> blocked_cells(const Problem& problem, const GridGeometry& grid) {
  if (!problem.blocked) return {};
  std::vector<std::uint8_t> blocked(std::size_t(grid.cell_count()), 0);
  for (int k = 0; k < grid.cells[2]; ++k)
    for (int j = 0; j < grid.cells[1]; ++j)
      for (int i = 0; i < grid.cells[0]; ++i) {
        const double x = grid.centre(0, i), y = grid.centre(1, j);
        if (x > 0.62 && x < 0.72 && y > 0.2 && y < 0.55) blocked[std::size_t(grid.index(i, j, k))] = 1;
      }
  return blocked;
}

// The blob (owned by material 1, or 1 and 2 split at its equator) in material 0's air.
InitialState initial_state(const Problem& problem, const GridGeometry& grid) {
  const auto cells = std::size_t(grid.cell_count());
  const auto materials = std::size_t(problem.materials);
  InitialState state;
  state.volume_fraction.assign(materials, std::vector<double>(cells));
  state.density.assign(materials, std::vector<double>(cells));
  state.specific_energy.assign(materials, std::vector<double>(cells));
  state.velocity.resize(materials);
  for (auto& velocity : state.velocity)
    for (int a = 0; a < problem.dimension; ++a) velocity[std::size_t(a)].assign(cells, 0.0);
  const double trace = problem.materials > 1 ? 1e-6 : 0.0;
  const double cx = problem.axisymmetric ? 0.0 : 0.45, cy = 0.4, cz = 0.5;
  const double pi = std::numbers::pi;
  for (int k = 0; k < grid.cells[2]; ++k)
    for (int j = 0; j < grid.cells[1]; ++j)
      for (int i = 0; i < grid.cells[0]; ++i) {
        const double x = grid.centre(0, i), y = grid.centre(1, j);
        const double dx = x - cx, dy = y - cy, dz = problem.dimension == 3 ? grid.centre(2, k) - cz : 0.0;
        const bool blob = dx * dx + dy * dy + dz * dz < 0.15 * 0.15;
        const int owner = !blob || problem.materials == 1 ? 0 : problem.materials == 2 || dy >= 0.0 ? 1 : 2;
        const double pressure = blob ? 1e7 : 1e5, density = blob ? 12.0 : 1.2;
        const auto c = std::size_t(grid.index(i, j, k));
        for (std::size_t m = 0; m < materials; ++m) {
          state.volume_fraction[m][c] = int(m) == owner ? 1.0 - double(problem.materials - 1) * trace : trace;
          state.density[m][c] = density;
          state.specific_energy[m][c] = pressure / ((kGases[m].gamma - 1.0) * density);
          state.velocity[m][0][c] = 30.0 * std::sin(pi * x) * std::cos(pi * y);
          state.velocity[m][1][c] = -30.0 * std::cos(pi * x) * std::sin(pi * y) + 15.0 * double(m);
          if (problem.dimension == 3) state.velocity[m][2][c] = 10.0 * std::sin(pi * grid.centre(2, k));
        }
      }
  return state;
}

void fingerprint(const Problem& problem) {
  const GridGeometry grid = grid_of(problem);
  std::vector<MaterialSpec> specs;
  for (int m = 0; m < problem.materials; ++m) {
    const Gas& gas = kGases[std::size_t(m)];
    specs.push_back({gas.name, ideal_gas(gas), gas.cv});
  }
  std::uint64_t hash = kFnvOffset;
  std::string status = "ok";
  try {
    IceSolver solver(grid, std::move(specs), options_of(problem), blocked_cells(problem, grid));
    solver.initialize(initial_state(problem, grid));
    for (int step = 0; step < problem.steps; ++step) {
      const double dt = solver.stable_time_step();
      hash = fnv1a(&dt, sizeof dt, hash);
      solver.advance(dt);
    }
    bcf::StateWriter writer;
    solver.save_state(writer);
    hash = fnv1a(writer.bytes().data(), writer.bytes().size(), hash);
    const auto floors = solver.floor_totals();
    hash = fnv1a(&floors.energy, sizeof floors.energy, hash);
    hash = fnv1a(&floors.events, sizeof floors.events, hash);
  } catch (const std::exception& error) {
    status = error.what();
  }
  std::printf("%-30s %016llx %s\n", problem.name, static_cast<unsigned long long>(hash), status.c_str());
}

}  // namespace

int main() {
  // name, dimension, cells, materials, order, corner transport, r-z, outflow, blocked, periodic,
  // time-centred, steps
  const Problem problems[] = {
      {"2d1_walls", 2, 48, 1, 2, false, false, false, false, false, true, 40},
      {"2d1_walls_corners", 2, 48, 1, 2, true, false, false, false, false, true, 40},
      {"2d1_order1", 2, 48, 1, 1, false, false, false, false, false, true, 30},
      {"2d1_order1_corners", 2, 48, 1, 1, true, false, false, false, false, true, 30},
      {"2d1_blocked_outflow", 2, 48, 1, 2, false, false, true, true, false, true, 40},
      {"2d1_blocked_outflow_corners", 2, 48, 1, 2, true, false, true, true, false, true, 40},
      {"2d1_periodic", 2, 48, 1, 2, false, false, false, false, true, true, 30},
      {"2d3_walls", 2, 48, 3, 2, false, false, false, false, false, true, 30},
      {"2d3_walls_corners", 2, 48, 3, 2, true, false, false, false, false, true, 30},
      {"2d3_blocked_outflow", 2, 48, 3, 2, false, false, true, true, false, true, 30},
      {"2d3_blocked_outflow_corners", 2, 48, 3, 2, true, false, true, true, false, true, 30},
      {"2d2_order1", 2, 40, 2, 1, false, false, false, false, false, true, 20},
      {"rz1_axis_outflow_blocked", 2, 48, 1, 2, false, true, true, true, false, true, 40},
      {"rz1_axis_corners", 2, 48, 1, 2, true, true, true, true, false, true, 40},
      {"rz3_axis_outflow_blocked", 2, 48, 3, 2, false, true, true, true, false, true, 30},
      {"rz3_axis_corners", 2, 48, 3, 2, true, true, true, true, false, true, 30},
      {"3d1_walls", 3, 20, 1, 2, false, false, false, false, false, true, 20},
      {"3d1_blocked_outflow", 3, 20, 1, 2, false, false, true, true, false, true, 20},
      {"3d1_order1", 3, 16, 1, 1, false, false, false, false, false, true, 15},
      {"3d3_walls", 3, 16, 3, 2, false, false, false, false, false, true, 15},
      {"3d3_blocked_outflow", 3, 16, 3, 2, false, false, true, true, false, true, 15},
      {"3d2_periodic", 3, 16, 2, 2, false, false, false, false, true, true, 15},
      // Uintah's time levels (time_centred off).
      {"2d1_blocked_outflow_uintah", 2, 48, 1, 2, false, false, true, true, false, false, 40},
      {"2d3_walls_uintah", 2, 48, 3, 2, false, false, false, false, false, false, 30},
      {"rz3_axis_outflow_uintah", 2, 48, 3, 2, false, true, true, true, false, false, 30},
      {"3d3_blocked_outflow_uintah", 3, 16, 3, 2, false, false, true, true, false, false, 15},
  };
  for (const Problem& problem : problems) fingerprint(problem);
}
