// Each node's placement chosen in the parameter panel (issue 7 item 4): the selector and the
// remote host field driven as a person does, undoable, a badge on the node, saved as `bcf run`
// reads it, and honoured by a run from the canvas (the node runs in a bcf-server child). A bad
// host:port is an error on the field and on the node, and nothing is written.
#include "bcf_cli.hpp"
#include "qt_environment.hpp"
#include "server_process.hpp"

#include "canvas_scene.hpp"
#include "document.hpp"
#include "main_window.hpp"
#include "node_item.hpp"
#include "parameter_dock.hpp"
#include "placement.hpp"
#include "run_controller.hpp"

#include <gtest/gtest.h>
#include <QAction>
#include <QComboBox>
#include <QEventLoop>
#include <QLineEdit>
#include <QTimer>
#include <unistd.h>

using bcf::studio::MainWindow;
using bcf::studio::test::test_registry;
using bcf::test::bcf_cli;

namespace {

// The person's gestures: pick an entry of the placement selector; type into the host field.
void choose(QComboBox* selector, bcf::PlacementKind kind) {
  ASSERT_TRUE(selector);
  const int i = selector->findData(static_cast<int>(kind));
  ASSERT_GE(i, 0);
  selector->setCurrentIndex(i);
  emit selector->activated(i);
}
void type_host(QLineEdit* field, const QString& text, bool finish) {
  ASSERT_TRUE(field);
  ASSERT_TRUE(field->isEnabled());
  field->setText(text);
  emit field->textEdited(text);
  if (finish) emit field->editingFinished();
}

bool has_host_error(const bcf::studio::Document& doc, const std::string& node) {
  for (const auto& d : doc.node_diagnostics(node))
    if (d.severity == bcf::Severity::Error && d.field.find(".placement.host") != std::string::npos) return true;
  return false;
}

// ramp -> scale on the canvas, scale selected so the panel shows it.
void build_ramp_scale(MainWindow& window) {
  auto& doc = window.document();
  ASSERT_EQ(doc.add_node("testkit.Ramp", {40, 60}), "");
  ASSERT_EQ(doc.add_node("testkit.Scale", {320, 60}), "");
  ASSERT_EQ(doc.connect_ports({"ramp", "series"}, {"scale", "series"}), "");
  ASSERT_EQ(doc.set_parameter("scale", "factor", "3"), "");
  window.scene()->select_node("scale");
  ASSERT_EQ(window.parameters()->node(), "scale");
}

// A bcf-server on loopback for the length of a test, with the build's plugins.
class LoopbackServer : public bcf::test::ServerProcess {
public:
  explicit LoopbackServer(const std::string& listen)
      : ServerProcess({"--listen", listen, "--plugin-path", bcf::test::plugin_dir().string()}) {}
};

TEST(HostAddress, TheFrameworksRuleWithReasons) {
  EXPECT_EQ(bcf::studio::host_problem("node7:9000"), "");
  EXPECT_EQ(bcf::studio::host_problem("127.0.0.1:1"), "");
  EXPECT_TRUE(bcf::studio::host_problem("").contains("NAME:PORT"));
  EXPECT_TRUE(bcf::studio::host_problem("node7").contains(":PORT"));
  EXPECT_TRUE(bcf::studio::host_problem(":9000").contains("host name"));
  EXPECT_TRUE(bcf::studio::host_problem("node7:http").contains("not a number"));
  EXPECT_TRUE(bcf::studio::host_problem("node7:65536").contains("1..65535"));
  EXPECT_TRUE(bcf::studio::host_problem("node7:0").contains("1..65535"));
  EXPECT_TRUE(bcf::studio::host_problem("node7:123456789012345678901").contains("1..65535"));
  EXPECT_TRUE(bcf::studio::host_problem("node 7:9000").contains("blanks"));
}

TEST(Placement, ChildProcessChosenInThePanelIsUndoableBadgedAndSaved) {
  MainWindow window(test_registry());
  build_ramp_scale(window);
  auto& doc = window.document();
  auto* panel = window.parameters();
  const int steps = doc.undo_stack()->count();

  choose(panel->placement_selector(), bcf::PlacementKind::Process);
  EXPECT_EQ(doc.network().find_node("scale")->placement.kind, bcf::PlacementKind::Process);
  EXPECT_EQ(doc.undo_stack()->count(), steps + 1);
  EXPECT_EQ(window.scene()->node_item("scale")->placement_badge(), "process");
  EXPECT_EQ(window.scene()->node_item("ramp")->placement_badge(), "");  // in-process: no badge
  EXPECT_FALSE(panel->host_field()->isEnabled());

  doc.undo_stack()->undo();
  EXPECT_EQ(doc.network().find_node("scale")->placement.kind, bcf::PlacementKind::InProcess);
  EXPECT_EQ(window.scene()->node_item("scale")->placement_badge(), "");
  EXPECT_EQ(panel->placement_selector()->currentData().toInt(), static_cast<int>(bcf::PlacementKind::InProcess));
  doc.undo_stack()->redo();
  EXPECT_EQ(panel->placement_selector()->currentData().toInt(), static_cast<int>(bcf::PlacementKind::Process));

  bcf::test::TempDir dir("gui-placement");
  const auto file = dir.path() / "placed.yaml";
  ASSERT_TRUE(window.save_file(QString::fromStdString(file.string())));
  const std::string text = bcf::test::read_file(file);
  // The scale node's entry carries the key exactly as the user guide writes it; ramp has none.
  const auto scale_at = text.find("name: scale");
  ASSERT_NE(scale_at, std::string::npos) << text;
  EXPECT_NE(text.find("placement: process", scale_at), std::string::npos) << text;
  EXPECT_EQ(text.find("placement"), text.find("placement: process", scale_at)) << text;
  auto parsed = bcf::parse_network_file(file);
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(parsed.network.find_node("scale")->placement.kind, bcf::PlacementKind::Process);

  // `bcf run` accepts and runs it: scale in a bcf-server child started for it.
  auto r = bcf::test::run_command(bcf_cli() + " run " + file.string() + " -q -o " + (dir.path() / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;

  // Opened again, the panel shows the placement read from the file.
  MainWindow reopened(test_registry());
  ASSERT_TRUE(reopened.open_file(QString::fromStdString(file.string()), true));
  reopened.scene()->select_node("scale");
  EXPECT_EQ(reopened.parameters()->placement_selector()->currentData().toInt(),
            static_cast<int>(bcf::PlacementKind::Process));
  EXPECT_EQ(reopened.scene()->node_item("scale")->placement_badge(), "process");
}

// Run > Run on the canvas honours the placement: a node placed in a child process executes in a
// bcf-server child, which the failure it is asked for names (with a pid other than ours).
TEST(Placement, ARunFromTheCanvasRunsTheNodeInABcfServerChild) {
  MainWindow window(test_registry());
  auto& doc = window.document();
  ASSERT_EQ(doc.add_node("testkit.Fail", {40, 60}), "");
  ASSERT_EQ(doc.set_parameter("fail", "mode", "execute"), "");
  window.scene()->select_node("fail");
  choose(window.parameters()->placement_selector(), bcf::PlacementKind::Process);
  bcf::test::TempDir dir("gui-placement-run");
  ASSERT_TRUE(window.save_file(QString::fromStdString((dir.path() / "fail.yaml").string())));

  QString summary;
  QEventLoop loop;
  QObject::connect(window.runner(), &bcf::studio::RunController::finished, [&](bool ok, const QString& s) {
    EXPECT_FALSE(ok);
    summary = s;
    loop.quit();
  });
  window.run_action()->trigger();
  QTimer::singleShot(60000, &loop, &QEventLoop::quit);
  loop.exec();
  EXPECT_TRUE(summary.contains("asked to fail in execute")) << summary.toStdString();
  EXPECT_TRUE(summary.contains("on bcf-server child process")) << summary.toStdString();
  EXPECT_FALSE(summary.contains("child process " + QString::number(::getpid()) + ")")) << summary.toStdString();
}

// The same with a remote host typed into the field: the node executes on the bcf-server
// listening there, which its failure names.
TEST(Placement, ARunFromTheCanvasRunsTheNodeOnTheRemoteHostTyped) {
  const std::string address = "127.0.0.1:" + std::to_string(bcf::test::free_port());
  LoopbackServer server(address);
  ASSERT_TRUE(server.ready());
  MainWindow window(test_registry());
  auto& doc = window.document();
  ASSERT_EQ(doc.add_node("testkit.Fail", {40, 60}), "");
  ASSERT_EQ(doc.set_parameter("fail", "mode", "execute"), "");
  window.scene()->select_node("fail");
  choose(window.parameters()->placement_selector(), bcf::PlacementKind::Host);
  type_host(window.parameters()->host_field(), QString::fromStdString(address), true);
  ASSERT_EQ(doc.network().find_node("fail")->placement.host, address);
  bcf::test::TempDir dir("gui-placement-host-run");
  ASSERT_TRUE(window.save_file(QString::fromStdString((dir.path() / "fail.yaml").string())));

  QString summary;
  QEventLoop loop;
  QObject::connect(window.runner(), &bcf::studio::RunController::finished, [&](bool ok, const QString& s) {
    EXPECT_FALSE(ok);
    summary = s;
    loop.quit();
  });
  window.run_action()->trigger();
  QTimer::singleShot(60000, &loop, &QEventLoop::quit);
  loop.exec();
  EXPECT_TRUE(summary.contains("asked to fail in execute")) << summary.toStdString();
  EXPECT_TRUE(summary.contains(QString::fromStdString("bcf-server at " + address))) << summary.toStdString();
}

TEST(Placement, ABadHostPortIsAnErrorOnTheFieldAndTheNodeAndIsNotWritten) {
  MainWindow window(test_registry());
  build_ramp_scale(window);
  auto& doc = window.document();
  auto* panel = window.parameters();
  const int steps = doc.undo_stack()->count();

  choose(panel->placement_selector(), bcf::PlacementKind::Host);
  ASSERT_TRUE(panel->host_field()->isEnabled());
  // Nothing typed yet: the field asks for the address, the node shows it as a problem.
  EXPECT_TRUE(panel->host_problem_text().contains("NAME:PORT")) << panel->host_problem_text().toStdString();
  EXPECT_TRUE(has_host_error(doc, "scale"));

  type_host(panel->host_field(), "node7:http", true);
  EXPECT_TRUE(panel->host_problem_text().contains("not a number")) << panel->host_problem_text().toStdString();
  EXPECT_FALSE(panel->host_field()->styleSheet().isEmpty());  // drawn red
  EXPECT_TRUE(has_host_error(doc, "scale"));
  EXPECT_TRUE(window.scene()->node_item("scale")->toolTip().contains("not a number"));
  EXPECT_EQ(doc.network().find_node("scale")->placement.kind, bcf::PlacementKind::InProcess);  // not written
  EXPECT_EQ(doc.undo_stack()->count(), steps);
  // The panel keeps what was typed while the canvas redraws the badge.
  EXPECT_EQ(panel->host_field()->text(), "node7:http");

  type_host(panel->host_field(), "node7:9000", true);
  EXPECT_EQ(panel->host_problem_text(), "");
  EXPECT_FALSE(has_host_error(doc, "scale"));
  EXPECT_EQ(doc.network().find_node("scale")->placement.kind, bcf::PlacementKind::Host);
  EXPECT_EQ(doc.network().find_node("scale")->placement.host, "node7:9000");
  EXPECT_EQ(window.scene()->node_item("scale")->placement_badge(), "node7:9000");
  EXPECT_EQ(doc.undo_stack()->count(), steps + 1);

  bcf::test::TempDir dir("gui-host");
  const auto file = dir.path() / "remote.yaml";
  ASSERT_TRUE(window.save_file(QString::fromStdString(file.string())));
  EXPECT_NE(bcf::test::read_file(file).find("placement: {host: node7:9000}"), std::string::npos)
      << bcf::test::read_file(file);
  auto r = bcf::test::run_command(bcf_cli() + " validate " + file.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;

  // Back to in-process: the host field is off, the badge gone, one more undo step.
  choose(panel->placement_selector(), bcf::PlacementKind::InProcess);
  EXPECT_EQ(doc.network().find_node("scale")->placement.kind, bcf::PlacementKind::InProcess);
  EXPECT_EQ(window.scene()->node_item("scale")->placement_badge(), "");
}

// A hand-written file whose host parses but cannot be reached as written: the node carries the
// error at once, and a run from the canvas is refused naming it (not tried at run time).
TEST(Placement, ABadHostInAFileIsShownOnItsNodeAndRefusedForARun) {
  bcf::test::TempDir dir("gui-host-file");
  const auto file = dir.path() / "bad_host.yaml";
  bcf::test::write_file(file, R"(bcf_network: 1
nodes:
  - name: ramp
    component: testkit.Ramp
    placement: {host: "node7:99999"}
)");
  MainWindow window(test_registry());
  ASSERT_TRUE(window.open_file(QString::fromStdString(file.string()), true));
  EXPECT_TRUE(has_host_error(window.document(), "ramp"));
  EXPECT_TRUE(window.scene()->node_item("ramp")->toolTip().contains("1..65535"));
  window.scene()->select_node("ramp");
  EXPECT_TRUE(window.parameters()->host_problem_text().contains("1..65535"));
  bcf::studio::RunController runner(test_registry());
  const QString why = runner.start(window.document().network(), dir.path() / "out");
  EXPECT_TRUE(why.contains("node7:99999")) << why.toStdString();
  EXPECT_FALSE(runner.running());
}

}  // namespace
