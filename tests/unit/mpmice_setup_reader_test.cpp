// The ICE set-up file reader: a valid two-material file resolves its states through the EOS
// (checked against closed forms), the default background is sea-level air, the soil plugin's
// Tillotson is reached by name, explosives come from the library, and every bad input is an
// error naming the file, the line and the field.
#include "burn/programmed_burn.hpp"
#include "setup/burn_model.hpp"
#include "setup/explosive_materials.hpp"
#include "setup/initial_state_builder.hpp"
#include "setup/setup_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mpmice_setup_test_support.hpp"

namespace {

using namespace bcf::mpmice;

SetupSources sources() {
  SetupSources s;
  s.eos = setup_testing::eos_factory();
  return s;
}

ProblemSetup read(const std::string& text) { return read_setup_text(text, "case.yaml", sources()); }

// The SetupError a text raises (fails the test when it raises none).
SetupError error_of(const std::string& text) {
  try {
    read(text);
  } catch (const SetupError& e) {
    return e;
  }
  ADD_FAILURE() << "no SetupError for:\n" << text;
  return SetupError("", 0, 0, "", "");
}

const std::string water_air = R"(bcf_ice_setup: 1
grid:
  dimension: 1
  cells: [100]
  lower: [0]
  upper: [1]
materials:
  - name: air
    eos: {model: ideal-gas, gamma: 1.4}
    cv: 717.6
  - name: water
    eos: {model: stiffened-gas, gamma: 4.4, p_inf: 6.0e8}
    cv: 4186
background: {material: air, density: 50, pressure: 1.0e5}
regions:
  - name: column
    material: water
    box: {lower: [0], upper: [0.7]}
    density: 1000
    pressure: 1.0e9
boundaries: {x-: wall, x+: outflow}
gauges:
  - {name: interface, position: [0.7]}
)";

TEST(MpmiceSetupReader, WaterAirStatesFollowFromTheEos) {
  const ProblemSetup s = read(water_air);
  EXPECT_EQ(s.grid.dimension, 1);
  EXPECT_EQ(s.grid.cells[0], 100);
  EXPECT_DOUBLE_EQ(s.grid.spacing[0], 0.01);
  ASSERT_EQ(s.materials.size(), 2u);
  ASSERT_EQ(s.regions.size(), 1u);
  // Stiffened gas: e = (p + gamma p_inf) / ((gamma - 1) rho) (Saurel & Abgrall 1999 form), inverted
  // by Newton, exact for an EOS linear in e; 1e-12 relative is round-off.
  const double e_water = (1.0e9 + 4.4 * 6.0e8) / (3.4 * 1000.0);
  EXPECT_NEAR(s.regions[0].state.specific_energy, e_water, 1e-12 * e_water);
  // Ideal gas: e = p / ((gamma - 1) rho).
  EXPECT_NEAR(s.background.state.specific_energy, 1.0e5 / (0.4 * 50.0), 1e-9);
  EXPECT_EQ(s.boundaries[0][0], BoundaryKind::wall);
  EXPECT_EQ(s.boundaries[0][1], BoundaryKind::outflow);
  ASSERT_EQ(s.gauges.size(), 1u);
  EXPECT_DOUBLE_EQ(s.gauges[0].position[0], 0.7);
}

TEST(MpmiceSetupReader, DefaultBackgroundIsSeaLevelAir) {
  const ProblemSetup s = read(R"(bcf_ice_setup: 1
grid: {dimension: 2, coordinates: axisymmetric, cells: [4, 4], lower: [0, 0], upper: [1, 1]}
materials:
  - {name: gas, eos: {model: ideal-gas, gamma: 1.4}, cv: 717.6}
)");
  const auto& air = s.materials[s.background.material];
  EXPECT_EQ(air.spec.name, "air");
  // rho = p / ((gamma - 1) c_v T) at 101325 Pa and 288.15 K (ISO 2533 sea level): 1.2253 kg/m^3,
  // the standard 1.225 to the precision of c_v = 717.6.
  EXPECT_NEAR(s.background.state.density, 101325.0 / (0.4 * 717.6 * 288.15), 1e-12);
  EXPECT_NEAR(s.background.state.density, 1.225, 1e-3);
  EXPECT_EQ(s.boundaries[0][0], BoundaryKind::axis);  // r = 0 is the axis by default
}

TEST(MpmiceSetupReader, SoilTillotsonFromTheSoilPluginAtOneAtmosphere) {
  const ProblemSetup s = read(R"(bcf_ice_setup: 1
grid: {dimension: 1, cells: [10], lower: [0], upper: [1]}
materials:
  - {name: soil, eos: {model: tillotson, preset: paper-soil}, cv: 800}
background: {material: soil, density: 1700, pressure: 101325}
)");
  // The paper's soil at rho0 and 1 atm: (a + b/(e/E0 + 1)) rho0 e = p, a quadratic in e solved in
  // closed form (the root without cancellation), independently of the reader's Newton iteration.
  const double a = 0.5, b = 1.3, E0 = 6e6, q = 101325.0 / 1700.0;
  const double qb = (a + b) * E0 - q;
  const double e = 2.0 * q * E0 / (qb + std::sqrt(qb * qb + 4.0 * a * q * E0));
  EXPECT_NEAR(s.background.state.specific_energy, e, 1e-9 * e);
}

TEST(MpmiceSetupReader, ExplosiveFromTheLibrary) {
  SetupSources src = sources();
  // PBX 9501 has an unreacted Murnaghan and products JWL in the library; C-4 has only its products.
  src.explosive = [](const std::string&) -> ExplosiveMaterials { throw bcf::Error("unused"); };
  const std::string text = R"(bcf_ice_setup: 1
grid: {dimension: 1, cells: [10], lower: [0], upper: [1]}
materials:
  - {name: air, eos: {model: ideal-gas, gamma: 1.4}, cv: 717.6}
  - {name: hmx, explosive: PBX 9501}
  - {name: c4, explosive: C-4}
regions:
  - {name: charge, material: hmx, box: {lower: [0], upper: [0.1]}, pressure: 101325, temperature: 288.15}
  - {name: products, material: c4.products, box: {lower: [0.5], upper: [0.6]}, density: 1601, specific_energy: 5.6215e6}
burn: {model: programmed, explosive: hmx, initiation: {point: [0]}}
)";
  // Through the component's own explosive factory (setup/explosive_materials.hpp).
  ProblemSetup s;
  {
    SetupSources real = sources();
    real.explosive = [&real](const std::string& name) { return explosive_materials(name, real.eos); };
    s = read_setup_text(text, "case.yaml", real);
  }
  ASSERT_NE(s.material_index("hmx"), std::size_t(-1));
  ASSERT_NE(s.material_index("hmx.products"), std::size_t(-1));
  EXPECT_EQ(s.material_index("c4"), std::size_t(-1));  // no unreacted EOS for C-4
  ASSERT_NE(s.material_index("c4.products"), std::size_t(-1));
  // Murnaghan with p0 = 1 atm and no thermal term: rho = rho0 = 1840 at 1 atm (library, Dobratz 1985).
  EXPECT_NEAR(s.regions[0].state.density, 1840.0, 1e-9 * 1840.0);
  // Products at rho0 with e = E0/rho0 = 9e9/1601: the JWL at V = 1 (an independent evaluation of
  // Lee, Hornig & Kury's form with the library's C-4 set) gives the constant-volume explosion pressure.
  const double V = 1.0, A = 609.77e9, B = 12.95e9, R1 = 4.5, R2 = 1.4, w = 0.25;
  const double p_cv = A * (1 - w / (R1 * V)) * std::exp(-R1 * V) + B * (1 - w / (R2 * V)) * std::exp(-R2 * V) +
                      w * 1601.0 * 5.6215e6 / V;
  EXPECT_NEAR(s.regions[1].state.pressure, p_cv, 1e-9 * p_cv);
  ASSERT_TRUE(s.burn);
  EXPECT_EQ(s.burn->reactant, s.material_index("hmx"));
  EXPECT_EQ(s.burn->products, s.material_index("hmx.products"));
  // The burn model it makes: a programmed burn from the point x = 0 at the library's D_CJ of
  // PBX 9501, 8800 m/s (Dobratz & Crawford 1985): the front reaches x = 0.1 m at 0.1/8800 s.
  const auto model = make_burn_model(s);
  ASSERT_TRUE(model);
  const auto* programmed = dynamic_cast<const ProgrammedBurn*>(model.get());
  ASSERT_TRUE(programmed);
  EXPECT_NEAR(programmed->lighting_time({0.1, 0.0, 0.0}), 0.1 / 8800.0, 1e-15);
}

void expect_error(const std::string& text, int line, const std::string& field, const std::string& words) {
  const SetupError e = error_of(text);
  EXPECT_EQ(e.file(), "case.yaml");
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.field(), field) << e.what();
  EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  EXPECT_EQ(e.parameter(), "setup");
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(MpmiceSetupReader, UnknownMaterialNamesFileLineAndField) {
  expect_error(replace(water_air, "    material: water", "    material: sand"), 17, "regions[0].material",
               "unknown material 'sand' (defined: air, water)");
}

TEST(MpmiceSetupReader, UnknownEosModel) {
  expect_error(replace(water_air, "model: stiffened-gas", "model: stiffend-gas"), 12, "materials[1].eos.model",
               "unknown equation of state 'stiffend-gas'");
}

TEST(MpmiceSetupReader, UnknownAndMissingEosParameters) {
  expect_error(replace(water_air, "gamma: 4.4,", "gama: 4.4,"), 12, "materials[1].eos.gama", "unknown parameter");
  // JWL has no default for A: a required parameter.
  expect_error(replace(water_air, "{model: stiffened-gas, gamma: 4.4, p_inf: 6.0e8}",
                       "{model: jwl, rho0: 1601, B: 1, R1: 4.5, R2: 1.4, omega: 0.25}"),
               12, "materials[1].eos", "missing required parameter 'A'");
  // Out of the EOS's declared range.
  // The numbers as the shortest text that reads back (0.9, not 0.90000000000000002).
  expect_error(replace(water_air, "gamma: 4.4,", "gamma: 0.9,"), 12, "materials[1].eos.gamma", "must be > 1, got 0.9");
  EXPECT_EQ(std::string(error_of(replace(water_air, "gamma: 4.4,", "gamma: 0.9,")).what()).find("0.9000"), std::string::npos);
}

TEST(MpmiceSetupReader, NegativeDensity) {
  expect_error(replace(water_air, "    density: 1000", "    density: -1000"), 19, "regions[0].density", "must be > 0");
}

TEST(MpmiceSetupReader, UnknownKey) {
  expect_error(replace(water_air, "  cells: [100]", "  cels: [100]"), 4, "grid.cels", "unknown key");
  expect_error(replace(water_air, "boundaries: {x-: wall", "boundaries: {x-: wal"), 21, "boundaries.x-",
               "unknown boundary 'wal'");
}

TEST(MpmiceSetupReader, StateNeedsExactlyTwoQuantities) {
  expect_error(replace(water_air, "    pressure: 1.0e9\n", "    pressure: 1.0e9\n    temperature: 300\n"), 16,
               "regions[0]", "give exactly two of pressure, density and temperature");
}

TEST(MpmiceSetupReader, RegionOutsideAxisymmetryAndBadGrid) {
  expect_error(replace(water_air, "  upper: [1]", "  upper: [-1]"), 6, "grid.upper[0]", "above the lower corner");
  expect_error(R"(bcf_ice_setup: 1
grid: {dimension: 2, coordinates: axisymmetric, cells: [4, 4], lower: [0, 0], upper: [1, 1]}
materials:
  - {name: gas, eos: {model: ideal-gas}, cv: 717.6}
regions:
  - {material: gas, sphere: {centre: [0.2, 0.5], radius: 0.1}, density: 1, pressure: 1}
)",
               6, "regions[0].sphere.centre", "on the axis");
}

TEST(MpmiceSetupReader, GravityIsAVectorAlongZInAxisymmetricRuns) {
  const std::string base = R"(bcf_ice_setup: 1
grid: {dimension: 2, coordinates: axisymmetric, cells: [4, 4], lower: [0, 0], upper: [1, 1]}
materials:
  - {name: gas, eos: {model: ideal-gas}, cv: 717.6}
gravity: [0, -9.81]
)";
  EXPECT_DOUBLE_EQ(read(base).gravity[1], -9.81);
  expect_error(replace(base, "[0, -9.81]", "[1, -9.81]"), 5, "gravity[0]", "gravity is along z");
  expect_error(replace(base, "[0, -9.81]", "[-9.81]"), 5, "gravity", "expected a list of 2 numbers");
}

TEST(MpmiceSetupReader, HydrostaticBackgroundFollowsTheLinearPressureProfile) {
  const std::string text = R"(bcf_ice_setup: 1
grid: {dimension: 1, cells: [10], lower: [0], upper: [100]}
materials:
  - {name: air, eos: {model: ideal-gas, gamma: 1.4}, cv: 717.6}
gravity: [-9.81]
background: {material: air, pressure: 101325, temperature: 288.15, hydrostatic_reference: [0]}
)";
  const ProblemSetup s = read(text);
  const InitialState init = build_initial_state(s, rasterise(s.grid, {}, 1));
  const double rho_ref = 101325.0 / (0.4 * 717.6 * 288.15);
  for (int i = 0; i < 10; ++i) {
    const auto c = std::size_t(i);
    // p = p_ref + rho_ref g (x - x_ref) at the centre, at the background's energy: the ideal gas
    // gives it back from (rho, e) to round-off. 100 m of air: 1.2 kPa, about 1 % of p_ref.
    const double expected = 101325.0 - rho_ref * 9.81 * (10.0 * i + 5.0);
    const double p = s.materials[0].spec.eos->pressure(init.density[0][c], init.specific_energy[0][c]).pressure;
    EXPECT_NEAR(p, expected, 1e-9 * expected) << i;
  }
  expect_error(replace(text, "gravity: [-9.81]\n", ""), 5, "background.hydrostatic_reference", "needs 'gravity'");
}

TEST(MpmiceSetupReader, YamlSyntaxErrorHasItsLine) {
  const SetupError e = error_of("bcf_ice_setup: 1\ngrid: {dimension: 1\nmaterials: []\n");
  EXPECT_GE(e.line(), 2) << e.what();
  EXPECT_NE(std::string(e.what()).find("YAML syntax"), std::string::npos);
}

TEST(MpmiceSetupReader, EqualPriorityOverlapNamesBothRegionsWithTheirLines) {
  const std::string text = replace(water_air, "boundaries:", R"(  - name: bubble
    material: air
    box: {lower: [0.6], upper: [0.8]}
    priority: 0
    density: 1
    pressure: 1.0e5
boundaries:)");
  const ProblemSetup s = read(text);
  std::vector<RasterRegion> shapes;
  for (const auto& r : s.regions) shapes.push_back(r.geometry);
  try {
    rasterise(s.grid, shapes, 4);
    FAIL() << "expected the ambiguity error";
  } catch (const bcf::ParameterError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("ambiguous overlapping regions 'column' (case.yaml:16) and 'bubble' (case.yaml:21)"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("cell (60, 0, 0)"), std::string::npos) << m;
  }
}

TEST(MpmiceSetupReader, BurnNeedsAnExplosiveWithAReactant) {
  SetupSources real = sources();
  real.explosive = [&real](const std::string& name) { return explosive_materials(name, real.eos); };
  const std::string text = R"(bcf_ice_setup: 1
grid: {dimension: 1, cells: [10], lower: [0], upper: [1]}
materials:
  - {name: c4, explosive: C-4}
burn: {model: programmed, explosive: c4, initiation: {point: [0]}}
)";
  try {
    read_setup_text(text, "case.yaml", real);
    FAIL();
  } catch (const SetupError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.field(), "burn.explosive");
    EXPECT_NE(std::string(e.what()).find("no unreacted EOS"), std::string::npos) << e.what();
  }
}

TEST(MpmiceSetupReader, SurfaceRegionNeedsItsConnectedClosedMesh) {
  const std::string text = R"(bcf_ice_setup: 1
grid: {dimension: 3, cells: [4, 4, 4], lower: [-0.5, -0.5, -0.5], upper: [1.5, 1.5, 1.5]}
materials:
  - {name: gas, eos: {model: ideal-gas}, cv: 717.6}
regions:
  - {name: inside, material: gas, surface: region_surface, density: 2, pressure: 1.0e5}
)";
  try {
    read(text);
    FAIL() << "an unconnected region_surface must be an error";
  } catch (const SetupError& e) {
    EXPECT_EQ(e.line(), 6);
    EXPECT_EQ(e.field(), "regions[0].surface");
    EXPECT_NE(std::string(e.what()).find("not connected"), std::string::npos) << e.what();
  }
  // The unit cube [0,1]^3 (a tetrahedral fan is enough for an inside test: 12 triangles).
  bcf::SurfaceMesh cube;
  cube.name = "cube";
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) cube.vertices.insert(cube.vertices.end(), {double(i), double(j), double(k)});
  cube.triangles = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                    2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
  SetupSources src = sources();
  src.region_surface = std::make_shared<TriangleSurface>(cube, "region_surface");
  ASSERT_TRUE(src.region_surface->closed());
  const ProblemSetup s = read_setup_text(text, "case.yaml", src);
  std::vector<RasterRegion> shapes{s.regions[0].geometry};
  const auto f = rasterise(s.grid, shapes, 2);
  // Cells of 0.5 m: the cube fills exactly the 2 x 2 x 2 cells between 0 and 1 (faces on cell
  // faces, between the samples).
  double filled = 0.0;
  for (std::int64_t c = 0; c < s.grid.cell_count(); ++c) filled += f.at(0, c);
  EXPECT_DOUBLE_EQ(filled, 8.0);
  EXPECT_DOUBLE_EQ(f.at(0, s.grid.index(1, 2, 1)), 1.0);

  // An open surface has no inside.
  cube.triangles.resize(cube.triangles.size() - 3);
  src.region_surface = std::make_shared<TriangleSurface>(cube, "region_surface");
  try {
    read_setup_text(text, "case.yaml", src);
    FAIL();
  } catch (const SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("is not closed"), std::string::npos) << e.what();
  }
}

}  // namespace
