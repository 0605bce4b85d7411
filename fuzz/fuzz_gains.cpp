// libFuzzer target: the gains parser, io::ParseGainsYaml, on arbitrary text. Oracle (oracle.hpp): the text parses
// or raises InputError; a text that parses is written back (io::GainsToYaml) and parsed again, and the round trip
// must be exact: the same kinds and sections, and the same YAML text again (numbers are written in shortest
// round-trip form, so equal text means bit-equal gains).
#include <cstddef>
#include <cstdint>
#include <string>

#include "oracle.hpp"
#include "uuvsmc/io/gains_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using uuvsmc::fuzz::Finding;
  const std::string text(reinterpret_cast<const char*>(data), size);
  uuvsmc::io::GainsFile parsed;
  if (!uuvsmc::fuzz::ParsesOrInputError("gains", [&] { parsed = uuvsmc::io::ParseGainsYaml(text); })) return 0;

  std::string written;
  uuvsmc::io::GainsFile back;
  if (!uuvsmc::fuzz::ParsesOrInputError("gains round trip", [&] {
        written = uuvsmc::io::GainsToYaml(parsed);
        back = uuvsmc::io::ParseGainsYaml(written);
      })) {
    Finding("gains: accepted gains whose written form is rejected:\n" + written);
  }
  // Sections compare by what is written (registry::GainSet): a file with neither section reads as the defaults,
  // written back with both sections.
  if (back.controller_type != parsed.controller_type || back.observer_type != parsed.observer_type ||
      back.WritesController() != parsed.WritesController() || back.WritesObserver() != parsed.WritesObserver()) {
    Finding("gains: the round trip changed the kinds or sections:\n" + written);
  }
  const std::string rewritten = uuvsmc::io::GainsToYaml(back);
  if (rewritten != written) Finding("gains: the round trip changed the gains:\n" + written + "\nvs\n" + rewritten);
  return 0;
}
