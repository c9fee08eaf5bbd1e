#include "ice/equilibration.hpp"

#include <bcf/sdk/error.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bcf::mpmice {

namespace {

struct Residual {
  bool admissible = true;  // every EOS could be inverted at this pressure
  double value = 0.0;      // Σθ − 1
  double slope = 0.0;      // dR/dP
};

Residual evaluate(std::span<EquilibrationMaterial> materials, double p, double filled_volume) {
  Residual r;
  double sum_theta = 0.0;
  for (auto& m : materials) {
    if (m.bulk_density <= 0.0) continue;
    try {
      const double rho = m.eos->density(p, m.specific_energy, m.material_density);
      if (!(rho > 0.0) || !std::isfinite(rho)) {
        r.admissible = false;
        return r;
      }
      const materials::PressureState s = m.eos->pressure(rho, m.specific_energy);
      m.eos_state = s;  // kept for the sound speed if this pressure is the solution
      m.material_density = rho;
      m.volume_fraction = m.bulk_density / rho;
      sum_theta += m.volume_fraction;
      // dθ/dP = −θ / (ρ° ∂p/∂ρ) (brief §1.2); a non-positive ∂p/∂ρ leaves the slope unusable.
      r.slope -= m.volume_fraction / (rho * s.dp_drho);
    } catch (const SolverError&) {
      r.admissible = false;
      return r;
    }
  }
  r.value = sum_theta - filled_volume;
  return r;
}

}  // namespace

EquilibrationResult equilibrate(std::span<EquilibrationMaterial> materials, double pressure_guess,
                                int max_iterations, double tolerance, double filled_volume) {
  EquilibrationResult result;
  const double inf = std::numeric_limits<double>::infinity();
  double low = -inf;  // R > 0 here (pressure too low)
  double high = inf;  // R < 0 here
  double p = std::isfinite(pressure_guess) ? pressure_guess : 0.0;
  double last_admissible = std::numeric_limits<double>::quiet_NaN();
  for (int iteration = 1; iteration <= max_iterations; ++iteration) {
    result.iterations = iteration;
    const Residual r = evaluate(materials, p, filled_volume);
    double next;
    if (!r.admissible) {
      low = std::max(low, p);
      next = std::isfinite(high) ? 0.5 * (low + high)
             : std::isfinite(last_admissible) ? 0.5 * (p + last_admissible)
                                              : std::abs(p) * 2.0 + 1.0;
    } else {
      last_admissible = p;
      result.residual = r.value;
      if (std::abs(r.value) <= tolerance) {
        result.pressure = p;
        result.converged = true;
        break;
      }
      if (r.value > 0.0) low = std::max(low, p);
      else high = std::min(high, p);
      // Bracket as narrow as the arithmetic allows: accept if the residual is near the tolerance.
      if (std::isfinite(low) && std::isfinite(high) &&
          high - low <= 8.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(low), std::abs(high))) {
        result.pressure = p;
        result.converged = std::abs(r.value) <= 1e3 * tolerance;
        if (!result.converged) result.failure = "pressure bracket collapsed above the tolerance";
        return result;
      }
      next = (r.slope < 0.0 && std::isfinite(r.slope)) ? p - r.value / r.slope : std::numeric_limits<double>::quiet_NaN();
      if (!(next > low && next < high)) {
        const double scale = std::max(std::abs(p), 1e-30);
        if (std::isfinite(low) && std::isfinite(high)) next = 0.5 * (low + high);
        else if (std::isfinite(low)) next = p + 2.0 * scale;
        else next = p - 2.0 * scale;
      }
    }
    p = next;
  }
  if (!result.converged) {
    result.pressure = p;
    if (!result.failure) result.failure = "equilibration pressure did not converge";
    return result;
  }
  // Sound speeds at the solution, from the EOS state of the last evaluation (at the solution's
  // ρ° and e, so the same values a new call would return).
  for (auto& m : materials) {
    if (m.bulk_density <= 0.0) continue;
    const materials::PressureState& s = m.eos_state;
    const double c2 = s.dp_drho + s.dp_de * s.pressure / (m.material_density * m.material_density);
    if (!(c2 > 0.0)) {
      result.converged = false;
      result.failure = "non-positive sound speed squared at the equilibrium";
      return result;
    }
    m.sound_speed = std::sqrt(c2);
  }
  return result;
}

bool negative_energy_matters(const materials::EquationOfState& eos, double rho, double e) {
  try {
    return eos.pressure(rho, e).dp_de != 0.0;
  } catch (const SolverError&) {
    return true;
  }
}

}  // namespace bcf::mpmice
