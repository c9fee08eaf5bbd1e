// Co-simulation of one coupling group: the coordinator picks each coupling window, advances the
// members in the declared (staggered) order and exchanges their interface data; the implicit
// scheme repeats each window, rolling state back through save/restore, until the relaxed
// interface data stops changing (Aitken's dynamic relaxation, as in Küttler & Wall,
// Comput. Mech. 43 (2008) 61-72).
#include "port_data_numeric.hpp"
#include "run_state.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

namespace bcf::detail {
namespace {

std::string seconds_text(double t) {
  std::ostringstream os;
  os.precision(6);
  os << t << " s";
  return os.str();
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  return std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
}

// An observer's input fed by a member: delivered whenever the member's data changes. The source's
// "node.port" key and its archive slot are worked out once, so that a step builds no strings.
struct ObserverFeed {
  std::size_t observer;
  std::string port;
  Endpoint source;
  std::string source_key;    // source.str(), the key RunState keeps the member's data under
  std::size_t archive_slot;  // index into Coordinator::archived_, shared by feeds of one source
  std::shared_ptr<const PortData> last;
};

struct ExchangeRoute {
  std::size_t from;  // member index
  std::string from_port;
  std::size_t to;
  std::string to_port;
};

// A member's exchange output with its "node.port" key and the routes it feeds, worked out once,
// so that publishing it every window builds no strings and searches no lists.
struct ExchangeOutput {
  std::string port;
  std::string key;
  std::vector<std::size_t> routes;  // indices into Coordinator::routes_
};

class Coordinator {
public:
  Coordinator(RunState& state, const CouplingDecl& group) : state_(state), group_(group) {
    for (const auto& name : group.nodes) members_.push_back(&state.node(name));
    for (std::size_t j = 0; j < members_.size(); ++j)
      for (const auto& r : members_[j]->inputs)
        if (r.exchange)
          routes_.push_back({index_of(r.source.node), r.source.port, j, r.port});
    exchange_outputs_.resize(members_.size());
    for (std::size_t i = 0; i < members_.size(); ++i)
      for (const auto& p : members_[i]->descriptor().ports) {
        if (p.direction != PortDirection::Output || !p.exchange) continue;
        ExchangeOutput out{p.name, Endpoint{members_[i]->name(), p.name}.str(), {}};
        for (std::size_t r = 0; r < routes_.size(); ++r)
          if (routes_[r].from == i && routes_[r].from_port == p.name) out.routes.push_back(r);
        exchange_outputs_[i].push_back(std::move(out));
      }
    std::map<std::string, std::size_t> slot_of_source;  // "node.port" -> archive slot
    for (const auto& name : group.observers) {
      NodeRuntime& o = state.node(name);
      for (const auto& r : o.inputs)
        if (std::find(group.nodes.begin(), group.nodes.end(), r.source.node) != group.nodes.end()) {
          std::string key = r.source.str();
          const auto slot = slot_of_source.try_emplace(key, slot_of_source.size()).first->second;
          feeds_.push_back({observers_.size(), r.port, r.source, std::move(key), slot, nullptr});
        }
      observers_.push_back(&o);
    }
    archived_.resize(slot_of_source.size());
    pick_relaxed_port();
  }

  void run() {
    double t = group_.start_time;
    std::int64_t step = 0;
    double next_checkpoint = group_.checkpoint_interval > 0 ? t + group_.checkpoint_interval : std::numeric_limits<double>::infinity();

    for (auto* m : members_) {
      state_.set_state(*m, NodeState::Running);
      guarded(*m, step, t, "initialize", [&] { m->instance->initialize(); });
      publish(index_of(m->name()));
    }
    if (state_.options.restart_from) restore_checkpoint(t, step, next_checkpoint);
    for (auto* o : observers_) {
      state_.set_state(*o, NodeState::Running);
      guarded(*o, step, t, "initialize", [&] { o->instance->initialize(); });
    }
    feed_observers(step, t);

    const auto wall_start = std::chrono::steady_clock::now();
    const double span = group_.end_time - group_.start_time;
    // A window shorter than this is rounding, not simulation.
    const double time_epsilon = 1e-12 * std::max(std::abs(group_.end_time), span);
    while (group_.end_time - t > time_epsilon) {
      if (state_.stop_requested()) {
        write_checkpoint(t, step, next_checkpoint);
        stopped_ = true;
        break;
      }
      if (step >= group_.max_steps)
        throw Error("coupling group '" + group_.name + "' reached max_steps = " + std::to_string(group_.max_steps) +
                    " at t = " + seconds_text(t) + " before its end time " + seconds_text(group_.end_time));

      // Each member's stable step from the state at the window's start.
      std::vector<double> stable(members_.size());
      for (std::size_t i = 0; i < members_.size(); ++i) {
        guarded(*members_[i], step, t, "stable_time_step", [&] { stable[i] = members_[i]->instance->stable_time_step(); });
        if (!(stable[i] > 0))
          throw SolverError("node '" + members_[i]->name() + "', step " + std::to_string(step) + ", t = " + seconds_text(t) +
                            ": stable time step is " + std::to_string(stable[i]) + " (the solver has lost stability)");
      }
      double window = group_.step == CouplingStep::Fixed ? group_.window : *std::min_element(stable.begin(), stable.end());
      if (!std::isfinite(window))
        throw Error("coupling group '" + group_.name + "': no member limits the step; give a fixed 'step' window");
      window = std::min(window, group_.end_time - t);
      // Do not leave a sliver of a window at the end.
      if (group_.end_time - (t + window) < 1e-9 * window) window = group_.end_time - t;

      if (group_.scheme == CouplingScheme::Explicit) explicit_window(t, window, stable, step);
      else implicit_window(t, window, stable, step);

      t = (group_.end_time - (t + window) <= time_epsilon) ? group_.end_time : t + window;
      ++step;
      for (auto* m : members_) m->outcome.steps = step;
      if (t >= next_checkpoint - time_epsilon) {
        write_checkpoint(t, step, next_checkpoint);
        while (next_checkpoint <= t + time_epsilon) next_checkpoint += group_.checkpoint_interval;
      }
      feed_observers(step, t);
      report(step, t, span, wall_start);
    }

    for (auto* m : members_) {
      guarded(*m, step, t, "finalize", [&] { m->instance->finalize(); });
      guarded(*m, step, t, "outputs", [&] { state_.collect_outputs(*m); });
    }
    feed_observers(step, t);
    for (auto* o : observers_) {
      guarded(*o, step, t, "finalize", [&] { o->instance->finalize(); });
      guarded(*o, step, t, "outputs", [&] { state_.collect_outputs(*o); });
    }
    if (stopped_)
      throw StopRequest("stopped at step " + std::to_string(step) + ", t = " + seconds_text(t) +
                        "; resume with --restart from the archive");
  }

  // After a failure: finalize what can be finalized and keep the outputs.
  void salvage() noexcept {
    for (auto* m : members_) {
      try {
        m->instance->finalize();
        state_.collect_outputs(*m);
      } catch (...) {
        // The member's own failure is already reported; keep what the others give.
      }
    }
    // Observers see what the members gave last (a writer keeps the snapshot before the failure).
    for (auto* o : observers_) {
      try {
        o->instance->finalize();
        state_.collect_outputs(*o);
      } catch (...) {
      }
    }
  }

private:
  std::size_t index_of(const std::string& node) const {
    for (std::size_t i = 0; i < members_.size(); ++i)
      if (members_[i]->name() == node) return i;
    throw Error("internal: '" + node + "' is not in coupling group '" + group_.name + "'");
  }

  template <class F>
  void guarded(NodeRuntime& m, std::int64_t step, double t, const char* what, F&& f) {
    try {
      f();
    } catch (const StopRequest&) {
      throw;
    } catch (const std::exception& e) {
      throw Error("node '" + m.name() + "' (" + m.descriptor().name + "), step " + std::to_string(step) + ", t = " +
                  seconds_text(t) + ": " + what + ": " + e.what());
    }
  }

  // Hand each observer the members' data that changed since it last ran, and run it.
  void feed_observers(std::int64_t step, double t) {
    for (std::size_t o = 0; o < observers_.size(); ++o) {
      bool fresh = false;
      for (auto& f : feeds_) {
        if (f.observer != o) continue;
        auto data = state_.latest_by_key(f.source_key);
        if (!data || data == f.last) continue;
        archive_snapshot(f, data, step, t);
        observers_[o]->instance->set_input(f.port, data);
        f.last = std::move(data);
        fresh = true;
      }
      if (!fresh) continue;
      guarded(*observers_[o], step, t, "execute", [&] { observers_[o]->instance->execute(); });
      observers_[o]->outcome.steps += 1;  // an observer's steps are its executions
    }
  }

  // The run archive keeps every snapshot an observer is handed (docs/archive-format.md,
  // /snapshots): each distinct data of a member's output once, however many observers take it.
  void archive_snapshot(const ObserverFeed& feed, const std::shared_ptr<const PortData>& data, std::int64_t step, double t) {
    if (!state_.archive) return;
    auto& last = archived_[feed.archive_slot];
    if (last == data) return;
    state_.archive->append_snapshot(feed.source.node, feed.source.port, data_time(*data).value_or(t), step, *data);
    last = data;
  }

  // Fetch a member's exchange outputs, reject NaN, and hand them to its partners.
  void publish(std::size_t i, bool skip_relaxed = false) {
    NodeRuntime& m = *members_[i];
    for (const ExchangeOutput& out : exchange_outputs_[i]) {
      auto data = m.instance->output(out.port);
      if (!data) continue;
      // Unchanged since the last window (a solver that hands on a snapshot only at its output
      // times): its partners hold it already, and it was checked then.
      if (data == state_.latest_by_key(out.key)) continue;
      if (auto where = find_nan(*data)) throw SolverError("output '" + out.port + "' contains NaN at " + *where);
      state_.remember_by_key(out.key, data);
      for (std::size_t index : out.routes) {
        const ExchangeRoute& r = routes_[index];
        if (skip_relaxed && std::find(relaxed_.begin(), relaxed_.end(), &r) != relaxed_.end()) continue;
        members_[r.to]->instance->set_input(r.to_port, data);
      }
    }
  }

  // Advance member i over [t, t + window], in sub-steps when its stable step is smaller.
  void advance_member(std::size_t i, double t, double window, double stable, std::int64_t step) {
    NodeRuntime& m = *members_[i];
    const auto substeps = static_cast<std::int64_t>(std::max(1.0, std::ceil(window / stable - 1e-9)));
    const double h = window / static_cast<double>(substeps);
    for (std::int64_t s = 0; s < substeps; ++s) {
      const double ts = (s + 1 == substeps) ? t + window - h : t + static_cast<double>(s) * h;
      guarded(m, step, ts, "advance", [&] { m.instance->advance(ts, h); });
    }
  }

  void explicit_window(double t, double window, const std::vector<double>& stable, std::int64_t step) {
    for (std::size_t i = 0; i < members_.size(); ++i) {
      advance_member(i, t, window, stable[i], step);
      guarded(*members_[i], step, t + window, "exchange", [&] { publish(i); });
    }
  }

  // The relaxed data: the exchange output that carries a later member's result back to an
  // earlier member (it closes the Gauss-Seidel loop), unless the network names one.
  void pick_relaxed_port() {
    if (group_.scheme != CouplingScheme::Implicit) return;
    std::string node, port;
    if (!group_.relaxed.empty()) {
      auto dot_pos = group_.relaxed.find('.');
      node = group_.relaxed.substr(0, dot_pos);
      port = group_.relaxed.substr(dot_pos + 1);
    } else {
      const ExchangeRoute* best = nullptr;
      for (const auto& r : routes_)
        if (r.to <= r.from && (!best || r.from > best->from)) best = &r;
      if (best) {
        node = members_[best->from]->name();
        port = best->from_port;
      }
    }
    for (const auto& r : routes_)
      if (members_[r.from]->name() == node && r.from_port == port) relaxed_.push_back(&r);
    if (relaxed_.empty())
      throw Error("coupling group '" + group_.name + "' is implicit but no exchange connection feeds a member's output "
                  "back to an earlier member; name the relaxed output with 'relax: NODE.PORT'");
    relaxed_key_ = Endpoint{node, port}.str();
  }

  void implicit_window(double t, double window, const std::vector<double>& stable, std::int64_t step) {
    const ExchangeRoute& feedback = *relaxed_.front();
    NodeRuntime& source = *members_[feedback.from];
    std::vector<std::vector<std::byte>> saved(members_.size());
    for (std::size_t i = 0; i < members_.size(); ++i)
      guarded(*members_[i], step, t, "save_state", [&] { saved[i] = members_[i]->instance->save_state(); });

    auto current = state_.latest_by_key(relaxed_key_);
    if (!current) throw Error("node '" + source.name() + "' published no '" + feedback.from_port + "' to relax");
    std::vector<double> x = flatten_arrays(*current);
    std::vector<double> r_prev;
    double omega = group_.initial_relaxation;
    int iteration = 0;
    for (;; ++iteration) {
      if (iteration > 0)
        for (std::size_t i = 0; i < members_.size(); ++i)
          guarded(*members_[i], step, t, "restore_state", [&] { members_[i]->instance->restore_state(saved[i]); });
      auto relaxed = with_arrays(*current, x);
      for (const ExchangeRoute* r : relaxed_) members_[r->to]->instance->set_input(r->to_port, relaxed);
      for (std::size_t i = 0; i < members_.size(); ++i) {
        advance_member(i, t, window, stable[i], step);
        guarded(*members_[i], step, t + window, "exchange", [&] { publish(i, true); });
      }
      auto produced = state_.latest_by_key(relaxed_key_);
      std::vector<double> hx = flatten_arrays(*produced);
      if (hx.size() != x.size())
        throw Error("node '" + source.name() + "': the size of '" + feedback.from_port + "' changed within a coupling window");
      std::vector<double> r(x.size());
      for (std::size_t k = 0; k < x.size(); ++k) r[k] = hx[k] - x[k];
      const double norm_r = std::sqrt(dot(r, r)), norm_hx = std::sqrt(dot(hx, hx));
      if (norm_r <= group_.tolerance * std::max(norm_hx, 1e-300) || norm_r == 0.0) break;
      if (iteration + 1 >= group_.max_iterations) {
        state_.log(group_.name, LogLevel::Warning,
                   "step " + std::to_string(step) + ", t = " + seconds_text(t) + ": implicit coupling did not converge in " +
                       std::to_string(group_.max_iterations) + " iterations (residual " + std::to_string(norm_r / norm_hx) +
                       "); continuing with the last iterate");
        break;
      }
      if (!r_prev.empty()) {
        std::vector<double> dr(r.size());
        for (std::size_t k = 0; k < r.size(); ++k) dr[k] = r[k] - r_prev[k];
        const double denom = dot(dr, dr);
        if (denom > 0) omega = -omega * dot(r_prev, dr) / denom;
      }
      for (std::size_t k = 0; k < x.size(); ++k) x[k] += omega * r[k];
      r_prev = std::move(r);
      current = produced;
    }
    total_iterations_ += iteration + 1;
    // The converged output goes to its consumer for the next window.
    for (const ExchangeRoute* r : relaxed_)
      members_[r->to]->instance->set_input(r->to_port, state_.latest_by_key(relaxed_key_));
  }

  void write_checkpoint(double t, std::int64_t step, double next_checkpoint) {
    if (!state_.archive || group_.checkpoint_interval <= 0) return;
    Checkpoint c;
    c.group = group_.name;
    c.step = step;
    c.time = t;
    for (auto* m : members_) {
      guarded(*m, step, t, "save_state", [&] { c.component_states[m->name()] = m->instance->save_state(); });
      for (const auto& p : m->descriptor().ports)
        if (p.direction == PortDirection::Output && p.exchange)
          if (auto d = state_.latest({m->name(), p.name})) c.port_data[m->name() + "." + p.name] = d;
    }
    c.scalars["next_checkpoint"] = next_checkpoint;
    state_.archive->write_checkpoint(c);
  }

  void restore_checkpoint(double& t, std::int64_t& step, double& next_checkpoint) {
    auto archive = RunArchive::open(*state_.options.restart_from);
    auto c = archive->latest_checkpoint(group_.name);
    if (!c)
      throw Error("restart archive " + state_.options.restart_from->string() + " has no checkpoint of coupling group '" +
                  group_.name + "'");
    for (auto* m : members_) {
      auto it = c->component_states.find(m->name());
      if (it == c->component_states.end())
        throw Error("restart archive has no saved state for node '" + m->name() + "' of group '" + group_.name + "'");
      guarded(*m, c->step, c->time, "restore_state", [&] { m->instance->restore_state(it->second); });
    }
    for (const auto& [key, data] : c->port_data) {
      auto dot_pos = key.find('.');
      const std::string node = key.substr(0, dot_pos), port = key.substr(dot_pos + 1);
      state_.remember(node, port, data);
      for (const auto& r : routes_)
        if (members_[r.from]->name() == node && r.from_port == port) members_[r.to]->instance->set_input(r.to_port, data);
    }
    t = c->time;
    step = c->step;
    if (auto it = c->scalars.find("next_checkpoint"); it != c->scalars.end()) next_checkpoint = it->second;
    for (auto* m : members_) m->outcome.steps = step;
    state_.log(group_.name, LogLevel::Info, "restarted from step " + std::to_string(step) + ", t = " + seconds_text(t));
  }

  void report(std::int64_t step, double t, double span, std::chrono::steady_clock::time_point wall_start) {
    if (!state_.options.observer) return;
    Progress p;
    p.step = step;
    p.simulated_time = t;
    p.fraction = span > 0 ? (t - group_.start_time) / span : 1.0;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (p.fraction > 0 && p.fraction < 1) {
      std::ostringstream os;
      os.precision(3);
      os << "ETA " << wall * (1 - p.fraction) / p.fraction << " s";
      if (group_.scheme == CouplingScheme::Implicit)
        os << ", " << static_cast<double>(total_iterations_) / static_cast<double>(step) << " iterations/step";
      p.message = os.str();
    }
    state_.options.observer->progress(group_.name, p);
  }

  RunState& state_;
  const CouplingDecl& group_;
  std::vector<NodeRuntime*> members_;
  std::vector<NodeRuntime*> observers_;
  std::vector<ObserverFeed> feeds_;
  std::vector<std::shared_ptr<const PortData>> archived_;  // by ObserverFeed::archive_slot: last snapshot written
  std::vector<ExchangeRoute> routes_;
  std::vector<std::vector<ExchangeOutput>> exchange_outputs_;  // per member
  std::string relaxed_key_;  // "node.port" of the relaxed output (implicit groups)
  std::vector<const ExchangeRoute*> relaxed_;
  std::int64_t total_iterations_ = 0;
  bool stopped_ = false;
};

}  // namespace

void run_coupled_group(RunState& state, const CouplingDecl& group) {
  Coordinator c(state, group);
  try {
    c.run();
  } catch (const StopRequest&) {
    throw;
  } catch (...) {
    c.salvage();
    throw;
  }
}

}  // namespace bcf::detail
