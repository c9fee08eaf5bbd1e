// Reading network files (YAML). Every problem is reported with its file, line and field; the
// parser carries on after a problem so that one run of `bcf validate` lists them all.
#include <bcf/framework/network.hpp>
#include <bcf/framework/units.hpp>
#include <bcf/sdk/parameters.hpp>

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <sstream>

namespace bcf {
namespace {

class Parser {
public:
  Parser(std::string file, NetworkParse& out) : file_(std::move(file)), out_(out) {}

  void parse(const std::string& text) {
    out_.network.file = file_;
    out_.network.source_text = text;
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      error(e.mark, "", "YAML syntax: " + e.msg);
      return;
    }
    if (!root.IsMap()) {
      error(root.Mark(), "", "a network file is a YAML mapping with keys bcf_network, nodes, connections, coupling");
      return;
    }
    check_keys(root, "", {"bcf_network", "name", "description", "nodes", "connections", "coupling"});
    auto version = root["bcf_network"];
    if (!version) {
      error(root.Mark(), "bcf_network", "missing schema version (write 'bcf_network: " +
                                            std::to_string(network_schema_version) + "' at the top)");
    } else {
      int v = 0;
      if (!as_int(version, "bcf_network", v)) {
      } else if (v != network_schema_version) {
        error(version.Mark(), "bcf_network", "schema version " + std::to_string(v) + " is not supported (this framework reads version " +
                                                  std::to_string(network_schema_version) + ")");
      } else {
        out_.network.schema_version = v;
      }
    }
    if (auto n = root["name"]) as_string(n, "name", out_.network.name);
    if (auto d = root["description"]) as_string(d, "description", out_.network.description);
    parse_nodes(root["nodes"], root.Mark());
    parse_connections(root["connections"]);
    parse_couplings(root["coupling"]);
  }

private:
  static SourceLocation loc(const std::string& file, const YAML::Mark& m) {
    return {file, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
  }
  void error(const YAML::Mark& m, std::string field, std::string message) {
    out_.diagnostics.push_back({Severity::Error, loc(file_, m), std::move(field), std::move(message)});
  }

  void check_keys(const YAML::Node& map, const std::string& prefix, std::initializer_list<const char*> allowed) {
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      bool ok = false;
      for (const char* a : allowed) ok = ok || key == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        error(kv.first.Mark(), prefix.empty() ? key : prefix + "." + key, "unknown key (expected one of: " + list + ")");
      }
    }
  }

  bool as_string(const YAML::Node& n, const std::string& field, std::string& out) {
    if (!n.IsScalar()) {
      error(n.Mark(), field, "expected a single value");
      return false;
    }
    out = n.Scalar();
    return true;
  }
  bool as_int(const YAML::Node& n, const std::string& field, int& out) {
    std::string s;
    if (!as_string(n, field, s)) return false;
    try {
      std::size_t pos = 0;
      long v = std::stol(s, &pos);
      if (pos != s.size()) throw std::invalid_argument(s);
      out = static_cast<int>(v);
      return true;
    } catch (const std::exception&) {
      error(n.Mark(), field, "expected an integer, got '" + s + "'");
      return false;
    }
  }
  // A value with a unit, converted to `unit`; a bare number is taken as already in `unit`.
  bool as_quantity(const YAML::Node& n, const std::string& field, const char* unit, double& out) {
    std::string s;
    if (!as_string(n, field, s)) return false;
    try {
      Quantity q = parse_quantity(s);
      out = q.unit.empty() ? q.value : convert_units(q.value, q.unit, unit);
      return true;
    } catch (const UnitError& e) {
      error(n.Mark(), field, std::string(e.what()) + " (expected a value in " + unit + ")");
      return false;
    }
  }

  void parse_nodes(const YAML::Node& nodes, const YAML::Mark& root_mark) {
    if (!nodes) {
      error(root_mark, "nodes", "a network needs a 'nodes' list");
      return;
    }
    if (!nodes.IsSequence()) {
      error(nodes.Mark(), "nodes", "expected a list of nodes ('- name: ...')");
      return;
    }
    std::set<std::string> names;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const YAML::Node& n = nodes[i];
      const std::string field = "nodes[" + std::to_string(i) + "]";
      if (!n.IsMap()) {
        error(n.Mark(), field, "expected a mapping with name, component, parameters");
        continue;
      }
      check_keys(n, field, {"name", "component", "parameters", "placement", "position"});
      NodeDecl node;
      node.where = loc(file_, n.Mark());
      if (!n["name"]) error(n.Mark(), field + ".name", "missing");
      else if (as_string(n["name"], field + ".name", node.name)) {
        if (!valid_identifier(node.name))
          error(n["name"].Mark(), field + ".name", "'" + node.name + "' is not a valid node name (letters, digits, '_' and '-', not starting with a digit)");
        else if (!names.insert(node.name).second)
          error(n["name"].Mark(), field + ".name", "a node named '" + node.name + "' already exists");
      }
      if (!n["component"]) error(n.Mark(), field + ".component", "missing");
      else {
        as_string(n["component"], field + ".component", node.component);
        node.component_where = loc(file_, n["component"].Mark());
      }
      if (auto p = n["parameters"]) parse_parameters(p, field + ".parameters", node);
      if (auto p = n["placement"]) parse_placement(p, field + ".placement", node.placement);
      if (auto p = n["position"]) {
        if (!p.IsSequence() || p.size() != 2) error(p.Mark(), field + ".position", "expected [x, y]");
        else {
          try {
            node.position = std::array<double, 2>{p[0].as<double>(), p[1].as<double>()};
          } catch (const YAML::Exception&) {
            error(p.Mark(), field + ".position", "expected two numbers [x, y]");
          }
        }
      }
      out_.network.nodes.push_back(std::move(node));
    }
  }

  void parse_parameters(const YAML::Node& params, const std::string& field, NodeDecl& node) {
    if (!params.IsMap()) {
      error(params.Mark(), field, "expected a mapping of parameter: value");
      return;
    }
    for (const auto& kv : params) {
      ParameterEntry e;
      e.name = kv.first.Scalar();
      e.where = loc(file_, kv.second.Mark());
      const std::string f = field + "." + e.name;
      if (node.find_parameter(e.name)) {
        error(kv.first.Mark(), f, "given twice");
        continue;
      }
      if (kv.second.IsScalar()) {
        e.text = kv.second.Scalar();
      } else if (kv.second.IsSequence()) {
        e.is_list = true;
        bool ok = true;
        for (const auto& item : kv.second) {
          if (!item.IsScalar()) {
            error(item.Mark(), f, "list items must be single values");
            ok = false;
            break;
          }
          e.items.push_back(item.Scalar());
        }
        if (!ok) continue;
      } else if (kv.second.IsNull()) {
        error(kv.second.Mark(), f, "has no value");
        continue;
      } else {
        error(kv.second.Mark(), f, "expected a value or a list of values");
        continue;
      }
      node.parameters.push_back(std::move(e));
    }
  }

  void parse_placement(const YAML::Node& p, const std::string& field, Placement& placement) {
    placement.where = loc(file_, p.Mark());
    if (p.IsScalar()) {
      const std::string s = p.Scalar();
      if (s == "in-process") placement.kind = PlacementKind::InProcess;
      else if (s == "process") placement.kind = PlacementKind::Process;
      else error(p.Mark(), field, "unknown placement '" + s + "' (in-process, process, {host: NAME:PORT}, {mpi: RANKS})");
      return;
    }
    if (!p.IsMap() || p.size() != 1) {
      error(p.Mark(), field, "expected in-process, process, {host: NAME:PORT} or {mpi: RANKS}");
      return;
    }
    if (auto h = p["host"]) {
      placement.kind = PlacementKind::Host;
      // The address itself is checked by validation (bcf::host_address_problem), so that the
      // studio can open such a file and show the problem on its node.
      as_string(h, field + ".host", placement.host);
    } else if (auto m = p["mpi"]) {
      placement.kind = PlacementKind::Mpi;
      if (as_int(m, field + ".mpi", placement.ranks) && placement.ranks < 1)
        error(m.Mark(), field + ".mpi", "needs at least one rank");
    } else {
      check_keys(p, field, {"host", "mpi"});
    }
  }

  bool parse_endpoint(const YAML::Node& n, const std::string& field, Endpoint& ep, SourceLocation& where) {
    std::string s;
    if (!n) return false;
    where = loc(file_, n.Mark());
    if (!as_string(n, field, s)) return false;
    auto dot = s.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == s.size() || s.find('.', dot + 1) != std::string::npos) {
      error(n.Mark(), field, "expected NODE.PORT, got '" + s + "'");
      return false;
    }
    ep.node = s.substr(0, dot);
    ep.port = s.substr(dot + 1);
    return true;
  }

  void parse_connections(const YAML::Node& conns) {
    if (!conns) return;
    if (!conns.IsSequence()) {
      error(conns.Mark(), "connections", "expected a list of '- from: NODE.PORT, to: NODE.PORT'");
      return;
    }
    for (std::size_t i = 0; i < conns.size(); ++i) {
      const YAML::Node& c = conns[i];
      const std::string field = "connections[" + std::to_string(i) + "]";
      if (!c.IsMap()) {
        error(c.Mark(), field, "expected a mapping with from and to");
        continue;
      }
      check_keys(c, field, {"from", "to"});
      ConnectionDecl d;
      d.where = loc(file_, c.Mark());
      bool ok = true;
      if (!c["from"]) {
        error(c.Mark(), field + ".from", "missing");
        ok = false;
      } else ok = parse_endpoint(c["from"], field + ".from", d.from, d.from_where) && ok;
      if (!c["to"]) {
        error(c.Mark(), field + ".to", "missing");
        ok = false;
      } else ok = parse_endpoint(c["to"], field + ".to", d.to, d.to_where) && ok;
      if (ok) out_.network.connections.push_back(std::move(d));
    }
  }

  void parse_couplings(const YAML::Node& groups) {
    if (!groups) return;
    if (!groups.IsSequence()) {
      error(groups.Mark(), "coupling", "expected a list of coupling groups");
      return;
    }
    std::set<std::string> names;
    for (std::size_t i = 0; i < groups.size(); ++i) {
      const YAML::Node& g = groups[i];
      const std::string field = "coupling[" + std::to_string(i) + "]";
      if (!g.IsMap()) {
        error(g.Mark(), field, "expected a mapping");
        continue;
      }
      check_keys(g, field, {"name", "nodes", "start_time", "end_time", "step", "scheme", "tolerance",
                            "max_iterations", "initial_relaxation", "relax", "checkpoint_every", "max_steps",
                            "observers"});
      CouplingDecl c;
      c.where = loc(file_, g.Mark());
      c.name = "coupling" + std::to_string(i);
      if (auto n = g["name"]) as_string(n, field + ".name", c.name);
      if (!names.insert(c.name).second) error(g.Mark(), field + ".name", "a coupling group named '" + c.name + "' already exists");
      if (auto n = g["nodes"]; !n || !n.IsSequence() || n.size() == 0) {
        error(n ? n.Mark() : g.Mark(), field + ".nodes", "expected the list of coupled nodes in stagger order");
      } else {
        for (const auto& item : n) {
          std::string s;
          if (as_string(item, field + ".nodes", s)) c.nodes.push_back(s);
        }
      }
      if (auto n = g["observers"]) {
        if (!n.IsSequence()) {
          error(n.Mark(), field + ".observers", "expected a list of dataflow nodes to run during the co-simulation");
        } else {
          for (const auto& item : n) {
            std::string s;
            if (as_string(item, field + ".observers", s)) c.observers.push_back(s);
          }
        }
      }
      if (auto n = g["start_time"]) as_quantity(n, field + ".start_time", "s", c.start_time);
      if (auto n = g["end_time"]) {
        if (as_quantity(n, field + ".end_time", "s", c.end_time) && c.end_time <= c.start_time)
          error(n.Mark(), field + ".end_time", "must be after start_time");
      } else {
        error(g.Mark(), field + ".end_time", "missing (when does the co-simulation end?)");
      }
      if (auto n = g["step"]) {
        std::string s;
        if (as_string(n, field + ".step", s)) {
          if (s == "stable") c.step = CouplingStep::Stable;
          else if (as_quantity(n, field + ".step", "s", c.window)) {
            c.step = CouplingStep::Fixed;
            if (!(c.window > 0)) error(n.Mark(), field + ".step", "a fixed coupling window must be positive");
          }
        }
      }
      if (auto n = g["scheme"]) {
        std::string s;
        if (as_string(n, field + ".scheme", s)) {
          if (s == "explicit") c.scheme = CouplingScheme::Explicit;
          else if (s == "implicit") c.scheme = CouplingScheme::Implicit;
          else error(n.Mark(), field + ".scheme", "unknown scheme '" + s + "' (explicit or implicit)");
        }
      }
      if (auto n = g["tolerance"]) {
        if (as_quantity(n, field + ".tolerance", "1", c.tolerance) && !(c.tolerance > 0))
          error(n.Mark(), field + ".tolerance", "must be positive");
      }
      if (auto n = g["max_iterations"]) {
        if (as_int(n, field + ".max_iterations", c.max_iterations) && c.max_iterations < 1)
          error(n.Mark(), field + ".max_iterations", "must be at least 1");
      }
      if (auto n = g["initial_relaxation"]) {
        if (as_quantity(n, field + ".initial_relaxation", "1", c.initial_relaxation) &&
            !(c.initial_relaxation > 0 && c.initial_relaxation <= 1))
          error(n.Mark(), field + ".initial_relaxation", "must be in (0, 1]");
      }
      if (auto n = g["relax"]) as_string(n, field + ".relax", c.relaxed);
      if (auto n = g["checkpoint_every"]) {
        if (as_quantity(n, field + ".checkpoint_every", "s", c.checkpoint_interval) && c.checkpoint_interval < 0)
          error(n.Mark(), field + ".checkpoint_every", "must not be negative");
      }
      if (auto n = g["max_steps"]) {
        int ms = 0;
        if (as_int(n, field + ".max_steps", ms)) {
          if (ms < 1) error(n.Mark(), field + ".max_steps", "must be at least 1");
          else c.max_steps = ms;
        }
      }
      out_.network.couplings.push_back(std::move(c));
    }
  }

  static bool valid_identifier(const std::string& s) {
    if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
    for (char ch : s)
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-')) return false;
    return true;
  }

  std::string file_;
  NetworkParse& out_;
};

}  // namespace

const ParameterEntry* NodeDecl::find_parameter(std::string_view parameter) const {
  for (const auto& p : parameters)
    if (p.name == parameter) return &p;
  return nullptr;
}

const NodeDecl* Network::find_node(std::string_view node) const {
  for (const auto& n : nodes)
    if (n.name == node) return &n;
  return nullptr;
}
NodeDecl* Network::find_node(std::string_view node) {
  for (auto& n : nodes)
    if (n.name == node) return &n;
  return nullptr;
}

NetworkParse parse_network_text(const std::string& text, const std::string& file_name) {
  NetworkParse out;
  Parser(file_name, out).parse(text);
  return out;
}

NetworkParse parse_network_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    NetworkParse out;
    out.network.file = file;
    out.diagnostics.push_back({Severity::Error, {file.string(), 0, 0}, "", "cannot open the network file"});
    return out;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_network_text(ss.str(), file.string());
}

std::vector<Diagnostic> apply_overrides(Network& network, const std::vector<std::string>& overrides) {
  std::vector<Diagnostic> diags;
  for (const auto& o : overrides) {
    SourceLocation where{"--set", 0, 0};
    auto eq = o.find('=');
    auto dot = o.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq) {
      diags.push_back({Severity::Error, where, o, "expected NODE.PARAMETER=VALUE"});
      continue;
    }
    const std::string node_name = o.substr(0, dot);
    const std::string param = o.substr(dot + 1, eq - dot - 1);
    std::string value = o.substr(eq + 1);
    NodeDecl* node = network.find_node(node_name);
    if (!node) {
      diags.push_back({Severity::Error, where, o, "no node named '" + node_name + "'"});
      continue;
    }
    ParameterEntry e;
    e.name = param;
    e.where = where;
    // "[a, b, c]" sets a list.
    if (value.size() >= 2 && value.front() == '[' && value.back() == ']') {
      e.is_list = true;
      std::stringstream ss(value.substr(1, value.size() - 2));
      std::string item;
      while (std::getline(ss, item, ',')) {
        auto b = item.find_first_not_of(' ');
        auto en = item.find_last_not_of(' ');
        if (b != std::string::npos) e.items.push_back(item.substr(b, en - b + 1));
      }
    } else {
      e.text = value;
    }
    bool replaced = false;
    for (auto& p : node->parameters)
      if (p.name == param) {
        p = e;
        replaced = true;
      }
    if (!replaced) node->parameters.push_back(std::move(e));
  }
  return diags;
}

std::string format_network(const Network& network) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "bcf_network" << YAML::Value << network.schema_version;
  if (!network.name.empty()) out << YAML::Key << "name" << YAML::Value << network.name;
  if (!network.description.empty()) out << YAML::Key << "description" << YAML::Value << network.description;
  out << YAML::Key << "nodes" << YAML::Value << YAML::BeginSeq;
  for (const auto& n : network.nodes) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << n.name;
    out << YAML::Key << "component" << YAML::Value << n.component;
    if (!n.parameters.empty()) {
      out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
      for (const auto& p : n.parameters) {
        out << YAML::Key << p.name << YAML::Value;
        if (p.is_list) {
          out << YAML::Flow << YAML::BeginSeq;
          for (const auto& i : p.items) out << i;
          out << YAML::EndSeq;
        } else {
          out << p.text;
        }
      }
      out << YAML::EndMap;
    }
    switch (n.placement.kind) {
      case PlacementKind::InProcess: break;
      case PlacementKind::Process: out << YAML::Key << "placement" << YAML::Value << "process"; break;
      case PlacementKind::Host:
        out << YAML::Key << "placement" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "host"
            << YAML::Value << n.placement.host << YAML::EndMap;
        break;
      case PlacementKind::Mpi:
        out << YAML::Key << "placement" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "mpi"
            << YAML::Value << n.placement.ranks << YAML::EndMap;
        break;
    }
    if (n.position)
      out << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq << (*n.position)[0]
          << (*n.position)[1] << YAML::EndSeq;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (!network.connections.empty()) {
    out << YAML::Key << "connections" << YAML::Value << YAML::BeginSeq;
    for (const auto& c : network.connections)
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "from" << YAML::Value << c.from.str() << YAML::Key << "to"
          << YAML::Value << c.to.str() << YAML::EndMap;
    out << YAML::EndSeq;
  }
  if (!network.couplings.empty()) {
    out << YAML::Key << "coupling" << YAML::Value << YAML::BeginSeq;
    // The shortest text that reads back as the same double (0.1 s, not 0.10000000000000001 s).
    auto seconds = [](double v) { return format_parameter_value(v) + " s"; };
    for (const auto& c : network.couplings) {
      out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << c.name;
      out << YAML::Key << "nodes" << YAML::Value << YAML::Flow << c.nodes;
      out << YAML::Key << "start_time" << YAML::Value << seconds(c.start_time);
      out << YAML::Key << "end_time" << YAML::Value << seconds(c.end_time);
      out << YAML::Key << "step" << YAML::Value << (c.step == CouplingStep::Stable ? std::string("stable") : seconds(c.window));
      out << YAML::Key << "scheme" << YAML::Value << (c.scheme == CouplingScheme::Explicit ? "explicit" : "implicit");
      if (c.scheme == CouplingScheme::Implicit) {
        out << YAML::Key << "tolerance" << YAML::Value << c.tolerance;
        out << YAML::Key << "max_iterations" << YAML::Value << c.max_iterations;
        out << YAML::Key << "initial_relaxation" << YAML::Value << c.initial_relaxation;
        if (!c.relaxed.empty()) out << YAML::Key << "relax" << YAML::Value << c.relaxed;
      }
      if (c.checkpoint_interval > 0) out << YAML::Key << "checkpoint_every" << YAML::Value << seconds(c.checkpoint_interval);
      if (c.max_steps != CouplingDecl{}.max_steps) out << YAML::Key << "max_steps" << YAML::Value << c.max_steps;
      if (!c.observers.empty()) out << YAML::Key << "observers" << YAML::Value << YAML::Flow << c.observers;
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace bcf
