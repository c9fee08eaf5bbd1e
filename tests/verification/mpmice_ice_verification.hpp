#pragma once
// Shared set-up and error norms for the ICE verification tests (mpmice_ice_*_test.cpp): a 1D
// Riemann problem with one or two materials built directly through the IceSolver API, run to a
// time, and compared with the exact solution of tests/support/exact/. Header-only, used by the
// test executables only.
#include "eos/stiffened_gas.hpp"
#include "ice/ice_solver.hpp"

#include <exact/riemann.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace bcf::mpmice::verification {

// The project's stiffened-gas EOS (p_inf = 0: ideal gas), configured through its parameters.
inline std::shared_ptr<const materials::EquationOfState> stiffened_gas_eos(double gamma, double p_inf,
                                                                          double reference_density) {
  auto eos = std::make_shared<StiffenedGas>();
  ParameterSet p;
  p.set("gamma", gamma);
  p.set("p_inf", p_inf);
  p.set("reference_density", reference_density);
  eos->configure(p);
  return eos;
}

inline double stiffened_gas_energy(const exact::StiffenedGas& gas, double density, double pressure) {
  return (pressure + gas.gamma * gas.p_inf) / ((gas.gamma - 1.0) * density);
}

struct RiemannProblem {
  exact::StiffenedGas left_gas, right_gas;
  exact::GasState left, right;
  double length = 1.0;  // domain [0, length]
  double x0 = 0.5;      // initial discontinuity
  double end_time = 0.2;
  // true: two ICE materials, material 0 left of x0 and material 1 right of it, each present on
  // the other side with volume fraction `trace` (0: absent); false: one material (left_gas ==
  // right_gas).
  bool two_materials = false;
  double trace = 1e-6;
  // The state of a trace: false, its own side's density at the local pressure (a gas trace in
  // the water is then at 50 kg/m^3 and 1e9 Pa, e = 5e7 J/kg, 7e4 K); true, the host's
  // temperature and pressure, as an input that sets one temperature per region writes it (both
  // materials have c_v = 717.5 J/(kg K) and no cold energy, so equal T is equal e), its density
  // from its own EOS.
  bool trace_at_host_temperature = false;
};

// The numerical solution at end_time, cell by cell, with the mixture quantities an observer sees
// (bulk density summed over materials, mass-weighted velocity, the common pressure).
struct RiemannRun {
  GridGeometry grid;
  std::vector<double> x, density, velocity, pressure;
  std::vector<std::vector<double>> volume_fraction;  // [material][cell]
  double initial_energy = 0, final_energy = 0;       // total energy (J per m^2 of cross-section)
  std::vector<double> initial_mass, final_mass;
  double initial_momentum = 0, final_momentum = 0;
  std::int64_t steps = 0;
};

inline RiemannRun run_riemann(const RiemannProblem& problem, int cells, IceOptions options) {
  GridGeometry grid;
  grid.dimension = 1;
  grid.cells = {cells, 1, 1};
  grid.spacing = {problem.length / cells, 1, 1};
  const bool two = problem.two_materials;
  std::vector<MaterialSpec> materials;
  // c_v = 717.5 J/(kg K) only defines the output temperature: heat exchange is off by default.
  const exact::StiffenedGas& lg = problem.left_gas;
  materials.push_back({"left", stiffened_gas_eos(lg.gamma, lg.p_inf, problem.left.density), 717.5});
  if (two)
    materials.push_back(
        {"right", stiffened_gas_eos(problem.right_gas.gamma, problem.right_gas.p_inf, problem.right.density), 717.5});
  IceSolver solver(grid, materials, options);

  const std::size_t n = std::size_t(cells), nm = materials.size();
  InitialState state;
  state.volume_fraction.assign(nm, std::vector<double>(n));
  state.density.assign(nm, std::vector<double>(n));
  state.specific_energy.assign(nm, std::vector<double>(n));
  state.velocity.assign(nm, {std::vector<double>(n), {}, {}});
  for (std::size_t i = 0; i < n; ++i) {
    const bool left_side = grid.centre(0, int(i)) < problem.x0;
    const exact::GasState& s = left_side ? problem.left : problem.right;
    if (!two) {
      state.volume_fraction[0][i] = 1.0;
      state.density[0][i] = s.density;
      state.specific_energy[0][i] = stiffened_gas_energy(problem.left_gas, s.density, s.pressure);
      state.velocity[0][0][i] = s.velocity;
      continue;
    }
    // Each material at its own side's density everywhere and at the local pressure, so the
    // initial state is in pressure equilibrium; the trace fraction carries negligible mass.
    for (std::size_t m = 0; m < 2; ++m) {
      const exact::StiffenedGas& gas = m == 0 ? problem.left_gas : problem.right_gas;
      const double rho = m == 0 ? problem.left.density : problem.right.density;
      const bool home = (m == 0) == left_side;
      state.volume_fraction[m][i] = home ? 1.0 - problem.trace : problem.trace;
      state.density[m][i] = rho;
      state.specific_energy[m][i] = stiffened_gas_energy(gas, rho, s.pressure);
      if (!home && problem.trace_at_host_temperature) {
        const exact::StiffenedGas& host = m == 0 ? problem.right_gas : problem.left_gas;
        const double e = stiffened_gas_energy(host, s.density, s.pressure);
        state.specific_energy[m][i] = e;
        state.density[m][i] = (s.pressure + gas.gamma * gas.p_inf) / ((gas.gamma - 1.0) * e);
      }
      state.velocity[m][0][i] = s.velocity;
    }
  }
  solver.initialize(state);

  RiemannRun run;
  run.grid = grid;
  auto totals_into = [&](double& energy, std::vector<double>& mass, double& momentum) {
    const IceTotals t = solver.totals();
    energy = solver.total_energy();
    mass = t.mass;
    momentum = t.momentum[0];
  };
  totals_into(run.initial_energy, run.initial_mass, run.initial_momentum);
  while (solver.time() < problem.end_time * (1 - 1e-14)) {
    solver.advance(std::min(solver.stable_time_step(), problem.end_time - solver.time()));
  }
  run.steps = solver.step();
  totals_into(run.final_energy, run.final_mass, run.final_momentum);

  run.x.resize(n);
  for (std::size_t i = 0; i < n; ++i) run.x[i] = grid.centre(0, int(i));
  solver.gather(CellQuantity::pressure, 0, run.pressure);
  run.density.assign(n, 0.0);
  run.velocity.assign(n, 0.0);
  std::vector<double> bulk, u;
  for (std::size_t m = 0; m < nm; ++m) {
    solver.gather(CellQuantity::bulk_density, int(m), bulk);
    solver.gather(CellQuantity::velocity_x, int(m), u);
    for (std::size_t i = 0; i < n; ++i) {
      run.density[i] += bulk[i];
      run.velocity[i] += bulk[i] * u[i];
    }
    run.volume_fraction.emplace_back();
    solver.gather(CellQuantity::volume_fraction, int(m), run.volume_fraction.back());
  }
  for (std::size_t i = 0; i < n; ++i) run.velocity[i] /= run.density[i];
  return run;
}

// L1 norms per unit length, sum |q_i - q_exact| dx, of density, velocity and pressure against
// the exact solution averaged over each cell (8 midpoint samples: the cell average is what a
// finite-volume scheme approximates, and it removes the O(dx) bias of centre sampling at a jump).
struct L1Errors {
  double density = 0, velocity = 0, pressure = 0;
};

inline L1Errors l1_errors(const RiemannRun& run, const exact::RiemannSolution& exact, double x0, double time) {
  L1Errors e;
  const double dx = run.grid.spacing[0];
  constexpr int samples = 8;
  for (std::size_t i = 0; i < run.x.size(); ++i) {
    double rho = 0, u = 0, p = 0;
    for (int k = 0; k < samples; ++k) {
      const double x = run.x[i] + ((k + 0.5) / samples - 0.5) * dx;
      const auto q = exact.sample((x - x0) / time);
      rho += q.density / samples;
      u += q.velocity / samples;
      p += q.pressure / samples;
    }
    e.density += std::abs(run.density[i] - rho) * dx;
    e.velocity += std::abs(run.velocity[i] - u) * dx;
    e.pressure += std::abs(run.pressure[i] - p) * dx;
  }
  return e;
}

// An independent reference calculation: Godunov's first-order scheme with the exact Riemann
// solver at every face (Godunov 1959; Toro 2009 ch. 6), one stiffened gas, transmissive ends,
// at the same CFL number as the ICE run, on the same grid. Its L1 error is the yardstick for
// "how large may a first-order error be on this problem".
inline RiemannRun run_godunov(const RiemannProblem& problem, int cells, double cfl) {
  const exact::StiffenedGas gas = problem.left_gas;
  const double g = gas.gamma, pinf = gas.p_inf;
  const std::size_t n = std::size_t(cells);
  const double dx = problem.length / cells;
  std::vector<double> mass(n + 2), momentum(n + 2), energy(n + 2);  // with one ghost per end
  auto primitive = [&](std::size_t i) {
    const double rho = mass[i], u = momentum[i] / rho;
    const double p = (g - 1.0) * (energy[i] - 0.5 * rho * u * u) - g * pinf;
    return exact::GasState{rho, u, p};
  };
  for (std::size_t i = 1; i <= n; ++i) {
    const double x = (double(i) - 0.5) * dx;
    const exact::GasState& s = x < problem.x0 ? problem.left : problem.right;
    mass[i] = s.density;
    momentum[i] = s.density * s.velocity;
    energy[i] = (s.pressure + g * pinf) / (g - 1.0) + 0.5 * s.density * s.velocity * s.velocity;
  }
  std::vector<double> f_mass(n + 1), f_momentum(n + 1), f_energy(n + 1);
  double time = 0;
  RiemannRun run;
  while (time < problem.end_time * (1 - 1e-14)) {
    mass[0] = mass[1]; momentum[0] = momentum[1]; energy[0] = energy[1];
    mass[n + 1] = mass[n]; momentum[n + 1] = momentum[n]; energy[n + 1] = energy[n];
    double max_speed = 0;
    for (std::size_t i = 1; i <= n; ++i) {
      const exact::GasState s = primitive(i);
      max_speed = std::max(max_speed, std::abs(s.velocity) + std::sqrt(g * (s.pressure + pinf) / s.density));
    }
    const double dt = std::min(cfl * dx / max_speed, problem.end_time - time);
    for (std::size_t f = 0; f <= n; ++f) {
      const exact::RiemannSolution face(gas, primitive(f), gas, primitive(f + 1));
      const exact::RiemannPoint q = face.sample(0.0);
      const double e_total = q.density * (q.specific_energy + 0.5 * q.velocity * q.velocity);
      f_mass[f] = q.density * q.velocity;
      f_momentum[f] = q.density * q.velocity * q.velocity + q.pressure;
      f_energy[f] = (e_total + q.pressure) * q.velocity;
    }
    for (std::size_t i = 1; i <= n; ++i) {
      mass[i] -= dt / dx * (f_mass[i] - f_mass[i - 1]);
      momentum[i] -= dt / dx * (f_momentum[i] - f_momentum[i - 1]);
      energy[i] -= dt / dx * (f_energy[i] - f_energy[i - 1]);
    }
    time += dt;
    ++run.steps;
  }
  run.grid.dimension = 1;
  run.grid.cells = {cells, 1, 1};
  run.grid.spacing = {dx, 1, 1};
  for (std::size_t i = 1; i <= n; ++i) {
    const exact::GasState s = primitive(i);
    run.x.push_back((double(i) - 0.5) * dx);
    run.density.push_back(s.density);
    run.velocity.push_back(s.velocity);
    run.pressure.push_back(s.pressure);
  }
  return run;
}

inline double observed_order(double coarse_error, double fine_error, double refinement = 2.0) {
  return std::log(coarse_error / fine_error) / std::log(refinement);
}

// Total variation sum |q_{i+1} - q_i| over the cells whose centres lie in [x_begin, x_end].
inline double total_variation(const std::vector<double>& x, const std::vector<double>& q, double x_begin,
                              double x_end) {
  double tv = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    if (x[i] >= x_begin && x[i + 1] <= x_end) tv += std::abs(q[i + 1] - q[i]);
  return tv;
}

}  // namespace bcf::mpmice::verification
