/// @file
/// Forward-mode dual numbers for differentiating the discretised closed loop (the tracking objective's exact
/// gradient, docs/tuning.md "Exact gradient"): `Dual` is Eigen's AutoDiffScalar with a fixed number of derivative
/// lanes (kDualLanes, stored inline: no heap), and ScalarOps<Dual> gives the templated kernels their functions
/// (core/scalar.hpp). Every value is the double function of the value, so a Dual kernel's values are those of the
/// double kernel up to the summation order of Eigen's products; derivatives follow by the chain rule.
///
/// One-sided derivatives at the non-smooth points (the value there is the double function's):
///   |x| at x = 0: +∂x (the right derivative); sgn(x): 0 everywhere; ⌈x⌋^a at x = 0: 0 (SignedPowsOfM);
///   a clip at its limit: the derivative of the branch the comparison takes (model::Allocate: inside at equality).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "uuvsmc/core/scalar.hpp"

namespace uuvsmc {

/// Derivative lanes of one Dual: directions evaluated together (a gradient of n variables takes ⌈n/kDualLanes⌉
/// runs, each carrying kDualLanes directions).
inline constexpr int kDualLanes = 8;
using DualLanes = Eigen::Matrix<double, kDualLanes, 1>;
using Dual = Eigen::AutoDiffScalar<DualLanes>;

template <>
struct ScalarOps<Dual> {
  static double Value(const Dual& x) noexcept { return x.value(); }
  static Dual Constant(double v) noexcept { return Dual(v, DualLanes::Zero()); }
  static Dual WithValue(const Dual& x, double v) noexcept { return Dual(v, x.derivatives()); }
  static Dual Abs(const Dual& x) noexcept {
    return Dual(std::fabs(x.value()), x.value() < 0.0 ? DualLanes(-x.derivatives()) : x.derivatives());
  }
  /// ∂(x^y) = x^y (y ∂x/x + ln x ∂y), x > 0, with ∂x/x formed first (both may be tiny).
  static Dual Pow(const Dual& x, const Dual& y) noexcept {
    const double v = std::pow(x.value(), y.value());
    return Dual(v, (x.derivatives() / x.value()) * (v * y.value()) + y.derivatives() * (v * std::log(x.value())));
  }
  static Dual Sin(const Dual& x) noexcept {
    return Dual(std::sin(x.value()), x.derivatives() * std::cos(x.value()));
  }
  static Dual Cos(const Dual& x) noexcept {
    return Dual(std::cos(x.value()), x.derivatives() * (-std::sin(x.value())));
  }
  static Dual Exp(const Dual& x) noexcept {
    const double v = std::exp(x.value());
    return Dual(v, x.derivatives() * v);
  }
  static Dual Sqrt(const Dual& x) noexcept {
    const double v = std::sqrt(x.value());
    return Dual(v, x.derivatives() * (0.5 / v));
  }
};

/// A Dual variable: value v, derivative 1 in `lane` (no lane: −1).
[[nodiscard]] inline Dual DualVariable(double v, int lane) noexcept {
  DualLanes d = DualLanes::Zero();
  if (lane >= 0 && lane < kDualLanes) d[lane] = 1.0;
  return Dual(v, d);
}

}  // namespace uuvsmc
