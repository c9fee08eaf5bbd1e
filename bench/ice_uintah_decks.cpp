// The ICE solver on Uintah's own ICE decks, for a side-by-side rate with Uintah's `sus` on the same
// problems (issue 3, "Performance"; scripts/peers/uintah.sh builds sus and runs these decks, its
// `compare` mode alternates sus with these benchmarks). Linked into ice_bench, so
// `ice_bench --benchmark_filter=ice_uintah_deck` runs them:
//   ice_uintah_deck/bw3d   src/StandAlone/inputs/ICE/BwSmall.ups: 50^3 single-material blast wave
//   ice_uintah_deck/exp2d  src/StandAlone/inputs/ICE/explosion.ups: Toro's 2D explosion, as
//                          uintah.sh runs it (AMR off, 256 x 256 x 1 cells on 4 x 4 patches)
// Every number below is the deck's (Uintah/Uintah d4508b2, 2026-07-28), quoted by its tag.
//
// Matched: cells and domain (<Box>), patches (<patches>: sus runs each patch as a task, we thread
// over patches; both run one thread here), <cfl> with Uintah's default "aggressive" time step
// (ICE::actuallyComputeStableTimestep: cfl min over cells and axes of dx_a / (c + |u_a|), the
// formula of IceSolver::stable_time_step), its control of the first steps (<delt_init> caps the
// first step, ApplicationCommon.cc; <max_delt_increase> lets dt grow to at most (1 + value) times
// the previous one), <advection type = "SecondOrder"/> (advection_order 2), the material
// (ideal gas, <gamma>, <specific_heat>, no viscosity or conduction: both decks' 0.0), the initial
// states (<density>, <temperature>; the pressure follows, p = (gamma - 1) rho cv T, and agrees
// with the deck's <pressure>), and the geometry fill: a cell takes the state of the last
// <geom_object> that holds any of its <res> = 2 x 2 (x 2) sample points (ICEMaterial::
// initializeCells, single-material branch; the points at 1/4 and 3/4 of the cell per axis).
// One material, so no exchange coefficients.
// Steps: sus runs 40 (uintah.sh's <max_Timesteps>) and its rate counts the wall time between the
// ends of steps 5 and 40; here steps 1-5 run untimed and steps 6-40 are the 35 timed iterations.
//
// Not matched (BCF cannot take the setting; the nearest is used):
//   - BwSmall's <SpecificHeatModel type="airNasa"/>: Uintah evaluates c_v and gamma per cell from
//     NASA's polynomials for O2 and N2 at the cell's temperature; BCF's ideal gas has constant
//     <specific_heat> and <gamma> (the deck's values, which are air's near 300 K). The initial
//     pressures agree (p = rho R T either way), but Uintah's hot spot at 3000 K holds about 1.4
//     times the internal energy, so its blast is stronger.
//   - "Neumann" (zero-gradient) faces: BCF's nearest kind is outflow (zero-gradient ghosts, then
//     advanced as outgoing waves, ice_outflow.cpp). In 40 steps no wave reaches those faces in
//     either deck, so the flows agree; the ghost work differs a little.
//   - Uintah's 2D grid is one cell thick in z with symmetric z faces and a layer of extra cells;
//     BCF's 2D grid has no z axis. Both count the 256 x 256 interior cells.
//   - time_centred: Uintah's ICE uses the time levels of IceOptions::time_centred = false;
//     BCF's default is true. Both are registered (time_centred:0 is the matched one).
// Counters: cells_per_s = interior cells x timed steps / wall s of those steps (the rate as issue 3
// and uintah.sh count it); cells_per_cpu_s the same per CPU-second of the process (getrusage user
// + sys); sim_time_s the time reached after step 40; and, along the line from the centre of the
// charge to the x+ face (the cells of Uintah's lineExtract line in uintah.sh's profile decks), the
// peak pressure peak_p_Pa, its distance from the centre r_peak_m, and the blast front r_front_m,
// the outermost cell with p at least halfway from the ambient pressure to that peak (both outside
// the charge's initial extent, where the blast wave runs): the same
// flow in both codes is checked on these (scripts/peers/uintah_profile.py computes them from
// sus's lineExtract files).
#include "eos/ideal_gas.hpp"
#include "ice/ice_solver.hpp"

#include <benchmark/benchmark.h>

#include <bcf/sdk/parameters.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace {

using bcf::mpmice::BoundaryKind;
using bcf::mpmice::IceSolver;

constexpr int kSteps = 40;         // uintah.sh: <max_Timesteps> 40
constexpr int kUntimedSteps = 5;   // uintah.sh: SKIP=5, its rate starts after step 5

struct GasState {
  double density;      // [kg/m^3] <density>
  double temperature;  // [K] <temperature>
};

struct Deck {
  const char* name;
  int dimension;
  std::array<int, 3> cells;          // <resolution>
  std::array<double, 3> lower;       // <lower>
  std::array<double, 3> upper;       // <upper>
  std::array<int, 3> patch_cells;    // <resolution> / <patches>
  std::array<std::array<BoundaryKind, 2>, 3> boundaries;
  double gamma;                      // <gamma>
  double cv;                         // <specific_heat> [J/(kg K)]
  double cfl;                        // <cfl>
  double delt_init;                  // <delt_init> [s]: the first step's cap
  double max_delt_increase;          // <max_delt_increase>: 0 = no limit (Uintah's default)
  GasState ambient;                  // the first <geom_object> (the box minus the charge)
  GasState charge;                   // the second <geom_object>
  bool (*in_charge)(const std::array<double, 3>& point);
  std::array<double, 3> centre;      // of the charge: the profile line runs from here along +x
  double charge_radius;              // [m] the charge's extent along that line
};

// BwSmall.ups <box label="hot_spot">: min [0.4, 0.4, 0.4], max [0.6, 0.6, 0.6] (BoxGeometryPiece::
// inside: min <= p <= max).
bool in_hot_spot(const std::array<double, 3>& p) {
  for (const double x : p)
    if (!(x >= 0.4 && x <= 0.6)) return false;
  return true;
}

// explosion.ups <sphere label="driverGas">: origin [0, 0, 0], radius 0.4 (SphereGeometryPiece::
// inside: |p - origin|^2 <= r^2). A sphere: the sample points of the one-cell-thick grid sit at
// z = -0.025 and +0.025, so the circle they see has radius sqrt(0.16 - 0.025^2) = 0.3992.
bool in_driver_gas(const std::array<double, 3>& p) {
  return p[0] * p[0] + p[1] * p[1] + p[2] * p[2] <= 0.4 * 0.4;
}

constexpr auto kOutflow = BoundaryKind::outflow;      // the decks' "Neumann" faces
constexpr auto kSymmetry = BoundaryKind::symmetry;    // <BCType ... var = "symmetry">

const std::array<Deck, 2> kDecks{{
    // BwSmall.ups: <lower> [0,0,0] <upper> [1,1,1] <resolution> [50,50,50] <patches> [1,1,2];
    // Neumann pressure, velocity, temperature and density on all six faces; <cfl> 0.25;
    // <delt_init> 1.0e-9, no <max_delt_increase>; <gamma> 1.3992215173352451, <specific_heat>
    // 721.8712622036791; ambient <density> 0.11719839492715756, <temperature> 300 (<pressure>
    // 10132.50); hot spot <density> 0.11719839492715754, <temperature> 3000 (<pressure> 101325).
    {"bw3d", 3, {50, 50, 50}, {0, 0, 0}, {1, 1, 1}, {50, 50, 25},
     {{{kOutflow, kOutflow}, {kOutflow, kOutflow}, {kOutflow, kOutflow}}},
     1.3992215173352451, 721.8712622036791, 0.25, 1.0e-9, 0.0,
     {0.11719839492715756, 300.0}, {0.11719839492715754, 3000.0}, in_hot_spot, {0.5, 0.5, 0.5}, 0.1},
    // explosion.ups (as uintah.sh runs it): <lower> [-1,-1,-0.05] <upper> [1,1,0.05], resolution
    // 256 x 256 x 1 on 4 x 4 patches; x- and y- "symmetry", x+ and y+ Neumann; <cfl> 0.2;
    // <delt_init> 1.0e-5, <max_delt_increase> 2.0; <gamma> 1.4, <specific_heat> 1.0; ambient
    // <density> 0.125, <temperature> 2.0 (<pressure> 0.1); driver gas <density> 1.0,
    // <temperature> 2.5 (<pressure> 1.0).
    {"exp2d", 2, {256, 256, 1}, {-1, -1, -0.05}, {1, 1, 0.05}, {64, 64, 1},
     {{{kSymmetry, kOutflow}, {kSymmetry, kOutflow}, {kSymmetry, kSymmetry}}},
     1.4, 1.0, 0.2, 1.0e-5, 2.0, {0.125, 2.0}, {1.0, 2.5}, in_driver_gas, {0.0, 0.0, 0.0}, 0.4},
}};

bcf::mpmice::GridGeometry grid_of(const Deck& deck) {
  bcf::mpmice::GridGeometry grid;
  grid.dimension = deck.dimension;
  for (std::size_t a = 0; a < 3; ++a) {
    grid.cells[a] = deck.cells[a];
    grid.lower[a] = deck.lower[a];
    grid.spacing[a] = (deck.upper[a] - deck.lower[a]) / deck.cells[a];
  }
  return grid;
}

// ICEMaterial::initializeCells with <res> [2,2,2]: the cell is the charge's if any of its sample
// points is inside the charge (the charge is the later <geom_object>, so it wins).
bool cell_in_charge(const Deck& deck, const bcf::mpmice::GridGeometry& grid, int i, int j, int k) {
  const std::array<int, 3> index{i, j, k};
  for (int corner = 0; corner < 8; ++corner) {
    std::array<double, 3> point{};
    for (std::size_t a = 0; a < 3; ++a) {
      const double low = grid.lower[a] + index[a] * grid.spacing[a];
      point[a] = low + ((corner >> a & 1) ? 0.75 : 0.25) * grid.spacing[a];
    }
    if (deck.in_charge(point)) return true;
  }
  return false;
}

bcf::mpmice::InitialState initial_state(const Deck& deck, const bcf::mpmice::GridGeometry& grid) {
  const auto n = static_cast<std::size_t>(grid.cell_count());
  bcf::mpmice::InitialState s;
  s.volume_fraction.assign(1, std::vector<double>(n, 1.0));
  s.density.assign(1, std::vector<double>(n));
  s.specific_energy.assign(1, std::vector<double>(n));
  s.velocity.resize(1);
  for (int a = 0; a < grid.dimension; ++a) s.velocity[0][static_cast<std::size_t>(a)].assign(n, 0.0);
  for (int k = 0; k < grid.cells[2]; ++k)
    for (int j = 0; j < grid.cells[1]; ++j)
      for (int i = 0; i < grid.cells[0]; ++i) {
        const GasState& gas = cell_in_charge(deck, grid, i, j, k) ? deck.charge : deck.ambient;
        const auto c = static_cast<std::size_t>(grid.index(i, j, k));
        s.density[0][c] = gas.density;
        s.specific_energy[0][c] = deck.cv * gas.temperature;  // ideal gas: e = c_v T
      }
  return s;
}

double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// The blast wave along the profile line, the cells from the charge's centre to the x+ face in
// the row through the centre (the first cell centre at or beyond it on each axis), outside the
// charge's initial extent (inside it the charge's own pressure may still be the highest).
struct Profile {
  double peak_pressure = 0.0;  // [Pa]
  double peak_radius = 0.0;    // [m] from the centre
  double front_radius = 0.0;   // [m] outermost cell with p >= (p_ambient + peak) / 2
};

Profile blast_profile(const Deck& deck, const IceSolver& solver) {
  const auto& grid = solver.grid();
  std::vector<double> pressure;
  solver.gather(bcf::mpmice::CellQuantity::pressure, 0, pressure);
  std::array<int, 3> first{0, 0, 0};
  for (std::size_t a = 0; a < static_cast<std::size_t>(grid.dimension); ++a)
    while (grid.centre(static_cast<int>(a), first[a]) < deck.centre[a]) ++first[a];
  const double ambient = (deck.gamma - 1.0) * deck.ambient.density * deck.cv * deck.ambient.temperature;
  while (grid.centre(0, first[0]) - deck.centre[0] <= deck.charge_radius) ++first[0];
  Profile p;
  for (int i = first[0]; i < grid.cells[0]; ++i) {
    const double value = pressure[static_cast<std::size_t>(grid.index(i, first[1], first[2]))];
    if (value > p.peak_pressure) {
      p.peak_pressure = value;
      p.peak_radius = grid.centre(0, i) - deck.centre[0];
    }
  }
  for (int i = first[0]; i < grid.cells[0]; ++i)
    if (pressure[static_cast<std::size_t>(grid.index(i, first[1], first[2]))] >= 0.5 * (ambient + p.peak_pressure))
      p.front_radius = grid.centre(0, i) - deck.centre[0];
  return p;
}

// Uintah's time-step control (ApplicationCommon.cc): the first step at most <delt_init>, each
// later one at most (1 + <max_delt_increase>) times the one before when that is set.
double next_time_step(const Deck& deck, const IceSolver& solver, double previous) {
  double dt = solver.stable_time_step();
  if (previous <= 0.0) return std::min(dt, deck.delt_init);
  if (deck.max_delt_increase > 0.0) dt = std::min(dt, (1.0 + deck.max_delt_increase) * previous);
  return dt;
}

void ice_uintah_deck(benchmark::State& state, const Deck& deck) {
  const bool time_centred = state.range(0) != 0;
  const auto grid = grid_of(deck);
  auto eos = std::make_shared<bcf::mpmice::IdealGas>();
  bcf::ParameterSet parameters;
  parameters.set("gamma", deck.gamma);
  parameters.set("cv", deck.cv);
  parameters.set("reference_density", deck.ambient.density);
  std::unique_ptr<IceSolver> solver;
  double dt = 0.0;
  try {
    eos->configure(parameters);
    bcf::mpmice::IceOptions options;
    options.threads = 1;  // sus: one MPI rank, no threads
    options.cfl = deck.cfl;
    options.advection_order = 2;
    options.time_centred = time_centred;
    options.boundaries = deck.boundaries;
    options.patch_cells = deck.patch_cells;
    std::vector<bcf::mpmice::MaterialSpec> specs{{"gas", eos, deck.cv}};
    solver = std::make_unique<IceSolver>(grid, std::move(specs), options);
    solver->initialize(initial_state(deck, grid));
    for (int s = 0; s < kUntimedSteps; ++s) {
      dt = next_time_step(deck, *solver, dt);
      solver->advance(dt);
    }
  } catch (const std::exception& e) {
    state.SkipWithError((std::string("set-up failed: ") + e.what()).c_str());
    return;
  }

  double seconds = 0.0, cpu = 0.0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    const double cpu_start = cpu_seconds();
    const auto start = std::chrono::steady_clock::now();
    try {
      dt = next_time_step(deck, *solver, dt);
      solver->advance(dt);
    } catch (const std::exception& e) {
      state.SkipWithError((std::string("advance failed: ") + e.what()).c_str());
      return;
    }
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cpu += cpu_seconds() - cpu_start;
    ++steps;
  }
  const double cell_updates = static_cast<double>(grid.cell_count()) * static_cast<double>(steps);
  state.counters["cells_per_s"] = cell_updates / seconds;
  state.counters["cells_per_cpu_s"] = cell_updates / cpu;
  state.counters["sim_time_s"] = solver->time();
  const Profile profile = blast_profile(deck, *solver);
  state.counters["peak_p_Pa"] = profile.peak_pressure;
  state.counters["r_peak_m"] = profile.peak_radius;
  state.counters["r_front_m"] = profile.front_radius;
}

[[maybe_unused]] const bool registered = [] {
  for (const Deck& deck : kDecks)
    benchmark::RegisterBenchmark((std::string("ice_uintah_deck/") + deck.name).c_str(), ice_uintah_deck, deck)
        ->ArgName("time_centred")
        ->DenseRange(0, 1)
        ->Iterations(kSteps - kUntimedSteps)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  return true;
}();

}  // namespace
