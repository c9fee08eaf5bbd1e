// Reading network files: structure, units, overrides, and problems reported with line and field.
#include <bcf/framework/network.hpp>

#include <gtest/gtest.h>

namespace {

bool has(const std::vector<bcf::Diagnostic>& ds, int line, const std::string& field, const std::string& text) {
  for (const auto& d : ds)
    if (d.where.line == line && d.field == field && d.message.find(text) != std::string::npos) return true;
  return false;
}
std::string all(const std::vector<bcf::Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += d.str() + "\n";
  return s;
}

TEST(NetworkParser, ReadsNodesConnectionsCouplingAndPositions) {
  const char* text = R"(bcf_network: 1
name: demo
nodes:
  - name: a
    component: testkit.Oscillator
    parameters: {mass: 2 kg, x0: 15 cm}
    position: [10, 20]
  - name: b
    component: testkit.Oscillator
    placement: {host: "cluster-node:7000"}
connections:
  - {from: a.motion, to: b.partner}
coupling:
  - name: g
    nodes: [a, b]
    end_time: 2.3 ms
    step: 10 us
    scheme: implicit
    checkpoint_every: 1 ms
)";
  auto p = bcf::parse_network_text(text, "demo.yaml");
  ASSERT_TRUE(p.ok()) << all(p.diagnostics);
  const auto& n = p.network;
  EXPECT_EQ(n.name, "demo");
  ASSERT_EQ(n.nodes.size(), 2u);
  EXPECT_EQ(n.nodes[0].find_parameter("x0")->text, "15 cm");
  EXPECT_EQ(n.nodes[0].find_parameter("x0")->where.line, 6);
  ASSERT_TRUE(n.nodes[0].position);
  EXPECT_DOUBLE_EQ((*n.nodes[0].position)[1], 20.0);
  EXPECT_EQ(n.nodes[1].placement.kind, bcf::PlacementKind::Host);
  EXPECT_EQ(n.nodes[1].placement.host, "cluster-node:7000");
  ASSERT_EQ(n.connections.size(), 1u);
  EXPECT_EQ(n.connections[0].to.str(), "b.partner");
  ASSERT_EQ(n.couplings.size(), 1u);
  EXPECT_DOUBLE_EQ(n.couplings[0].end_time, 2.3e-3);
  EXPECT_EQ(n.couplings[0].step, bcf::CouplingStep::Fixed);
  EXPECT_DOUBLE_EQ(n.couplings[0].window, 10e-6);
  EXPECT_EQ(n.couplings[0].scheme, bcf::CouplingScheme::Implicit);
  EXPECT_DOUBLE_EQ(n.couplings[0].checkpoint_interval, 1e-3);
}

TEST(NetworkParser, FormatReadsBackToTheSameNetwork) {
  const char* text = R"(bcf_network: 1
nodes:
  - name: a
    component: testkit.Oscillator
    parameters: {mass: 2 kg, list: [1 m, 2 cm]}
    position: [10.5, 20]
    placement: process
  - {name: b, component: testkit.Oscillator}
  - {name: probe, component: testkit.Probe}
connections: [{from: a.motion, to: b.partner}]
coupling: [{name: g, nodes: [a, b], end_time: 0.1 s, scheme: implicit, tolerance: 1e-9, max_steps: 500, observers: [probe]}]
)";
  auto p = bcf::parse_network_text(text, "a.yaml");
  ASSERT_TRUE(p.ok()) << all(p.diagnostics);
  // Times are written as the shortest text that reads back as the same double.
  EXPECT_NE(bcf::format_network(p.network).find("end_time: 0.1 s"), std::string::npos) << bcf::format_network(p.network);
  EXPECT_EQ(p.network.couplings[0].end_time, 0.1);
  auto q = bcf::parse_network_text(bcf::format_network(p.network), "b.yaml");
  ASSERT_TRUE(q.ok()) << all(q.diagnostics) << bcf::format_network(p.network);
  EXPECT_EQ(bcf::format_network(q.network), bcf::format_network(p.network));
  EXPECT_EQ(q.network.nodes[0].placement.kind, bcf::PlacementKind::Process);
  EXPECT_EQ(q.network.couplings[0].observers, std::vector<std::string>{"probe"});
  EXPECT_EQ(q.network.couplings[0].max_steps, 500);
  ASSERT_TRUE(q.network.nodes[0].find_parameter("list")->is_list);
  EXPECT_EQ(q.network.nodes[0].find_parameter("list")->items[1], "2 cm");
  EXPECT_DOUBLE_EQ(q.network.couplings[0].tolerance, 1e-9);
}

TEST(NetworkParser, ReportsEveryProblemWithLineAndField) {
  const char* text = R"(bcf_network: 1
nodez: []
nodes:
  - name: a
    component: testkit.Oscillator
    colour: red
  - name: a
    component: testkit.Ramp
  - name: 9lives
  - component: x
    placement: cloud
connections:
  - {from: a, to: b.partner}
  - {to: b.x}
coupling:
  - nodes: [a]
    end_time: 3 kg
    scheme: sideways
)";
  auto p = bcf::parse_network_text(text, "bad.yaml");
  const auto& d = p.diagnostics;
  EXPECT_FALSE(p.ok());
  EXPECT_TRUE(has(d, 2, "nodez", "unknown key")) << all(d);
  EXPECT_TRUE(has(d, 6, "nodes[0].colour", "unknown key")) << all(d);
  EXPECT_TRUE(has(d, 7, "nodes[1].name", "already exists")) << all(d);
  EXPECT_TRUE(has(d, 9, "nodes[2].name", "not a valid node name")) << all(d);
  EXPECT_TRUE(has(d, 9, "nodes[2].component", "missing")) << all(d);
  EXPECT_TRUE(has(d, 10, "nodes[3].name", "missing")) << all(d);
  EXPECT_TRUE(has(d, 11, "nodes[3].placement", "unknown placement 'cloud'")) << all(d);
  EXPECT_TRUE(has(d, 13, "connections[0].from", "expected NODE.PORT")) << all(d);
  EXPECT_TRUE(has(d, 14, "connections[1].from", "missing")) << all(d);
  EXPECT_TRUE(has(d, 17, "coupling[0].end_time", "cannot be converted")) << all(d);
  EXPECT_TRUE(has(d, 18, "coupling[0].scheme", "unknown scheme")) << all(d);
  for (const auto& x : d) EXPECT_EQ(x.where.file, "bad.yaml");
}

TEST(NetworkParser, YamlSyntaxErrorHasItsLine) {
  auto p = bcf::parse_network_text("bcf_network: 1\nnodes:\n  - name: [a\n", "broken.yaml");
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.diagnostics[0].message.find("YAML syntax"), std::string::npos);
  EXPECT_GE(p.diagnostics[0].where.line, 3);
}

TEST(NetworkParser, MissingVersionAndWrongVersion) {
  auto p = bcf::parse_network_text("nodes: []\n", "v.yaml");
  EXPECT_TRUE(has(p.diagnostics, 1, "bcf_network", "missing schema version"));
  p = bcf::parse_network_text("bcf_network: 7\nnodes: []\n", "v.yaml");
  EXPECT_TRUE(has(p.diagnostics, 1, "bcf_network", "not supported"));
}

TEST(NetworkParser, MissingFileIsReported) {
  auto p = bcf::parse_network_file("/nonexistent/net.yaml");
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.diagnostics[0].where.file, "/nonexistent/net.yaml");
}

TEST(NetworkParser, OverridesReplaceOrAddParameters) {
  auto p = bcf::parse_network_text("bcf_network: 1\nnodes:\n  - {name: a, component: c, parameters: {m: 1 kg}}\n", "o.yaml");
  ASSERT_TRUE(p.ok());
  auto d = bcf::apply_overrides(p.network, {"a.m=3 g", "a.v=[1, 2 m]", "b.m=1", "nonsense"});
  EXPECT_EQ(p.network.nodes[0].find_parameter("m")->text, "3 g");
  EXPECT_EQ(p.network.nodes[0].find_parameter("v")->items.size(), 2u);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NE(d[0].message.find("no node named 'b'"), std::string::npos);
  EXPECT_EQ(d[0].where.file, "--set");
  EXPECT_NE(d[1].message.find("NODE.PARAMETER=VALUE"), std::string::npos);
}

}  // namespace
