#pragma once
// One ICE run as the components drive it: the set-up read and resolved, the solver, the burn, the
// structure loads and gauges recorded as it steps, the snapshots at the requested times, and the
// outputs published whether the run finishes, is stopped or fails. mpmice.Ice (dataflow) loops
// over step() itself; mpmice.IceStepping (steppable) takes one step() per coupling window.
#include "ice/ice_solver.hpp"
#include "setup/gauges.hpp"
#include "setup/problem_setup.hpp"
#include "setup/structure.hpp"

#include <bcf/sdk/component.hpp>

#include <chrono>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace bcf::mpmice {

struct IceRunControls {
  std::string setup_file;
  double cfl = 0.4;
  int advection_order = 2;
  bool corner_transport = false;
  bool time_centred = true;  // IceOptions::time_centred
  int threads = 0;
  double gauge_interval = 0.0;     // [s]; 0: every step
  std::vector<double> field_times; // [s], increasing
  double expected_end_time = 0.0;  // [s], to reserve history storage (0: unknown)
};

// A number for log and progress messages: six significant digits.
std::string message_number(double v);

class IceRun {
public:
  // Reads the set-up (errors name file, line, field), builds and initialises the solver, takes
  // the snapshots due at t = 0 and the first gauge and load samples.
  IceRun(Context& context, const IceRunControls& controls);

  double time() const { return solver_->time(); }
  std::int64_t steps() const { return steps_; }
  const IceSolver& solver() const { return *solver_; }

  // The largest step from here: the solver's (CFL and burn-front limits), not past the next
  // field time or `until`.
  double stable_time_step(double until = std::numeric_limits<double>::infinity()) const;
  // Advance by dt; a field time reached or passed takes a snapshot; records gauges and loads.
  // Throws IceError (the state stays that of the last good step).
  void step(double dt, bool last = false);

  // Snapshots taken so far (field_times reached), in time order.
  const std::vector<std::shared_ptr<const Field>>& snapshots() const { return snapshots_; }
  // The state now as a Field.
  std::shared_ptr<const Field> fields_now() const;

  // Gauges, loads (with a structure) and the summary table, as of now.
  void publish_histories(Context& context, bool stopped) const;

  // Checkpoint: the solver's state and the histories recorded so far (snapshots already handed
  // on are not kept). restore_state() needs a run made from the same set-up and structure.
  void save_state(StateWriter& out) const;
  void restore_state(StateReader& in);
  void log_result(Context& context) const;

private:
  void sample(bool force);

  IceRunControls controls_;
  ProblemSetup setup_;
  std::unique_ptr<IceSolver> solver_;
  std::unique_ptr<GaugeRecorder> gauges_;
  std::unique_ptr<StructureLoads> loads_;
  std::vector<double> pressure_;
  std::vector<std::shared_ptr<const Field>> snapshots_;
  std::size_t next_field_ = 0;
  double next_sample_ = 0.0;
  std::int64_t steps_ = 0;
  double dt_min_ = std::numeric_limits<double>::infinity(), dt_max_ = 0.0;
  std::vector<double> mass0_;
  double energy0_ = 0.0;
  std::int64_t open_cells_ = 0;
  std::chrono::steady_clock::time_point start_;
  double wall_seconds_ = 0.0;
};

}  // namespace bcf::mpmice
