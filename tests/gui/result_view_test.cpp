// The result view on run archives written by `bcf run`: the outputs are listed; an FE state is
// drawn with the archive's nodes and elements, deformed by its displacement, coloured by any array
// with the archive's range; several archives of one network step through time; TimeSeries and
// LoadCurves are plotted with the archive's values; Field, ParticleSet and SurfaceMesh are drawn;
// a missing file and a file that is not an archive give a message box naming the file. Screenshots
// go to <build>/gui/result_view_*.png.
//
// VTK's Qt widget needs a real OpenGL context, which Qt's offscreen platform cannot give, so this
// test starts an Xvfb X server of its own (xvfb_environment.hpp).
#include "canvas_view.hpp"
#include "main_window.hpp"
#include "plot_view.hpp"
#include "result_set.hpp"
#include "results_panel.hpp"
#include "run_controller.hpp"
#include "scene_view.hpp"
#include "bcf_cli.hpp"
#include "test_support.hpp"
#include "xvfb_environment.hpp"

#include <bcf/framework/archive.hpp>
#include <bcf/framework/registry.hpp>
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEventLoop>
#include <QImage>
#include <QListWidget>
#include <QMessageBox>
#include <QSlider>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <set>

namespace {

using bcf::studio::MainWindow;
using bcf::studio::ResultsPanel;
using bcf::test::TempDir;
namespace fs = std::filesystem;

using bcf::studio::test::XvfbEnvironment;

// Every test fails, rather than passes unseen, when there is no display.
class ResultView : public ::testing::Test {
protected:
  void SetUp() override { ASSERT_TRUE(XvfbEnvironment::problem().empty()) << XvfbEnvironment::problem(); }
};

const bcf::Registry& registry() {
  static bcf::Registry r;
  static const bool loaded = (r.load_path({bcf::test::plugin_dir()}), true);
  (void)loaded;
  return r;
}

QString qs(const fs::path& p) { return QString::fromStdString(p.string()); }

QString output_png(const char* name) {
  QDir().mkpath(qs(bcf::test::binary_dir() / "gui"));
  return qs(bcf::test::binary_dir() / "gui" / name);
}

// `bcf run` of a network file; the archive it wrote.
fs::path bcf_run(const fs::path& network, const fs::path& out) {
  const std::string command = bcf::test::bcf_command("run '" + network.string() + "' -o '" + out.string() + "'");
  const auto result = bcf::test::run_command(command);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return out / "run.h5";
}

// The fe example's deck through fe.Explicit alone, to `end` (a ParameterSet real: "1 ms").
fs::path write_plate_network(const fs::path& dir, const std::string& end) {
  const fs::path file = dir / ("plate_" + std::to_string(std::hash<std::string>{}(end)) + ".yaml");
  bcf::test::write_file(file, "bcf_network: 1\nname: plate\nnodes:\n"
                              "  - {name: deck, component: fe.KeywordReader, parameters: {file: '" +
                                  (bcf::test::examples_dir() / "fe" / "plate_clamped_shell.k").string() +
                                  "', units: ton-mm-s}}\n"
                                  "  - {name: plate, component: fe.Explicit, parameters: {end_time: " +
                                  end + ", history: history centre, history_interval: 10 us, threads: 1}}\n"
                                  "connections:\n  - {from: deck.model, to: plate.model}\n"
                                  "  - {from: deck.loads, to: plate.loads}\n");
  return file;
}

std::shared_ptr<bcf::FEModel> read_fe(const fs::path& archive, const std::string& node, const std::string& port) {
  auto data = bcf::RunArchive::open(archive)->read_output(node, port);
  return std::dynamic_pointer_cast<bcf::FEModel>(data);
}

const bcf::NamedArray* find(const std::vector<bcf::NamedArray>& arrays, const std::string& name) {
  auto it = std::find_if(arrays.begin(), arrays.end(), [&](const auto& a) { return a.name == name; });
  return it == arrays.end() ? nullptr : &*it;
}

// Min and max of one component (or, for -1, of the Euclidean norm) of an array, computed here
// independently of VTK.
std::array<double, 2> range_of(const bcf::NamedArray& a, int component) {
  std::array<double, 2> r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  const auto n = static_cast<std::size_t>(a.components);
  for (std::size_t i = 0; i < a.values.size() / n; ++i) {
    double v = 0.0;
    if (component < 0) {
      for (std::size_t c = 0; c < n; ++c) v += a.values[i * n + c] * a.values[i * n + c];
      v = std::sqrt(v);
    } else {
      v = a.values[i * n + static_cast<std::size_t>(component)];
    }
    r[0] = std::min(r[0], v);
    r[1] = std::max(r[1], v);
  }
  return r;
}

std::size_t element_count(const bcf::FEModel& m) {
  std::size_t n = 0;
  for (const auto& b : m.blocks) n += b.element_ids.size();
  return n;
}

std::size_t colours(const QImage& image) {
  std::set<QRgb> seen;
  for (int y = 0; y < image.height(); y += 3)
    for (int x = 0; x < image.width(); x += 3) seen.insert(image.pixel(x, y));
  return seen.size();
}

// The ranges are compared to within rounding: VTK sums the squares in another order.
void expect_range(const std::array<double, 2>& shown, const std::array<double, 2>& expected) {
  const double tol = 1e-12 * std::max(std::abs(expected[0]), std::abs(expected[1]));
  EXPECT_NEAR(shown[0], expected[0], tol);
  EXPECT_NEAR(shown[1], expected[1], tol);
}

QStringList listed(const ResultsPanel& panel) {
  QStringList items;
  for (int i = 0; i < panel.output_list()->count(); ++i) items << panel.output_list()->item(i)->text();
  return items;
}

TEST_F(ResultView, FeStateOfTheFeExampleDrawnColouredAndDeformed) {
  TempDir dir("gui-result-fe");
  const fs::path archive = bcf_run(bcf::test::examples_dir() / "networks" / "fe_plate_pulse.yaml", dir.path() / "out");
  const auto model = read_fe(archive, "plate", "state");
  ASSERT_TRUE(model);

  MainWindow window(registry());
  // The network on the canvas too, as after a run of it: the picture for the user guide.
  ASSERT_TRUE(window.open_file(qs(bcf::test::examples_dir() / "networks" / "fe_plate_pulse.yaml"), true));
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_EQ(window.open_run_archives({qs(archive)}, true), QString());
  ResultsPanel& panel = *window.results();
  const QStringList items = listed(panel);
  for (const char* expected : {"plate.state  (FEModel)", "plate.histories  (TimeSeries)", "deck.loads  (LoadCurves)",
                               "deck.model  (FEModel)", "plate.summary  (Table)"})
    EXPECT_TRUE(items.contains(expected)) << expected << " not in " << items.join(", ").toStdString();

  ASSERT_TRUE(panel.select("plate.state"));
  auto* scene = panel.scene_view();
  ASSERT_TRUE(scene);
  ASSERT_EQ(panel.current_view(), scene) << panel.message().toStdString();
  // The archive's 21 x 21 nodes and 20 x 20 shells.
  EXPECT_EQ(scene->drawn()->GetNumberOfPoints(), static_cast<vtkIdType>(model->node_ids.size()));
  EXPECT_EQ(scene->drawn()->GetNumberOfCells(), static_cast<vtkIdType>(element_count(*model)));

  // First shown: the displacement's magnitude, with its range in the archive, unit on the bar.
  const bcf::NamedArray* u = find(model->node_arrays, "displacement");
  ASSERT_TRUE(u);
  EXPECT_EQ(scene->colour_array(), "displacement");
  EXPECT_EQ(scene->colour_component(), -1);
  expect_range(scene->scalar_range(), range_of(*u, -1));
  EXPECT_EQ(scene->colour_bar_title(), "displacement magnitude\n[m]");

  // Deformed by the true displacement (scale 1): point i = reference + u_i; scale 0: reference.
  ASSERT_EQ(u->components, 3);
  double largest_uz = 0.0;
  vtkIdType at = 0;
  for (std::size_t i = 0; i < model->node_ids.size(); ++i)
    if (std::abs(u->values[3 * i + 2]) > largest_uz) largest_uz = std::abs(u->values[3 * i + 2]), at = static_cast<vtkIdType>(i);
  EXPECT_GT(largest_uz, 0.0);  // the pulse bends the plate
  double p[3];
  scene->drawn()->GetPoint(at, p);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(p[k], model->coordinates[3 * static_cast<std::size_t>(at) + static_cast<std::size_t>(k)] +
                          u->values[3 * static_cast<std::size_t>(at) + static_cast<std::size_t>(k)],
                1e-12);
  scene->warp_scale()->setValue(0.0);
  scene->drawn()->GetPoint(at, p);
  EXPECT_NEAR(p[2], model->coordinates[3 * static_cast<std::size_t>(at) + 2], 1e-15);
  scene->warp_scale()->setValue(1.0);

  // Colouring by the stress's first component (cell data): the archive's range, not the
  // displacement's; an array it does not have is refused and changes nothing.
  const bcf::NamedArray* stress = find(model->element_arrays, "stress");
  ASSERT_TRUE(stress);
  ASSERT_TRUE(scene->set_colouring("stress", 0));
  expect_range(scene->scalar_range(), range_of(*stress, 0));
  EXPECT_NE(scene->scalar_range()[1], range_of(*u, -1)[1]);
  EXPECT_EQ(scene->array_box()->currentData().toString(), "stress");
  EXPECT_TRUE(scene->colour_bar_title().endsWith("[Pa]")) << scene->colour_bar_title().toStdString();
  EXPECT_FALSE(scene->set_colouring("no_such_array", 0));
  EXPECT_FALSE(scene->set_colouring("stress", 99));
  EXPECT_EQ(scene->colour_array(), "stress");
  // One state in one archive: nothing to step through.
  EXPECT_EQ(scene->state_count(), 1);
  EXPECT_FALSE(scene->time_slider()->isEnabled());

  // The picture for the user guide: the plate coloured by its displacement's z, deformed ten
  // times its true 13 mm so the shape shows.
  ASSERT_TRUE(scene->set_colouring("displacement", 2));
  expect_range(scene->scalar_range(), range_of(*u, 2));
  scene->warp_scale()->setValue(10.0);
  scene->drawn()->GetPoint(at, p);
  EXPECT_NEAR(p[2], model->coordinates[3 * static_cast<std::size_t>(at) + 2] + 10.0 * u->values[3 * static_cast<std::size_t>(at) + 2], 1e-12);
  scene->reset_camera();
  QTest::qWait(50);          // the dock's new size laid out first
  window.view()->fit_all();  // the canvas, now smaller beside the results dock
  QTest::qWait(100);
  const QImage view = scene->vtk_widget()->grabFramebuffer();
  EXPECT_GT(colours(view), 50u) << "the VTK view looks blank";
  ASSERT_TRUE(view.save(output_png("result_view_fe_state_3d.png")));
  const QImage whole = window.grab().toImage();
  EXPECT_GT(colours(whole), 50u);
  ASSERT_TRUE(whole.save(output_png("result_view_fe_state.png")));
}

TEST_F(ResultView, SeveralArchivesMakeATimeSeriesOfStatesTheSliderStepsThrough) {
  TempDir dir("gui-result-time");
  // Given latest first: the view orders the states by their time.
  const fs::path late = bcf_run(write_plate_network(dir.path(), "0.6 ms"), dir.path() / "late");
  const fs::path early = bcf_run(write_plate_network(dir.path(), "0.3 ms"), dir.path() / "early");
  const auto early_model = read_fe(early, "plate", "state"), late_model = read_fe(late, "plate", "state");
  ASSERT_TRUE(early_model && late_model);
  ASSERT_LT(early_model->time, late_model->time);

  MainWindow window(registry());
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_EQ(window.open_run_archives({qs(late), qs(early)}, true), QString());
  ResultsPanel& panel = *window.results();
  EXPECT_TRUE(listed(panel).contains("plate.state  (FEModel), 2 states")) << listed(panel).join(", ").toStdString();
  ASSERT_TRUE(panel.select("plate.state"));
  auto* scene = panel.scene_view();
  ASSERT_TRUE(scene);
  ASSERT_EQ(scene->state_count(), 2);
  EXPECT_TRUE(scene->time_slider()->isEnabled());
  EXPECT_EQ(scene->state_index(), 0);
  ASSERT_TRUE(scene->set_colouring("velocity", -1));
  const auto v_early = range_of(*find(early_model->node_arrays, "velocity"), -1);
  const auto v_late = range_of(*find(late_model->node_arrays, "velocity"), -1);
  ASSERT_NE(v_early[1], v_late[1]);  // else the check below could not tell the states apart
  expect_range(scene->scalar_range(), v_early);

  // The slider as a person drags it: the later state, the colouring kept.
  scene->time_slider()->setValue(1);
  EXPECT_EQ(scene->state_index(), 1);
  EXPECT_EQ(scene->colour_array(), "velocity");
  expect_range(scene->scalar_range(), v_late);
  const bcf::NamedArray* u_late = find(late_model->node_arrays, "displacement");
  double p[3];
  scene->drawn()->GetPoint(0, p);
  EXPECT_NEAR(p[2], late_model->coordinates[2] + u_late->values[2], 1e-12);
  scene->time_slider()->setValue(0);
  expect_range(scene->scalar_range(), v_early);
}

TEST_F(ResultView, HistoriesAndLoadCurvesArePlottedWithTheArchivesValues) {
  TempDir dir("gui-result-plot");
  const fs::path archive = bcf_run(write_plate_network(dir.path(), "0.3 ms"), dir.path() / "out");
  auto store = bcf::RunArchive::open(archive);
  const auto histories = std::dynamic_pointer_cast<bcf::TimeSeries>(store->read_output("plate", "histories"));
  const auto loads = std::dynamic_pointer_cast<bcf::LoadCurves>(store->read_output("deck", "loads"));
  ASSERT_TRUE(histories && loads);
  ASSERT_FALSE(histories->channels.empty());
  ASSERT_EQ(loads->curves.size(), 1u);

  MainWindow window(registry());
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_EQ(window.open_run_archives({qs(archive)}, true), QString());
  ResultsPanel& panel = *window.results();
  ASSERT_TRUE(panel.select("plate.histories"));
  auto* plot = panel.plot_view();
  ASSERT_TRUE(plot);
  ASSERT_EQ(panel.current_view(), plot);
  ASSERT_EQ(plot->line_names().size(), static_cast<int>(histories->channels.size()));
  // At first the lines in the first channel's unit, each with the archive's samples.
  QStringList expected_shown;
  const std::string first_unit = histories->channels.front().unit;
  for (const auto& c : histories->channels)
    if (c.unit == first_unit && expected_shown.size() < 8) expected_shown << QString::fromStdString(c.name);
  EXPECT_EQ(plot->shown_lines(), expected_shown);
  EXPECT_EQ(plot->chart()->GetNumberOfPlots(), expected_shown.size());
  for (const auto& c : histories->channels) {
    vtkTable* t = plot->line_table(QString::fromStdString(c.name));
    if (!expected_shown.contains(QString::fromStdString(c.name))) {
      EXPECT_EQ(t, nullptr);
      continue;
    }
    ASSERT_TRUE(t);
    ASSERT_EQ(t->GetNumberOfRows(), static_cast<vtkIdType>(histories->time.size()));
    for (std::size_t i = 0; i < histories->time.size(); i += 7) {
      EXPECT_EQ(t->GetValue(static_cast<vtkIdType>(i), 0).ToDouble(), histories->time[i]);
      EXPECT_EQ(t->GetValue(static_cast<vtkIdType>(i), 1).ToDouble(), c.values[i]);
    }
  }
  // Ticking a channel of another unit adds its line.
  auto other = std::find_if(histories->channels.begin(), histories->channels.end(),
                            [&](const auto& c) { return c.unit != first_unit; });
  ASSERT_NE(other, histories->channels.end());
  ASSERT_TRUE(plot->set_line_shown(QString::fromStdString(other->name), true));
  EXPECT_EQ(plot->chart()->GetNumberOfPlots(), expected_shown.size() + 1);
  ASSERT_TRUE(plot->set_line_shown(QString::fromStdString(other->name), false));
  QTest::qWait(100);
  const QImage picture = plot->vtk_widget()->grabFramebuffer();
  EXPECT_GT(colours(picture), 4u) << "the plot looks blank";
  ASSERT_TRUE(picture.save(output_png("result_view_histories.png")));

  // The deck's pressure pulse, in SI as the archive holds it.
  ASSERT_TRUE(panel.select("deck.loads"));
  ASSERT_EQ(plot->line_names().size(), 1);
  vtkTable* t = plot->line_table(plot->line_names().front());
  ASSERT_TRUE(t);
  const auto& curve = loads->curves.front();
  ASSERT_EQ(t->GetNumberOfRows(), static_cast<vtkIdType>(curve.time.size()));
  for (std::size_t i = 0; i < curve.time.size(); ++i) {
    EXPECT_EQ(t->GetValue(static_cast<vtkIdType>(i), 0).ToDouble(), curve.time[i]);
    EXPECT_EQ(t->GetValue(static_cast<vtkIdType>(i), 1).ToDouble(), curve.value[i]);
  }
  EXPECT_TRUE(plot->line_names().front().endsWith("(pressure)")) << plot->line_names().front().toStdString();

  // The history nodes' motion, node by node and axis by axis, as the archive holds it (per time
  // sample, 3 values per node).
  const auto kinematics = std::dynamic_pointer_cast<bcf::Kinematics>(store->read_output("plate", "kinematics"));
  ASSERT_TRUE(kinematics);
  ASSERT_FALSE(kinematics->node_ids.empty());
  ASSERT_TRUE(panel.select("plate.kinematics"));
  EXPECT_EQ(plot->line_names().size(), static_cast<int>(kinematics->node_ids.size() * 9));
  const QString uz = QString("node %1 displacement_z").arg(kinematics->node_ids.front());
  ASSERT_TRUE(plot->set_line_shown(uz, true));
  vtkTable* uz_table = plot->line_table(uz);
  ASSERT_TRUE(uz_table);
  const std::size_t nodes = kinematics->node_ids.size();
  ASSERT_EQ(uz_table->GetNumberOfRows(), static_cast<vtkIdType>(kinematics->time.size()));
  for (std::size_t i = 0; i < kinematics->time.size(); ++i)
    EXPECT_EQ(uz_table->GetValue(static_cast<vtkIdType>(i), 1).ToDouble(), kinematics->displacement[i * nodes * 3 + 2]);

  // A table output is shown as a table.
  ASSERT_TRUE(panel.select("plate.summary"));
  EXPECT_EQ(panel.current_view(), panel.table_view());
  EXPECT_GT(panel.table_view()->rowCount(), 0);
}

TEST_F(ResultView, FieldParticlesAndSurfaceAreDrawnWithTheirArrays) {
  TempDir dir("gui-result-field");
  // A Field from `bcf run` (testkit.BigField: one cell-centred array, 100 cells in a row) ...
  const fs::path network = dir.path() / "field.yaml";
  bcf::test::write_file(network, "bcf_network: 1\nname: field\nnodes:\n"
                                 "  - {name: source, component: testkit.BigField, parameters: {megabytes: 0.0008}}\n");
  const fs::path field_archive = bcf_run(network, dir.path() / "out");
  const auto field = std::dynamic_pointer_cast<bcf::Field>(bcf::RunArchive::open(field_archive)->read_output("source", "field"));
  ASSERT_TRUE(field);
  // ... and particles and a surface in an archive written here.
  const fs::path archive = dir.path() / "made.h5";
  bcf::ParticleSet particles;
  bcf::NamedArray mass{"mass", 1, {}};
  for (int i = 0; i < 50; ++i) {
    particles.x.push_back(0.01 * i);
    particles.y.push_back(std::sin(0.3 * i));
    particles.z.push_back(0.0);
    mass.values.push_back(1.0 + 0.1 * i);
  }
  particles.arrays.push_back(mass);
  bcf::SurfaceMesh surface;
  surface.vertices = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  surface.triangles = {0, 1, 2, 0, 2, 3};
  surface.part_ids = {4, 7};
  {
    auto w = bcf::RunArchive::create(archive);
    w->write_output("cloud", "particles", particles);
    w->write_output("hull", "surface", surface);
  }

  MainWindow window(registry());
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_EQ(window.open_run_archives({qs(field_archive)}, true), QString());
  ResultsPanel& panel = *window.results();
  ASSERT_TRUE(panel.select("source.field"));
  auto* scene = panel.scene_view();
  ASSERT_TRUE(scene);
  const auto cells = field->cells[0] * field->cells[1] * field->cells[2];
  EXPECT_EQ(scene->drawn()->GetNumberOfCells(), cells);
  EXPECT_EQ(scene->drawn()->GetNumberOfPoints(), (field->cells[0] + 1) * (field->cells[1] + 1) * (field->cells[2] + 1));
  EXPECT_EQ(scene->colour_array(), QString::fromStdString(field->arrays.front().name));
  expect_range(scene->scalar_range(), range_of(field->arrays.front(), 0));

  ASSERT_EQ(window.open_run_archives({qs(archive)}, true), QString());
  ASSERT_TRUE(panel.select("cloud.particles"));
  EXPECT_EQ(scene->drawn()->GetNumberOfPoints(), 50);
  EXPECT_EQ(scene->colour_array(), "mass");
  expect_range(scene->scalar_range(), range_of(mass, 0));
  ASSERT_TRUE(panel.select("hull.surface"));
  EXPECT_EQ(scene->drawn()->GetNumberOfPoints(), 4);
  EXPECT_EQ(scene->drawn()->GetNumberOfCells(), 2);
  // Its only array is the part id, which is then what it is coloured by.
  ASSERT_TRUE(scene->set_colouring("part_id", 0));
  EXPECT_EQ(scene->scalar_range()[0], 4.0);
  EXPECT_EQ(scene->scalar_range()[1], 7.0);
}

TEST_F(ResultView, ARunOnTheCanvasListsItsOutputsWhenItEnds) {
  TempDir dir("gui-result-run");
  const fs::path network = dir.path() / "ramp_scale.yaml";
  fs::copy_file(bcf::test::data_dir() / "networks" / "ramp_scale.yaml", network);
  MainWindow window(registry());
  ASSERT_TRUE(window.open_file(qs(network), true));
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QAction* run = nullptr;
  for (QAction* a : window.findChildren<QAction*>())
    if (a->text() == "&Run") run = a;
  ASSERT_TRUE(run);

  bool finished = false, ok = false;
  QEventLoop loop;
  // Connected after the window's own handler, which has loaded the archive when this runs.
  QObject::connect(window.runner(), &bcf::studio::RunController::finished, [&](bool good, const QString&) {
    finished = true;
    ok = good;
    loop.quit();
  });
  QTimer::singleShot(8000, &loop, &QEventLoop::quit);
  run->trigger();
  loop.exec();
  ASSERT_TRUE(finished) << "the run did not end within 8 s";
  ASSERT_TRUE(ok);

  ResultsPanel& panel = *window.results();
  const QStringList items = listed(panel);
  for (const char* expected : {"ramp.series  (TimeSeries)", "twice.scaled  (TimeSeries)", "thrice.scaled  (TimeSeries)"})
    EXPECT_TRUE(items.contains(expected)) << expected << " not in " << items.join(", ").toStdString();
  // thrice = 3 x the ramp, sample by sample, as the plot shows them.
  ASSERT_TRUE(panel.select("ramp.series"));
  auto* plot = panel.plot_view();
  ASSERT_TRUE(plot);
  ASSERT_FALSE(plot->shown_lines().isEmpty());
  const QString channel = plot->shown_lines().front();
  vtkTable* ramp = plot->line_table(channel);
  ASSERT_TRUE(ramp);
  std::vector<double> ramp_values;
  for (vtkIdType i = 0; i < ramp->GetNumberOfRows(); ++i) ramp_values.push_back(ramp->GetValue(i, 1).ToDouble());
  ASSERT_TRUE(panel.select("thrice.scaled"));
  vtkTable* thrice = plot->line_table(channel);
  ASSERT_TRUE(thrice);
  ASSERT_EQ(thrice->GetNumberOfRows(), static_cast<vtkIdType>(ramp_values.size()));
  EXPECT_GT(ramp_values.back(), 0.0);
  for (std::size_t i = 0; i < ramp_values.size(); ++i)
    EXPECT_DOUBLE_EQ(thrice->GetValue(static_cast<vtkIdType>(i), 1).ToDouble(), 3.0 * ramp_values[i]) << i;
}

TEST_F(ResultView, InconsistentDataIsReportedInPlaceOfTheView) {
  TempDir dir("gui-result-inconsistent");
  const fs::path archive = dir.path() / "bad.h5";
  bcf::SurfaceMesh surface;
  surface.vertices = {0, 0, 0, 1, 0, 0, 1, 1, 0};
  surface.triangles = {0, 1, 9};  // vertex 9 does not exist
  bcf::SurfaceMesh good;
  good.vertices = {0, 0, 0, 1, 0, 0, 1, 1, 0};
  good.triangles = {0, 1, 2};
  {
    auto w = bcf::RunArchive::create(archive);
    w->write_output("hull", "surface", surface);
    w->write_output("hull", "good", good);
  }
  MainWindow window(registry());
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_EQ(window.open_run_archives({qs(archive)}, true), QString());
  ResultsPanel& panel = *window.results();
  ASSERT_TRUE(panel.select("hull.surface"));
  EXPECT_TRUE(panel.message().startsWith("Cannot show hull.surface: ")) << panel.message().toStdString();
  EXPECT_TRUE(panel.message().contains("hull.surface")) << panel.message().toStdString();
  // The next output still shows.
  ASSERT_TRUE(panel.select("hull.good"));
  ASSERT_TRUE(panel.scene_view());
  EXPECT_EQ(panel.current_view(), panel.scene_view());
  EXPECT_EQ(panel.scene_view()->drawn()->GetNumberOfCells(), 1);

  // A series whose second state is inconsistent: the slider refuses it and keeps the first.
  const fs::path second = dir.path() / "second.h5";
  {
    auto w = bcf::RunArchive::create(second);
    w->write_output("hull", "good", surface);
  }
  ASSERT_EQ(window.open_run_archives({qs(archive), qs(second)}, true), QString());
  ASSERT_TRUE(panel.select("hull.good"));
  auto* scene = panel.scene_view();
  ASSERT_EQ(scene->state_count(), 2);
  scene->time_slider()->setValue(1);
  EXPECT_EQ(scene->state_index(), 0);
  EXPECT_EQ(scene->time_slider()->value(), 0);
  EXPECT_EQ(scene->drawn()->GetNumberOfCells(), 1);
}

// Opens files through the menu's path with message boxes on, and returns the box's text.
QString message_box_text(MainWindow& window, const QStringList& files, QString* returned) {
  QString text;
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      text = box->text();
      box->accept();
    }
  });
  poll.start(20);
  *returned = window.open_run_archives(files);
  return text;
}

TEST_F(ResultView, MissingFileAndNotAnArchiveGiveAMessageNamingTheFile) {
  TempDir dir("gui-result-bad");
  MainWindow window(registry());
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QString returned;

  const fs::path missing = dir.path() / "no_such_run.h5";
  QString text = message_box_text(window, {qs(missing)}, &returned);
  EXPECT_EQ(text, "run archive '" + qs(missing) + "': no such file");
  EXPECT_EQ(returned, text);

  const fs::path yaml = bcf::test::data_dir() / "networks" / "ramp_scale.yaml";
  text = message_box_text(window, {qs(yaml)}, &returned);
  EXPECT_TRUE(text.startsWith("'" + qs(yaml) + "' is not a BCF run archive")) << text.toStdString();

  const fs::path empty = dir.path() / "empty.h5";
  { std::ofstream touch(empty); }
  text = message_box_text(window, {qs(empty)}, &returned);
  EXPECT_TRUE(text.startsWith("'" + qs(empty) + "' is not a BCF run archive")) << text.toStdString();
  // The dock still says what it said before: nothing was loaded.
  EXPECT_TRUE(window.results()->results().empty());
}

}  // namespace
