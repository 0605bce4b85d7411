// The `assumptions` mapping of an --assume file, a gains file or a scenario file, read from its YAML node (shared by
// io/assumptions_yaml.cpp and the gains and scenario parsers, which validate their section with it).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "uuvsmc/io/assumptions_yaml.hpp"

namespace uuvsmc::io::detail {

/// Reads the mapping `node`; `path` prefixes the keys in messages ("" for an --assume file, "assumptions" in a gains
/// or scenario file; `source` names the whole document when it is not a mapping).
/// @throws InputError as ParseAssumptionsYaml.
[[nodiscard]] AssumptionsInput ReadAssumptionsNode(const YAML::Node& node, const std::string& path,
                                                   const std::string& source);

}  // namespace uuvsmc::io::detail
