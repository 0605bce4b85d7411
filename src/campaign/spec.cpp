#include "uuvsmc/campaign/spec.hpp"

#include <openssl/evp.h>
#include <yaml-cpp/yaml.h>

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "uuvsmc/io/read_file.hpp"
// The scenario and gains parsers' YAML helpers (one document, plain unique keys, numbers, strings).
#include "../io/yaml_input.hpp"
#include "uuvsmc/campaign/sample.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/read_file.hpp"
#include "uuvsmc/registry/registry.hpp"

namespace uuvsmc::campaign {

namespace {

using io::detail::ReadDouble;
using io::detail::ReadString;

/// A node in a few words (io::detail::DescribeShape), control characters escaped: a message stays one line.
std::string Shape(const YAML::Node& node) { return io::EscapeBytes(io::detail::DescribeShape(node)); }

/// io::detail::RejectUnknownKeys, after refusing a key with control characters (named escaped, on one line).
void RejectUnknownKeys(const YAML::Node& map, const std::string& path, const std::set<std::string>& allowed) {
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) continue;  // named by io::detail::KeyText below
    const std::string& key = kv.first.Scalar();
    if (io::EscapeBytes(key) != key) {
      throw InputError(path + "." + io::EscapeBytes(key), "(unknown key)", "keys are plain names");
    }
  }
  io::detail::RejectUnknownKeys(map, path, allowed);
}

const std::vector<std::string> kPlantKeys{"mass", "inertia", "added_mass", "linear_damping", "quadratic_damping"};
const std::vector<std::string> kSignalKeys{"offset", "amplitude", "frequency", "phase", "phase2"};

std::string Join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

std::vector<std::string> GainKeys(const registry::GainsKind* kind, bool* any_per_dof) {
  std::vector<std::string> keys;
  if (kind == nullptr) return keys;
  for (const registry::GainField& g : kind->fields) {
    if (g.shape == registry::FieldShape::kEnum) continue;
    keys.emplace_back(g.key);
    if (g.shape == registry::FieldShape::kPerDof) *any_per_dof = true;
  }
  return keys;
}

std::string AllowedPaths(const std::string& controller, const std::string& observer) {
  bool c_dof = false, o_dof = false;
  const std::vector<std::string> c = GainKeys(registry::FindController(controller), &c_dof);
  const std::vector<std::string> o = GainKeys(registry::FindObserver(observer), &o_dof);
  std::string out = "one of plant.{" + Join(kPlantKeys, ",") + "}, current.{" + Join(kSignalKeys, ",") +
                    "}[0-5], disturbance.{" + Join(kSignalKeys, ",") + "}[0-5], eta0[0-5], v_r0[0-5]";
  if (!c.empty()) out += ", gains.controller.{" + Join(c, ",") + "}" + (c_dof ? "[0-5] (per-DOF keys)" : "");
  if (!o.empty()) out += ", gains.observer.{" + Join(o, ",") + "}" + (o_dof ? "[0-5] (per-DOF keys)" : "");
  return out + ", noise.seed";
}

/// Splits "name[i]" into name and i (−1 without brackets); false when the brackets are malformed.
bool SplitIndex(const std::string& path, std::string* name, int* index) {
  const std::size_t open = path.find('[');
  if (open == std::string::npos) {
    *name = path;
    *index = -1;
    return true;
  }
  if (path.size() != open + 3 || path[open + 2] != ']' || path[open + 1] < '0' || path[open + 1] > '5') return false;
  *name = path.substr(0, open);
  *index = path[open + 1] - '0';
  return true;
}

std::int64_t ReadInteger(const YAML::Node& node, const std::string& field, std::int64_t lo, std::int64_t hi,
                         const std::string& allowed) {
  if (!node.IsScalar()) throw InputError(field, Shape(node), allowed);
  try {
    const auto v = node.as<long long>();
    if (v < lo || v > hi) throw InputError(field, node.Scalar(), allowed);
    return v;
  } catch (const YAML::Exception&) {
    throw InputError(field, node.Scalar(), allowed);
  }
}

std::uint64_t ReadUnsigned64(const YAML::Node& node, const std::string& field) {
  const std::string allowed = "an unsigned 64-bit integer";
  if (!node.IsScalar()) throw InputError(field, Shape(node), allowed);
  const std::string& s = node.Scalar();
  if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos) {
    throw InputError(field, s, allowed);
  }
  try {
    std::size_t used = 0;
    const unsigned long long v = std::stoull(s, &used);
    if (used != s.size()) throw InputError(field, s, allowed);
    return v;
  } catch (const std::out_of_range&) {
    throw InputError(field, s, allowed);
  }
}

/// The one key of a distribution or grid mapping.
std::pair<std::string, YAML::Node> OneKey(const YAML::Node& node, const std::string& field,
                                          const std::string& allowed) {
  if (!node.IsMap() || node.size() != 1) throw InputError(field, Shape(node), allowed);
  const auto it = node.begin();
  return {io::detail::KeyText(it->first, field, Shape), it->second};
}

std::vector<double> ReadNumbers(const YAML::Node& node, const std::string& field, std::size_t n,
                                const std::string& allowed) {
  if (!node.IsSequence() || (n != 0 && node.size() != n) || node.size() == 0) {
    throw InputError(field, Shape(node), allowed);
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < node.size(); ++i) v.push_back(ReadDouble(node[i], field + "[" + std::to_string(i) + "]"));
  return v;
}

const std::string kDistributions =
    "one of {uniform: [a, b]}, {normal: {mean: m, std: s}}, {relative_uniform: r}, {relative_normal: s}, "
    "{log_uniform: [a, b]}";
const std::string kGrids = "one of {grid: [a, b, n]}, {log_grid: [a, b, n]}, {list: [x, ...]}, "
                           "{latin_hypercube: [a, b, n]}";

Distribution ReadDistribution(const YAML::Node& node, const std::string& field, const FieldPath& path) {
  Distribution d;
  if (path.kind == FieldKind::kNoiseSeed) {
    if (!node.IsScalar() || node.Scalar() != "per_sample") {
      throw InputError(field, node.IsScalar() ? io::EscapeBytes(node.Scalar()) : Shape(node),
                       "per_sample (a seed drawn per sample)");
    }
    d.kind = DistributionKind::kPerSample;
    return d;
  }
  const auto [kind, value] = OneKey(node, field, kDistributions);
  const std::string f = field + "." + kind;
  if (kind == "uniform" || kind == "log_uniform") {
    const std::vector<double> ab = ReadNumbers(value, f, 2, "[a, b] with a < b");
    d.kind = kind == "uniform" ? DistributionKind::kUniform : DistributionKind::kLogUniform;
    d.a = ab[0];
    d.b = ab[1];
    if (!(d.b > d.a)) throw InputError(f, fmt::format("[{}, {}]", FormatValue(d.a), FormatValue(d.b)), "[a, b] with a < b");
    if (kind == "log_uniform" && !(d.a > 0.0)) {
      throw InputError(f, fmt::format("[{}, {}]", FormatValue(d.a), FormatValue(d.b)), "[a, b] with 0 < a < b");
    }
  } else if (kind == "normal") {
    if (!value.IsMap()) throw InputError(f, Shape(value), "{mean: m, std: s} with s >= 0");
    RejectUnknownKeys(value, f, {"mean", "std"});
    if (!value["mean"] || !value["std"]) throw InputError(f, "(incomplete)", "{mean: m, std: s} with s >= 0");
    d.kind = DistributionKind::kNormal;
    d.a = ReadDouble(value["mean"], f + ".mean");
    d.b = ReadDouble(value["std"], f + ".std");
    if (!(d.b >= 0.0)) throw InputError(f + ".std", FormatValue(d.b), "a standard deviation >= 0");
  } else if (kind == "relative_uniform" || kind == "relative_normal") {
    d.kind = kind == "relative_uniform" ? DistributionKind::kRelativeUniform : DistributionKind::kRelativeNormal;
    d.a = ReadDouble(value, f);
    if (!(d.a >= 0.0)) throw InputError(f, FormatValue(d.a), "a relative spread >= 0");
  } else {
    throw InputError(field, io::EscapeBytes(kind), kDistributions);
  }
  return d;
}

Grid ReadGrid(const YAML::Node& node, const std::string& field) {
  const auto [kind, value] = OneKey(node, field, kGrids);
  const std::string f = field + "." + kind;
  Grid g;
  if (kind == "list") {
    g.kind = GridKind::kList;
    g.values = ReadNumbers(value, f, 0, "a non-empty list of numbers");
    g.n = static_cast<int>(g.values.size());
    return g;
  }
  if (kind != "grid" && kind != "log_grid" && kind != "latin_hypercube") {
    throw InputError(field, io::EscapeBytes(kind), kGrids);
  }
  g.kind = kind == "grid" ? GridKind::kGrid : kind == "log_grid" ? GridKind::kLogGrid : GridKind::kLatinHypercube;
  const std::string allowed = "[a, b, n] with a < b and n an integer >= 1";
  if (!value.IsSequence() || value.size() != 3) throw InputError(f, Shape(value), allowed);
  g.a = ReadDouble(value[0], f + "[0]");
  g.b = ReadDouble(value[1], f + "[1]");
  g.n = static_cast<int>(ReadInteger(value[2], f + "[2]", 1, 1'000'000, "an integer n in [1, 1000000]"));
  if (!(g.b > g.a)) throw InputError(f, fmt::format("[{}, {}, {}]", FormatValue(g.a), FormatValue(g.b), g.n), allowed);
  if (g.kind == GridKind::kLogGrid && !(g.a > 0.0)) {
    throw InputError(f, fmt::format("[{}, {}, {}]", FormatValue(g.a), FormatValue(g.b), g.n),
                     "[a, b, n] with 0 < a < b (a logarithmic grid)");
  }
  return g;
}

std::string DistributionName(DistributionKind k) {
  switch (k) {
    case DistributionKind::kUniform: return "uniform";
    case DistributionKind::kNormal: return "normal";
    case DistributionKind::kRelativeUniform: return "relative_uniform";
    case DistributionKind::kRelativeNormal: return "relative_normal";
    case DistributionKind::kLogUniform: return "log_uniform";
    case DistributionKind::kPerSample: return "per_sample";
  }
  return "";
}

std::string GridName(GridKind k) {
  switch (k) {
    case GridKind::kGrid: return "grid";
    case GridKind::kLogGrid: return "log_grid";
    case GridKind::kList: return "list";
    case GridKind::kLatinHypercube: return "latin_hypercube";
  }
  return "";
}

}  // namespace

const std::vector<std::string>& RecordNames() {
  static const std::vector<std::string> names{
      "status",      "rmse",       "convergence_time", "steady_state_error", "final_error",     "saturation_fraction",
      "chattering",  "energy",     "current_rmse",     "disturbance_rmse",   "bound_ok",
      "sliding_bound", "envelope"};
  return names;
}

bool CampaignSpec::records(const std::string& metric) const {
  for (const std::string& r : record) {
    if (r == metric) return true;
  }
  return false;
}

std::int64_t CampaignSpec::points() const {
  std::int64_t p = 1;
  bool lhs = false;
  for (const SweepEntry& e : sweep) {
    if (e.grid.kind == GridKind::kLatinHypercube) {
      if (!lhs) p *= e.grid.n;
      lhs = true;
    } else {
      p *= e.grid.n;
    }
  }
  return p;
}

FieldPath ParseFieldPath(const std::string& path, const std::string& field, const std::string& controller,
                         const std::string& observer) {
  const auto unknown = [&] { return InputError(field, io::EscapeBytes(path), AllowedPaths(controller, observer)); };
  std::string name;
  int index = -1;
  if (!SplitIndex(path, &name, &index)) throw unknown();
  FieldPath f;
  f.path = path;
  f.index = index;
  const auto starts = [&](const std::string& prefix) { return name.rfind(prefix, 0) == 0; };
  const auto in = [](const std::vector<std::string>& v, const std::string& s) {
    for (const std::string& x : v) {
      if (x == s) return true;
    }
    return false;
  };
  if (starts("plant.")) {
    f.kind = FieldKind::kPlant;
    f.key = name.substr(6);
    if (!in(kPlantKeys, f.key) || index >= 0) throw unknown();
  } else if (starts("current.") || starts("disturbance.")) {
    f.kind = starts("current.") ? FieldKind::kCurrent : FieldKind::kDisturbance;
    f.key = name.substr(name.find('.') + 1);
    if (!in(kSignalKeys, f.key) || index < 0) throw unknown();
  } else if (name == "eta0" || name == "v_r0") {
    f.kind = name == "eta0" ? FieldKind::kEta0 : FieldKind::kVr0;
    if (index < 0) throw unknown();
  } else if (starts("gains.controller.") || starts("gains.observer.")) {
    const bool is_controller = starts("gains.controller.");
    f.kind = is_controller ? FieldKind::kControllerGain : FieldKind::kObserverGain;
    f.key = name.substr(is_controller ? 17 : 15);
    const registry::GainsKind* kind =
        is_controller ? registry::FindController(controller) : registry::FindObserver(observer);
    const registry::GainField* g = nullptr;
    if (kind != nullptr) {
      for (const registry::GainField& x : kind->fields) {
        if (x.key == f.key) g = &x;
      }
    }
    if (g == nullptr || g->shape == registry::FieldShape::kEnum) throw unknown();
    if (g->shape == registry::FieldShape::kScalar && index >= 0) throw unknown();
    f.factor = g->shape == registry::FieldShape::kPerDof && index < 0;
  } else if (name == "noise.seed" && index < 0) {
    f.kind = FieldKind::kNoiseSeed;
  } else {
    throw unknown();
  }
  return f;
}

std::string Sha256Hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("SHA-256 failed (OpenSSL EVP_Digest)");
  }
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

namespace {

CampaignSpec ParseCampaign(const std::string& text, const std::string& source, const std::filesystem::path& base_dir) {
  const std::string doc_allowed = "a YAML mapping with one key, campaign";
  YAML::Node root;
  try {
    root = io::detail::LoadOneDocument(text, source, doc_allowed);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "line " + std::to_string(e.mark.line + 1), "valid YAML (" + io::EscapeBytes(e.msg) + ")");
  }
  if (!root.IsMap()) throw InputError(source, Shape(root), doc_allowed);
  io::detail::RejectDuplicateKeys(root, "", Shape);
  RejectUnknownKeys(root, "", {"campaign"});
  const YAML::Node c = root["campaign"];
  if (!c || !c.IsMap()) throw InputError("campaign", c ? Shape(c) : "(missing)", "a mapping");
  RejectUnknownKeys(c, "campaign", {"name", "base", "samples", "seed", "vary", "sweep", "record"});
  for (const char* required : {"name", "base", "samples", "seed"}) {
    if (!c[required]) throw InputError(std::string("campaign.") + required, "(missing)", "a value (docs/campaigns.md)");
  }
  CampaignSpec spec;
  spec.base_dir = base_dir;
  spec.name = ReadString(c["name"], "campaign.name");
  if (spec.name.empty() || spec.name.size() > 200 || io::EscapeBytes(spec.name) != spec.name ||
      spec.name.find('/') != std::string::npos) {
    throw InputError("campaign.name", spec.name.empty() ? "(empty)" : io::EscapeBytes(spec.name.substr(0, 200)),
                     "a name of 1 to 200 characters, without '/' or control characters");
  }

  const YAML::Node b = c["base"];
  if (!b.IsMap()) throw InputError("campaign.base", Shape(b), "a mapping");
  RejectUnknownKeys(b, "campaign.base", {"scenario", "vehicle", "plant_vehicle", "controller", "observer", "gains",
                                         "integrator", "attitude", "dt", "t_end", "noise_seed"});
  if (!b["scenario"]) throw InputError("campaign.base.scenario", "(missing)", "a built-in scenario name or a YAML file");
  BaseSpec& base = spec.base;
  const auto str = [&](const char* key, std::string* out) {
    if (b[key]) *out = ReadString(b[key], std::string("campaign.base.") + key);
    if (b[key] && out->empty()) throw InputError(std::string("campaign.base.") + key, "(empty)", "a value");
  };
  str("scenario", &base.scenario);
  str("vehicle", &base.vehicle);
  str("plant_vehicle", &base.plant_vehicle);
  str("controller", &base.controller);
  str("observer", &base.observer);
  str("gains", &base.gains);
  str("integrator", &base.integrator);
  str("attitude", &base.attitude);
  if (b["dt"]) base.dt = ReadDouble(b["dt"], "campaign.base.dt");
  if (b["t_end"]) base.t_end = ReadDouble(b["t_end"], "campaign.base.t_end");
  if (b["noise_seed"]) base.noise_seed = ReadUnsigned64(b["noise_seed"], "campaign.base.noise_seed");
  const app::Experiment ex = BuildBaseExperiment(base, base_dir);

  spec.samples = ReadInteger(c["samples"], "campaign.samples", 1, kMaxCampaignSamples,
                             "an integer in [1, " + std::to_string(kMaxCampaignSamples) + "]");
  spec.seed = ReadUnsigned64(c["seed"], "campaign.seed");

  std::set<std::string> fields;
  if (const YAML::Node v = c["vary"]) {
    if (!v.IsMap()) throw InputError("campaign.vary", Shape(v), "a mapping FIELD: DISTRIBUTION");
    for (const auto& kv : v) {
      const std::string path = io::detail::KeyText(kv.first, "campaign.vary", Shape);
      const std::string field = "campaign.vary." + io::EscapeBytes(path);
      VaryEntry e;
      e.field = ParseFieldPath(path, "campaign.vary", ex.controller, ex.observer);
      e.distribution = ReadDistribution(kv.second, field, e.field);
      fields.insert(path);
      spec.vary.push_back(std::move(e));
    }
  }
  if (const YAML::Node s = c["sweep"]) {
    if (!s.IsMap()) throw InputError("campaign.sweep", Shape(s), "a mapping FIELD: GRID");
    int lhs_n = 0;
    for (const auto& kv : s) {
      const std::string path = io::detail::KeyText(kv.first, "campaign.sweep", Shape);
      const std::string field = "campaign.sweep." + io::EscapeBytes(path);
      SweepEntry e;
      e.field = ParseFieldPath(path, "campaign.sweep", ex.controller, ex.observer);
      if (e.field.kind == FieldKind::kNoiseSeed) {
        throw InputError("campaign.sweep", io::EscapeBytes(path), "a field other than noise.seed (vary it with per_sample)");
      }
      if (fields.contains(path)) throw InputError(field, "(also in campaign.vary)", "a field in vary or in sweep, not both");
      e.grid = ReadGrid(kv.second, field);
      if (e.grid.kind == GridKind::kLatinHypercube) {
        if (lhs_n != 0 && e.grid.n != lhs_n) {
          throw InputError(field + ".latin_hypercube[2]", std::to_string(e.grid.n),
                           "the n of the other latin_hypercube axes (" + std::to_string(lhs_n) + "): they form one design");
        }
        lhs_n = e.grid.n;
      }
      spec.sweep.push_back(std::move(e));
    }
  }
  // The total is bounded before anything is sized by it.
  {
    long double total = static_cast<long double>(spec.samples);
    bool lhs = false;
    for (const SweepEntry& e : spec.sweep) {
      if (e.grid.kind != GridKind::kLatinHypercube || !lhs) total *= e.grid.n;
      lhs = lhs || e.grid.kind == GridKind::kLatinHypercube;
    }
    if (total > static_cast<long double>(kMaxCampaignSamples)) {
      throw InputError("campaign.samples", std::to_string(spec.samples),
                       "at most " + std::to_string(kMaxCampaignSamples) + " samples times sweep points in all");
    }
  }

  std::vector<std::string> record{"status",     "rmse",     "convergence_time", "saturation_fraction",
                                  "chattering", "bound_ok", "envelope"};
  if (const YAML::Node r = c["record"]) {
    if (!r.IsSequence()) throw InputError("campaign.record", Shape(r), "a list of " + Join(RecordNames(), ", "));
    record.clear();
    for (std::size_t i = 0; i < r.size(); ++i) {
      const std::string field = "campaign.record[" + std::to_string(i) + "]";
      const std::string name = ReadString(r[i], field);
      bool known = false;
      for (const std::string& n : RecordNames()) known = known || n == name;
      if (!known) throw InputError(field, io::EscapeBytes(name), "one of " + Join(RecordNames(), ", "));
      for (const std::string& n : record) {
        if (n == name) throw InputError(field, name, "each record name at most once");
      }
      record.push_back(name);
    }
  }
  for (const std::string& n : RecordNames()) {
    for (const std::string& x : record) {
      if (x == n) spec.record.push_back(n);
    }
  }

  // Canonical form and hash.
  nlohmann::json j;
  j["format"] = 1;
  j["name"] = spec.name;
  j["base"] = {{"scenario", base.scenario},
               {"vehicle", base.vehicle},
               {"plant_vehicle", base.plant_vehicle},
               {"controller", ex.controller},
               {"observer", ex.observer},
               {"gains", base.gains.empty() ? std::string("paper") : base.gains},
               {"integrator", base.integrator},
               {"attitude", base.attitude},
               {"dt", ex.scenario.dt},
               {"t_end", ex.scenario.t_end},
               {"noise_seed", base.noise_seed}};
  j["samples"] = spec.samples;
  j["seed"] = spec.seed;
  j["vary"] = nlohmann::json::array();
  for (const VaryEntry& e : spec.vary) {
    j["vary"].push_back({{"field", e.field.path},
                         {"distribution", DistributionName(e.distribution.kind)},
                         {"a", e.distribution.a},
                         {"b", e.distribution.b}});
  }
  j["sweep"] = nlohmann::json::array();
  for (const SweepEntry& e : spec.sweep) {
    j["sweep"].push_back({{"field", e.field.path},
                          {"grid", GridName(e.grid.kind)},
                          {"a", e.grid.a},
                          {"b", e.grid.b},
                          {"n", e.grid.n},
                          {"values", e.grid.values}});
  }
  j["record"] = spec.record;
  spec.canonical = j.dump();
  std::string hashed = spec.canonical;
  const auto add_file = [&](const std::string& what, const std::filesystem::path& p) {
    hashed += "\n" + what + "\n" + io::ReadInputFile(p, "campaign.base." + what, "input file");
  };
  const std::filesystem::path scenario_path(base.scenario);
  if (scenario_path.extension() == ".yaml" || scenario_path.extension() == ".yml") {
    add_file("scenario", scenario_path.is_relative() ? base_dir / scenario_path : scenario_path);
  }
  if (!base.gains.empty() && base.gains != "paper") {
    const std::filesystem::path p(base.gains);
    add_file("gains", p.is_relative() ? base_dir / p : p);
  }
  if (ex.vehicle.source != "built-in") add_file("vehicle", ex.vehicle.source);
  if (ex.plant_vehicle && ex.plant_vehicle->source != "built-in") add_file("plant_vehicle", ex.plant_vehicle->source);
  spec.hash = Sha256Hex(hashed);
  return spec;
}

}  // namespace

CampaignSpec ParseCampaignYaml(const std::string& text, const std::string& source,
                               const std::filesystem::path& base_dir) {
  try {
    return ParseCampaign(text, source, base_dir);
  } catch (const InputError& e) {
    // Every message on one line: a value the user wrote may hold control characters (escaped as \xHH).
    const std::string field = io::EscapeBytes(e.field()), value = io::EscapeBytes(e.value()),
                      allowed = io::EscapeBytes(e.allowed());
    if (field == e.field() && value == e.value() && allowed == e.allowed()) throw;
    throw InputError(field, value, allowed);
  }
}

CampaignSpec LoadCampaignYaml(const std::filesystem::path& path, const std::string& field) {
  return ParseCampaignYaml(io::ReadInputFile(path, field, "YAML campaign file"), field, path.parent_path());
}

}  // namespace uuvsmc::campaign
