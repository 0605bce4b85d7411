#include "uuvsmc/io/scenario_yaml.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/read_file.hpp"
#include "uuvsmc/registry/registry.hpp"
#include "uuvsmc/scenario/limits.hpp"
#include "assumptions_node.hpp"
#include "yaml_input.hpp"

namespace uuvsmc::io {
namespace {

std::string Describe(const YAML::Node& node) { return detail::DescribeShape(node); }

using detail::RejectUnknownKeys;

using detail::ReadDouble;

template <int N>
Eigen::Matrix<double, N, 1> ReadVector(const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() != static_cast<std::size_t>(N)) {
    throw InputError(field, Describe(node), "a list of exactly " + std::to_string(N) + " numbers");
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = ReadDouble(node[static_cast<std::size_t>(i)], field + "[" + std::to_string(i) + "]");
  return v;
}

using detail::ReadString;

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

/// A pose [x, y, z, φ, θ, ψ] (or [x, y, z] when `position_only`) in m and the file's angle unit, the pitch checked as
/// written, returned in rad.
Vector6 ReadPoseIn(const YAML::Node& node, const std::string& field, bool degrees, bool position_only) {
  const int n = position_only ? 3 : 6;
  if (!node.IsSequence() || node.size() != static_cast<std::size_t>(n)) {
    throw InputError(field, Describe(node),
                     position_only ? "a position [x, y, z] (m; heading: path sets the yaw)"
                                   : "a pose of exactly 6 numbers [x, y, z, phi, theta, psi] (m, angle_unit)");
  }
  Vector6 v = Vector6::Zero();
  for (int i = 0; i < n; ++i) {
    v[i] = ReadDouble(node[static_cast<std::size_t>(i)], field + "[" + std::to_string(i) + "]");
  }
  if (!position_only) {
    RequirePitch(v, degrees, field);
    if (degrees) v.tail<3>() *= DegToRad(1.0);
  }
  return v;
}

YAML::Node Required(const YAML::Node& node, const std::string& field, const std::string& what) {
  if (!node) throw InputError(field, "(missing)", what);
  return node;
}

/// One non-blank line of a CSV file: its 1-based number, its text (for messages) and its cells, blanks and tabs
/// removed.
struct CsvLine {
  int number{0};
  std::string text;
  std::vector<std::string> cells;
};

/// The non-blank lines of CSV text (LF or CRLF), split at commas.
std::vector<CsvLine> SplitCsv(const std::string& text) {
  std::vector<CsvLine> lines;
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::string compact;
    for (const char c : line) {
      if (c != ' ' && c != '\t') compact += c;
    }
    if (compact.empty()) continue;
    CsvLine out{line_no, std::move(line), {}};
    for (std::size_t start = 0;;) {
      const std::size_t comma = compact.find(',', start);
      out.cells.push_back(compact.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    lines.push_back(std::move(out));
  }
  return lines;
}

/// The cells of a CSV row as finite numbers. @throws InputError (at, the line, allowed) for an empty, non-numeric
/// or non-finite cell.
void ParseFiniteCells(const CsvLine& line, const std::string& at, const std::string& allowed, double* values) {
  for (std::size_t k = 0; k < line.cells.size(); ++k) {
    const std::string& cell = line.cells[k];
    char* stop = nullptr;
    values[k] = std::strtod(cell.c_str(), &stop);
    if (cell.empty() || stop != cell.c_str() + cell.size() || !std::isfinite(values[k])) {
      throw InputError(at, EscapeBytes(line.text), allowed);
    }
  }
}

/// @throws InputError (at, "t = …", …) unless t is greater than the previous row's time.
void RequireIncreasingTime(const std::vector<double>& times, double t, const std::string& at) {
  if (!times.empty() && !(t > times.back())) {
    throw InputError(at, "t = " + FormatValue(t),
                     "a time greater than the previous row's (" + FormatValue(times.back()) + " s)");
  }
}

/// A table file (t, x, y, z, phi, theta, psi with a header), read by io::ReadInputFile; angles in `degrees` or rad.
scenario::PathPtr ReadTable(const std::filesystem::path& file, const std::string& written, bool degrees) {
  const std::string text = ReadInputFile(file, "reference.file", "CSV table file (t,x,y,z,phi,theta,psi)");
  static const std::vector<std::string> kHeader{"t", "x", "y", "z", "phi", "theta", "psi"};
  std::vector<double> times;
  std::vector<Vector6> rows;
  bool header = false;
  for (const CsvLine& line : SplitCsv(text)) {
    const std::string field = "reference.file line " + std::to_string(line.number);
    if (!header) {
      if (line.cells != kHeader) throw InputError(field, EscapeBytes(line.text), "the header t,x,y,z,phi,theta,psi");
      header = true;
      continue;
    }
    if (line.cells.size() != kHeader.size()) {
      throw InputError(field, EscapeBytes(line.text), "7 comma-separated numbers t,x,y,z,phi,theta,psi");
    }
    double values[7];
    ParseFiniteCells(line, field, "7 finite numbers t,x,y,z,phi,theta,psi", values);
    Vector6 pose;
    for (int k = 0; k < 6; ++k) pose[k] = values[k + 1];
    RequirePitch(pose, degrees, field);
    if (degrees) pose.tail<3>() *= DegToRad(1.0);
    RequireIncreasingTime(times, values[0], field);
    times.push_back(values[0]);
    rows.push_back(pose);
  }
  if (!header) throw InputError("reference.file", written, "a CSV table with the header t,x,y,z,phi,theta,psi");
  if (rows.size() < 2) {
    throw InputError("reference.file", written + " (" + std::to_string(rows.size()) + " rows)",
                     "a table of at least 2 rows");
  }
  return std::make_shared<const scenario::TablePath>(std::move(times), std::move(rows), file.string(),
                                                     degrees ? "deg" : "rad", "reference");
}

/// The rows of an open-loop table file (a header `t,NAME,…` of k + 1 cells, then rows t,v1,…,vk), read by
/// io::ReadInputFile; `field` names the key (open_loop.wrench.table or open_loop.thrusters.table).
void ReadScheduleTable(const std::filesystem::path& file, const std::string& written, const std::string& field,
                       signals::Schedule* out) {
  const std::string text = ReadInputFile(file, field, "CSV table file (t,v1,...,vk)");
  int columns = 0;  // k + 1, from the header
  for (const CsvLine& line : SplitCsv(text)) {
    const std::string at = field + " line " + std::to_string(line.number);
    const std::vector<std::string>& cells = line.cells;
    if (columns == 0) {
      if (cells.size() < 2 || cells.front() != "t" || cells.size() > static_cast<std::size_t>(kMaxThrusters) + 1) {
        throw InputError(at, EscapeBytes(line.text),
                         "a header t,v1,...,vk with 1 to " + std::to_string(kMaxThrusters) + " value columns");
      }
      columns = static_cast<int>(cells.size());
      continue;
    }
    if (cells.size() != static_cast<std::size_t>(columns)) {
      throw InputError(at, EscapeBytes(line.text),
                       std::to_string(columns) + " comma-separated numbers, as the header");
    }
    double values[kMaxThrusters + 1];
    ParseFiniteCells(line, at, std::to_string(columns) + " finite numbers", values);
    RequireIncreasingTime(out->times, values[0], at);
    ThrusterVector v(columns - 1);
    for (int k = 1; k < columns; ++k) v[k - 1] = values[k];
    out->times.push_back(values[0]);
    out->values.push_back(v);
  }
  if (columns == 0) throw InputError(field, written, "a CSV table with a header t,v1,...,vk");
  if (out->values.empty()) throw InputError(field, written + " (0 rows)", "a table of at least 1 row");
}

/// A list of 1 … kMaxThrusters numbers.
ThrusterVector ReadValues(const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() < 1 || node.size() > static_cast<std::size_t>(kMaxThrusters)) {
    throw InputError(field, Describe(node), "a list of 1 to " + std::to_string(kMaxThrusters) + " numbers");
  }
  ThrusterVector v(static_cast<Eigen::Index>(node.size()));
  for (std::size_t i = 0; i < node.size(); ++i) {
    v[static_cast<Eigen::Index>(i)] = ReadDouble(node[i], field + "[" + std::to_string(i) + "]");
  }
  return v;
}

/// The `open_loop` mapping (docs/scenarios.md "Open-loop runs"): exactly one of wrench / thrusters, each exactly
/// one of constant / steps / table.
std::shared_ptr<const signals::Schedule> ReadOpenLoop(const YAML::Node& node, const std::filesystem::path& base_dir) {
  using signals::Schedule;
  if (!node.IsMap()) throw InputError("open_loop", Describe(node), "a mapping with wrench or thrusters");
  RejectUnknownKeys(node, "open_loop", {"wrench", "thrusters"});
  if (static_cast<bool>(node["wrench"]) == static_cast<bool>(node["thrusters"])) {
    throw InputError("open_loop", node["wrench"] ? "both wrench and thrusters" : "neither wrench nor thrusters",
                     "exactly one of wrench (6 values, N and N m) or thrusters (one value per thruster, N)");
  }
  auto schedule = std::make_shared<Schedule>();
  const bool wrench = static_cast<bool>(node["wrench"]);
  schedule->target = wrench ? Schedule::Target::kWrench : Schedule::Target::kThrusters;
  const std::string path = wrench ? "open_loop.wrench" : "open_loop.thrusters";
  const YAML::Node spec = wrench ? node["wrench"] : node["thrusters"];
  if (!spec.IsMap()) throw InputError(path, Describe(spec), "a mapping with constant, steps or table");
  RejectUnknownKeys(spec, path, {"constant", "steps", "table"});
  const int forms = static_cast<int>(static_cast<bool>(spec["constant"])) +
                    static_cast<int>(static_cast<bool>(spec["steps"])) +
                    static_cast<int>(static_cast<bool>(spec["table"]));
  if (forms != 1) {
    throw InputError(path, forms == 0 ? "(no schedule)" : "several schedules", "exactly one of constant, steps, table");
  }
  if (const YAML::Node c = spec["constant"]) {
    schedule->form = Schedule::Form::kConstant;
    schedule->field = path + ".constant";
    schedule->times.push_back(0.0);
    schedule->values.push_back(ReadValues(c, schedule->field));
  } else if (const YAML::Node steps = spec["steps"]) {
    schedule->form = Schedule::Form::kSteps;
    schedule->field = path + ".steps";
    if (!steps.IsSequence() || steps.size() == 0) {
      throw InputError(schedule->field, Describe(steps), "a list of {t, value} steps, the first at t = 0");
    }
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const std::string at = schedule->field + "[" + std::to_string(i) + "]";
      const YAML::Node step = steps[i];
      if (!step.IsMap()) throw InputError(at, Describe(step), "a mapping {t: s, value: [...]}");
      RejectUnknownKeys(step, at, {"t", "value"});
      schedule->times.push_back(ReadDouble(Required(step["t"], at + ".t", "a time, s"), at + ".t"));
      const std::string value_field = at + ".value";
      schedule->values.push_back(ReadValues(Required(step["value"], value_field, "a list of numbers"), value_field));
    }
  } else {
    schedule->form = Schedule::Form::kTable;
    schedule->field = path + ".table";
    const std::string written = ReadString(spec["table"], schedule->field);
    const std::filesystem::path file = std::filesystem::path(written).is_relative() ? base_dir / written
                                                                                    : std::filesystem::path(written);
    ReadScheduleTable(file, EscapeBytes(written), schedule->field, schedule.get());
    schedule->table_file = file.string();
  }
  schedule->Validate();
  return schedule;
}

/// The `reference` mapping: one kind (registry::Paths()) and its keys. Without `kind` the base's kind is kept,
/// and a helix or set-point takes the keys it leaves out from the base's path.
scenario::PathPtr ReadReference(const YAML::Node& ref, const scenario::PathPtr& base, bool degrees,
                                const std::filesystem::path& base_dir) {
  if (!ref.IsMap()) throw InputError("reference", Describe(ref), "a mapping");
  std::string kind(base->kind());
  if (ref["kind"]) {
    kind = ReadString(ref["kind"], "reference.kind");
    if (registry::FindPath(kind) == nullptr) {
      throw InputError("reference.kind", kind, registry::Names(registry::Paths(), " or "));
    }
  } else if (registry::FindPath(kind) == nullptr) {
    throw InputError("reference.kind", "(missing)", registry::Names(registry::Paths(), " or "));
  }
  std::set<std::string> keys = {"kind"};
  {
    std::string list(registry::FindPath(kind)->keys);
    std::size_t start = 0;
    while (start < list.size()) {
      std::size_t comma = list.find(',', start);
      if (comma == std::string::npos) comma = list.size();
      std::string word = list.substr(start, comma - start);
      while (!word.empty() && word.front() == ' ') word.erase(0, 1);
      for (std::size_t bar; (bar = word.find(" | ")) != std::string::npos;) {
        keys.insert(word.substr(0, bar));
        word.erase(0, bar + 3);
      }
      keys.insert(word);
      start = comma + 1;
    }
  }
  RejectUnknownKeys(ref, "reference", keys);
  const double angle = degrees ? DegToRad(1.0) : 1.0;
  auto number = [&](const char* key) { return ReadDouble(ref[key], std::string("reference.") + key); };
  auto required_number = [&](const char* key, const char* what) {
    const std::string field = std::string("reference.") + key;
    return ReadDouble(Required(ref[key], field, what), field);
  };
  auto optional_number = [&](const char* key) -> std::optional<double> {
    if (!ref[key]) return std::nullopt;
    return number(key);
  };
  const auto* base_helix = dynamic_cast<const scenario::HelixPath*>(base.get());
  const auto* base_setpoint = dynamic_cast<const scenario::SetpointPath*>(base.get());
  Vector6 center = base_helix != nullptr ? base_helix->center()
                   : base_setpoint != nullptr ? base_setpoint->center()
                                              : Vector6::Zero();
  if (ref["center"]) center = ReadPoseIn(ref["center"], "reference.center", degrees, false);
  if (kind == "setpoint") return std::make_shared<const scenario::SetpointPath>(center, "reference");
  if (kind == "helix") {
    double radius = base_helix != nullptr ? base_helix->radius() : 0.0;
    double omega = base_helix != nullptr ? base_helix->omega() : 0.0;
    double descent = base_helix != nullptr ? base_helix->descent_rate() : 0.0;
    if (ref["radius"]) radius = number("radius");
    if (ref["omega"]) omega = number("omega");
    if (ref["descent_rate"]) descent = number("descent_rate");
    return std::make_shared<const scenario::HelixPath>(center, radius, omega, descent, "reference");
  }
  if (kind == "line") {
    scenario::LinePath::Params p;
    const char* pose = "a pose [x, y, z, phi, theta, psi] (m, angle_unit)";
    p.start = ReadPoseIn(Required(ref["start"], "reference.start", pose), "reference.start", degrees, false);
    p.end = ReadPoseIn(Required(ref["end"], "reference.end", pose), "reference.end", degrees, false);
    p.speed = optional_number("speed");
    p.duration = optional_number("duration");
    if (ref["t_start"]) p.t_start = number("t_start");
    return std::make_shared<const scenario::LinePath>(p, "reference");
  }
  if (kind == "waypoints") {
    scenario::WaypointsPath::Params p;
    if (ref["heading"]) {
      const std::string heading = ReadString(ref["heading"], "reference.heading");
      if (heading != "path" && heading != "given") throw InputError("reference.heading", heading, "path or given");
      p.heading_from_path = heading == "path";
    }
    const YAML::Node list = Required(ref["waypoints"], "reference.waypoints", "a list of at least 2 waypoints");
    if (!list.IsSequence()) throw InputError("reference.waypoints", Describe(list), "a list of at least 2 waypoints");
    for (std::size_t i = 0; i < list.size(); ++i) {
      p.waypoints.push_back(ReadPoseIn(list[i], "reference.waypoints[" + std::to_string(i) + "]", degrees,
                                       p.heading_from_path));
    }
    p.speed = optional_number("speed");
    if (const YAML::Node times = ref["times"]) {
      if (!times.IsSequence()) throw InputError("reference.times", Describe(times), "a list of times (s)");
      for (std::size_t i = 0; i < times.size(); ++i) {
        p.times.push_back(ReadDouble(times[i], "reference.times[" + std::to_string(i) + "]"));
      }
      if (p.times.empty()) throw InputError("reference.times", "a list of 0", "one time per waypoint");
    }
    return std::make_shared<const scenario::WaypointsPath>(std::move(p), "reference");
  }
  if (kind == "lawnmower") {
    scenario::LawnmowerPath::Params p;
    if (const YAML::Node origin = ref["origin"]) {
      if (!origin.IsSequence() || origin.size() != 2) {
        throw InputError("reference.origin", Describe(origin), "a position [x, y] (m)");
      }
      p.origin_x = ReadDouble(origin[0], "reference.origin[0]");
      p.origin_y = ReadDouble(origin[1], "reference.origin[1]");
    }
    if (ref["heading"]) p.heading = number("heading") * angle;
    p.row_length = required_number("row_length", "the length of a row (m)");
    p.spacing = required_number("spacing", "the distance between rows (m)");
    const double rows = required_number("rows", "the number of rows");
    if (rows != std::floor(rows) || rows < 1 || rows > 10000) {
      throw InputError("reference.rows", FormatValue(rows), "an integer in [1, 10000]");
    }
    p.rows = static_cast<int>(rows);
    p.depth = required_number("depth", "the depth of the rows (m, positive down)");
    p.speed = required_number("speed", "the speed along the rows (m/s)");
    p.turn_radius = required_number("turn_radius", "the radius of the turns (m, at most spacing / 2)");
    return std::make_shared<const scenario::LawnmowerPath>(p, "reference");
  }
  // table
  const std::string written = ReadString(Required(ref["file"], "reference.file", "a CSV file"), "reference.file");
  bool table_degrees = degrees;
  if (ref["angle_unit"]) {
    const std::string unit = ReadString(ref["angle_unit"], "reference.angle_unit");
    if (unit != "deg" && unit != "rad") throw InputError("reference.angle_unit", unit, "deg or rad");
    table_degrees = unit == "deg";
  }
  const std::filesystem::path file(written);
  return ReadTable(file.is_absolute() ? file : base_dir / file, EscapeBytes(written), table_degrees);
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
scenario::Scenario ParseScenarioYamlLines(const std::string& text, const std::string& source,
                                          const std::filesystem::path& base_dir) {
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
                               "observer", "vehicle", "nominal_vehicle", "plant_vehicle", "plant_perturbation",
                               "open_loop", "assumptions"});
  // certify mode's assumptions (io/assumptions_yaml.hpp): validated here, read by `verify`.
  if (root["assumptions"]) (void)detail::ReadAssumptionsNode(root["assumptions"], "assumptions", source);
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
    s.reference = ReadReference(ref, s.reference, degrees, base_dir);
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
  // An open-loop scenario plays its schedule with no observer, unless the file (or the CLI) names them.
  if (const YAML::Node open_loop = root["open_loop"]) {
    s.open_loop = ReadOpenLoop(open_loop, base_dir);
    s.default_controller = "open_loop";
    s.default_observer = "none";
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

scenario::Scenario ParseScenarioYaml(const std::string& text, const std::string& source,
                                     const std::filesystem::path& base_dir) {
  // As ParseGainsYaml: yaml-cpp never sees text that is not UTF-8 (fuzz_scenario found a loop without end there).
  if (!IsValidUtf8(text)) throw InputError(source, "text with bytes that are not UTF-8", "YAML text in UTF-8");
  try {
    return ParseScenarioYamlLines(text, source, base_dir);
  } catch (const InputError& e) {
    throw InputError(OnOneLine(e.field()), OnOneLine(e.value()), OnOneLine(e.allowed()));
  }
}

namespace {

/// A YAML double-quoted scalar: backslash, quote and control characters escaped.
std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\x{:02x}", static_cast<unsigned>(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string SignalYaml(const scenario::Signal6& s) {
  using scenario::RoundTripList;
  return fmt::format("{{offset: {}, amplitude: {}, frequency: {}, phase: {}, phase2: {}, product: {}}}",
                     RoundTripList(s.offset.data(), 6), RoundTripList(s.amplitude.data(), 6),
                     RoundTripList(s.frequency.data(), 6), RoundTripList(s.phase.data(), 6),
                     RoundTripList(s.phase2.data(), 6), s.product ? "true" : "false");
}

}  // namespace

std::string ScenarioToYaml(const scenario::Scenario& s) {
  using scenario::RoundTrip;
  using scenario::RoundTripList;
  std::string out;
  out += "# uuvsmc scenario (docs/scenarios.md); angles in rad, lengths in m, times in s\n";
  out += "name: " + Quoted(s.name) + "\n";
  out += "description: " + Quoted(s.description) + "\n";
  out += "angle_unit: rad\n";
  out += "reference: " + s.reference->ToYaml() + "\n";
  out += "current: " + SignalYaml(s.current) + "\n";
  out += "disturbance: " + SignalYaml(s.disturbance) + "\n";
  out += "noise_sigma: " + RoundTripList(s.noise_sigma.data(), 12) + "\n";
  out += "eta0: " + RoundTripList(s.eta0.data(), 6) + "\n";
  out += "v_r0: " + RoundTripList(s.v_r0.data(), 6) + "\n";
  out += "t_end: " + RoundTrip(s.t_end) + "\n";
  out += "dt: " + RoundTrip(s.dt) + "\n";
  out += "observer_substeps: " + std::to_string(s.observer_substeps) + "\n";
  out += "controller: " + s.default_controller + "\n";
  out += "observer: " + s.default_observer + "\n";
  if (s.open_loop) out += "open_loop: " + s.open_loop->ToYaml() + "\n";
  // The vehicles it names (docs/vehicles.md "In a scenario"), only where it names one.
  if (!s.vehicle.empty()) out += "vehicle: " + Quoted(s.vehicle) + "\n";
  if (!s.nominal_vehicle.empty()) out += "nominal_vehicle: " + Quoted(s.nominal_vehicle) + "\n";
  if (!s.plant_vehicle.empty()) out += "plant_vehicle: " + Quoted(s.plant_vehicle) + "\n";
  const model::VehiclePerturbation& r = s.plant_perturbation;
  if (r.any()) {
    out += "plant_perturbation: {mass: " + RoundTrip(r.mass) + ", inertia: " + RoundTrip(r.inertia) +
           ", added_mass: " + RoundTrip(r.added_mass) + ", linear_damping: " + RoundTrip(r.linear_damping) +
           ", quadratic_damping: " + RoundTrip(r.quadratic_damping) + "}\n";
  }
  return out;
}

scenario::Scenario LoadScenarioYaml(const std::filesystem::path& path, const std::string& field) {
  scenario::Scenario s = ParseScenarioYaml(ReadInputFile(path, field, "YAML scenario file"),
                                           EscapeBytes(path.string()), path.parent_path());
  // A vehicle file named by the scenario is relative to the scenario file's folder (a built-in name stays).
  for (std::string* v : {&s.vehicle, &s.nominal_vehicle, &s.plant_vehicle}) {
    const std::filesystem::path file(*v);
    if (v->empty() || registry::FindVehicle(*v) != nullptr || !file.is_relative()) continue;
    *v = (path.parent_path() / file).string();
  }
  return s;
}

}  // namespace uuvsmc::io
