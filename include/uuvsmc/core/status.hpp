/// @file
/// Errors and statuses. Three tiers:
///  - InputError (an exception) for bad configuration: thrown at construction or load time, never in a step;
///    it names the field, the value and what is allowed, and the CLI turns it into exit code 2;
///  - StepStatus, a plain enum returned by the noexcept hot-path functions;
///  - RunStatus, the outcome of a whole simulation, with the time and the state where it stopped.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace uuvsmc {

/// Bad user input: a field, the value given, and what is allowed. what() is a single line.
class InputError : public std::invalid_argument {
 public:
  InputError(std::string field, std::string value, std::string allowed)
      : std::invalid_argument(field + " = " + value + ": " + allowed),
        field_(std::move(field)),
        value_(std::move(value)),
        allowed_(std::move(allowed)) {}

  [[nodiscard]] const std::string& field() const noexcept { return field_; }
  [[nodiscard]] const std::string& value() const noexcept { return value_; }
  [[nodiscard]] const std::string& allowed() const noexcept { return allowed_; }

 private:
  std::string field_;
  std::string value_;
  std::string allowed_;
};

/// Outcome of a hot-path evaluation (kinematics, control law, observer step). Never thrown.
enum class StepStatus {
  kOk = 0,
  /// |cos θ| fell below the singularity threshold: T(Θ), J(η)⁻¹'s use in control and J̇ carry 1/cos θ.
  kEulerSingularity,
  /// A non-finite value appeared in an input or an output.
  kNonFinite,
};

[[nodiscard]] constexpr const char* ToString(StepStatus s) noexcept {
  switch (s) {
    case StepStatus::kOk: return "ok";
    case StepStatus::kEulerSingularity: return "euler_singularity";
    case StepStatus::kNonFinite: return "non_finite";
  }
  return "unknown";
}

}  // namespace uuvsmc
