#pragma once
// The equilibration pressure of one cell (brief §1.2; Harlow & Amsden, JCP 18:440, 1975): with
// the bulk densities ρ_m and specific energies e_m held fixed, find P such that the material
// volumes fill the cell,
//     R(P) = Σ_m ρ_m / ρ°_m(P, e_m) − 1 = 0   (− filled_volume with volume traces held),
// where ρ°_m(P, e) is the inverse of the material's EOS (EquationOfState::density). R decreases
// with P (dθ_m/dP = −θ_m / (ρ°_m ∂p/∂ρ) < 0), so Newton's method is safeguarded by a bracket
// [P_low (R > 0), P_high (R < 0)]: a Newton step that leaves the bracket, or a non-positive
// derivative, is replaced by bisection (or by an expansion while a side is still unbounded). A
// trial pressure the EOS cannot invert (SolverError from density()) is treated as too low.
#include <bcf/sdk/materials.hpp>

#include <cmath>
#include <cstddef>
#include <span>

namespace bcf::mpmice {

// A material whose volume fraction in a mixed cell is below this is a volume trace there
// (IceSolver's equilibration pass, ice_equilibrate.cpp): it keeps its advected volume, ρ° = m / (m v),
// is not relaxed to the cell's pressure and does not compress (c = 0, like a mass trace); the
// other materials fill the rest of the cell. Why: a gas trace in a liquid that the equilibrium
// relaxes instantly fills any tension deficit of the liquid (the contact's start-up puts the
// water beside it at −1.5 p*), a free expansion that then persists as a hot gas pocket
// (docs/theory/ice.md §3, "Trace gas in a liquid under tension"). The value: 10 × the 1e-6 that
// Uintah inputs give absent materials, so such traces stay held while advection smears them;
// the pressure error a held volume can cause is below θ K_host (δv/v) (water: 2.6e4 Pa per unit
// of relative volume mismatch, 0.2 % of the water/air p*). Measured: the water/air contact is
// the same (TV(p)/p* 0.02-0.03) for any threshold from 2e-6 to 1e-3.
inline constexpr double volume_trace_fraction = 1e-5;

struct EquilibrationMaterial {
  const materials::EquationOfState* eos = nullptr;
  double bulk_density = 0.0;      // ρ_m [kg/m^3], fixed; 0 = material absent (skipped)
  double specific_energy = 0.0;   // e_m [J/kg], fixed
  double material_density = 0.0;  // in: guess for ρ°_m; out: ρ°_m at the solution
  double volume_fraction = 0.0;   // out: θ_m = ρ_m / ρ°_m
  double sound_speed = 0.0;       // out: c_m, c² = ∂p/∂ρ + (∂p/∂e) p / ρ°² (brief §1.2)
  materials::PressureState eos_state{};  // work: p, ∂p/∂ρ, ∂p/∂e at the last trial pressure
};

struct EquilibrationResult {
  double pressure = 0.0;
  int iterations = 0;
  bool converged = false;
  double residual = 0.0;  // Σθ − 1 at the end
  const char* failure = nullptr;  // why, when not converged
};

// Solve one cell. `tolerance` bounds |Σθ − filled_volume|; filled_volume (≤ 1) is the fraction of
// the cell the materials given must fill (less than 1 where volume traces hold the rest,
// ice_storage.hpp). At least one material must be present. Does not throw for a non-converging
// cell (the caller names the cell); returns converged = false.
EquilibrationResult equilibrate(std::span<EquilibrationMaterial> materials, double pressure_guess,
                                int max_iterations, double tolerance, double filled_volume = 1.0);

// A negative specific internal energy is an error where the pressure depends on it (a gas whose
// energy went negative has lost its thermal energy to round-off or a too large step); condensed
// EOS whose pressure does not depend on e (Murnaghan, the JWL++ reactant) may go below their
// reference energy harmlessly. Shared by the initial-state checks and the equilibration pass.
bool negative_energy_matters(const materials::EquationOfState& eos, double rho, double e);

// Tension (P < 0) is physical in a liquid or solid down to its EOS limit (a stiffened gas down
// to −p∞) and impossible in a gas; the EOS decides: a gas can only give P < 0 with e < 0 (refused
// by the energy check), a mixture with a gas at P <= 0 has no equilibrium (density() refuses it),
// and every accepted state must have c² > 0. So a negative pressure is not an error by itself;
// NaN is.
inline bool pressure_admissible(double p) { return std::isfinite(p); }

}  // namespace bcf::mpmice
