// libFuzzer target: the scenario parser, io::ParseScenarioYaml, on arbitrary text. Oracle (oracle.hpp): the text
// parses or raises InputError; a scenario that parses has passed Scenario::Validate(), so its horizon and period
// are finite and positive and its pitch is inside the |theta| < 89 deg rule (re-checked here).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "oracle.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using uuvsmc::fuzz::Finding;
  const std::string text(reinterpret_cast<const char*>(data), size);
  uuvsmc::scenario::Scenario s;
  if (!uuvsmc::fuzz::ParsesOrInputError("scenario",
                                        [&] { s = uuvsmc::io::ParseScenarioYaml(text, "scenario file"); })) {
    return 0;
  }
  if (!(std::isfinite(s.dt) && s.dt > 0.0 && std::isfinite(s.t_end) && s.t_end > 0.0)) {
    Finding("scenario: accepted a non-positive or non-finite dt or t_end");
  }
  if (!(std::fabs(s.eta0[4]) < uuvsmc::DegToRad(89.0))) Finding("scenario: accepted |theta(0)| >= 89 deg");
  return 0;
}
