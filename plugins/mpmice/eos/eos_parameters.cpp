#include "eos/eos_parameters.hpp"

#include <bcf/sdk/error.hpp>

#include <cmath>

namespace bcf::mpmice {

ParameterSpec real_parameter(std::string name, std::string unit, std::string doc, RealBounds bounds,
                             std::optional<double> default_value) {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = ParameterType::Real;
  s.unit = std::move(unit);
  s.doc = std::move(doc);
  s.minimum = bounds.minimum;
  s.minimum_exclusive = bounds.minimum_exclusive;
  s.maximum = bounds.maximum;
  if (default_value) s.default_value = *default_value;
  return s;
}

double read_real(const ParameterSet& values, const std::vector<ParameterSpec>& specs, std::string_view name) {
  const ParameterSpec* spec = nullptr;
  for (const ParameterSpec& s : specs)
    if (s.name == name) spec = &s;
  if (!spec) throw Error("internal: parameter '" + std::string(name) + "' is not declared");
  double v = 0.0;
  if (values.contains(name)) {
    v = values.real(name);
  } else if (spec->default_value && std::holds_alternative<double>(*spec->default_value)) {
    v = std::get<double>(*spec->default_value);
  } else {
    throw ParameterError(spec->name, "is required" + (spec->unit.empty() ? std::string() : " [" + spec->unit + "]"));
  }
  // Numbers in the messages as the shortest text that reads back as the same double.
  const std::string value = format_parameter_value(v);
  if (!std::isfinite(v)) throw ParameterError(spec->name, "must be a finite number, got " + value);
  if (spec->minimum) {
    const double lo = *spec->minimum;
    const bool bad = spec->minimum_exclusive ? !(v > lo) : !(v >= lo);
    if (bad) {
      throw ParameterError(spec->name, std::string("must be ") + (spec->minimum_exclusive ? "> " : ">= ") +
                                           format_parameter_value(lo) + ", got " + value);
    }
  }
  if (spec->maximum && !(v <= *spec->maximum)) {
    throw ParameterError(spec->name, "must be <= " + format_parameter_value(*spec->maximum) + ", got " + value);
  }
  return v;
}

}  // namespace bcf::mpmice
