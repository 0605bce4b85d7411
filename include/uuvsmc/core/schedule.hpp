/// @file
/// An open-loop schedule: a body wrench τ(t) (6 values, N and N·m) or thruster commands u(t) (n values, N) given
/// as a constant, zero-order-hold steps or a linearly interpolated table (docs/scenarios.md "Open-loop runs"). A
/// value type below `scenario` and `control`: the scenario holds it, the open-loop controller (control/open_loop.hpp)
/// plays it back. Evaluation is noexcept and allocation-free (the rows are built before the run).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "uuvsmc/core/types.hpp"

namespace uuvsmc::signals {

/// One schedule of wrenches or thruster commands.
struct Schedule {
  enum class Target { kWrench, kThrusters };
  enum class Form { kConstant, kSteps, kTable };

  Target target{Target::kWrench};
  Form form{Form::kConstant};
  /// Row times, s: {0} for a constant; strictly increasing from 0 for steps; strictly increasing for a table.
  std::vector<double> times;
  /// One value per row, each of width() entries (6 for a wrench).
  std::vector<ThrusterVector> values;
  /// The key the values were given under, for messages (e.g. "open_loop.thrusters.constant").
  std::string field;
  /// The table file as the scenario wrote it (form kTable), for the record.
  std::string table_file;

  /// Entries per value: 6 for a wrench, the thruster count for thrusters (0 when empty).
  [[nodiscard]] int width() const noexcept { return values.empty() ? 0 : static_cast<int>(values.front().size()); }
  /// "wrench" or "thrusters".
  [[nodiscard]] const char* target_word() const noexcept;
  /// "constant", "steps" or "table".
  [[nodiscard]] const char* form_word() const noexcept;

  /// The value at t ≥ 0 into *out: steps and constant hold row i on [t_i, t_{i+1}) (zero-order hold); a table
  /// interpolates linearly between rows and holds its first row before t_0 and its last after the last time.
  /// *index is a moving cursor (start it at 0; t non-decreasing between calls keeps each lookup O(1) amortised).
  void Evaluate(double t, std::size_t* index, ThrusterVector* out) const noexcept;

  /// @throws InputError naming `field` (or `field` + "[i].t" / "[i].value") for no rows, rows of different or
  ///   wrong width (a wrench has 6), a width above kMaxThrusters, non-finite values or times, or times not
  ///   strictly increasing (steps and constant start at 0).
  void Validate() const;

  /// The schedule as one YAML flow mapping, the `open_loop` key of a scenario (a table names its file).
  [[nodiscard]] std::string ToYaml() const;
};

}  // namespace uuvsmc::signals
