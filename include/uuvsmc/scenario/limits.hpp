/// @file
/// The numeric limits of a scenario's settings: one table, used by Scenario::Validate, by the scenario YAML parser
/// and by the CLI options that override them (`--dt`, `--t-end`, `--observer-substeps`), so a value is allowed
/// in a file exactly when it is allowed on the command line (docs/scenarios.md "Limits").
#pragma once

namespace uuvsmc::scenario::limits {

/// The control period dt, in s: [kDtMin, kDtMax].
inline constexpr double kDtMin = 1e-6;
inline constexpr double kDtMax = 1.0;
inline constexpr const char* kDtAllowed = "a control period in [1e-6, 1] s";

/// The horizon t_end, in s: (0, kTEndMax], and at least one control period.
inline constexpr double kTEndMax = 1e5;
inline constexpr const char* kTEndAllowed = "a horizon in (0, 1e5] s";

/// Observer steps per control period: an integer in [kObserverSubstepsMin, kObserverSubstepsMax].
inline constexpr int kObserverSubstepsMin = 1;
inline constexpr int kObserverSubstepsMax = 10000;
inline constexpr const char* kObserverSubstepsAllowed = "an integer in [1, 10000]";

/// The initial and reference pitch: |θ| < kMaxPitchDeg degrees (ZYX Euler angles are singular at ±90°). A YAML
/// file compares the value in the unit it is written in (degrees: |θ| < 89 exactly; radians: |θ| < DegToRad(89)),
/// before any conversion.
inline constexpr double kMaxPitchDeg = 89.0;

}  // namespace uuvsmc::scenario::limits
