// The studio's results from a run archive with snapshot series (docs/archive-format.md,
// /snapshots): ResultSet::from_archives takes a port's snapshots as its states, in time order,
// then its last data only when that is new; the result view's time slider steps through them.
// The co-simulation is the Sedov blast of examples/ice (mpmice.IceStepping handing fields to a
// bcf.VtkWriter observer at 0.1 and 0.3 s, run to 0.5 s): each state's shock radius is checked
// against the similarity solution at the state's time, so a state shown at the wrong time fails.
// Screenshots: <build>/gui/result_snapshots_sedov_early{,_3d}.png (the blast at the first snapshot).
#include "main_window.hpp"
#include "result_set.hpp"
#include "results_panel.hpp"
#include "scene_view.hpp"
#include "bcf_cli.hpp"
#include "test_support.hpp"
#include "xvfb_environment.hpp"

#include <bcf/framework/archive.hpp>
#include <bcf/framework/registry.hpp>
#include <bcf/sdk/error.hpp>

#include <gtest/gtest.h>

#include <QDir>
#include <QImage>
#include <QSlider>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

namespace fs = std::filesystem;
using bcf::studio::ResultSet;
using bcf::test::TempDir;

// `bcf run` of the Sedov co-simulation; the archive it wrote.
fs::path run_sedov_cosimulation(const fs::path& dir) {
  const fs::path network = dir / "sedov_cosim.yaml";
  bcf::test::write_file(network, "bcf_network: 1\nname: sedov_cosim\nnodes:\n"
                                 "  - name: ice\n    component: mpmice.IceStepping\n"
                                 "    parameters: {setup: '" +
                                     (bcf::test::examples_dir() / "ice" / "sedov.setup.yaml").string() +
                                     "', cfl: 0.4, threads: 1, field_times: [0.1 s, 0.3 s]}\n"
                                     "  - {name: paraview, component: bcf.VtkWriter, parameters: {basename: sedov}}\n"
                                     "connections:\n  - {from: ice.fields, to: paraview.field}\n"
                                     "coupling:\n  - {name: blast, nodes: [ice], end_time: 0.5 s, observers: [paraview]}\n");
  const std::string command =
      bcf::test::bcf_command("run -q '" + network.string() + "' -o '" + (dir / "out").string() + "'");
  const auto result = bcf::test::run_command(command);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return dir / "out" / "run.h5";
}

// Sedov-Taylor similarity solution (Kamm & Timmes 2007, LA-UR-07-2849), spherical, gamma 1.4:
// R(t) = (E t^2 / (alpha rho0))^(1/5) with the set-up's E = 0.851072, rho0 = 1 and
// alpha = 0.851060 (examples/ice/sedov.setup.yaml; verification-data.md section 1.4).
double exact_shock_radius(double t) { return std::pow(0.851072 * t * t / 0.851060, 0.2); }

const bcf::NamedArray& array_of(const bcf::PortData& data, const std::string& name) {
  const auto* a = static_cast<const bcf::Field&>(data).find(name);
  if (!a) throw bcf::Error("no array '" + name + "'");
  return *a;
}

// The shock on the wall z = 0 (the first row of cells, r outwards): the outermost point where the
// density falls through (rho0 + row peak) / 2, interpolated linearly between cell centres -- the
// middle of the captured shock, as tests/verification/mpmice_ice_sedov.hpp measures it.
double shock_radius_on_the_wall(const bcf::PortData& data) {
  const auto& f = static_cast<const bcf::Field&>(data);
  const auto& rho = array_of(f, "density").values;
  const auto n = static_cast<std::size_t>(f.cells[0]);
  const double dx = f.spacing[0];
  const double peak = *std::max_element(rho.begin(), rho.begin() + static_cast<std::ptrdiff_t>(n));
  const double level = 0.5 * (1.0 + peak);
  for (std::size_t i = n - 1; i > 0; --i)
    if (rho[i - 1] >= level && rho[i] < level)
      return f.origin[0] + dx * (static_cast<double>(i) - 0.5 + (rho[i - 1] - level) / (rho[i - 1] - rho[i]));
  return 0.0;
}

std::array<double, 2> range_of(const bcf::NamedArray& a) {
  const auto [lo, hi] = std::minmax_element(a.values.begin(), a.values.end());
  return {*lo, *hi};
}

// Shared by the tests: one Sedov run (about 2 s).
class ResultSnapshots : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<TempDir>("gui-result-snapshots");
    archive_ = run_sedov_cosimulation(dir_->path());
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static inline std::unique_ptr<TempDir> dir_;
  static inline fs::path archive_;
};

TEST_F(ResultSnapshots, ASeriesGivesTheStatesInTimeOrderAtTheRightTimes) {
  const ResultSet set = ResultSet::from_archives({archive_});
  const auto* fields = set.find("ice.fields");
  ASSERT_TRUE(fields);
  // 0.1 s and 0.3 s (field_times) and the end of the run, 0.5 s; the last data (also at 0.5 s) is
  // not repeated.
  ASSERT_EQ(fields->states.size(), 3u);
  const double times[] = {0.1, 0.3, 0.5};
  for (std::size_t k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    EXPECT_NEAR(fields->times[k], times[k], 1e-12);
    EXPECT_EQ(fields->times[k], static_cast<const bcf::Field&>(*fields->states[k]).time);
    EXPECT_NE(fields->sources[k].find("(snapshot " + std::to_string(k) + ")"), std::string::npos) << fields->sources[k];
    // The physics at that time. Cell size dx = 0.015; the verification test bounds the
    // angle-averaged radius by 1.5 dx and the spread over rays by 2.5 dx, so one ray lies within
    // 1.5 + 2.5 = 4 dx = 0.06 of R(t). The states are 0.22 and 0.14 apart in R: a state taken
    // for its neighbour fails. Measured: R - R(t) = -0.012, -0.020, -0.020 (0.8 to 1.4 dx).
    EXPECT_NEAR(shock_radius_on_the_wall(*fields->states[k]), exact_shock_radius(fields->times[k]), 0.06);
  }
  // Histories have no series: one state, the last data.
  const auto* gauges = set.find("ice.gauges");
  ASSERT_TRUE(gauges);
  EXPECT_EQ(gauges->states.size(), 1u);
}

TEST_F(ResultSnapshots, TheLastDataIsAddedOnlyWhenItIsNew) {
  const fs::path file = dir_->path() / "made.h5";
  auto field_at = [](double t) {
    bcf::Field f;
    f.time = t;
    f.arrays.push_back({"pressure", 1, {t}});
    return f;
  };
  bcf::TimeSeries partial, whole;
  partial.time = {0.0};
  partial.channels = {{"x", "m", {1.0}}};
  whole.time = {0.0, 1.0};
  whole.channels = {{"x", "m", {1.0, 2.0}}};
  {
    auto w = bcf::RunArchive::create(file);
    // Later than the series: appended.
    w->append_snapshot("a", "field", 1e-3, 1, field_at(1e-3));
    w->append_snapshot("a", "field", 2e-3, 2, field_at(2e-3));
    w->write_output("a", "field", field_at(3e-3));
    // The same as the last snapshot: not repeated.
    w->append_snapshot("b", "field", 1e-3, 1, field_at(1e-3));
    w->write_output("b", "field", field_at(1e-3));
    // A history that changed after the last hand-over: appended after it.
    w->append_snapshot("c", "series", 0.5, 3, partial);
    w->write_output("c", "series", whole);
    // A series without last data (a failed run): the snapshots alone.
    w->append_snapshot("d", "field", 4e-3, 4, field_at(4e-3));
  }
  const ResultSet set = ResultSet::from_archives({file});
  ASSERT_EQ(set.outputs().size(), 4u);
  EXPECT_EQ(set.find("a.field")->times, (std::vector<double>{1e-3, 2e-3, 3e-3}));
  EXPECT_EQ(set.find("b.field")->times, (std::vector<double>{1e-3}));
  const auto* c = set.find("c.series");
  ASSERT_EQ(c->states.size(), 2u);
  EXPECT_EQ(c->times, (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(static_cast<const bcf::TimeSeries&>(*c->states.back()).time.size(), 2u);
  EXPECT_EQ(set.find("d.field")->times, (std::vector<double>{4e-3}));
  // Several archives still merge by time: the made archive's a.field and one state at 2.5 ms.
  const fs::path other = dir_->path() / "other.h5";
  bcf::RunArchive::create(other)->write_output("a", "field", field_at(2.5e-3));
  const ResultSet merged = ResultSet::from_archives({file, other});
  EXPECT_EQ(merged.find("a.field")->times, (std::vector<double>{1e-3, 2e-3, 2.5e-3, 3e-3}));
}

TEST_F(ResultSnapshots, TheTimeSliderStepsThroughTheSnapshots) {
  ASSERT_TRUE(bcf::studio::test::XvfbEnvironment::problem().empty()) << bcf::studio::test::XvfbEnvironment::problem();
  static bcf::Registry registry;
  registry.load_path({bcf::test::plugin_dir()});
  const ResultSet expected = ResultSet::from_archives({archive_});
  const auto& states = expected.find("ice.fields")->states;

  bcf::studio::MainWindow window(registry);
  window.resize(1400, 900);
  window.show();
  ASSERT_TRUE(bcf::studio::test::wait_until_exposed(window));
  ASSERT_EQ(window.open_run_archives({QString::fromStdString(archive_.string())}, true), QString());
  auto& panel = *window.results();
  ASSERT_TRUE(panel.select("ice.fields"));
  auto* scene = panel.scene_view();
  ASSERT_TRUE(scene);
  ASSERT_EQ(scene->state_count(), 3);
  EXPECT_TRUE(scene->time_slider()->isEnabled());
  EXPECT_EQ(scene->time_slider()->maximum(), 2);
  ASSERT_TRUE(scene->set_colouring("density", 0));
  // Each state's own density range, from the archive's values (VTK takes min and max exactly).
  for (int k : {0, 2, 1, 0}) {
    scene->time_slider()->setValue(k);
    EXPECT_EQ(scene->state_index(), k);
    EXPECT_EQ(scene->colour_array(), "density");
    const auto range = range_of(array_of(*states[static_cast<std::size_t>(k)], "density"));
    EXPECT_EQ(scene->scalar_range()[0], range[0]) << k;
    EXPECT_EQ(scene->scalar_range()[1], range[1]) << k;
  }
  ASSERT_NE(range_of(array_of(*states[0], "density"))[1], range_of(array_of(*states[2], "density"))[1]);

  // The blast at the first snapshot (0.1 s), to look at: the 3D view and the whole window.
  scene->time_slider()->setValue(0);
  bcf::studio::test::process_events_for(100);  // the dock's new size laid out first
  // The field is the r-z plane (one cell deep): the view's own camera looks at it square on,
  // along -z with the second axis up.
  vtkRenderer* renderer = scene->vtk_widget()->renderWindow()->GetRenderers()->GetFirstRenderer();
  ASSERT_TRUE(renderer);
  scene->reset_camera();
  vtkCamera* camera = renderer->GetActiveCamera();
  const double* normal = camera->GetViewPlaneNormal();
  EXPECT_NEAR(normal[2], 1.0, 1e-12);
  EXPECT_NEAR(camera->GetViewUp()[1], 1.0, 1e-12);
  bcf::studio::test::process_events_for(100);
  const auto png = [](const char* name) {
    QDir().mkpath(QString::fromStdString((bcf::test::binary_dir() / "gui").string()));
    return QString::fromStdString((bcf::test::binary_dir() / "gui" / name).string());
  };
  const QImage view = scene->vtk_widget()->grabFramebuffer();
  ASSERT_FALSE(view.isNull());
  ASSERT_TRUE(view.save(png("result_snapshots_sedov_early_3d.png")));
  ASSERT_TRUE(window.grab().toImage().save(png("result_snapshots_sedov_early.png")));
}

}  // namespace
