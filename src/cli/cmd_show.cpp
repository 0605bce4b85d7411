#include "cli/cmd_show.hpp"

#include <filesystem>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"
#include "uuvsmc/io/vehicle_yaml.hpp"
#include "uuvsmc/registry/registry.hpp"
#include "uuvsmc/scenario/scenario.hpp"

namespace uuvsmc::cli {

int RunShowCommand(const ShowArgs& args, std::ostream& out) {
  if (args.kind == "scenario") {
    if (!args.controller.empty() || !args.observer.empty()) {
      throw InputError(!args.controller.empty() ? "--controller" : "--observer",
                       !args.controller.empty() ? args.controller : args.observer, "an option of show gains only");
    }
    if (args.name.empty()) {
      throw InputError("NAME", "(missing)", "a built-in scenario name (see uuvsmc scenarios) or a YAML file");
    }
    const std::filesystem::path path(args.name);
    const scenario::Scenario s = path.extension() == ".yaml" || path.extension() == ".yml"
                                     ? io::LoadScenarioYaml(path, "NAME")
                                     : scenario::FindBuiltinScenario(args.name);
    out << io::ScenarioToYaml(s);
    return 0;
  }
  if (args.kind == "gains") {
    if (!args.name.empty()) {
      throw InputError("NAME", args.name, "nothing after show gains (use --controller, --observer)");
    }
    registry::GainSet gains;  // the defaults: the paper's gains
    if (!args.controller.empty()) {
      if (registry::FindController(args.controller) == nullptr) {
        throw InputError("--controller", args.controller, "one of " + registry::Names(registry::Controllers(), ", "));
      }
      gains.controller_type = args.controller;
    }
    if (!args.observer.empty()) {
      if (registry::FindObserver(args.observer) == nullptr) {
        throw InputError("--observer", args.observer, "one of " + registry::Names(registry::Observers(), ", "));
      }
      gains.observer_type = args.observer;
    }
    out << "# uuvsmc gains (docs/architecture.md \"Gains file\"); the default values (the paper's)\n";
    out << io::GainsToYaml(gains);
    return 0;
  }
  if (args.kind == "vehicle") {
    if (!args.controller.empty() || !args.observer.empty()) {
      throw InputError(!args.controller.empty() ? "--controller" : "--observer",
                       !args.controller.empty() ? args.controller : args.observer, "an option of show gains only");
    }
    if (args.name.empty()) {
      throw InputError("NAME", "(missing)", "a built-in vehicle name (see uuvsmc vehicles) or a vehicle YAML file");
    }
    out << io::VehicleToYaml(io::ResolveVehicle(args.name, "NAME").vehicle);
    return 0;
  }
  throw InputError("KIND", args.kind, "scenario, gains or vehicle");
}

}  // namespace uuvsmc::cli
