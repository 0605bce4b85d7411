// Rules shared by every YAML input file (gains, scenario): one document, plain scalar keys, each key at most once
// in every mapping at every depth (docs/architecture.md "Resource limits", docs/scenarios.md).
#pragma once

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "uuvsmc/core/status.hpp"

namespace uuvsmc::io::detail {

/// Records where the second document of a stream starts: the mark of its first node (as YAML::Node::Mark()).
class SecondDocumentMark : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& /*mark*/) override { ++documents_; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t /*anchor*/) override { Node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t /*anchor*/) override { Node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                const std::string& /*value*/) override {
    Node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                       YAML::EmitterStyle::value /*style*/) override {
    Node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                  YAML::EmitterStyle::value /*style*/) override {
    Node(mark);
  }
  void OnMapEnd() override {}
  [[nodiscard]] const YAML::Mark& mark() const noexcept { return mark_; }

 private:
  void Node(const YAML::Mark& mark) {
    if (documents_ == 2 && !seen_) {
      mark_ = mark;
      seen_ = true;
    }
  }
  int documents_{0};
  bool seen_{false};
  YAML::Mark mark_;
};

/// The one document of the YAML text (a null node for an empty stream). yaml-cpp 0.7's LoadAll can loop without
/// end on some malformed streams (found by fuzz_gains: ", er: [1, 2\n&"), so the text is parsed with Load and at
/// most two documents are read to find a second one. @throws YAML::Exception for a syntax error, InputError
/// (field, "a second YAML document at line N", allowed) for a stream of more than one document.
inline YAML::Node LoadOneDocument(const std::string& text, const std::string& field, const std::string& allowed) {
  YAML::Node first = YAML::Load(text);
  std::istringstream in(text);
  YAML::Parser parser(in);
  SecondDocumentMark marks;
  if (parser.HandleNextDocument(marks) && parser.HandleNextDocument(marks)) {
    throw InputError(field, "a second YAML document at line " + std::to_string(marks.mark().line + 1),
                     allowed + " (one YAML document, no second ---)");
  }
  return first;
}

/// The text of a mapping key. @throws InputError (path, the key, "keys must be plain names") for a key that is a
/// list, a mapping or null.
inline std::string KeyText(const YAML::Node& key, const std::string& path,
                           const std::function<std::string(const YAML::Node&)>& describe) {
  if (!key.IsScalar()) throw InputError(path.empty() ? "(top level)" : path, describe(key) + " (a key)",
                                        "keys must be plain names");
  return key.Scalar();
}

/// A node in a few words for a message: a scalar as written, "a list of N", "a mapping" or "null" (the scenario and
/// vehicle files' convention).
inline std::string DescribeShape(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  if (node.IsMap()) return "a mapping";
  return "null";
}

/// @throws InputError (path.key, "(unknown key)", "one of …") for a key of `map` not in `allowed` (path "" names the
/// top level: the key alone), or KeyText's error for a key that is not a plain name.
inline void RejectUnknownKeys(const YAML::Node& map, const std::string& path, const std::set<std::string>& allowed) {
  for (const auto& kv : map) {
    const std::string key = KeyText(kv.first, path, DescribeShape);
    if (!allowed.contains(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(path.empty() ? key : path + "." + key, "(unknown key)", "one of " + list);
    }
  }
}

/// A finite number. @throws InputError (field, the value, "a number" / "a finite number").
inline double ReadDouble(const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) throw InputError(field, DescribeShape(node), "a number");
  try {
    const double v = node.as<double>();
    if (!std::isfinite(v)) throw InputError(field, node.Scalar(), "a finite number");
    return v;
  } catch (const YAML::Exception&) {
    throw InputError(field, node.Scalar(), "a number");
  }
}

/// A scalar as text. @throws InputError (field, the node, "a string") for a list, a mapping or null.
inline std::string ReadString(const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) throw InputError(field, DescribeShape(node), "a string");
  RequireUtf8(field, node.Scalar());
  return node.Scalar();
}

/// Walks `node` (its mappings and lists, at every depth) and throws InputError (path.key, the value, "each key at
/// most once") for the second occurrence of a key in one mapping, or KeyText's error for a non-scalar key.
/// `path` is the node's own name ("" for the top level); list entries are named path[i].
inline void RejectDuplicateKeys(const YAML::Node& node, const std::string& path,
                                const std::function<std::string(const YAML::Node&)>& describe) {
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& entry : node) {
      const std::string key = KeyText(entry.first, path, describe);
      const std::string field = path.empty() ? key : path + "." + key;
      if (!seen.insert(key).second) throw InputError(field, describe(entry.second), "each key at most once");
      RejectDuplicateKeys(entry.second, field, describe);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      RejectDuplicateKeys(node[i], path + "[" + std::to_string(i) + "]", describe);
    }
  }
}

}  // namespace uuvsmc::io::detail
