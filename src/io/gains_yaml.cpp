#include "uuvsmc/io/gains_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"

namespace uuvsmc::io {
namespace {

using control::FstsmcGains;
using control::PidGains;
using control::StismcGains;
using control::VfDotMode;
using observer::EshsmoGains;
using observer::FftesoGains;

// ------------------------------------------------------------------------------------------------- reading helpers

/// A node as it would be written in flow style, for messages ("[1, 2, 3]", "{a: 1}", "abc").
std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(empty)";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  YAML::Emitter emitter;
  emitter << YAML::Flow << node;
  return emitter.c_str();
}

std::string JoinKeys(const std::vector<std::string>& keys) {
  std::string out;
  for (const auto& key : keys) out += (out.empty() ? "" : ", ") + key;
  return out;
}

std::string KeyText(const YAML::Node& key, const std::string& section) {
  if (!key.IsScalar()) throw InputError(section, Describe(key), "keys must be plain names");
  return key.Scalar();
}

/// A YAML scalar read as a double: the whole text must be a decimal or exponent number (std::from_chars).
double ParseNumber(const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) throw InputError(field, Describe(node), "a number");
  std::string_view text = node.Scalar();
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
    throw InputError(field, Describe(node), "a number");
  }
  return value;
}

/// A per-DOF list: exactly six numbers, x, y, z, φ, θ, ψ.
Vector6 ParseVector6(const YAML::Node& node, const std::string& field) {
  constexpr const char* kAllowed = "6 required, one per DOF (x, y, z, phi, theta, psi)";
  if (!node.IsSequence()) throw InputError(field, Describe(node) + " (not a list)", std::string("a list; ") + kAllowed);
  if (node.size() != static_cast<std::size_t>(kDof)) {
    throw InputError(field, Describe(node) + " (" + std::to_string(node.size()) + " entries given)", kAllowed);
  }
  Vector6 out;
  for (int i = 0; i < kDof; ++i) {
    out[i] = ParseNumber(node[static_cast<std::size_t>(i)], field + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::string ParseWord(const YAML::Node& node, const std::string& field, const std::vector<std::string>& allowed) {
  const std::string allowed_text = "one of " + JoinKeys(allowed);
  if (!node.IsScalar()) throw InputError(field, Describe(node), allowed_text);
  for (const auto& word : allowed) {
    if (node.Scalar() == word) return word;
  }
  throw InputError(field, Describe(node), allowed_text);
}

VfDotMode ParseVfDotMode(const YAML::Node& node, const std::string& field) {
  const std::string word = ParseWord(node, field, {"literal", "filtered", "omit"});
  if (word == "literal") return VfDotMode::kLiteral;
  if (word == "omit") return VfDotMode::kOmit;
  return VfDotMode::kFiltered;
}

StismcGains::Variant ParseVariant(const YAML::Node& node, const std::string& field) {
  const std::string word = ParseWord(node, field, {"ism", "reaching", "paper_like"});
  if (word == "reaching") return StismcGains::Variant::kReaching;
  if (word == "paper_like") return StismcGains::Variant::kPaperLike;
  return StismcGains::Variant::kIsm;
}

/// Checks the section is a mapping with a `type` among `types`, no duplicate key and no key outside
/// `allowed_keys(type)`; returns the type.
template <typename AllowedKeys>
std::string ReadSectionType(const YAML::Node& section, const std::string& name, const std::vector<std::string>& types,
                            AllowedKeys allowed_keys) {
  if (!section.IsMap()) throw InputError(name, Describe(section), "a mapping with a type key");
  const YAML::Node type_node = section["type"];
  if (!type_node.IsDefined()) throw InputError(name + ".type", "(missing)", "one of " + JoinKeys(types));
  const std::string type = ParseWord(type_node, name + ".type", types);
  const std::vector<std::string> allowed = allowed_keys(type);
  std::set<std::string> seen;
  for (const auto& entry : section) {
    const std::string key = KeyText(entry.first, name);
    const std::string field = name + "." + key;
    if (!seen.insert(key).second) throw InputError(field, Describe(entry.second), "each key at most once");
    bool known = key == "type";
    for (const auto& allowed_key : allowed) known = known || key == allowed_key;
    if (!known) {
      throw InputError(field, Describe(entry.second),
                       "unknown key; allowed for type " + type + ": type, " + JoinKeys(allowed));
    }
  }
  return type;
}

std::vector<std::string> ControllerKeys(const std::string& type) {
  if (type == "fstsmc") return {"m", "C", "K1", "K2", "K3", "K4", "vf_dot_mode", "vf_dot_filter_time_constant"};
  if (type == "stismc") return {"variant", "lambda", "C", "k1", "k2", "vf_dot_mode", "vf_dot_filter_time_constant"};
  return {"kp", "ki", "kd"};
}

std::vector<std::string> ObserverKeys(const std::string& type) {
  if (type == "eshsmo") return {"l1", "l2", "beta1", "beta2", "beta3"};
  if (type == "ffteso") return {"lambda1", "lambda2", "k1", "k2", "alpha"};
  return {};
}

void ParseController(const YAML::Node& section, GainsFile* out) {
  const std::string type = ReadSectionType(section, "controller", {"fstsmc", "stismc", "pid"}, ControllerKeys);
  out->controller_type = type;
  out->controller_given = true;
  for (const auto& entry : section) {
    const std::string key = entry.first.Scalar();
    const std::string field = "controller." + key;
    const YAML::Node& value = entry.second;
    if (key == "type") continue;
    if (type == "fstsmc") {
      FstsmcGains& g = out->fstsmc;
      if (key == "m") g.m = ParseNumber(value, field);
      else if (key == "C") g.C = ParseVector6(value, field);
      else if (key == "K1") g.K1 = ParseVector6(value, field);
      else if (key == "K2") g.K2 = ParseVector6(value, field);
      else if (key == "K3") g.K3 = ParseVector6(value, field);
      else if (key == "K4") g.K4 = ParseVector6(value, field);
      else if (key == "vf_dot_mode") g.vf_dot_mode = ParseVfDotMode(value, field);
      else g.vf_dot_filter_time_constant = ParseNumber(value, field);
    } else if (type == "stismc") {
      StismcGains& g = out->stismc;
      if (key == "variant") g.variant = ParseVariant(value, field);
      else if (key == "lambda") g.lambda = ParseVector6(value, field);
      else if (key == "C") g.C = ParseVector6(value, field);
      else if (key == "k1") g.k1 = ParseVector6(value, field);
      else if (key == "k2") g.k2 = ParseVector6(value, field);
      else if (key == "vf_dot_mode") g.vf_dot_mode = ParseVfDotMode(value, field);
      else g.vf_dot_filter_time_constant = ParseNumber(value, field);
    } else {
      PidGains& g = out->pid;
      if (key == "kp") g.kp = ParseVector6(value, field);
      else if (key == "ki") g.ki = ParseVector6(value, field);
      else g.kd = ParseVector6(value, field);
    }
  }
  if (type == "fstsmc") out->fstsmc.Validate();
  else if (type == "stismc") out->stismc.Validate();
  else out->pid.Validate();
}

void ParseObserver(const YAML::Node& section, GainsFile* out) {
  const std::string type = ReadSectionType(section, "observer", {"eshsmo", "ffteso", "none"}, ObserverKeys);
  out->observer_type = type;
  out->observer_given = true;
  for (const auto& entry : section) {
    const std::string key = entry.first.Scalar();
    const std::string field = "observer." + key;
    const YAML::Node& value = entry.second;
    if (key == "type") continue;
    if (type == "eshsmo") {
      EshsmoGains& g = out->eshsmo;
      if (key == "l1") g.l1 = ParseNumber(value, field);
      else if (key == "l2") g.l2 = ParseNumber(value, field);
      else if (key == "beta1") g.beta1 = ParseNumber(value, field);
      else if (key == "beta2") g.beta2 = ParseNumber(value, field);
      else g.beta3 = ParseNumber(value, field);
    } else {
      FftesoGains& g = out->ffteso;
      if (key == "lambda1") g.lambda1 = ParseNumber(value, field);
      else if (key == "lambda2") g.lambda2 = ParseNumber(value, field);
      else if (key == "k1") g.k1 = ParseNumber(value, field);
      else if (key == "k2") g.k2 = ParseNumber(value, field);
      else g.alpha = ParseNumber(value, field);
    }
  }
  if (type == "eshsmo") out->eshsmo.Validate();
  else if (type == "ffteso") out->ffteso.Validate();
}

// ------------------------------------------------------------------------------------------------- writing helpers

void EmitNumber(YAML::Emitter& e, const char* key, double value) {
  e << YAML::Key << key << YAML::Value << FormatValue(value);
}

void EmitVector(YAML::Emitter& e, const char* key, const Vector6& v) {
  e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < kDof; ++i) e << FormatValue(v[i]);
  e << YAML::EndSeq;
}

const char* ToWord(VfDotMode mode) {
  switch (mode) {
    case VfDotMode::kLiteral: return "literal";
    case VfDotMode::kFiltered: return "filtered";
    case VfDotMode::kOmit: return "omit";
  }
  return "filtered";
}

const char* ToWord(StismcGains::Variant variant) {
  switch (variant) {
    case StismcGains::Variant::kIsm: return "ism";
    case StismcGains::Variant::kReaching: return "reaching";
    case StismcGains::Variant::kPaperLike: return "paper_like";
  }
  return "ism";
}

}  // namespace

GainsFile ParseGainsYaml(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& ex) {
    throw InputError("gains", "YAML syntax error at line " + std::to_string(ex.mark.line + 1) + ", column " +
                                  std::to_string(ex.mark.column + 1) + " (" + ex.msg + ")",
                     "a YAML mapping with the keys controller, observer");
  }
  GainsFile out;
  if (root.IsNull()) return out;  // an empty file: every default
  if (!root.IsMap()) throw InputError("gains", Describe(root), "a YAML mapping with the keys controller, observer");
  std::set<std::string> seen;
  for (const auto& entry : root) {
    const std::string key = KeyText(entry.first, "gains");
    if (!seen.insert(key).second) throw InputError(key, Describe(entry.second), "each key at most once");
    if (key == "controller") {
      ParseController(entry.second, &out);
    } else if (key == "observer") {
      ParseObserver(entry.second, &out);
    } else {
      throw InputError(key, Describe(entry.second), "unknown key; allowed at the top level: controller, observer");
    }
  }
  return out;
}

GainsFile LoadGainsYaml(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError("gains file", path, "a readable YAML file");
  std::ostringstream buffer;
  buffer << file.rdbuf();
  if (file.bad()) throw InputError("gains file", path, "a readable YAML file");
  return ParseGainsYaml(buffer.str());
}

std::string GainsToYaml(const GainsFile& gains) {
  if (gains.controller_type != "fstsmc" && gains.controller_type != "stismc" && gains.controller_type != "pid") {
    throw InputError("controller.type", gains.controller_type, "one of fstsmc, stismc, pid");
  }
  if (gains.observer_type != "eshsmo" && gains.observer_type != "ffteso" && gains.observer_type != "none") {
    throw InputError("observer.type", gains.observer_type, "one of eshsmo, ffteso, none");
  }
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "controller" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "type" << YAML::Value << gains.controller_type;
  if (gains.controller_type == "fstsmc") {
    const FstsmcGains& g = gains.fstsmc;
    EmitNumber(e, "m", g.m);
    EmitVector(e, "C", g.C);
    EmitVector(e, "K1", g.K1);
    EmitVector(e, "K2", g.K2);
    EmitVector(e, "K3", g.K3);
    EmitVector(e, "K4", g.K4);
    e << YAML::Key << "vf_dot_mode" << YAML::Value << ToWord(g.vf_dot_mode);
    EmitNumber(e, "vf_dot_filter_time_constant", g.vf_dot_filter_time_constant);
  } else if (gains.controller_type == "stismc") {
    const StismcGains& g = gains.stismc;
    e << YAML::Key << "variant" << YAML::Value << ToWord(g.variant);
    EmitVector(e, "lambda", g.lambda);
    EmitVector(e, "C", g.C);
    EmitVector(e, "k1", g.k1);
    EmitVector(e, "k2", g.k2);
    e << YAML::Key << "vf_dot_mode" << YAML::Value << ToWord(g.vf_dot_mode);
    EmitNumber(e, "vf_dot_filter_time_constant", g.vf_dot_filter_time_constant);
  } else if (gains.controller_type == "pid") {
    EmitVector(e, "kp", gains.pid.kp);
    EmitVector(e, "ki", gains.pid.ki);
    EmitVector(e, "kd", gains.pid.kd);
  }
  e << YAML::EndMap;
  e << YAML::Key << "observer" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "type" << YAML::Value << gains.observer_type;
  if (gains.observer_type == "eshsmo") {
    EmitNumber(e, "l1", gains.eshsmo.l1);
    EmitNumber(e, "l2", gains.eshsmo.l2);
    EmitNumber(e, "beta1", gains.eshsmo.beta1);
    EmitNumber(e, "beta2", gains.eshsmo.beta2);
    EmitNumber(e, "beta3", gains.eshsmo.beta3);
  } else if (gains.observer_type == "ffteso") {
    EmitNumber(e, "lambda1", gains.ffteso.lambda1);
    EmitNumber(e, "lambda2", gains.ffteso.lambda2);
    EmitNumber(e, "k1", gains.ffteso.k1);
    EmitNumber(e, "k2", gains.ffteso.k2);
    EmitNumber(e, "alpha", gains.ffteso.alpha);
  }
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace uuvsmc::io
