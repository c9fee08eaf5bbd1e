#include "run_state.hpp"

#include "port_data_numeric.hpp"

namespace bcf::detail {

RunState::RunState(const ResolvedNetwork& net, const RunOptions& opt, RunArchive* arch, const std::atomic<bool>& halt)
    : network(net), options(opt), archive(arch), halt_(halt) {}

NodeRuntime& RunState::node(std::string_view name) {
  for (auto& n : nodes)
    if (n.name() == name) return n;
  throw Error("internal: no node '" + std::string(name) + "'");
}

void RunState::set_state(NodeRuntime& n, NodeState s) {
  {
    std::lock_guard lock(mutex_);
    n.outcome.state = s;
  }
  if (options.observer) options.observer->node_state(n.name(), s);
}

void RunState::log(const std::string& node, LogLevel level, const std::string& message) {
  if (options.observer) options.observer->log(node, level, message);
}

std::shared_ptr<const PortData> RunState::latest(const Endpoint& ep) { return latest_by_key(ep.str()); }

std::shared_ptr<const PortData> RunState::latest_by_key(const std::string& key) {
  std::lock_guard lock(mutex_);
  auto it = outputs_.find(key);
  return it == outputs_.end() ? nullptr : it->second;
}

void RunState::deliver_inputs(NodeRuntime& n, bool include_exchange) {
  for (const auto& route : n.inputs) {
    if (route.exchange && !include_exchange) continue;
    if (auto data = latest(route.source)) n.instance->set_input(route.port, std::move(data));
  }
}

void RunState::remember(const std::string& node, const std::string& port, std::shared_ptr<const PortData> data) {
  remember_by_key(Endpoint{node, port}.str(), std::move(data));
}

void RunState::remember_by_key(const std::string& key, std::shared_ptr<const PortData> data) {
  std::lock_guard lock(mutex_);
  outputs_[key] = std::move(data);
}

void RunState::collect_outputs(NodeRuntime& n, bool archive_it) {
  for (const auto& p : n.descriptor().ports) {
    if (p.direction != PortDirection::Output) continue;
    auto data = n.instance->output(p.name);
    if (!data) continue;
    if (auto where = find_nan(*data))
      throw SolverError("output '" + p.name + "' contains NaN at " + *where);
    remember(n.name(), p.name, data);
    if (archive_it && archive) archive->write_output(n.name(), p.name, *data);
  }
}

std::map<std::string, std::shared_ptr<const PortData>> RunState::outputs_snapshot() {
  std::lock_guard lock(mutex_);
  return outputs_;
}

}  // namespace bcf::detail
