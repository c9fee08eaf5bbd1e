// Which error a failing ICE step names when several cells fail in it: step 8 (primitives and
// equilibration) runs row by row, so the error is that of the first failing cell in row order
// (k, then j, then i) of the first patch (in patch order) that has one. This pins that order: a
// change of the loop order (column by column, the patch's whole primitive pass before its
// equilibration, reversed rows ...) names another cell and fails here.
//
// The failures are made deterministic with a gas at rest at one uniform pressure (nothing moves,
// and with power-of-two spacings and p = ρ e / 2 every value is exact, so every cell keeps its ρ
// bitwise) whose equation of state, once armed after initialize(), refuses densities above 1.5:
// the cells given ρ = 2 or 4 fail in the first step's equilibration, the others pass.
#include "ice/ice_solver.hpp"
#include "mpmice_ice_test_gases.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace bcf::mpmice {
namespace {

// p = (γ − 1) ρ e with γ = 1.5; refuses ρ > 1.5 while armed.
class ArmedGas final : public materials::EquationOfState {
public:
  explicit ArmedGas(std::shared_ptr<std::atomic<bool>> armed) : armed_(std::move(armed)) {}
  std::vector<ParameterSpec> parameters() const override { return {}; }
  void configure(const ParameterSet&) override {}
  double reference_density() const override { return 1.0; }
  materials::PressureState pressure(double rho, double e) const override {
    if (*armed_ && rho > 1.5) throw SolverError("armed test gas refuses density " + std::to_string(rho));
    return {0.5 * rho * e, 0.5 * e, 0.5 * rho};
  }
  using materials::EquationOfState::pressure;
  double density(double p, double e, double) const override { return p / (0.5 * e); }

private:
  std::shared_ptr<std::atomic<bool>> armed_;
};

struct Marked {
  int i, j, material;
  double rho;
};

constexpr int n = 8;  // 8 × 8 cells of 1/8: every cell volume and ρ V exact

// An 8 × 8 grid of `materials` materials at rest at p = 1 (each cell pure material 0 unless
// marked), patches of patch × patch cells; the marked cells get ρ and e = 2/ρ (p = 1 again, exact).
// Returns the error the first step throws.
IceError first_step_error(std::size_t materials, int patch, const std::vector<Marked>& marked) {
  auto armed = std::make_shared<std::atomic<bool>>(false);
  std::vector<MaterialSpec> specs;
  for (std::size_t m = 0; m < materials; ++m)
    specs.push_back({"gas" + std::to_string(m), std::make_shared<ArmedGas>(armed), 717.5});
  IceOptions o;
  o.threads = 1;
  o.patch_cells = {patch, patch, 1};
  IceSolver solver(test_gases::cube_grid(2, n, 0.125), specs, o);
  InitialState s = test_gases::empty_state(materials, n * n);
  for (std::size_t c = 0; c < std::size_t(n * n); ++c) {
    s.volume_fraction[0][c] = 1.0;
    s.specific_energy[0][c] = 2.0;
  }
  for (const Marked& m : marked) {
    const std::size_t c = std::size_t(m.i + n * m.j);
    s.volume_fraction[0][c] = 0.0;
    s.volume_fraction[std::size_t(m.material)][c] = 1.0;
    s.density[std::size_t(m.material)][c] = m.rho;
    s.specific_energy[std::size_t(m.material)][c] = 2.0 / m.rho;
  }
  solver.initialize(s);
  *armed = true;
  try {
    solver.advance(1e-3);
  } catch (const IceError& e) {
    return e;
  }
  ADD_FAILURE() << "the armed gas must stop the step";
  return IceError({-1, -1, -1}, "", 0, 0.0, "no error");
}

void expect_cell(const IceError& e, std::array<int, 3> cell, const std::string& material) {
  EXPECT_EQ(e.cell(), cell) << e.what();
  EXPECT_EQ(e.material(), material) << e.what();
  EXPECT_EQ(e.step(), 1);
  EXPECT_NE(e.reason().find("refuses"), std::string::npos) << e.what();
}

// One patch: (3, 2) is first in row order; (6, 2) comes later in its row, (1, 5) in a later row
// but first by column, (0, 7) first in reversed row order.
const std::vector<Marked> one_patch_cells(int material_of_first) {
  return {{6, 2, 0, 2.0}, {1, 5, 0, 4.0}, {3, 2, material_of_first, 4.0}, {0, 7, 0, 2.0}};
}

TEST(MpmiceIceErrorOrder, SingleMaterialNamesTheFirstFailingCellInRowOrder) {
  expect_cell(first_step_error(1, 8, one_patch_cells(0)), {3, 2, 0}, "gas0");
}

TEST(MpmiceIceErrorOrder, SeveralMaterialsNameTheFirstFailingCellInRowOrder) {
  // The multi-material rows (and the material named: gas1 owns the first failing cell).
  expect_cell(first_step_error(3, 8, one_patch_cells(1)), {3, 2, 0}, "gas1");
}

TEST(MpmiceIceErrorOrder, PatchOrderComesBeforeRowOrder) {
  // Patches of 4 × 4: (6, 1) lies in patch 1, (2, 3) in patch 0, (1, 6) in patch 2. Patch 0's cell
  // is named although (6, 1) comes first in the grid's row order.
  expect_cell(first_step_error(1, 4, {{6, 1, 0, 2.0}, {1, 6, 0, 2.0}, {2, 3, 0, 4.0}}), {2, 3, 0}, "gas0");
}

}  // namespace
}  // namespace bcf::mpmice
