// `uuvsmc show KIND [NAME]`: complete, loadable YAML templates on stdout (docs/scenarios.md "Templates",
// docs/vehicles.md).
#pragma once

#include <ostream>
#include <string>

namespace uuvsmc::cli {

/// Raw option text of `uuvsmc show`; validated in RunShowCommand.
struct ShowArgs {
  std::string kind;        // scenario | gains | vehicle
  std::string name;        // the built-in scenario or vehicle (or a YAML file of one) for `show scenario|vehicle`
  std::string controller;  // `show gains`: default fstsmc
  std::string observer;    // `show gains`: default eshsmo
};

/// `show scenario NAME`: io::ScenarioToYaml of the built-in scenario NAME (or of a scenario file, resolved);
/// `show gains [--controller C] [--observer O]`: io::GainsToYaml of the default (paper's) gains of C and O;
/// `show vehicle NAME`: io::VehicleToYaml of the built-in vehicle NAME (or of a vehicle file).
/// @throws InputError naming KIND, NAME, --controller or --observer.
int RunShowCommand(const ShowArgs& args, std::ostream& out);

}  // namespace uuvsmc::cli
