// Internal (src/verify): the search over the valid splits of V̇ (proofs/vdot_family.md) for the largest common
// certified rate, solved with Ipopt. Not installed; certify_controller.cpp rationalises and re-checks its result
// exactly, so nothing here is trusted.
#pragma once

#include <array>
#include <optional>

#include "uuvsmc/core/types.hpp"

namespace uuvsmc::verify::detail {

/// Maximises t over (a, b, c, t) subject to Π₁ + aS₁₂ + bS₂₂ + cS₂₃ − tΠ ⪰ 0 and Π₂ − 2aS₁₁ − (b/2)S₁₂ − cS₁₃ −
/// tΠ ⪰ 0 (a linear matrix inequality: λ_min of an affine matrix function is concave, so the problem has no
/// spurious local optimum). Each inequality is written M(a,b,c,t) = LLᵀ with L lower triangular, in the scaling
/// D = diag(Π)^(−½), and solved by Ipopt (limited-memory Hessian) from `start`, a point where both are positive
/// definite. @returns the (a, b, c) of the solution, or nullopt when Ipopt fails or the inputs are not finite.
[[nodiscard]] std::optional<std::array<double, 3>> MaximiseCommonRate(const Matrix3& pi1, const Matrix3& pi2,
                                                                      const Matrix3& pi,
                                                                      const std::array<double, 3>& start);

}  // namespace uuvsmc::verify::detail
