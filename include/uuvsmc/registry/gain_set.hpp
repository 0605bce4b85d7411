/// @file
/// The gains value type: the selected controller and observer kinds (registry/registry.hpp) and the gains of
/// every built-in kind, with a record of which sections a gains file gave. io/gains_yaml.hpp reads and writes it.
#pragma once

#include <memory>
#include <string>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/schedule.hpp"
#include "uuvsmc/observer/gains.hpp"

namespace uuvsmc::registry {

/// Everything a gains file can set. Only the gains of the selected kinds are read from or written to a file;
/// the others keep their defaults (the paper's values).
///
/// Sections: `controller_given` / `observer_given` say which sections a parsed file had. Written back
/// (io::GainsToYaml), a set with only `controller_given` has no observer section ("no observer": a reader keeps
/// its own observer), one with only `observer_given` has no controller section, and one with neither flag (a set
/// built in code) has both sections.
struct GainSet {
  std::string controller_type{"fstsmc"};  ///< a controller kind: fstsmc | stismc | pid | open_loop
  control::FstsmcGains fstsmc;
  control::StismcGains stismc;
  control::PidGains pid;
  std::string observer_type{"eshsmo"};  ///< an observer kind: eshsmo | ffteso | none
  observer::EshsmoGains eshsmo;
  observer::FftesoGains ffteso;
  /// The schedule the open_loop controller plays back (no gains file holds one: registry::RunClosedLoop takes the
  /// scenario's `open_loop` when this is empty).
  std::shared_ptr<const signals::Schedule> open_loop;
  bool controller_given{false};  ///< the file had a `controller` section
  bool observer_given{false};    ///< the file had an `observer` section

  /// Whether io::GainsToYaml writes the controller (observer) section: given, or neither section given.
  [[nodiscard]] bool WritesController() const noexcept { return controller_given || !observer_given; }
  [[nodiscard]] bool WritesObserver() const noexcept { return observer_given || !controller_given; }
};

}  // namespace uuvsmc::registry
