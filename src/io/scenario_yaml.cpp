#include "uuvsmc/io/scenario_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <string>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/read_file.hpp"
#include "uuvsmc/registry/registry.hpp"
#include "uuvsmc/scenario/limits.hpp"
#include "yaml_input.hpp"

namespace uuvsmc::io {
namespace {

std::string Describe(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  if (node.IsMap()) return "a mapping";
  return "null";
}

void RejectUnknownKeys(const YAML::Node& map, const std::string& path, const std::set<std::string>& allowed) {
  for (const auto& kv : map) {
    const std::string key = detail::KeyText(kv.first, path, Describe);
    if (!allowed.contains(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(path.empty() ? key : path + "." + key, "(unknown key)", "one of " + list);
    }
  }
}

double ReadDouble(const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) throw InputError(field, Describe(node), "a number");
  try {
    const double v = node.as<double>();
    if (!std::isfinite(v)) throw InputError(field, node.Scalar(), "a finite number");
    return v;
  } catch (const YAML::Exception&) {
    throw InputError(field, node.Scalar(), "a number");
  }
}

template <int N>
Eigen::Matrix<double, N, 1> ReadVector(const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() != static_cast<std::size_t>(N)) {
    throw InputError(field, Describe(node), "a list of exactly " + std::to_string(N) + " numbers");
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = ReadDouble(node[static_cast<std::size_t>(i)], field + "[" + std::to_string(i) + "]");
  return v;
}

std::string ReadString(const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) throw InputError(field, Describe(node), "a string");
  RequireUtf8(field, node.Scalar());
  return node.Scalar();
}

/// The pitch entry [4] of an angle vector, checked in the unit it is written in (scenario/limits.hpp): degrees
/// against 89 exactly, radians against DegToRad(89); before the conversion, so 89 deg is never let through by a
/// rounding step.
void RequirePitch(const Vector6& as_written, bool degrees, const std::string& field) {
  const double limit = degrees ? scenario::limits::kMaxPitchDeg : DegToRad(scenario::limits::kMaxPitchDeg);
  if (std::fabs(as_written[4]) >= limit) {
    throw InputError(field + "[4]", FormatValue(as_written[4]),
                     degrees ? "a pitch with |theta| < 89 deg (ZYX Euler angles are singular at +-90 deg)"
                             : "a pitch with |theta| < 89 deg = " + FormatValue(limit) +
                                   " rad (angle_unit rad; ZYX Euler angles are singular at +-90 deg)");
  }
}

/// A controller or observer name of the scenario, one of the registry's.
template <class List>
std::string ReadKindName(const YAML::Node& node, const std::string& field, const List& list) {
  const std::string word = ReadString(node, field);
  for (const auto& entry : list) {
    if (entry.name == word) return word;
  }
  throw InputError(field, word, "one of " + registry::Names(list, ", "));
}

void ReadSignal(const YAML::Node& node, const std::string& path, scenario::Signal6* s) {
  if (!node.IsMap()) throw InputError(path, Describe(node), "a mapping");
  RejectUnknownKeys(node, path, {"offset", "amplitude", "frequency", "phase", "phase2", "product"});
  if (node["offset"]) s->offset = ReadVector<6>(node["offset"], path + ".offset");
  if (node["amplitude"]) s->amplitude = ReadVector<6>(node["amplitude"], path + ".amplitude");
  if (node["frequency"]) s->frequency = ReadVector<6>(node["frequency"], path + ".frequency");
  if (node["phase"]) s->phase = ReadVector<6>(node["phase"], path + ".phase");
  if (node["phase2"]) s->phase2 = ReadVector<6>(node["phase2"], path + ".phase2");
  if (node["product"]) {
    const std::string p = ReadString(node["product"], path + ".product");
    if (p != "true" && p != "false") throw InputError(path + ".product", p, "true or false");
    s->product = p == "true";
  }
}

/// text with its line breaks and NUL bytes as spaces: user text (a quoted key or value, a block mapping written
/// back, yaml-cpp's message quoting a raw character) can hold them, and an InputError's message is one line
/// (core/status.hpp) that a NUL would cut short.
std::string OnOneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r' || c == '\0') c = ' ';
  }
  return text;
}

/// The parser; its InputErrors may hold line breaks and NULs from the user's text (the public function removes them).
scenario::Scenario ParseScenarioYamlLines(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = detail::LoadOneDocument(text, source, "a YAML mapping of scenario keys");
  } catch (const YAML::Exception& e) {
    throw InputError(source, "(not valid YAML)", "a YAML mapping; parser says: " + std::string(e.what()));
  }
  if (!root.IsMap()) throw InputError(source, Describe(root), "a YAML mapping of scenario keys");
  detail::RejectDuplicateKeys(root, "", Describe);
  RejectUnknownKeys(root, "", {"base", "name", "description", "angle_unit", "reference", "current", "disturbance",
                               "noise_sigma", "eta0", "v_r0", "t_end", "dt", "observer_substeps", "controller",
                               "observer", "vehicle", "nominal_vehicle", "plant_vehicle", "plant_perturbation"});
  scenario::Scenario s;
  if (root["base"]) {
    const std::string base = ReadString(root["base"], "base");
    bool found = false;
    std::string names;
    for (const scenario::Scenario& builtin : scenario::BuiltinScenarios()) {
      names += (names.empty() ? "" : ", ") + builtin.name;
      if (builtin.name == base) s = builtin, found = true;
    }
    if (!found) throw InputError("base", base, "a built-in scenario: one of " + names);
  }
  if (!root["name"]) throw InputError("name", "(missing)", "a scenario name");
  s.name = ReadString(root["name"], "name");
  if (root["description"]) s.description = ReadString(root["description"], "description");
  double angle_scale = DegToRad(1.0);
  if (root["angle_unit"]) {
    const std::string unit = ReadString(root["angle_unit"], "angle_unit");
    if (unit == "rad") {
      angle_scale = 1.0;
    } else if (unit != "deg") {
      throw InputError("angle_unit", unit, "deg or rad");
    }
  }
  const bool degrees = angle_scale != 1.0;
  auto scale_angles6 = [angle_scale](Vector6 v) {
    v.tail<3>() *= angle_scale;
    return v;
  };
  // An angle vector whose pitch is limited: checked as written, then converted.
  auto read_pose = [&](const YAML::Node& node, const std::string& field) {
    const Vector6 v = ReadVector<6>(node, field);
    RequirePitch(v, degrees, field);
    return scale_angles6(v);
  };
  if (const YAML::Node ref = root["reference"]) {
    if (!ref.IsMap()) throw InputError("reference", Describe(ref), "a mapping");
    RejectUnknownKeys(ref, "reference", {"kind", "center", "radius", "omega", "descent_rate"});
    if (ref["kind"]) {
      const std::string kind = ReadString(ref["kind"], "reference.kind");
      const registry::PathEntry* path = registry::FindPath(kind);
      if (path == nullptr) throw InputError("reference.kind", kind, registry::Names(registry::Paths(), " or "));
      s.reference.kind = path->kind;
    }
    if (ref["center"]) s.reference.center = read_pose(ref["center"], "reference.center");
    if (ref["radius"]) s.reference.radius = ReadDouble(ref["radius"], "reference.radius");
    if (ref["omega"]) s.reference.omega = ReadDouble(ref["omega"], "reference.omega");
    if (ref["descent_rate"]) s.reference.descent_rate = ReadDouble(ref["descent_rate"], "reference.descent_rate");
  }
  if (root["current"]) ReadSignal(root["current"], "current", &s.current);
  if (root["disturbance"]) ReadSignal(root["disturbance"], "disturbance", &s.disturbance);
  if (root["noise_sigma"]) {
    Vector12 sigma = ReadVector<12>(root["noise_sigma"], "noise_sigma");
    sigma.segment<3>(3) *= angle_scale;
    sigma.segment<3>(9) *= angle_scale;
    s.noise_sigma = sigma;
  }
  if (root["eta0"]) s.eta0 = read_pose(root["eta0"], "eta0");
  if (root["v_r0"]) s.v_r0 = scale_angles6(ReadVector<6>(root["v_r0"], "v_r0"));
  if (root["t_end"]) s.t_end = ReadDouble(root["t_end"], "t_end");
  if (root["dt"]) s.dt = ReadDouble(root["dt"], "dt");  // limits: Validate (scenario.dt), as for --dt
  if (root["observer_substeps"]) {
    const double n = ReadDouble(root["observer_substeps"], "observer_substeps");
    if (n != std::floor(n) || n < scenario::limits::kObserverSubstepsMin ||
        n > scenario::limits::kObserverSubstepsMax) {
      throw InputError("observer_substeps", FormatValue(n), scenario::limits::kObserverSubstepsAllowed);
    }
    s.observer_substeps = static_cast<int>(n);
  }
  if (root["controller"]) {
    s.default_controller = ReadKindName(root["controller"], "controller", registry::Controllers());
  }
  if (root["observer"]) s.default_observer = ReadKindName(root["observer"], "observer", registry::Observers());
  // The vehicles (docs/vehicles.md "In a scenario"): names or files, resolved when the run is set up.
  if (root["vehicle"]) s.vehicle = ReadString(root["vehicle"], "vehicle");
  if (root["nominal_vehicle"]) s.nominal_vehicle = ReadString(root["nominal_vehicle"], "nominal_vehicle");
  if (root["plant_vehicle"]) s.plant_vehicle = ReadString(root["plant_vehicle"], "plant_vehicle");
  if (const YAML::Node pert = root["plant_perturbation"]) {
    if (!pert.IsMap()) throw InputError("plant_perturbation", Describe(pert), "a mapping of relative changes");
    RejectUnknownKeys(pert, "plant_perturbation",
                      {"mass", "inertia", "added_mass", "linear_damping", "quadratic_damping"});
    model::VehiclePerturbation& r = s.plant_perturbation;
    if (pert["mass"]) r.mass = ReadDouble(pert["mass"], "plant_perturbation.mass");
    if (pert["inertia"]) r.inertia = ReadDouble(pert["inertia"], "plant_perturbation.inertia");
    if (pert["added_mass"]) r.added_mass = ReadDouble(pert["added_mass"], "plant_perturbation.added_mass");
    if (pert["linear_damping"]) {
      r.linear_damping = ReadDouble(pert["linear_damping"], "plant_perturbation.linear_damping");
    }
    if (pert["quadratic_damping"]) {
      r.quadratic_damping = ReadDouble(pert["quadratic_damping"], "plant_perturbation.quadratic_damping");
    }
    r.Validate();
  }
  s.Validate();
  return s;
}

}  // namespace

scenario::Scenario ParseScenarioYaml(const std::string& text, const std::string& source) {
  // As ParseGainsYaml: yaml-cpp never sees text that is not UTF-8 (fuzz_scenario found a loop without end there).
  if (!IsValidUtf8(text)) throw InputError(source, "text with bytes that are not UTF-8", "YAML text in UTF-8");
  try {
    return ParseScenarioYamlLines(text, source);
  } catch (const InputError& e) {
    throw InputError(OnOneLine(e.field()), OnOneLine(e.value()), OnOneLine(e.allowed()));
  }
}

scenario::Scenario LoadScenarioYaml(const std::filesystem::path& path, const std::string& field) {
  scenario::Scenario s =
      ParseScenarioYaml(ReadInputFile(path, field, "YAML scenario file"), EscapeBytes(path.string()));
  // A vehicle file named by the scenario is relative to the scenario file's folder (a built-in name stays).
  for (std::string* v : {&s.vehicle, &s.nominal_vehicle, &s.plant_vehicle}) {
    const std::filesystem::path file(*v);
    if (v->empty() || registry::FindVehicle(*v) != nullptr || !file.is_relative()) continue;
    *v = (path.parent_path() / file).string();
  }
  return s;
}

}  // namespace uuvsmc::io
