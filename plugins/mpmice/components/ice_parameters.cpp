#include "components/ice_parameters.hpp"

#include <bcf/sdk/error.hpp>

#include <cmath>
#include <optional>

namespace bcf::mpmice {

namespace {

ParameterSpec spec(std::string name, ParameterType type, std::string unit, std::optional<ParameterValue> value,
                   std::string doc) {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = type;
  s.unit = std::move(unit);
  s.default_value = std::move(value);
  s.doc = std::move(doc);
  return s;
}

}  // namespace

const char* const ice_component_doc =
    "Solves the multi-material ICE equations (Kashiwa et al. LA-UR-93-3922; Kashiwa & Rauenzahn LA-UR-94-771) on a "
    "uniform 1D, 2D, 3D or axisymmetric grid, conserving total energy (docs/theory/ice.md). The set-up file (YAML, "
    "format in docs/user-guide.md and examples/ice/README.md) gives the grid, materials (any registered EOS, the "
    "soil plugin's included, or an explosive from the library), regions with their initial state, boundary "
    "conditions, gravity, the burn, the structure treatment and gauges. A SurfaceMesh on `structure` is a rigid "
    "obstacle: the cells it blocks have no fluid, and every triangle is loaded by the overpressure (p - p_ambient) "
    "of the open cell along its outward normal. Totals are per radian in axisymmetric runs.";

void add_ice_ports_and_parameters(ComponentDescriptor& d, bool steppable) {
  d.ports.push_back({"structure", PortDirection::Input, DataType::SurfaceMesh, false, false,
                     "Rigid structure (plate, hull): triangles counter-clockwise seen from outside (the loaded side)."});
  d.ports.push_back({"region_surface", PortDirection::Input, DataType::SurfaceMesh, false, false,
                     "A closed surface a set-up region can use as its shape ('surface: region_surface')."});
  d.ports.push_back({"fields", PortDirection::Output, DataType::Field, false, steppable,
                     steppable ? "Cell-centred state at each of field_times and at the end, handed on when taken (an "
                                 "observer such as bcf.VtkWriter writes each): pressure, density, velocity, temperature, "
                                 "and per material volume_fraction.<name> and density.<name>."
                               : "Cell-centred state at the end: pressure, density, velocity, temperature, and per "
                                 "material volume_fraction.<name> and density.<name>. For snapshots in time, use "
                                 "mpmice.IceStepping with a bcf.VtkWriter observer."});
  d.ports.push_back({"gauges", PortDirection::Output, DataType::TimeSeries, false, false,
                     "Per gauge: pressure, mixture density and mass-averaged velocity."});
  d.ports.push_back({"loads", PortDirection::Output, DataType::LoadCurves, false, false,
                     "One overpressure curve per structure triangle (segment_set = triangle index + 1), then the total "
                     "force x, y, z [N]."});
  d.ports.push_back({"summary", PortDirection::Output, DataType::Table, false, false,
                     "Steps, time-step range, mass and energy totals and drift, impulse on the structure, cells, wall "
                     "time, cell updates per second."});
  ParameterSpec setup = spec("setup", ParameterType::String, "", std::nullopt, "The ICE set-up file (YAML).");
  setup.is_input_file = true;
  d.parameters.push_back(setup);
  if (!steppable) {
    ParameterSpec end = spec("end_time", ParameterType::Real, "s", std::nullopt, "Simulated time to reach.");
    end.minimum = 0.0;
    end.minimum_exclusive = true;
    d.parameters.push_back(end);
  }
  ParameterSpec cfl = spec("cfl", ParameterType::Real, "", 0.4, "Courant number of the time step, (0, 1].");
  cfl.minimum = 0.0;
  cfl.minimum_exclusive = true;
  cfl.maximum = 1.0;
  d.parameters.push_back(cfl);
  ParameterSpec order = spec("advection_order", ParameterType::Integer, "", std::int64_t{2},
                             "1: donor cell; 2: limited linear reconstruction (van Leer).");
  order.minimum = 1;
  order.maximum = 2;
  d.parameters.push_back(order);
  d.parameters.push_back(spec("corner_transport", ParameterType::Boolean, "", false,
                              "2D: corner (transverse) pieces in the advection's face fluxes. Second order along "
                              "the diagonal; about twice the cost of a 2D step."));
  d.parameters.push_back(spec("time_centred", ParameterType::Boolean, "", true,
                              "Lagrangian phase second order in time where the flow expands and the pressure is "
                              "smooth (t^{n+1/2} face velocities, (P^n + P^{n+1})/2 forces, blended off at shocks); "
                              "false: Uintah's time levels everywhere (docs/theory/ice.md §3)."));
  ParameterSpec threads = spec("threads", ParameterType::Integer, "", std::int64_t{0},
                               "OpenMP threads over patches (0: the solver chooses from the machine and the patch count).");
  threads.minimum = 0;
  d.parameters.push_back(threads);
  if (!steppable) {
    ParameterSpec steps = spec("max_steps", ParameterType::Integer, "", std::int64_t{1000000},
                               "Stop (keeping the results) after this many steps.");
    steps.minimum = 1;
    d.parameters.push_back(steps);
  }
  ParameterSpec gauge = spec("gauge_interval", ParameterType::Real, "s", 0.0,
                             "Time between gauge and load-curve samples (0: every step). The impulse integrates every "
                             "step regardless.");
  gauge.minimum = 0.0;
  d.parameters.push_back(gauge);
  d.parameters.push_back(spec("field_times", ParameterType::RealList, "s", std::vector<double>{},
                              steppable ? "Times at which a snapshot of the fields is handed on (the step lands on them)."
                                        : "Times at which the component keeps a snapshot of the fields (the step lands "
                                          "on them)."));
}

IceRunControls read_ice_controls(const ParameterSet& p, bool steppable) {
  IceRunControls c;
  c.setup_file = p.string("setup");
  if (c.setup_file.empty()) throw ParameterError("setup", "name the ICE set-up file");
  if (!steppable) {
    c.expected_end_time = p.real("end_time");
    if (!(c.expected_end_time > 0.0) || !std::isfinite(c.expected_end_time))
      throw ParameterError("end_time", "must be a positive time");
  }
  c.cfl = p.real("cfl");
  if (!(c.cfl > 0.0 && c.cfl <= 1.0)) throw ParameterError("cfl", "must be in (0, 1]");
  c.advection_order = static_cast<int>(p.integer("advection_order"));
  if (c.advection_order != 1 && c.advection_order != 2) throw ParameterError("advection_order", "must be 1 or 2");
  c.corner_transport = p.boolean("corner_transport");
  c.time_centred = p.boolean("time_centred");
  c.threads = static_cast<int>(p.integer("threads"));
  if (c.threads < 0) throw ParameterError("threads", "must be >= 0");
  c.gauge_interval = p.real("gauge_interval");
  if (!(c.gauge_interval >= 0.0) || !std::isfinite(c.gauge_interval))
    throw ParameterError("gauge_interval", "must be >= 0 s");
  c.field_times = p.real_list("field_times");
  for (std::size_t i = 0; i < c.field_times.size(); ++i) {
    if (!std::isfinite(c.field_times[i]) || c.field_times[i] < 0.0)
      throw ParameterError("field_times", "times must be >= 0 s");
    if (i > 0 && !(c.field_times[i] > c.field_times[i - 1])) throw ParameterError("field_times", "times must increase");
  }
  return c;
}

}  // namespace bcf::mpmice
