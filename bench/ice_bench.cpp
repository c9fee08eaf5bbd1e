// The multi-material ICE solver's throughput (plugins/mpmice/ice/ice_solver.hpp): material-cell
// updates per second, mat_cells_per_s = cells x materials x steps / wall time, for a 2D and a 3D
// explosion at two sizes each, with 1 to 4 materials, on 1 and 2 threads. The figures, and the
// peers they are compared with (CloverLeaf, STREAM), are in docs/performance.md ("ICE solver").
//
// Problem: a circle (2D) or sphere (3D) of radius 0.1 m at 100 times the ambient pressure in the
// middle of a 1 m box of still gas with walls all round: a blast wave runs outwards, so after
// the first steps every cell near the front does real work (shock, rarefaction, mixing), the
// work a buried-blast run does. With 3 materials the ambient gas is air (gamma 1.4) and the
// blob is split between two other ideal gases (gamma 1.3 in its upper half, gamma 5/3 in its
// lower half); with 4 the lower half is split again, the gamma 5/3 gas at x >= 0 and CO2
// (gamma 1.29) at x < 0; with 2 the whole blob is the gamma 1.3 gas. Every material is present in every
// cell (a trace volume fraction where it is absent), as the solver stores all materials in all
// cells, so the work per material-cell is the same everywhere and the rate measures the cost of
// a material, not of a sparse layout. Two materials separate the multi-material path's fixed
// cost (exchange solves, iterative equilibration) from the cost of each added material; 2, 3
// and 4 materials give that cost's growth with N (linear: a + b N).
//
// Each benchmark builds and initialises its solver outside the timing, then advances
// kWarmupSteps steps untimed (first touch of the step's arrays), then times a fixed number of
// steps, each dt = stable_time_step() (its cost is part of a step, as calc_dt is in CloverLeaf's).
//
// The same binary also runs Uintah's own ICE decks, ice_uintah_deck/* (ice_uintah_decks.cpp).
#include "eos/ideal_gas.hpp"
#include "ice/ice_solver.hpp"

#include <benchmark/benchmark.h>

#include <bcf/sdk/parameters.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

using bcf::mpmice::IceSolver;

constexpr int kWarmupSteps = 3;
// Each configuration times about this many material-cell updates (at least kMinSteps steps), so
// that a run lasts a few seconds at the rates measured here and small grids are not dominated by
// the timer.
constexpr double kTargetUpdates = 2.0e7;
constexpr int kMinSteps = 10;

// Ambient state: sea-level air, 1 bar at 1.2 kg/m^3 (about 290 K for an ideal gas with
// R = 287 J/(kg K)); the blob: 100 bar at 10 times the density. A pressure ratio of 100 drives a
// shock of Mach about 4.1 into the air at first (shock-tube relation, e.g. Toro, "Riemann Solvers
// and Numerical Methods for Fluid Dynamics", 3rd ed. 2009, §4.3), strong enough that mixed cells
// at the blob's edge see real compression, without the tiny first time step of a
// detonation-products ratio. Of a step's cost only the equilibration's iteration count depends
// on the ratio.
constexpr double kAmbientPressure = 1.0e5;      // [Pa]
constexpr double kAmbientDensity = 1.2;         // [kg/m^3]
constexpr double kBlobPressure = 1.0e7;         // [Pa]
constexpr double kBlobDensity = 12.0;           // [kg/m^3]
constexpr double kBlobRadius = 0.1;             // [m]
constexpr double kTraceVolumeFraction = 1e-6;   // an absent material's share of a cell
// A Taylor-Green vortex (Taylor & Green, Proc. R. Soc. A 158:499, 1937) of 20 m/s (Mach 0.06 in
// the air) under the blast: divergence-free with no normal velocity on the walls, it puts flow on
// every face from the first step, so that the quiet gas ahead of the blast does not skip the
// advection of still faces and the rate is that of a grid in motion everywhere.
constexpr double kVortexSpeed = 20.0;           // [m/s]

struct Gas {
  const char* name;
  double gamma;
  double cv;  // [J/(kg K)] = R / (gamma - 1)
};
// Air: gamma 1.4, R = 287.05 J/(kg K) (US Standard Atmosphere 1976); a products-like gas, gamma
// 1.3; helium-like monatomic gas, gamma 5/3, R = 2077 J/(kg K) (NIST); CO2 near 300 K, gamma
// 1.288 (cp 37.2 J/(mol K), NIST Chemistry WebBook; cv = cp - R = 28.9), R = 8.314462/0.04401 =
// 188.92 J/(kg K). The values only set sound speeds and so the time step; the cost per step does not
// depend on them.
constexpr std::array<Gas, 4> kGases{{{"air", 1.4, 287.05 / 0.4},
                                     {"products", 1.3, 287.05 / 0.3},
                                     {"helium", 5.0 / 3.0, 2077.0 / (2.0 / 3.0)},
                                     {"co2", 1.288, 188.92 / 0.288}}};

std::shared_ptr<bcf::mpmice::IdealGas> ideal_gas(const Gas& gas, double reference_density) {
  auto eos = std::make_shared<bcf::mpmice::IdealGas>();
  bcf::ParameterSet p;
  p.set("gamma", gas.gamma);
  p.set("cv", gas.cv);
  p.set("reference_density", reference_density);
  eos->configure(p);
  return eos;
}

bcf::mpmice::GridGeometry box(int dimension, int cells_per_axis) {
  bcf::mpmice::GridGeometry grid;
  grid.dimension = dimension;
  const double h = 1.0 / cells_per_axis;  // a 1 m box
  for (int a = 0; a < 3; ++a) {
    grid.cells[a] = a < dimension ? cells_per_axis : 1;
    grid.spacing[a] = a < dimension ? h : 1.0;
  }
  return grid;
}

// Which material fills a cell: 0 ambient; with 3 materials 1 the upper half of the blob, 2 the
// lower half; with 4 materials 1 the upper half, 2 the lower right quarter, 3 the lower left
// quarter; with 2 materials 1 the whole blob; with 1 the blob is the ambient gas at the blob
// state.
bcf::mpmice::InitialState explosion(const bcf::mpmice::GridGeometry& grid, int materials) {
  const auto n = static_cast<std::size_t>(grid.cell_count());
  bcf::mpmice::InitialState s;
  s.volume_fraction.assign(static_cast<std::size_t>(materials), std::vector<double>(n));
  s.density.assign(static_cast<std::size_t>(materials), std::vector<double>(n));
  s.specific_energy.assign(static_cast<std::size_t>(materials), std::vector<double>(n));
  s.velocity.resize(static_cast<std::size_t>(materials));
  for (auto& v : s.velocity)
    for (int a = 0; a < grid.dimension; ++a) v[static_cast<std::size_t>(a)].assign(n, 0.0);
  const double trace = materials > 1 ? kTraceVolumeFraction : 0.0;
  for (int k = 0; k < grid.cells[2]; ++k)
    for (int j = 0; j < grid.cells[1]; ++j)
      for (int i = 0; i < grid.cells[0]; ++i) {
        const std::array<double, 3> x{grid.centre(0, i) - 0.5, grid.centre(1, j) - 0.5,
                                      grid.dimension == 3 ? grid.centre(2, k) - 0.5 : 0.0};
        const bool in_blob = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] < kBlobRadius * kBlobRadius;
        const int owner = !in_blob || materials == 1 ? 0
                          : materials == 2 || x[1] >= 0.0 ? 1
                          : materials == 4 && x[0] < 0.0  ? 3
                                                          : 2;
        const double p = in_blob ? kBlobPressure : kAmbientPressure;
        const double rho = in_blob ? kBlobDensity : kAmbientDensity;
        const auto c = static_cast<std::size_t>(grid.index(i, j, k));
        const double pi = 3.141592653589793;
        const double sx = std::sin(pi * grid.centre(0, i)), cx = std::cos(pi * grid.centre(0, i));
        const double sy = std::sin(pi * grid.centre(1, j)), cy = std::cos(pi * grid.centre(1, j));
        const double cz = grid.dimension == 3 ? std::cos(pi * grid.centre(2, k)) : 1.0;
        for (int m = 0; m < materials; ++m) {
          const auto mi = static_cast<std::size_t>(m);
          s.volume_fraction[mi][c] = m == owner ? 1.0 - (materials - 1) * trace : trace;
          // Every material at the cell's pressure, p = (gamma - 1) rho e: initialize() then
          // starts from equilibrium.
          s.density[mi][c] = rho;
          s.specific_energy[mi][c] = p / ((kGases[mi].gamma - 1.0) * rho);
          s.velocity[mi][0][c] = kVortexSpeed * sx * cy * cz;
          s.velocity[mi][1][c] = -kVortexSpeed * cx * sy * cz;
        }
      }
  return s;
}

std::string precise(double value) {
  std::ostringstream out;
  out << std::setprecision(15) << value;
  return out.str();
}

int timed_steps(std::int64_t cells, int materials) {
  const double per_step = static_cast<double>(cells) * materials;
  return std::max(kMinSteps, static_cast<int>(kTargetUpdates / per_step + 0.5));
}

void ice_explosion(benchmark::State& state) {
  const int dimension = static_cast<int>(state.range(0));
  const int cells_per_axis = static_cast<int>(state.range(1));
  const int materials = static_cast<int>(state.range(2));
  const int threads = static_cast<int>(state.range(3));
  const bool corner_transport = state.range(4) != 0;
  const auto grid = box(dimension, cells_per_axis);

  std::vector<bcf::mpmice::MaterialSpec> specs;
  for (int m = 0; m < materials; ++m) {
    const Gas& gas = kGases[static_cast<std::size_t>(m)];
    specs.push_back({gas.name, ideal_gas(gas, kAmbientDensity), gas.cv});
  }
  bcf::mpmice::IceOptions options;
  options.threads = threads;
  options.corner_transport = corner_transport;
  // Patches are the unit of threading and of cache reuse: 64^2 in 2D (16 and 256 patches here),
  // 32^3 in 3D (8 and 64 patches; the default 64^3 would make the 64^3 grid one patch, one
  // thread, with 2.3 MB per array).
  options.patch_cells = dimension == 2 ? std::array<int, 3>{64, 64, 1} : std::array<int, 3>{32, 32, 32};
  std::unique_ptr<IceSolver> solver;
  try {
    solver = std::make_unique<IceSolver>(grid, std::move(specs), options);
    solver->initialize(explosion(grid, materials));
    for (int s = 0; s < kWarmupSteps; ++s) solver->advance(solver->stable_time_step());
  } catch (const std::exception& e) {
    state.SkipWithError((std::string("set-up failed: ") + e.what()).c_str());
    return;
  }

  // The rate of a solver that does not conserve is worth nothing: with walls all round and no
  // sources or gravity, each material's mass and the total energy Σ m (e + |u|²/2) must stay
  // constant to round-off (the solver's flux form, ice_step.cpp). 1e-9 relative allows the
  // round-off of summing ~10^6 cells over ~300 steps (about 1e-16 per operation) with a wide
  // margin and still catches any real leak, which shows at the level of a cell's share, 1e-6.
  const std::vector<double> mass_before = solver->totals().mass;
  const double energy_before = solver->total_energy();

  double seconds = 0.0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    try {
      solver->advance(solver->stable_time_step());
    } catch (const std::exception& e) {
      state.SkipWithError((std::string("advance failed: ") + e.what()).c_str());
      return;
    }
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++steps;
  }
  const std::vector<double> mass_after = solver->totals().mass;
  for (std::size_t m = 0; m < mass_after.size(); ++m)
    if (!(std::abs(mass_after[m] - mass_before[m]) <= 1e-9 * mass_before[m])) {
      state.SkipWithError(("mass of " + solver->material(m).name + " not conserved: " + precise(mass_before[m]) +
                           " -> " + precise(mass_after[m]) + " kg").c_str());
      return;
    }
  const double energy_after = solver->total_energy();
  if (!(std::abs(energy_after - energy_before) <= 1e-9 * energy_before)) {
    state.SkipWithError(("total energy not conserved: " + precise(energy_before) + " -> " +
                         precise(energy_after) + " J").c_str());
    return;
  }
  const double cell_updates = static_cast<double>(grid.cell_count()) * static_cast<double>(steps);
  state.counters["cells_per_s"] = cell_updates / seconds;
  state.counters["mat_cells_per_s"] = cell_updates * materials / seconds;
  state.counters["bytes_per_cell_per_mat"] = static_cast<double>(IceSolver::bytes_per_cell_per_material());
  state.counters["sim_time_us"] = 1e6 * solver->time();
}

void register_all() {
  struct Size {
    int dimension, cells_per_axis;
  };
  // Small (65 536 and 262 144 cells: state of tens of MB) and large (1 048 576 and 2 097 152
  // cells: hundreds of MB per material, like CloverLeaf's 960^2 benchmark deck).
  for (const Size size : {Size{2, 256}, Size{2, 1024}, Size{3, 64}, Size{3, 128}})
    for (const int materials : {1, 2, 3, 4})
      for (const int threads : {1, 2})
        // corners: IceOptions::corner_transport (2D only; off by default).
        for (const int corners : {0, 1}) {
          if (corners && size.dimension != 2) continue;
          std::int64_t cells = 1;
          for (int a = 0; a < size.dimension; ++a) cells *= size.cells_per_axis;
          benchmark::RegisterBenchmark("ice_explosion", ice_explosion)
              ->Args({size.dimension, size.cells_per_axis, materials, threads, corners})
              ->ArgNames({"dim", "n", "materials", "threads", "corners"})
              ->Iterations(timed_steps(cells, materials))
              ->Unit(benchmark::kMillisecond)
              ->UseRealTime();
        }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
