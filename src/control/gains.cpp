#include "uuvsmc/control/gains.hpp"

#include <cmath>
#include <string>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"

namespace uuvsmc::control {
namespace {

constexpr const char* kPositive = "a finite number > 0";

void RequirePositive(const std::string& field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) throw InputError(field, FormatValue(value), kPositive);
}

/// Every entry of a diagonal gain must be finite and positive; the field names the entry, e.g. "controller.K2[3]".
void RequirePositiveDiagonal(const std::string& field, const Vector6& diagonal) {
  for (int i = 0; i < kDof; ++i) {
    if (!(std::isfinite(diagonal[i]) && diagonal[i] > 0.0)) {
      throw InputError(field + "[" + std::to_string(i) + "]", FormatValue(diagonal[i]),
                       std::string(kPositive) + " (entry " + std::to_string(i) + " is DOF " + kDofNames[i] + ")");
    }
  }
}

void RequireMode(const std::string& field, VfDotMode mode) {
  if (mode != VfDotMode::kLiteral && mode != VfDotMode::kFiltered && mode != VfDotMode::kOmit) {
    throw InputError(field, std::to_string(static_cast<int>(mode)), "one of literal, filtered, omit");
  }
}

}  // namespace

void FstsmcGains::Validate() const {
  // m > 2 makes (m − 2)/m > 0, so the integral term of (41) holds no sign function [docs/equations.md §6.1].
  if (!(std::isfinite(m) && m > 2.0)) {
    throw InputError("controller.m", FormatValue(m), "a finite number > 2 (the exponents are (m-1)/m, (m-2)/m)");
  }
  RequirePositiveDiagonal("controller.C", C);
  RequirePositiveDiagonal("controller.K1", K1);
  RequirePositiveDiagonal("controller.K2", K2);
  RequirePositiveDiagonal("controller.K3", K3);
  RequirePositiveDiagonal("controller.K4", K4);
  RequireMode("controller.vf_dot_mode", vf_dot_mode);
  RequirePositive("controller.vf_dot_filter_time_constant", vf_dot_filter_time_constant);
}

void StismcGains::Validate() const {
  if (variant != Variant::kIsm && variant != Variant::kReaching && variant != Variant::kPaperLike) {
    throw InputError("controller.variant", std::to_string(static_cast<int>(variant)),
                     "one of ism, reaching, paper_like");
  }
  RequirePositiveDiagonal("controller.lambda", lambda);
  RequirePositiveDiagonal("controller.C", C);
  RequirePositiveDiagonal("controller.k1", k1);
  RequirePositiveDiagonal("controller.k2", k2);
  RequireMode("controller.vf_dot_mode", vf_dot_mode);
  RequirePositive("controller.vf_dot_filter_time_constant", vf_dot_filter_time_constant);
}

}  // namespace uuvsmc::control
