#include "uuvsmc/io/gains_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/registry/fields.hpp"
#include "uuvsmc/io/read_file.hpp"
#include "uuvsmc/registry/registry.hpp"
#include "assumptions_node.hpp"
#include "yaml_input.hpp"

namespace uuvsmc::io {
namespace {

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

/// Checks the section is a mapping with a `type` among the kinds and no key outside the kind's field table;
/// returns the kind.
const registry::GainsKind& ReadSectionType(const YAML::Node& section, const std::string& name,
                                           std::span<const registry::GainsKind> kinds) {
  std::vector<std::string> types;
  for (const registry::GainsKind& kind : kinds) types.emplace_back(kind.name);
  if (!section.IsMap()) throw InputError(name, Describe(section), "a mapping with a type key");
  const YAML::Node type_node = section["type"];
  if (!type_node.IsDefined()) throw InputError(name + ".type", "(missing)", "one of " + JoinKeys(types));
  const std::string type = ParseWord(type_node, name + ".type", types);
  const registry::GainsKind* kind = nullptr;
  for (const registry::GainsKind& k : kinds) kind = k.name == type ? &k : kind;
  std::vector<std::string> allowed;
  for (const registry::GainField& f : kind->fields) allowed.emplace_back(f.key);
  for (const auto& entry : section) {  // keys: plain and unique (detail::RejectDuplicateKeys, ParseGainsYaml)
    const std::string key = entry.first.Scalar();
    const std::string field = name + "." + key;
    bool known = key == "type";
    for (const auto& allowed_key : allowed) known = known || key == allowed_key;
    if (!known) {
      throw InputError(field, Describe(entry.second),
                       "unknown key; allowed for type " + type + ": type, " + JoinKeys(allowed));
    }
  }
  return *kind;
}

/// Reads one field of the kind's table from `value` into `out`.
void ParseField(const registry::GainField& f, const YAML::Node& value, const std::string& field,
                registry::GainSet* out) {
  switch (f.shape) {
    case registry::FieldShape::kScalar: f.set_scalar(*out, ParseNumber(value, field)); break;
    case registry::FieldShape::kPerDof: f.set_per_dof(*out, ParseVector6(value, field)); break;
    case registry::FieldShape::kEnum: {
      const std::vector<std::string> words(f.choices.begin(), f.choices.end());
      const std::string word = ParseWord(value, field, words);
      for (std::size_t i = 0; i < words.size(); ++i) {
        if (words[i] == word) f.set_choice(*out, i);
      }
      break;
    }
  }
}

/// Reads a `controller` or `observer` section into `out`, then validates the selected kind's gains; returns
/// the kind.
const registry::GainsKind& ParseSection(const YAML::Node& section, const std::string& name,
                                        std::span<const registry::GainsKind> kinds, registry::GainSet* out) {
  const registry::GainsKind& kind = ReadSectionType(section, name, kinds);
  for (const auto& entry : section) {
    const std::string key = entry.first.Scalar();
    if (key == "type") continue;
    for (const registry::GainField& f : kind.fields) {
      if (f.key == key) ParseField(f, entry.second, name + "." + key, out);
    }
  }
  kind.validate(*out);
  return kind;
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

/// Writes one section: `type` and every field of the kind's table, in table order.
void EmitSection(YAML::Emitter& e, const char* name, const registry::GainsKind& kind, const GainsFile& gains) {
  e << YAML::Key << name << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "type" << YAML::Value << std::string(kind.name);
  for (const registry::GainField& f : kind.fields) {
    const std::string key(f.key);
    switch (f.shape) {
      case registry::FieldShape::kScalar: EmitNumber(e, key.c_str(), f.get_scalar(gains)); break;
      case registry::FieldShape::kPerDof: EmitVector(e, key.c_str(), f.get_per_dof(gains)); break;
      case registry::FieldShape::kEnum:
        e << YAML::Key << key << YAML::Value << std::string(f.choices[f.get_choice(gains)]);
        break;
    }
  }
  e << YAML::EndMap;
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
GainsFile ParseGainsYamlLines(const std::string& text) {
  constexpr const char* kAllowed = "a YAML mapping with the keys controller, observer";
  YAML::Node root;
  try {
    root = detail::LoadOneDocument(text, "gains", kAllowed);
  } catch (const YAML::Exception& ex) {
    throw InputError("gains", "YAML syntax error at line " + std::to_string(ex.mark.line + 1) + ", column " +
                                  std::to_string(ex.mark.column + 1) + " (" + ex.msg + ")",
                     kAllowed);
  }
  GainsFile out;
  if (!root.IsMap()) throw InputError("gains", Describe(root), kAllowed);
  detail::RejectDuplicateKeys(root, "", Describe);  // the rule of every YAML input (scenario files too)
  for (const auto& entry : root) {
    const std::string key = entry.first.Scalar();
    if (key == "controller") {
      out.controller_type = ParseSection(entry.second, "controller", registry::Controllers(), &out).name;
      out.controller_given = true;
    } else if (key == "observer") {
      out.observer_type = ParseSection(entry.second, "observer", registry::Observers(), &out).name;
      out.observer_given = true;
    } else if (key == "assumptions") {
      // certify mode's assumptions (io/assumptions_yaml.hpp): validated here, read by `verify`.
      (void)detail::ReadAssumptionsNode(entry.second, "assumptions", "gains");
    } else {
      throw InputError(key, Describe(entry.second),
                       "unknown key; allowed at the top level: controller, observer, assumptions");
    }
  }
  return out;
}

}  // namespace

GainsFile ParseGainsYaml(const std::string& text) {
  // yaml-cpp 0.7 reads past what it decoded on text that is not UTF-8 (found by fuzz_gains under ASan, whose
  // allocator fills new memory: a loop without end), so such text never reaches it.
  if (!IsValidUtf8(text)) throw InputError("gains", "text with bytes that are not UTF-8", "YAML text in UTF-8");
  try {
    return ParseGainsYamlLines(text);
  } catch (const InputError& e) {
    throw InputError(OnOneLine(e.field()), OnOneLine(e.value()), OnOneLine(e.allowed()));
  }
}

GainsFile LoadGainsYaml(const std::string& path, const std::string& field) {
  return ParseGainsYaml(ReadInputFile(path, field, "YAML gains file"));
}

std::string GainsToYaml(const GainsFile& gains) {
  const registry::GainsKind* controller = registry::FindController(gains.controller_type);
  if (controller == nullptr) {
    throw InputError("controller.type", gains.controller_type,
                     "one of " + registry::Names(registry::Controllers(), ", "));
  }
  const registry::GainsKind* observer = registry::FindObserver(gains.observer_type);
  if (observer == nullptr) {
    throw InputError("observer.type", gains.observer_type, "one of " + registry::Names(registry::Observers(), ", "));
  }
  YAML::Emitter e;
  e << YAML::BeginMap;
  if (gains.WritesController()) EmitSection(e, "controller", *controller, gains);
  if (gains.WritesObserver()) EmitSection(e, "observer", *observer, gains);
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace uuvsmc::io
