#include "components/ice_run.hpp"

#include "setup/burn_model.hpp"
#include "setup/explosive_materials.hpp"
#include "setup/initial_state_builder.hpp"
#include "setup/setup_reader.hpp"
#include "setup/snapshot.hpp"

#include <bcf/sdk/materials.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace bcf::mpmice {

namespace {

// A time this close to a target counts as on it (rounding of t + dt).
bool reached(double t, double target) { return t >= target - 1e-12 * std::max(std::abs(target), 1e-30); }

}  // namespace

std::string message_number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

IceRun::IceRun(Context& context, const IceRunControls& controls) : controls_(controls) {
  SetupSources sources;
  sources.eos = [&context](const std::string& model) { return materials::create_equation_of_state(context, model); };
  sources.explosive = [&sources](const std::string& name) { return explosive_materials(name, sources.eos); };
  if (auto mesh = context.optional_input<SurfaceMesh>("region_surface"))
    sources.region_surface = std::make_shared<TriangleSurface>(*mesh, "region_surface");
  setup_ = read_setup_file(controls_.setup_file, sources);

  std::shared_ptr<const TriangleSurface> structure;
  std::vector<std::uint8_t> blocked;
  if (auto mesh = context.optional_input<SurfaceMesh>("structure")) {
    structure = std::make_shared<TriangleSurface>(*mesh, "structure");
    blocked = blocked_cells(setup_.grid, *structure, setup_.structure.blocking);
  }

  IceOptions options;
  options.cfl = controls_.cfl;
  options.advection_order = controls_.advection_order;
  options.corner_transport = controls_.corner_transport;
  options.time_centred = controls_.time_centred;
  options.gravity = setup_.gravity;
  options.momentum_exchange = setup_.momentum_exchange;
  options.heat_exchange = setup_.heat_exchange;
  options.boundaries = setup_.boundaries;
  options.patch_cells = setup_.patch_cells;
  options.threads = controls_.threads;
  solver_ = std::make_unique<IceSolver>(setup_.grid, setup_.material_specs(), options, blocked);
  std::vector<RasterRegion> shapes;
  for (const auto& r : setup_.regions) shapes.push_back(r.geometry);
  solver_->initialize(build_initial_state(setup_, rasterise(setup_.grid, shapes, setup_.samples_per_axis)));
  // A burn model's own step limit (the programmed burn's front, which the CFL does not see)
  // reaches the solver's stable_time_step() through SourceModel::time_step_limit.
  if (auto burn = make_burn_model(setup_)) solver_->add_source_model(std::move(burn));

  // Storage for the histories, reserved before the loop.
  const double end = controls_.expected_end_time;
  const std::size_t expected = controls_.gauge_interval > 0.0 && end > 0.0
                                   ? static_cast<std::size_t>(std::min(end / controls_.gauge_interval, 1e6)) + 2
                                   : 4096;
  gauges_ = std::make_unique<GaugeRecorder>(setup_, expected);
  if (structure) {
    const double ambient = setup_.structure.ambient_pressure.value_or(setup_.background.state.pressure);
    // Reserve at most about 32 MB of curve samples up front (a fine hull has 1e4 triangles);
    // longer histories grow as they need.
    const std::size_t per_curve = std::min(expected, std::size_t(4u << 20) / (structure->triangle_count() + 3) + 2);
    loads_ = std::make_unique<StructureLoads>(structure, segment_probe_cells(setup_.grid, *structure, blocked), ambient,
                                              per_curve);
    if (const std::size_t lost = loads_->unprobed_segments())
      context.log(LogLevel::Warning, std::to_string(lost) + " structure triangles have no open cell along their "
                                                            "outward normal inside the grid: they carry no load");
  }

  mass0_ = solver_->totals().mass;
  energy0_ = solver_->total_energy();
  open_cells_ = setup_.grid.cell_count() - std::count(blocked.begin(), blocked.end(), std::uint8_t{1});
  while (next_field_ < controls_.field_times.size() && controls_.field_times[next_field_] <= 0.0) {
    snapshots_.push_back(fields_now());
    ++next_field_;
  }
  sample(true);
  start_ = std::chrono::steady_clock::now();
}

double IceRun::stable_time_step(double until) const {
  double dt = std::min(solver_->stable_time_step(), until - time());
  if (next_field_ < controls_.field_times.size()) dt = std::min(dt, controls_.field_times[next_field_] - time());
  return dt;
}

void IceRun::step(double dt, bool last) {
  try {
    solver_->advance(dt);
  } catch (...) {
    wall_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    throw;
  }
  wall_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  ++steps_;
  dt_min_ = std::min(dt_min_, dt);
  dt_max_ = std::max(dt_max_, dt);
  // One snapshot however many field times this step passed (a coupling window may not land on them).
  bool due = false;
  while (next_field_ < controls_.field_times.size() && reached(time(), controls_.field_times[next_field_])) {
    due = true;
    ++next_field_;
  }
  if (due) snapshots_.push_back(fields_now());
  sample(last);
}

void IceRun::sample(bool force) {
  const bool keep = force || time() >= next_sample_;
  if (keep) {
    gauges_->record(*solver_);
    next_sample_ = time() + controls_.gauge_interval;
  }
  if (loads_) {
    solver_->gather(CellQuantity::pressure, 0, pressure_);
    loads_->record(time(), pressure_, keep);
  }
}

std::shared_ptr<const Field> IceRun::fields_now() const { return std::make_shared<Field>(snapshot(*solver_)); }

void IceRun::publish_histories(Context& context, bool stopped) const {
  context.set_output("gauges", gauges_->series());
  if (loads_) context.set_output("loads", loads_->curves());

  const IceSolver& solver = *solver_;
  const bool per_radian = solver.grid().axisymmetric();
  const std::string kg = per_radian ? "kg/rad" : "kg", joule = per_radian ? "J/rad" : "J";
  auto t = std::make_shared<Table>();
  t->name = "mpmice.Ice summary";
  t->row_labels = {"run"};
  auto add = [&](std::string name, std::string unit, double v) { t->columns.push_back({std::move(name), std::move(unit), {v}}); };
  const IceTotals totals = solver.totals();
  double mass0 = 0.0, mass = 0.0;
  for (double m : mass0_) mass0 += m;
  for (double m : totals.mass) mass += m;
  const double energy = solver.total_energy();
  add("time", "s", solver.time());
  add("steps", "1", double(steps_));
  add("dt_min", "s", steps_ > 0 ? dt_min_ : 0.0);
  add("dt_max", "s", dt_max_);
  add("cells", "1", double(solver.grid().cell_count()));
  add("open_cells", "1", double(open_cells_));
  add("mass_initial", kg, mass0);
  add("mass_final", kg, mass);
  add("mass_drift", "1", mass0 > 0.0 ? (mass - mass0) / mass0 : 0.0);
  for (std::size_t m = 0; m < totals.mass.size(); ++m) add("mass." + solver.material(m).name, kg, totals.mass[m]);
  add("energy_initial", joule, energy0_);
  add("energy_final", joule, energy);
  add("energy_drift", "1", energy0_ != 0.0 ? (energy - energy0_) / std::abs(energy0_) : 0.0);
  // The conservative energy floor (docs/theory/ice.md): how much energy it moved between materials.
  const IceFloorTotals floor = solver.floor_totals();
  add("floor_energy", joule, floor.energy);
  add("floor_events", "1", double(floor.events));
  const Vec3 impulse = loads_ ? loads_->impulse() : Vec3{0, 0, 0};
  add("impulse_x", "N*s", impulse[0]);
  add("impulse_y", "N*s", impulse[1]);
  add("impulse_z", "N*s", impulse[2]);
  add("wall_time", "s", wall_seconds_);
  add("cell_updates_per_second", "1/s", wall_seconds_ > 0.0 ? double(steps_) * double(open_cells_) / wall_seconds_ : 0.0);
  add("stopped", "1", stopped ? 1.0 : 0.0);
  context.set_output("summary", t);
}

void IceRun::save_state(StateWriter& out) const {
  solver_->save_state(out);
  gauges_->save_state(out);
  out.write(loads_ != nullptr);
  if (loads_) loads_->save_state(out);
  out.write(std::uint64_t(next_field_));
  out.write(next_sample_);
  out.write(steps_);
  out.write(dt_min_);
  out.write(dt_max_);
  out.write(mass0_);
  out.write(energy0_);
  out.write(wall_seconds_);
}

void IceRun::restore_state(StateReader& in) {
  solver_->restore_state(in);
  gauges_->restore_state(in);
  if (in.read<bool>() != (loads_ != nullptr))
    throw Error("mpmice: the saved run " + std::string(loads_ ? "had no" : "had a") + " structure; this one " +
                (loads_ ? "has" : "has none"));
  if (loads_) loads_->restore_state(in);
  next_field_ = static_cast<std::size_t>(in.read<std::uint64_t>());
  if (next_field_ > controls_.field_times.size()) throw Error("mpmice: the saved run had more field_times");
  in.read(next_sample_);
  in.read(steps_);
  in.read(dt_min_);
  in.read(dt_max_);
  in.read(mass0_);
  in.read(energy0_);
  in.read(wall_seconds_);
  snapshots_.clear();
  start_ = std::chrono::steady_clock::now() - std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                  std::chrono::duration<double>(wall_seconds_));
}

void IceRun::log_result(Context& context) const {
  std::ostringstream msg;
  msg << "ICE: " << steps_ << " steps to t = " << message_number(time()) << " s in " << message_number(wall_seconds_) << " s wall";
  if (loads_)
    msg << "; impulse on the structure (" << message_number(loads_->impulse()[0]) << ", " << message_number(loads_->impulse()[1]) << ", "
        << message_number(loads_->impulse()[2]) << ") N s";
  context.log(LogLevel::Info, msg.str());
}

}  // namespace bcf::mpmice
