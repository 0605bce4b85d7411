#include "uuvsmc/io/vehicle_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/read_file.hpp"
#include "uuvsmc/registry/registry.hpp"
#include "yaml_input.hpp"

namespace uuvsmc::io {
namespace {

// |‖d‖ − 1| up to which a thruster direction is taken as written (so a written file reads back bit for bit);
// a longer or shorter direction is normalised (docs/vehicles.md "thrusters").
constexpr double kUnitTolerance = 1e-9;

std::string Describe(const YAML::Node& node) { return detail::DescribeShape(node); }

using detail::RejectUnknownKeys;

using detail::ReadDouble;

using detail::ReadString;

template <int N>
Eigen::Matrix<double, N, 1> ReadVector(const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() != static_cast<std::size_t>(N)) {
    throw InputError(field, Describe(node), "a list of exactly " + std::to_string(N) + " numbers");
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) {
    v[i] = ReadDouble(node[static_cast<std::size_t>(i)], field + "[" + std::to_string(i) + "]");
  }
  return v;
}

/// N diagonal entries ([a, b, c]) or an N×N list of rows ([[…], …]).
template <int N>
Eigen::Matrix<double, N, N> ReadMatrix(const YAML::Node& node, const std::string& field, const std::string& unit) {
  const std::string n = std::to_string(N);
  const std::string allowed = "a list of " + n + " diagonal entries or a " + n + "x" + n + " list of rows (" + unit +
                              ")";
  if (!node.IsSequence() || node.size() != static_cast<std::size_t>(N)) throw InputError(field, Describe(node), allowed);
  if (node[0].IsSequence()) {
    Eigen::Matrix<double, N, N> a;
    for (int r = 0; r < N; ++r) {
      const YAML::Node row = node[static_cast<std::size_t>(r)];
      const std::string row_field = field + "[" + std::to_string(r) + "]";
      if (!row.IsSequence() || row.size() != static_cast<std::size_t>(N)) {
        throw InputError(row_field, Describe(row), "a row of exactly " + n + " numbers");
      }
      for (int c = 0; c < N; ++c) {
        a(r, c) = ReadDouble(row[static_cast<std::size_t>(c)], row_field + "[" + std::to_string(c) + "]");
      }
    }
    return a;
  }
  return ReadVector<N>(node, field).asDiagonal();
}

/// The parameters' own validation, its field ("vehicle.added_mass") kept; the matrix keys as the file spells them.
void ValidateParams(const model::VehicleParams& p) {
  try {
    p.Validate();
  } catch (const InputError& e) {
    std::string field = e.field();
    const std::string inertia = "vehicle.inertia_cg";
    if (field.rfind(inertia, 0) == 0) field = "vehicle.inertia" + field.substr(inertia.size());
    throw InputError(field, e.value(), e.allowed());
  }
}

model::Thruster ReadThruster(const YAML::Node& node, const std::string& path) {
  if (!node.IsMap()) throw InputError(path, Describe(node), "a mapping {position, direction, min, max, weight}");
  RejectUnknownKeys(node, path, {"position", "direction", "min", "max", "weight"});
  for (const char* key : {"position", "direction", "min", "max"}) {
    if (!node[key]) throw InputError(path + "." + key, "(missing)", "a value (docs/vehicles.md)");
  }
  model::Thruster t;
  t.position = ReadVector<3>(node["position"], path + ".position");
  Vector3 d = ReadVector<3>(node["direction"], path + ".direction");
  const double norm = d.norm();
  if (!std::isfinite(norm) || norm == 0.0) {
    throw InputError(path + ".direction", "[" + FormatValue(d[0]) + ", " + FormatValue(d[1]) + ", " +
                                              FormatValue(d[2]) + "]",
                     "a non-zero finite direction (normalised when not of unit length)");
  }
  if (std::fabs(norm - 1.0) > kUnitTolerance) d /= norm;
  t.direction = d;
  t.min_thrust = ReadDouble(node["min"], path + ".min");
  t.max_thrust = ReadDouble(node["max"], path + ".max");
  if (!(t.min_thrust < t.max_thrust)) {
    throw InputError(path + ".min", FormatValue(t.min_thrust),
                     "less than max = " + FormatValue(t.max_thrust) + " (N; min <= 0 <= max)");
  }
  if (node["weight"]) t.weight = ReadDouble(node["weight"], path + ".weight");
  return t;
}

model::ThrusterLayout ReadThrusters(const YAML::Node& node) {
  const std::string path = "vehicle.thrusters";
  if (!node.IsSequence() || node.size() == 0) {
    throw InputError(path, Describe(node), "a list of 1 to " + std::to_string(kMaxThrusters) + " thrusters");
  }
  if (node.size() > static_cast<std::size_t>(kMaxThrusters)) {
    throw InputError(path, Describe(node), "at most " + std::to_string(kMaxThrusters) + " thrusters");
  }
  std::vector<model::Thruster> thrusters;
  for (std::size_t i = 0; i < node.size(); ++i) {
    thrusters.push_back(ReadThruster(node[i], path + "[" + std::to_string(i) + "]"));
  }
  try {
    return model::ThrusterLayout(std::move(thrusters));
  } catch (const InputError& e) {
    // The layout names "thrusters[i].min" or "thrusters" (a DOF it cannot move); here it lives under vehicle.
    throw InputError("vehicle." + e.field(), e.value(), e.allowed());
  }
}

/// text with its line breaks and NUL bytes as spaces: an InputError's message is one line (core/status.hpp).
std::string OnOneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r' || c == '\0') c = ' ';
  }
  return text;
}

VehicleFile ParseLines(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = detail::LoadOneDocument(text, source, "a YAML mapping with one key, vehicle");
  } catch (const YAML::Exception& e) {
    throw InputError(source, "(not valid YAML)", "a YAML mapping; parser says: " + std::string(e.what()));
  }
  if (!root.IsMap()) throw InputError(source, Describe(root), "a YAML mapping with one key, vehicle");
  detail::RejectDuplicateKeys(root, "", Describe);
  for (const auto& kv : root) {
    const std::string key = detail::KeyText(kv.first, "", Describe);
    if (key != "vehicle") throw InputError(key, "(unknown key)", "vehicle (the one top-level key)");
  }
  const YAML::Node v = root["vehicle"];
  if (!v) throw InputError("vehicle", "(missing)", "a mapping of the vehicle's keys (docs/vehicles.md)");
  if (!v.IsMap()) throw InputError("vehicle", Describe(v), "a mapping of the vehicle's keys (docs/vehicles.md)");
  RejectUnknownKeys(v, "vehicle",
                    {"name", "description", "mass", "inertia", "r_g", "r_b", "g", "weight", "buoyancy", "added_mass",
                     "linear_damping", "quadratic_damping", "thrusters"});
  for (const char* key : {"name", "mass", "inertia", "added_mass", "linear_damping", "quadratic_damping",
                          "thrusters"}) {
    if (!v[key]) throw InputError(std::string("vehicle.") + key, "(missing)", "a value (docs/vehicles.md)");
  }
  VehicleFile out;
  out.name = ReadString(v["name"], "vehicle.name");
  if (out.name.empty()) throw InputError("vehicle.name", "(empty)", "a name");
  if (v["description"]) out.description = ReadString(v["description"], "vehicle.description");
  model::VehicleParams& p = out.params;
  p = model::VehicleParams{};
  p.mass = ReadDouble(v["mass"], "vehicle.mass");
  p.inertia_cg = ReadMatrix<3>(v["inertia"], "vehicle.inertia", "kg m^2 about the CG");
  if (v["r_g"]) p.r_g = ReadVector<3>(v["r_g"], "vehicle.r_g");
  if (v["r_b"]) p.r_b = ReadVector<3>(v["r_b"], "vehicle.r_b");
  if (v["g"]) p.gravity = ReadDouble(v["g"], "vehicle.g");
  p.weight = v["weight"] ? ReadDouble(v["weight"], "vehicle.weight") : p.mass * p.gravity;
  p.buoyancy = v["buoyancy"] ? ReadDouble(v["buoyancy"], "vehicle.buoyancy") : p.weight;
  p.added_mass = ReadMatrix<6>(v["added_mass"], "vehicle.added_mass", "kg, kg m, kg m^2");
  p.linear_damping = ReadMatrix<6>(v["linear_damping"], "vehicle.linear_damping", "N s/m, N m s/rad");
  p.quadratic_damping = ReadVector<6>(v["quadratic_damping"], "vehicle.quadratic_damping");
  ValidateParams(p);
  out.layout = ReadThrusters(v["thrusters"]);
  return out;
}

// Emitting -----------------------------------------------------------------------------------------------------

template <typename Derived>
std::string List(const Eigen::MatrixBase<Derived>& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i == 0 ? "" : ", ") + FormatValue(v(i));
  return out + "]";
}

/// The diagonal ([a, b, c]) when the matrix is diagonal, else the rows.
template <int N>
std::string MatrixText(const Eigen::Matrix<double, N, N>& a) {
  const Eigen::Matrix<double, N, 1> diagonal = a.diagonal();
  if (a == Eigen::Matrix<double, N, N>(diagonal.asDiagonal())) return List(diagonal);
  std::string out = "[";
  for (int r = 0; r < N; ++r) out += (r == 0 ? "" : ", ") + List(a.row(r).transpose());
  return out + "]";
}

/// A YAML double-quoted scalar.
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

VehicleFile ParseVehicleYaml(const std::string& text, const std::string& source) {
  if (!IsValidUtf8(text)) throw InputError(source, "text with bytes that are not UTF-8", "YAML text in UTF-8");
  try {
    return ParseLines(text, source);
  } catch (const InputError& e) {
    throw InputError(OnOneLine(e.field()), OnOneLine(e.value()), OnOneLine(e.allowed()));
  }
}

VehicleFile LoadVehicleYaml(const std::filesystem::path& path, const std::string& field) {
  return ParseVehicleYaml(ReadInputFile(path, field, "YAML vehicle file"), EscapeBytes(path.string()));
}

std::string VehicleToYaml(const VehicleFile& v) {
  const model::VehicleParams& p = v.params;
  std::string out;
  out += "# uuvsmc vehicle file (docs/vehicles.md): SI units, body frame x forward, y starboard, z down\n";
  out += "vehicle:\n";
  out += "  name: " + Quoted(v.name) + "\n";
  out += "  description: " + Quoted(v.description) + "\n";
  out += "  mass: " + FormatValue(p.mass) + "                 # kg\n";
  out += "  inertia: " + MatrixText(p.inertia_cg) + "   # kg m^2 about the CG, in B\n";
  out += "  r_g: " + List(p.r_g) + "   # m, CG from CO in B\n";
  out += "  r_b: " + List(p.r_b) + "   # m, CB from CO in B\n";
  out += "  g: " + FormatValue(p.gravity) + "   # m/s^2\n";
  out += "  weight: " + FormatValue(p.weight) + "   # N\n";
  out += "  buoyancy: " + FormatValue(p.buoyancy) + "   # N\n";
  out += "  added_mass: " + MatrixText(p.added_mass) + "   # M_A, positive (kg, kg m, kg m^2)\n";
  out += "  linear_damping: " + MatrixText(p.linear_damping) + "   # D_L, positive (N s/m, N m s/rad)\n";
  out += "  quadratic_damping: " + List(p.quadratic_damping) + "   # d_N, positive (N s^2/m^2, N m s^2/rad^2)\n";
  out += "  thrusters:   # position m in B, unit direction of positive thrust, min/max N, allocation weight\n";
  for (const model::Thruster& t : v.layout.thrusters()) {
    out += "    - { position: " + List(t.position) + ", direction: " + List(t.direction) +
           ", min: " + FormatValue(t.min_thrust) + ", max: " + FormatValue(t.max_thrust) +
           ", weight: " + FormatValue(t.weight) + " }\n";
  }
  return out;
}

VehicleFile BuiltinVehicle(const std::string& name, const std::string& field) {
  const registry::VehicleEntry* entry = registry::FindVehicle(name);
  if (entry == nullptr) {
    throw InputError(field, name,
                     "a built-in vehicle (" + registry::Names(registry::Vehicles(), ", ") +
                         ") or a YAML vehicle file (.yaml, .yml)");
  }
  return VehicleFile{std::string(entry->name), std::string(entry->description), entry->params(), entry->layout()};
}

ResolvedVehicle ResolveVehicle(const std::string& name_or_file, const std::string& field,
                               const std::filesystem::path& base_dir) {
  RequireUtf8(field, name_or_file);
  const std::filesystem::path path(name_or_file);
  if (registry::FindVehicle(name_or_file) == nullptr &&
      (path.extension() == ".yaml" || path.extension() == ".yml")) {
    const std::filesystem::path file = path.is_relative() && !base_dir.empty() ? base_dir / path : path;
    return ResolvedVehicle{LoadVehicleYaml(file, field), file.string()};
  }
  return ResolvedVehicle{BuiltinVehicle(name_or_file, field), "built-in"};
}

}  // namespace uuvsmc::io
