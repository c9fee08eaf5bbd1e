// Files: a hand-written network (no positions) is laid out; a network built and saved by the
// canvas parses, validates and runs unchanged, in-process and with `bcf run`; RunController runs
// it on a worker thread and reports node states to the GUI thread.
#include "bcf_cli.hpp"
#include "qt_environment.hpp"

#include "auto_layout.hpp"
#include "canvas_scene.hpp"
#include "document.hpp"
#include "node_item.hpp"
#include "run_controller.hpp"

#include <bcf/framework/resolved_network.hpp>
#include <gtest/gtest.h>
#include <QEventLoop>
#include <QThread>
#include <QTimer>
#include <map>

using bcf::studio::Document;
using bcf::studio::test::test_registry;

namespace {

const char* hand_written = R"(bcf_network: 1
name: chain
nodes:
  - {name: a, component: testkit.Ramp}
  - {name: b, component: testkit.Scale}
  - {name: c, component: testkit.Scale}
  - {name: d, component: testkit.Scale}
  - {name: e, component: testkit.Ramp}
connections:
  - {from: a.series, to: b.series}
  - {from: b.scaled, to: c.series}
  - {from: a.series, to: d.series}
)";

TEST(Layout, HandWrittenFileGetsLayeredPositionsWithoutOverlap) {
  auto parsed = bcf::parse_network_text(hand_written, "chain.yaml");
  ASSERT_TRUE(parsed.ok());
  Document doc(test_registry());
  doc.load(parsed.network);
  std::map<std::string, std::array<double, 2>> at;
  for (const auto& n : doc.network().nodes) {
    ASSERT_TRUE(n.position) << n.name;
    at[n.name] = *n.position;
  }
  // Longest path from the sources: a and e in column 0, b and d in 1, c in 2.
  EXPECT_EQ(at["a"][0], at["e"][0]);
  EXPECT_LT(at["a"][0], at["b"][0]);
  EXPECT_EQ(at["b"][0], at["d"][0]);
  EXPECT_LT(at["b"][0], at["c"][0]);
  // No two node boxes overlap (boxes as drawn: NodeItem's width, the tallest node's height).
  for (const auto& [n1, p1] : at)
    for (const auto& [n2, p2] : at) {
      if (n1 >= n2) continue;
      bool apart = std::abs(p1[0] - p2[0]) >= bcf::studio::NodeItem::width ||
                   std::abs(p1[1] - p2[1]) >= 120.0;
      EXPECT_TRUE(apart) << n1 << " and " << n2 << " overlap";
    }
}

TEST(Layout, KeepsGivenPositions) {
  bcf::Network net;
  bcf::NodeDecl a;
  a.name = "a";
  a.component = "testkit.Ramp";
  a.position = std::array<double, 2>{0.0, 0.0};
  bcf::NodeDecl b = a;
  b.name = "b";
  b.position.reset();
  net.nodes = {a, b};
  EXPECT_EQ(bcf::studio::auto_layout(net), 1);
  EXPECT_EQ((*net.nodes[0].position)[0], 0.0);
  // b is in column 0 too, and must not land on a.
  EXPECT_GE(std::abs((*net.nodes[1].position)[1]), bcf::studio::layout_row_height * 0.9);
}

TEST(Layout, UnknownComponentIsDrawnWithItsConnectionsAndFlagged) {
  auto parsed = bcf::parse_network_text(R"(bcf_network: 1
name: unknown
nodes:
  - {name: a, component: testkit.Ramp}
  - {name: m, component: nowhere.Mystery}
connections:
  - {from: a.series, to: m.input}
)",
                                        "unknown.yaml");
  ASSERT_TRUE(parsed.ok());
  Document doc(test_registry());
  bcf::studio::CanvasScene scene(doc);
  doc.load(parsed.network);
  ASSERT_NE(scene.node_item("m"), nullptr);
  EXPECT_NE(scene.node_item("m")->port("input"), nullptr);
  EXPECT_FALSE(doc.node_diagnostics("m").empty());
  EXPECT_EQ(scene.connection_items().size(), 1u);
}

// Build ramp -> scale on the canvas model and save it the way the window does.
std::string saved_network(const bcf::test::TempDir& dir) {
  Document doc(test_registry());
  doc.add_node("testkit.Ramp", {40, 60});
  doc.add_node("testkit.Scale", {320, 60});
  doc.connect_ports({"ramp", "series"}, {"scale", "series"});
  doc.set_parameter("ramp", "samples", "5");
  doc.set_parameter("scale", "factor", "3");
  std::filesystem::path file = dir.path() / "saved.yaml";
  bcf::test::write_file(file, bcf::format_network(doc.network()));
  return file.string();
}

TEST(SaveRun, SavedFileParsesValidatesKeepsPositionsAndRuns) {
  bcf::test::TempDir dir("gui-save");
  auto parsed = bcf::parse_network_file(saved_network(dir));
  ASSERT_TRUE(parsed.ok());
  ASSERT_EQ((*parsed.network.find_node("scale")->position)[0], 320.0);
  bcf::ResolvedNetwork resolved;
  auto problems = bcf::validate_network(parsed.network, test_registry(), &resolved);
  ASSERT_TRUE(problems.empty()) << problems.front().str();
  bcf::RunOptions options = bcf::test::no_archive();
  options.output_directory = dir.path() / "out";
  auto result = bcf::run_network(resolved, test_registry(), options);
  ASSERT_TRUE(result.ok) << result.error;
  auto series = std::dynamic_pointer_cast<const bcf::TimeSeries>(result.outputs.at("scale.scaled"));
  ASSERT_TRUE(series);
  ASSERT_EQ(series->time.size(), 5u);
  EXPECT_DOUBLE_EQ(series->channels.at(0).values.back(), 3.0);
}

TEST(SaveRun, SavedFileRunsWithTheCommandLine) {
  bcf::test::TempDir dir("gui-cli");
  std::string file = saved_network(dir);
  auto r = bcf::test::run_command(bcf::test::bcf_cli() + " run " + file + " -q -o " + (dir.path() / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(SaveRun, RunControllerReportsStatesOnTheGuiThread) {
  bcf::test::TempDir dir("gui-runner");
  auto parsed = bcf::parse_network_file(saved_network(dir));
  ASSERT_TRUE(parsed.ok());
  bcf::studio::RunController runner(test_registry());
  std::map<std::string, bcf::NodeState> states;
  bool finished = false, ok = false;
  QEventLoop loop;
  QObject::connect(&runner, &bcf::studio::RunController::node_state, [&](const QString& n, bcf::NodeState s) {
    EXPECT_EQ(QThread::currentThread(), qApp->thread());
    states[n.toStdString()] = s;
  });
  QObject::connect(&runner, &bcf::studio::RunController::finished, [&](bool good, const QString&) {
    finished = true;
    ok = good;
    loop.quit();
  });
  ASSERT_EQ(runner.start(parsed.network, dir.path() / "out"), "");
  EXPECT_FALSE(runner.start(parsed.network, dir.path() / "out").isEmpty());  // one run at a time
  QTimer::singleShot(60000, &loop, &QEventLoop::quit);
  loop.exec();
  ASSERT_TRUE(finished);
  EXPECT_TRUE(ok);
  EXPECT_FALSE(runner.running());
  EXPECT_EQ(states["ramp"], bcf::NodeState::Done);
  EXPECT_EQ(states["scale"], bcf::NodeState::Done);
}

TEST(SaveRun, RunControllerRefusesAnInvalidNetwork) {
  Document doc(test_registry());
  doc.add_node("testkit.Scale", {0, 0});  // required input open
  bcf::studio::RunController runner(test_registry());
  QString why = runner.start(doc.network(), "unused");
  EXPECT_TRUE(why.contains("problem")) << why.toStdString();
  EXPECT_FALSE(runner.running());
}

}  // namespace
