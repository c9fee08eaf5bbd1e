#pragma once
// The multi-material ICE solver (Implicit Continuous-fluid Eulerian; Kashiwa et al. LA-UR-93-3922,
// Kashiwa & Rauenzahn LA-UR-94-771; the step order of Uintah's ICE, see
// /work/shared/reference/mpmice-brief.md §1), explicit pressure, on a uniform grid cut into
// patches. The equations and the total-energy-conserving form of the step are written out in
// plugins/mpmice/ice/README.md and at the top of ice_step.cpp.
//
// Usage:
//   IceSolver solver(grid, {{"air", air_eos, 717.5}, {"soil", soil_eos, 800}}, options);
//   solver.initialize(state);            // checks the state, equilibrates the pressure
//   while (solver.time() < t_end) solver.advance(std::min(solver.stable_time_step(), t_end - solver.time()));
//   solver.gather(CellQuantity::pressure, 0, pressure);
//
// Threads: advance() runs OpenMP loops over the patches; the solver object itself is not
// thread safe (one caller at a time).
#include "grid/grid_geometry.hpp"
#include "ice/source_model.hpp"

#include <bcf/sdk/error.hpp>
#include <bcf/sdk/materials.hpp>
#include <bcf/sdk/state.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace bcf::mpmice {

// Boundary condition of one domain face (all materials):
//   wall, symmetry: reflecting (normal velocity mirrored, zero normal face velocity);
//   outflow: radiation ghosts, advanced as outgoing waves (ice_outflow.cpp; mass may leave and enter);
//   axis: the r = 0 face of an axisymmetric grid (reflecting in r);
//   periodic: both faces of an axis must be periodic.
enum class BoundaryKind { wall, outflow, symmetry, axis, periodic };

struct MaterialSpec {
  std::string name;
  std::shared_ptr<const materials::EquationOfState> eos;  // any EOS, incl. the soil plugin's
  double specific_heat = 717.5;  // c_v [J/(kg K)]: temperature T = (e − cold_energy) / c_v for heat exchange and output
  // The specific energy at 0 K [J/kg]. 0 for a gas whose e = c_v T (ideal gas); an EOS whose e
  // is measured from its reference density instead (Tillotson: e ~ 0 at rho0 and 1 atm) needs
  // e_ref − c_v T_ref here, or the heat exchange treats it as a body at ~0 K.
  double cold_energy = 0.0;
};

struct IceOptions {
  double cfl = 0.4;                       // (0, 1]; ParameterError otherwise
  int advection_order = 2;                // 1 (donor cell) or 2 (limited linear reconstruction)
  // 2D: each face flux also takes the corner (transverse) pieces of its donor region (corner
  // transport upwind; Colella, JCP 87:171, 1990; LeVeque, SIAM J. Numer. Anal. 33:627, 1996;
  // ice_advect_corners.cpp). false: face-normal slabs only. No effect in 1D and 3D. Off by default: it
  // doubles the cost of a 2D step for 13-15 % less Sedov front spread at 200^2 (docs/theory/ice.md
  // §5); a smooth flow along the diagonal gains most (order 1 -> 2).
  bool corner_transport = false;
  // Time levels of the Lagrangian phase (docs/theory/ice.md §3, ice_step.cpp). false: Uintah's —
  // face velocities over the full Δt, forces and work with P^{n+1}; both count the Δt² terms twice
  // (an O(Δt) pressure smoothing, the scheme's shock dissipation, and an error that grows with the
  // CFL number). true (default): where the flow expands at t^n and the pressure is smooth (Jameson's
  // second-difference sensor below 0.03, blended linearly) the face velocity is predicted towards
  // t^{n+1/2} and the face's force and work use P towards P^{n+1/2} = (P^n + P^{n+1})/2 (second
  // order in time); compressing faces and shocks keep Uintah's levels. Uintah's tube at cfl 0.25:
  // L1(ρ)/ρ_L 0.00453 -> 0.00397 (Uintah's own: 0.0042); the 2D Sedov fronts as with false.
  bool time_centred = true;
  std::array<double, 3> gravity{0, 0, 0}; // [m/s^2]
  // Upper triangle K_mn [kg/(m^3 s)] ordered 01, 02, ..., 12, ...: N(N-1)/2 values (empty = 1e15 all).
  std::vector<double> momentum_exchange;
  // Upper triangle H_mn [W/(m^3 K)], same order (empty = 0).
  std::vector<double> heat_exchange;
  // [axis][low, high]; default wall. Unused axes (beyond the grid dimension) are ignored.
  std::array<std::array<BoundaryKind, 2>, 3> boundaries{{{BoundaryKind::wall, BoundaryKind::wall},
                                                         {BoundaryKind::wall, BoundaryKind::wall},
                                                         {BoundaryKind::wall, BoundaryKind::wall}}};
  std::array<int, 3> patch_cells{64, 64, 64};  // patch size per axis (the last patch takes the rest)
  int threads = 0;                             // 0 = OpenMP default, at most one per 2 patches and per 32768 material-cells
  int max_equilibration_iterations = 100;
  double equilibration_tolerance = 1e-12;      // |sum theta - 1|
  double max_time_step = 1e30;                 // [s] stable_time_step() never returns more
  double min_time_step = 1e-20;                // [s] advance() refuses a smaller dt (IceError)
  // Conservative energy floor (ice_step.cpp, apply_energy_floor): a material with less than
  // floor_mass_fraction of its cell's mass whose e would fall below 0 gets e = c_v floor_temperature,
  // the energy taken from the material with the most internal energy in the cell (total energy
  // unchanged; counted in IceFloorTotals). 0 switches the floor off; 1 applies it to every material.
  double floor_mass_fraction = 1.0;
  double floor_temperature = 1.0;              // [K]
};

// What the energy floor moved since initialize() (committed steps only).
struct IceFloorTotals {
  double energy = 0.0;       // Σ energy handed from dominant to minor materials [J] (per radian in r-z)
  std::int64_t events = 0;   // material-cells floored
};

// Dense arrays over the global cells (GridGeometry::index order), per material. Blocked cells are
// not read.
struct InitialState {
  std::vector<std::vector<double>> volume_fraction;   // [material][cell], sums to 1 in open cells
  std::vector<std::vector<double>> density;           // material (microscopic) density rho° [kg/m^3]
  std::vector<std::vector<double>> specific_energy;   // e [J/kg]
  std::vector<std::array<std::vector<double>, 3>> velocity;  // [material][axis][cell] [m/s]; axes beyond the dimension may be empty
};

enum class CellQuantity {
  pressure,          // equilibration pressure [Pa] (the material index is ignored)
  volume_fraction,   // θ [-]
  material_density,  // ρ° [kg/m^3]
  bulk_density,      // ρ = θ ρ° [kg/m^3]
  velocity_x,        // [m/s]
  velocity_y,
  velocity_z,
  specific_energy,   // e [J/kg]
  temperature,       // (e − cold_energy) / c_v [K]
  sound_speed        // [m/s]
};

// Sums over the open interior cells (per radian when axisymmetric).
struct IceTotals {
  std::vector<double> mass;           // [kg] per material
  std::array<double, 3> momentum{};   // [kg m/s] all materials
  double internal_energy = 0.0;       // Σ m e [J]
  double kinetic_energy = 0.0;        // Σ m |u|^2 / 2 [J]
};

// A physical failure in one cell: negative density, energy or pressure, NaN, equilibration that
// does not converge, CFL violation.
class IceError : public bcf::SolverError {
public:
  IceError(std::array<int, 3> cell, std::string material, std::int64_t step, double time, const std::string& reason);
  const std::array<int, 3>& cell() const noexcept { return cell_; }
  const std::string& material() const noexcept { return material_; }  // empty when no single material
  std::int64_t step() const noexcept { return step_; }                 // the step being computed
  double time() const noexcept { return time_; }                       // at the start of that step
  const std::string& reason() const noexcept { return reason_; }

private:
  std::array<int, 3> cell_;
  std::string material_;
  std::int64_t step_;
  double time_;
  std::string reason_;
};

class IceSolver {
public:
  // blocked: optional dense mask over global cells (1 = rigid solid cell, no fluid; faces to it
  // are walls). Throws ParameterError naming the field for bad options, materials or grid.
  IceSolver(GridGeometry grid, std::vector<MaterialSpec> materials, IceOptions options,
            std::vector<std::uint8_t> blocked = {});
  ~IceSolver();
  IceSolver(IceSolver&&) noexcept;
  IceSolver& operator=(IceSolver&&) noexcept;
  IceSolver(const IceSolver&) = delete;
  IceSolver& operator=(const IceSolver&) = delete;

  // Checks the state (sizes, negative density, fractions not summing to 1: ParameterError naming
  // the field and cell) and equilibrates the pressure (IceError when it cannot).
  void initialize(const InitialState& state);
  void add_source_model(std::shared_ptr<SourceModel> model);

  // CFL: cfl * min over cells and axes of dx_i / (c + |u_i|), at most max_time_step and each
  // source model's time_step_limit().
  double stable_time_step() const;
  // One step of dt. Throws IceError; on a throw the solver state (and time, step) is unchanged:
  // the step writes into separate arrays and commits only when every cell passed its checks.
  void advance(double dt);
  double time() const;
  std::int64_t step() const;

  const GridGeometry& grid() const;
  std::size_t material_count() const;
  const MaterialSpec& material(std::size_t m) const;
  std::size_t patch_count() const;

  // Dense, global cell order; resized to cell_count(). Blocked cells get 0.
  void gather(CellQuantity q, int material, std::vector<double>& dense) const;
  // The value of the cell that contains point (outside the domain: ParameterError).
  double sample(CellQuantity q, int material, const std::array<double, 3>& point) const;
  IceTotals totals() const;
  // Total energy Σ m (e + |u|^2/2) [J], the conserved quantity of the step.
  double total_energy() const;
  // Energy the minor-material floor moved (IceOptions::floor_mass_fraction).
  IceFloorTotals floor_totals() const;

  // Everything needed to continue bitwise from here (checkpoints, restart, implicit coupling):
  // the committed state of every patch, ghosts included, the time, step and floor totals.
  // restore_state() needs a solver built with the same grid, patches and materials and throws
  // bcf::Error naming what differs.
  void save_state(StateWriter& out) const;
  void restore_state(StateReader& in);

  // Memory of one material in one cell (patch arrays, ghosts not counted) [bytes].
  static std::size_t bytes_per_cell_per_material();

  struct Impl;

private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace bcf::mpmice
