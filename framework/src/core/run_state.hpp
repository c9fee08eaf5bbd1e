#pragma once
// What the executor's units (dataflow nodes and coupled groups) share while a network runs.
#include <bcf/framework/archive.hpp>
#include <bcf/framework/executor.hpp>
#include <bcf/framework/instance.hpp>

#include <atomic>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace bcf::detail {

struct InputRoute {
  std::string port;   // this node's input port
  Endpoint source;    // the output feeding it
  bool exchange = false;  // both ends are exchange ports of one coupling group
};

struct NodeRuntime {
  const ResolvedNode* node = nullptr;
  std::unique_ptr<ComponentInstance> instance;
  std::vector<InputRoute> inputs;
  NodeOutcome outcome;
  const std::string& name() const { return node->decl->name; }
  const ComponentDescriptor& descriptor() const { return node->component->descriptor; }
};

class RunState {
public:
  // `halt` is the executor's own flag: set when the user asks to stop or a unit fails.
  RunState(const ResolvedNetwork& network, const RunOptions& options, RunArchive* archive,
           const std::atomic<bool>& halt);

  const ResolvedNetwork& network;
  const RunOptions& options;
  RunArchive* archive;  // may be null
  std::vector<NodeRuntime> nodes;

  NodeRuntime& node(std::string_view name);
  bool stop_requested() const { return halt_.load() || (options.stop_flag && options.stop_flag->load()); }
  void set_state(NodeRuntime& n, NodeState s);
  void log(const std::string& node, LogLevel level, const std::string& message);

  // Hand the latest data of every upstream output to the node's inputs (exchange inputs too
  // when `include_exchange`).
  void deliver_inputs(NodeRuntime& n, bool include_exchange);
  // The node's output data by port; null when it published nothing there.
  std::shared_ptr<const PortData> latest(const Endpoint& ep);
  // The same by its "node.port" key (Endpoint::str()), for callers that keep the key: no allocation.
  std::shared_ptr<const PortData> latest_by_key(const std::string& key);
  // Fetch every output of the node, reject NaN, remember it and write it to the archive.
  // Throws bcf::SolverError naming the port and the place of the NaN.
  void collect_outputs(NodeRuntime& n, bool archive_it = true);
  // Remember one output without archiving (exchange data during a co-simulation).
  void remember(const std::string& node, const std::string& port, std::shared_ptr<const PortData> data);
  // The same by its "node.port" key, for callers that keep the key.
  void remember_by_key(const std::string& key, std::shared_ptr<const PortData> data);

  std::map<std::string, std::shared_ptr<const PortData>> outputs_snapshot();

private:
  const std::atomic<bool>& halt_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const PortData>> outputs_;  // "node.port"
};

// Thrown when a unit ends early because a stop was requested (not a failure).
class StopRequest : public Error {
public:
  using Error::Error;
};

// Run one coupling group to its end time (or to a stop request). Throws bcf::Error with the
// node, step and reason on failure; members' outputs collected so far are kept in `state`.
void run_coupled_group(RunState& state, const CouplingDecl& group);

}  // namespace bcf::detail
