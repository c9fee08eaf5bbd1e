// mpmice.Ice through the built plugin, as the executor drives it: the Sod example against the
// exact Riemann solution, the Sedov example's shock radius against Kamm & Timmes, structure
// loads on a plate in quiescent gas against the closed form, and the run controls (max_steps
// keeps the partial outputs, bad set-ups and options are errors naming the field).
#include "component_harness.hpp"
#include "test_support.hpp"

#include <exact/riemann.hpp>
#include <exact/sedov.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

namespace {

using bcf::test::ComponentNode;
using bcf::test::TempDir;

const bcf::Registry& registry() { return bcf::test::plugin_registry("bcf-plugin-mpmice.so"); }

std::string example(const std::string& name) { return (bcf::test::examples_dir() / "ice" / name).string(); }

const bcf::NamedArray& array(const bcf::Field& f, const std::string& name) {
  const bcf::NamedArray* a = f.find(name);
  if (!a) throw std::runtime_error("no array " + name);
  return *a;
}

double summary(const bcf::Table& t, const std::string& column) { return bcf::test::column(t, column).at(0); }

TEST(MpmiceIceComponent, SodExampleMatchesTheExactRiemannSolution) {
  TempDir out("mpmice_sod");
  ComponentNode node(registry(), "mpmice.Ice",
                     {{"setup", example("sod.setup.yaml")}, {"end_time", 0.2}, {"threads", std::int64_t{1}},
                      {"gauge_interval", 0.01}},
                     out.path(), "ice");
  node.run();
  const auto fields = node.output<bcf::Field>("fields");
  EXPECT_DOUBLE_EQ(fields->time, 0.2);
  const auto& rho = array(*fields, "density").values;
  const auto& p = array(*fields, "pressure").values;
  ASSERT_EQ(rho.size(), 200u);
  const bcf::exact::RiemannSolution exact({1.4, 0.0}, {1.0, 0.0, 1.0}, {1.4, 0.0}, {0.125, 0.0, 0.1});
  // L1 error per unit length of the density against the exact profile averaged over each cell.
  double l1 = 0.0;
  const double dx = 1.0 / 200;
  for (std::size_t i = 0; i < 200; ++i) {
    double average = 0.0;
    for (int s = 0; s < 8; ++s) {
      const double x = (double(i) + (s + 0.5) / 8.0) * dx;
      average += exact.sample((x - 0.5) / 0.2).density / 8.0;
    }
    l1 += std::abs(rho[i] - average) * dx;
  }
  // The solver run directly on the same grid gives L1(rho) = 0.00621 at 200 cells (measured in
  // tests/verification/mpmice_ice_sod_test.cpp, first order at the discontinuities as Toro 2009
  // section 16 expects); through the set-up file and the component the error must be no larger,
  // with the same 10% margin. Donor cell gives 0.0112 at 100 and about 0.009 at 200 cells.
  EXPECT_LT(l1, 1.1 * 0.00621) << "L1(rho) = " << l1;
  // The star pressure plateau (x 0.5..0.8 at t = 0.2 holds p* = 0.30313): mid-plateau cells to 1%,
  // the plateau being flat to well within that at this resolution.
  EXPECT_NEAR(p[130], exact.star_pressure(), 0.01 * exact.star_pressure());

  // The gauge at x = 0.6 is in the left star region at the end: rho*_L = 0.42632.
  const auto gauges = node.output<bcf::TimeSeries>("gauges");
  const bcf::Channel* g = gauges->find("contact_side.density");
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->values.back(), exact.star_density_left(), 0.02 * exact.star_density_left());
  EXPECT_DOUBLE_EQ(gauges->time.back(), 0.2);
  EXPECT_NEAR(gauges->find("contact_side.pressure")->values.front(), 0.1, 1e-12);  // initially the right state

  // Walls at both ends: mass and total energy are conserved to round-off (the step is
  // conservative; 1e-12 relative allows for the summation of 200 cells over ~230 steps).
  const auto table = node.output<bcf::Table>("summary");
  EXPECT_LT(std::abs(summary(*table, "mass_drift")), 1e-12);
  EXPECT_LT(std::abs(summary(*table, "energy_drift")), 1e-12);
  EXPECT_NEAR(summary(*table, "mass_initial"), 0.5 * 1.0 + 0.5 * 0.125, 1e-14);
  EXPECT_GT(summary(*table, "steps"), 100.0);
  EXPECT_EQ(summary(*table, "stopped"), 0.0);
}

TEST(MpmiceIceComponent, SedovExampleShockRadiusMatchesKammTimmes) {
  TempDir out("mpmice_sedov");
  ComponentNode node(registry(), "mpmice.Ice",
                     {{"setup", example("sedov.setup.yaml")}, {"end_time", 1.0}, {"threads", std::int64_t{1}}},
                     out.path(), "ice");
  node.run();
  const auto fields = node.output<bcf::Field>("fields");
  const auto& rho = array(*fields, "density").values;
  const bcf::exact::SedovSolution exact(3, 1.4, 1.0, 0.851072);
  const double R = exact.shock_radius(1.0);
  ASSERT_NEAR(R, 1.0, 1e-4);  // Kamm & Timmes 2007 table 5: R(1) = 1 for this energy
  // The captured shock along the axis (r = 0 column) and along the z = 0 wall (first row): the
  // outermost cell centre whose density exceeds the midpoint of the captured jump, (1 + peak)/2.
  // A conservative scheme moves a smeared shock at the Rankine-Hugoniot speed, so its midpoint
  // sits at the exact radius to within about a cell (the smearing is symmetric to first order).
  const double h = 1.2 / 80;
  auto front = [&](bool along_axis) {
    double peak = 0.0;
    for (int k = 0; k < 80; ++k) peak = std::max(peak, rho[along_axis ? std::size_t(80 * k) : std::size_t(k)]);
    double where = 0.0;
    for (int k = 0; k < 80; ++k)
      if (rho[along_axis ? std::size_t(80 * k) : std::size_t(k)] > 0.5 * (1.0 + peak)) where = (k + 0.5) * h;
    return where;
  };
  EXPECT_NEAR(front(false), R, 1.5 * h);
  // Along the axis the front lags by 2.2 cells (measured: 0.9675 at 80 cells), about one cell more
  // than at the equator: an axis error of the solver (reported; the cells on r = 0 have the
  // smallest volumes), bounded here at 3 cells so that a worse axis treatment fails.
  EXPECT_NEAR(front(true), R, 3.0 * h);
  // Energy: the walls and axis reflect and nothing reaches the outflow faces by t = 1, so the
  // total energy is what the hot spot got: E/(4 pi) per radian (half the sphere in the domain).
  const auto table = node.output<bcf::Table>("summary");
  EXPECT_NEAR(summary(*table, "energy_final"), 0.851072 / (4.0 * 3.14159265358979323846), 1e-4 * 0.0677);
}

TEST(MpmiceIceComponent, ThreeDimensionalOctantBlastIsSymmetricAndReachesKammTimmesRadius) {
  // The Sedov blast of the example in 3D cartesian: one octant with reflecting walls at x, y, z = 0,
  // 24^3 cells of 0.05, the energy E/8 = 0.851072/8 in the grid-aligned corner box [0, 0.1]^3
  // (e = E / (rho0 (0.2)^3) = 106.384 J/kg for the mirrored cube of side 0.2).
  TempDir out("mpmice_octant");
  bcf::test::write_file(out.path() / "octant.setup.yaml", R"(bcf_ice_setup: 1
grid: {dimension: 3, cells: [24, 24, 24], lower: [0, 0, 0], upper: [1.2, 1.2, 1.2], patch: [12, 12, 12]}
materials:
  - {name: gas, eos: {model: ideal-gas, gamma: 1.4}, cv: 1.0}
background: {material: gas, density: 1.0, pressure: 1.0e-6}
regions:
  - {name: hot, material: gas, box: {lower: [0, 0, 0], upper: [0.1, 0.1, 0.1]}, density: 1.0, specific_energy: 106.384}
boundaries: {x-: wall, y-: wall, z-: wall, x+: outflow, y+: outflow, z+: outflow}
)");
  ComponentNode node(registry(), "mpmice.Ice",
                     {{"setup", (out.path() / "octant.setup.yaml").string()}, {"end_time", 1.0},
                      {"threads", std::int64_t{1}}},
                     out.path(), "ice");
  node.run();
  const auto fields = node.output<bcf::Field>("fields");
  const auto& rho = array(*fields, "density").values;
  const double h = 0.05;
  // The front (outermost centre above the midpoint of the captured jump) along each axis.
  auto front = [&](int axis) {
    const std::size_t stride = axis == 0 ? 1 : axis == 1 ? 24 : 576;
    double peak = 0.0, where = 0.0;
    for (std::size_t k = 0; k < 24; ++k) peak = std::max(peak, rho[k * stride]);
    for (std::size_t k = 0; k < 24; ++k)
      if (rho[k * stride] > 0.5 * (1.0 + peak)) where = (double(k) + 0.5) * h;
    return where;
  };
  const double fx = front(0), fy = front(1), fz = front(2);
  std::printf("octant fronts x %.4f y %.4f z %.4f\n", fx, fy, fz);
  // The scheme treats the three axes alike (dimension by dimension, same face formulas), so the
  // fronts agree to the cell; and at 24 cells the front lies within 2 cells of R(1) = 1
  // (Kamm & Timmes 2007), the coarser grid and hot spot (2 cells) smearing it more than the
  // 80-cell axisymmetric example.
  EXPECT_EQ(fx, fy);
  EXPECT_EQ(fy, fz);
  const bcf::exact::SedovSolution exact(3, 1.4, 1.0, 0.851072);
  EXPECT_NEAR(fx, exact.shock_radius(1.0), 2.0 * h);
  const auto table = node.output<bcf::Table>("summary");
  EXPECT_NEAR(summary(*table, "energy_final"), 0.851072 / 8.0, 1e-4 * 0.851072 / 8.0);
}

// A thin plate, one sheet of two triangles with normal +y, at y = 0.52, x 0.25..0.85, extruded
// along z over 2 m: area 1.2 m^2.
bcf::SurfaceMesh plate() {
  bcf::SurfaceMesh m;
  m.name = "plate";
  m.vertices = {0.25, 0.52, -1, 0.85, 0.52, -1, 0.85, 0.52, 1, 0.25, 0.52, 1};
  m.triangles = {0, 2, 1, 0, 3, 2};
  return m;
}

TEST(MpmiceIceComponent, PlateInQuiescentGasCarriesItsOverpressureTimesArea) {
  TempDir out("mpmice_plate");
  bcf::test::write_file(out.path() / "plate.setup.yaml", R"(bcf_ice_setup: 1
grid: {dimension: 2, cells: [20, 20], lower: [0, 0], upper: [1, 1]}
materials:
  - {name: air, eos: {model: ideal-gas, gamma: 1.4}, cv: 717.6}
background: {material: air, pressure: 1.0e5, temperature: 300}
structure: {blocking: crossed, ambient_pressure: 0.9e5}
)");
  ComponentNode node(registry(), "mpmice.Ice",
                     {{"setup", (out.path() / "plate.setup.yaml").string()},
                      {"end_time", 1e-3},
                      {"threads", std::int64_t{1}}},
                     out.path(), "ice");
  node.input("structure", std::make_shared<bcf::SurfaceMesh>(plate()));
  node.run();
  // Gas at rest stays at rest with a rigid obstacle in it, so every segment sees 1e5 Pa: the
  // overpressure over the 0.9e5 Pa ambient is 1e4 Pa, the force -1e4 Pa * 1.2 m^2 along -y
  // (against the outward normal +y), and the impulse that force times 1 ms (1e-9 relative:
  // round-off in the quiescent state and the trapezoidal sum).
  const auto loads = node.output<bcf::LoadCurves>("loads");
  ASSERT_EQ(loads->curves.size(), 2u + 3u);
  for (int s = 0; s < 2; ++s) {
    EXPECT_EQ(loads->curves[std::size_t(s)].segment_set, s + 1);
    EXPECT_EQ(loads->curves[std::size_t(s)].quantity, "pressure");
    EXPECT_NEAR(loads->curves[std::size_t(s)].value.back(), 1e4, 1e-9 * 1e4);
  }
  EXPECT_EQ(loads->curves[3].name, "total force y");
  EXPECT_NEAR(loads->curves[3].value.back(), -1.2e4, 1e-9 * 1.2e4);
  const auto table = node.output<bcf::Table>("summary");
  EXPECT_NEAR(summary(*table, "impulse_y"), -1.2e4 * 1e-3, 1e-9 * 12.0);
  EXPECT_NEAR(summary(*table, "impulse_x"), 0.0, 1e-12);
  // 0.05 m cells: the plate at y = 0.52 crosses row 10, x 0.25..0.85 cells 5..17.
  EXPECT_EQ(summary(*table, "open_cells"), 400.0 - 13.0);
  // Blocked cells hold no fluid in the fields.
  const auto fields = node.output<bcf::Field>("fields");
  EXPECT_EQ(array(*fields, "density").values[10 * 20 + 8], 0.0);
  EXPECT_GT(array(*fields, "density").values[11 * 20 + 8], 1.0);
}

// A closed box (x 0.8..0.9, y 0..0.2, z -1..1) spanning a 2D channel: a rigid wall across it.
bcf::SurfaceMesh wall_box() {
  bcf::SurfaceMesh m;
  m.name = "wall";
  const double x[2] = {0.8, 0.9}, y[2] = {0.0, 0.2}, z[2] = {-1.0, 1.0};
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) m.vertices.insert(m.vertices.end(), {x[i], y[j], z[k]});
  m.triangles = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
  return m;
}

TEST(MpmiceIceComponent, ReflectedSodShockLoadsARigidWallWithTheExactReflectedPressure) {
  // Sod's shock (left state behind it: rho 0.26557, u* 0.92745, p* 0.30313) runs into a rigid
  // wall at x = 0.8 at t = 0.3/1.7522 = 0.171 and reflects. Between the wall and the reflected
  // shock the gas is at rest at the reflected pressure, the star pressure of the symmetric
  // Riemann problem (shocked state against its mirror image, Toro 2009 section 4.3).
  TempDir out("mpmice_reflection");
  bcf::test::write_file(out.path() / "reflection.setup.yaml", R"(bcf_ice_setup: 1
grid: {dimension: 2, cells: [100, 20], lower: [0, 0], upper: [1, 0.2]}
materials:
  - {name: gas, eos: {model: ideal-gas, gamma: 1.4}, cv: 1.0}
background: {material: gas, density: 0.125, pressure: 0.1}
regions:
  - {name: driver, material: gas, box: {lower: [0, 0], upper: [0.5, 0.2]}, density: 1.0, pressure: 1.0}
boundaries: {x-: wall, x+: wall, y-: wall, y+: wall}
structure: {blocking: inside}
)");
  ComponentNode node(registry(), "mpmice.Ice",
                     {{"setup", (out.path() / "reflection.setup.yaml").string()}, {"end_time", 0.24},
                      {"threads", std::int64_t{1}}},
                     out.path(), "ice");
  node.input("structure", std::make_shared<bcf::SurfaceMesh>(wall_box()));
  node.run();
  const bcf::exact::RiemannSolution sod({1.4, 0.0}, {1.0, 0.0, 1.0}, {1.4, 0.0}, {0.125, 0.0, 0.1});
  const bcf::exact::GasState shocked{sod.star_density_right(), sod.star_velocity(), sod.star_pressure()};
  const bcf::exact::RiemannSolution reflection({1.4, 0.0}, shocked, {1.4, 0.0},
                                               {shocked.density, -shocked.velocity, shocked.pressure});
  const double p_reflected = reflection.star_pressure();  // 0.7804: 2.6 times the incident p*
  const auto loads = node.output<bcf::LoadCurves>("loads");
  // Triangles 8 and 9 are the box's x = 0.8 face (normal -x), loaded from the channel; the
  // overpressure is over the ambient 0.1 (the background pressure). At t = 0.24 the reflected shock
  // has moved about 0.06 back from the wall (exact speed ~0.84), so the cell next to the wall is
  // well inside the plateau: the captured plateau is within 2% of the exact value (the same
  // resolution as the 1D Sod plateau check, one cell of 0.01).
  for (std::size_t t : {std::size_t(8), std::size_t(9)}) {
    const auto& curve = loads->curves[t];
    EXPECT_NEAR(curve.value.back() + 0.1, p_reflected, 0.02 * p_reflected) << "segment " << t + 1;
    // Before the shock arrives the face sees the undisturbed right state.
    EXPECT_NEAR(curve.value.front(), 0.0, 1e-12);
  }
  // The net force on the wall box is along +x (pushed downstream) and equals the face load:
  // (p - p_ambient) times the face area 0.2 m x 2 m, for both face triangles together.
  const auto& fx = loads->curves[12].value;
  EXPECT_EQ(loads->curves[12].name, "total force x");
  EXPECT_NEAR(fx.back(), (loads->curves[8].value.back() + loads->curves[9].value.back()) / 2.0 * 0.4,
              1e-12 * 0.4);
  EXPECT_GT(fx.back(), 0.0);
}

TEST(MpmiceIceComponent, MaxStepsStopsKeepingTheOutputs) {
  TempDir out("mpmice_max_steps");
  ComponentNode node(registry(), "mpmice.Ice",
                     {{"setup", example("sod.setup.yaml")},
                      {"end_time", 0.2},
                      {"max_steps", std::int64_t{3}},
                      {"threads", std::int64_t{1}}},
                     out.path(), "ice");
  node.run();
  const auto table = node.output<bcf::Table>("summary");
  EXPECT_EQ(summary(*table, "steps"), 3.0);
  EXPECT_EQ(summary(*table, "stopped"), 1.0);
  const auto fields = node.output<bcf::Field>("fields");
  EXPECT_GT(fields->time, 0.0);
  EXPECT_LT(fields->time, 0.2);
  EXPECT_EQ(node.output<bcf::TimeSeries>("gauges")->time.size(), 4u);  // t = 0 and each step (interval 0)
}

// The density field of a run of mpmice.Ice with the Boolean parameter `name` given as `value`, or
// left to its default when `value` is empty.
std::vector<double> density_with_switch(const TempDir& out, bcf::test::Overrides parameters, const std::string& name,
                                        std::optional<bool> value, const std::string& run_name) {
  if (value) parameters.emplace(name, *value);
  ComponentNode node(registry(), "mpmice.Ice", parameters, out.path(), run_name);
  node.run();
  return array(*node.output<bcf::Field>("fields"), "density").values;
}

// The component parameter corner_transport reaches the solver: the Sedov example (to t = 1, as
// above) with the corner pieces on differs from the default run, whose fields are bitwise those
// of corner_transport: false (the default is off); both put the front at the equator within 1.5
// cells of Kamm & Timmes, the bound of the test above.
TEST(MpmiceIceComponent, CornerTransportParameterReachesTheSolver) {
  TempDir out("mpmice_corners");
  const bcf::test::Overrides sedov{{"setup", example("sedov.setup.yaml")}, {"end_time", 1.0}, {"threads", std::int64_t{1}}};
  const auto by_default = density_with_switch(out, sedov, "corner_transport", std::nullopt, "default");
  const auto off = density_with_switch(out, sedov, "corner_transport", false, "off");
  const auto on = density_with_switch(out, sedov, "corner_transport", true, "on");
  ASSERT_EQ(by_default.size(), 6400u);
  EXPECT_EQ(by_default, off);
  double largest_difference = 0.0;
  for (std::size_t c = 0; c < on.size(); ++c) largest_difference = std::max(largest_difference, std::abs(on[c] - off[c]));
  // The corner pieces move mass across cell corners the face-normal slabs do not: near the
  // front, where the density jumps by ~5, a fraction of a per cent of that is the least to expect.
  EXPECT_GT(largest_difference, 1e-3);
  const bcf::exact::SedovSolution exact(3, 1.4, 1.0, 0.851072);
  const double R = exact.shock_radius(1.0), h = 1.2 / 80;
  for (const auto* rho : {&off, &on}) {
    double peak = 0.0, where = 0.0;
    for (int k = 0; k < 80; ++k) peak = std::max(peak, (*rho)[std::size_t(k)]);
    for (int k = 0; k < 80; ++k)
      if ((*rho)[std::size_t(k)] > 0.5 * (1.0 + peak)) where = (k + 0.5) * h;
    EXPECT_NEAR(where, R, 1.5 * h);
  }
}

// The component parameter time_centred reaches the solver: Uintah's tube (the example's set-up, the
// deck's cfl 0.25, 0.5 ms) with it off differs from the default, whose fields are bitwise those of
// time_centred: true, and the default's density error against the exact solution at the cell
// centres, Σ|e|Δx/ρ_L, is below Uintah's 0.0042 (measured 0.00397; off, Uintah's levels, 0.00453,
// as mpmice_ice_uintah_tube_test, which builds the same problem through the solver API).
TEST(MpmiceIceComponent, TimeCentredParameterReachesTheSolver) {
  TempDir out("mpmice_time_centred");
  const bcf::test::Overrides tube{{"setup", example("uintah_riemann_sm.setup.yaml")}, {"end_time", 0.0005}, {"cfl", 0.25},
                                  {"threads", std::int64_t{1}}};
  const auto by_default = density_with_switch(out, tube, "time_centred", std::nullopt, "default");
  const auto off = density_with_switch(out, tube, "time_centred", false, "off");
  const auto on = density_with_switch(out, tube, "time_centred", true, "on");
  ASSERT_EQ(by_default.size(), 250u);
  EXPECT_EQ(by_default, on);
  const double rho_left = 1.1768292682926831, dx = 1.0 / 250;
  const bcf::exact::RiemannSolution exact({1.4, 0.0}, {rho_left, 0.0, 101325.0}, {1.4, 0.0}, {0.1 * rho_left, 0.0, 10132.5});
  auto error = [&](const std::vector<double>& rho) {
    double sum = 0.0;
    for (std::size_t i = 0; i < rho.size(); ++i) sum += std::abs(rho[i] - exact.sample(((double(i) + 0.5) * dx - 0.5) / 0.0005).density);
    return sum * dx / rho_left;
  };
  std::printf("Uintah tube through the component: L1/rho_L %.5f (Uintah's levels), %.5f (time-centred), %.5f (default)\n", error(off),
              error(on), error(by_default));
  EXPECT_LT(error(on), 0.0042);
  EXPECT_LT(error(on), 0.9 * error(off));
}

TEST(MpmiceIceComponent, BadSetupAndSolverOptionsAreErrorsNamingTheField) {
  TempDir out("mpmice_errors");
  bcf::test::write_file(out.path() / "bad.setup.yaml", R"(bcf_ice_setup: 1
grid: {dimension: 1, cells: [10], lower: [0], upper: [1]}
materials:
  - {name: air, eos: {model: ideal-gas, gamma: 1.4}, cv: 717.6}
regions:
  - {material: sand, box: {lower: [0], upper: [0.5]}, pressure: 1.0e5, temperature: 300}
)");
  {
    ComponentNode node(registry(), "mpmice.Ice", {{"setup", (out.path() / "bad.setup.yaml").string()}, {"end_time", 1e-3}},
                       out.path(), "ice");
    const std::string e = bcf::test::error_of([&] { node.run(); });
    EXPECT_NE(e.find("bad.setup.yaml:6:"), std::string::npos) << e;
    EXPECT_NE(e.find("'regions[0].material': unknown material 'sand'"), std::string::npos) << e;
  }
  {
    ComponentNode node(registry(), "mpmice.Ice",
                       {{"setup", example("sod.setup.yaml")}, {"end_time", 0.2}, {"cfl", 1.5}}, out.path(), "ice");
    const std::string e = bcf::test::error_of([&] { node.run(); });
    EXPECT_NE(e.find("parameter 'cfl'"), std::string::npos) << e;
  }
  {
    ComponentNode node(registry(), "mpmice.Ice",
                       {{"setup", example("sod.setup.yaml")}, {"end_time", 0.2}, {"field_times", std::vector<double>{0.1, 0.05}}},
                       out.path(), "ice");
    const std::string e = bcf::test::error_of([&] { node.run(); });
    EXPECT_NE(e.find("parameter 'field_times': times must increase"), std::string::npos) << e;
  }
}

}  // namespace
