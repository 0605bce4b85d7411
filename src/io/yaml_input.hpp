// Rules shared by every YAML input file (gains, scenario): one document, plain scalar keys, each key at most once
// in every mapping at every depth (docs/architecture.md "Resource limits", docs/scenarios.md).
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "uuvsmc/core/status.hpp"

namespace uuvsmc::io::detail {

/// The one document of a YAML stream (a null node for an empty stream). @throws InputError (field, "a second YAML
/// document at line N", allowed) for a stream of more than one document.
inline YAML::Node OneDocument(const std::vector<YAML::Node>& documents, const std::string& field,
                              const std::string& allowed) {
  if (documents.empty()) return YAML::Node();
  if (documents.size() > 1) {
    throw InputError(field, "a second YAML document at line " + std::to_string(documents[1].Mark().line + 1),
                     allowed + " (one YAML document, no second ---)");
  }
  return documents.front();
}

/// The text of a mapping key. @throws InputError (path, the key, "keys must be plain names") for a key that is a
/// list, a mapping or null.
inline std::string KeyText(const YAML::Node& key, const std::string& path,
                           const std::function<std::string(const YAML::Node&)>& describe) {
  if (!key.IsScalar()) throw InputError(path.empty() ? "(top level)" : path, describe(key) + " (a key)",
                                        "keys must be plain names");
  return key.Scalar();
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
