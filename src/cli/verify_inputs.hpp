// The inputs both modes of `uuvsmc verify` read (cmd_verify.cpp: audit; cmd_certify.cpp: certify).
#pragma once

#include <filesystem>
#include <string>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/scenario/scenario.hpp"

namespace uuvsmc::cli::verify_inputs {

inline bool IsYamlFile(const std::string& name) {
  const std::filesystem::path path(name);
  return path.extension() == ".yaml" || path.extension() == ".yml";
}

/// `--scenario NAME|FILE`: a .yaml/.yml file, else a built-in scenario (an unknown name names the flag).
inline scenario::Scenario LoadScenarioArgument(const std::string& name_or_file) {
  if (IsYamlFile(name_or_file)) return io::LoadScenarioYaml(name_or_file, "--scenario");
  try {
    return scenario::FindBuiltinScenario(name_or_file);
  } catch (const InputError& e) {
    throw InputError("--scenario", name_or_file, e.allowed());  // the flag the user wrote
  }
}

/// What both modes read: the gains and whether an observer runs.
struct GainsInput {
  control::FstsmcGains controller;
  observer::EshsmoGains observer;
  bool measured_state{false};  ///< no observer section, or observer none: Theorem 2 only
  std::string source{"the paper's gains (Sec. 5.2–5.3; docs/equations.md §5.2, §6.1)"};
};

inline GainsInput LoadGains(const std::string& path) {
  GainsInput g;
  if (path.empty()) return g;
  const io::GainsFile file = io::LoadGainsYaml(path, "--gains");
  if (file.controller_type != "fstsmc") {
    throw InputError("controller.type", file.controller_type, "verify checks the FSTSMC proof: fstsmc");
  }
  g.measured_state = !file.observer_given || file.observer_type == "none";
  if (!g.measured_state && file.observer_type != "eshsmo") {
    throw InputError("observer.type", file.observer_type,
                     "verify checks the ESHSMO proof: eshsmo (or none / no observer section: Theorem 2 only)");
  }
  g.controller = file.fstsmc;
  g.observer = file.eshsmo;
  g.source = "gains from " + path;
  return g;
}

}  // namespace uuvsmc::cli::verify_inputs
