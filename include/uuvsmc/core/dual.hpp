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
/// A forward-mode dual number with N inline derivative lanes (Dual is N = kDualLanes; the tracking gradient may
/// pick another lane count per run, docs/tuning.md "Exact gradient: cost per lane count").
template <int N>
using DualOf = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
using DualLanes = Eigen::Matrix<double, kDualLanes, 1>;
using Dual = DualOf<kDualLanes>;

template <int N>
struct ScalarOps<DualOf<N>> {
  using D = DualOf<N>;
  using Lanes = Eigen::Matrix<double, N, 1>;
  static double Value(const D& x) noexcept { return x.value(); }
  static D Constant(double v) noexcept { return D(v, Lanes::Zero()); }
  static D WithValue(const D& x, double v) noexcept { return D(v, x.derivatives()); }
  static D Abs(const D& x) noexcept {
    return D(std::fabs(x.value()), x.value() < 0.0 ? Lanes(-x.derivatives()) : x.derivatives());
  }
  /// ∂(x^y) = x^y (y ∂x/x + ln x ∂y), x > 0, with ∂x/x formed first (both may be tiny).
  static D Pow(const D& x, const D& y) noexcept {
    const double v = std::pow(x.value(), y.value());
    return D(v, (x.derivatives() / x.value()) * (v * y.value()) + y.derivatives() * (v * std::log(x.value())));
  }
  static D Sin(const D& x) noexcept { return D(std::sin(x.value()), x.derivatives() * std::cos(x.value())); }
  static D Cos(const D& x) noexcept { return D(std::cos(x.value()), x.derivatives() * (-std::sin(x.value()))); }
  static D Exp(const D& x) noexcept {
    const double v = std::exp(x.value());
    return D(v, x.derivatives() * v);
  }
  static D Sqrt(const D& x) noexcept {
    const double v = std::sqrt(x.value());
    return D(v, x.derivatives() * (0.5 / v));
  }
  static D Log(const D& x) noexcept { return D(std::log(x.value()), x.derivatives() / x.value()); }
};

/// A Dual variable: value v, derivative 1 in `lane` (no lane: −1).
[[nodiscard]] inline Dual DualVariable(double v, int lane) noexcept {
  DualLanes d = DualLanes::Zero();
  if (lane >= 0 && lane < kDualLanes) d[lane] = 1.0;
  return Dual(v, d);
}

}  // namespace uuvsmc
