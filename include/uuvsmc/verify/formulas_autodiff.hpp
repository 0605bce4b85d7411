/// @file
/// ScalarFunctions of verify/formulas.hpp for Eigen AutoDiff dual numbers. Every translation unit that instantiates
/// the formulas for AutoDiff includes this header (a formula with √, |·|, a power or log1p would otherwise not
/// compile, or pick the argument-dependent defaults). Each value is computed by the double function of
/// ScalarFunctions<double>, so the value of an AutoDiff formula equals the double formula bit for bit; the
/// derivatives follow by the chain rule:
///   ∂√x = ∂x/(2√x),  ∂|x| = sgn(x)∂x,  ∂(x^y) = x^y (y/x ∂x + ln x ∂y),  ∂log1p(x) = ∂x/(1 + x).
#pragma once

#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "uuvsmc/verify/formulas.hpp"

namespace uuvsmc::verify::formulas {

template <class DerType>
struct ScalarFunctions<Eigen::AutoDiffScalar<DerType>> {
  using Ad = Eigen::AutoDiffScalar<DerType>;
  using Double = ScalarFunctions<double>;

  static Ad Sqrt(const Ad& x) {
    const double v = Double::Sqrt(x.value());
    return Ad(v, x.derivatives() * (0.5 / v));
  }
  static Ad Abs(const Ad& x) {
    return Ad(Double::Abs(x.value()), x.value() < 0.0 ? DerType(-x.derivatives()) : x.derivatives());
  }
  static Ad Pow(const Ad& x, const Ad& y) {
    const double v = Double::Pow(x.value(), y.value());
    return Ad(v, x.derivatives() * (v * y.value() / x.value()) + y.derivatives() * (v * std::log(x.value())));
  }
  static Ad Log1p(const Ad& x) {
    return Ad(Double::Log1p(x.value()), x.derivatives() / (1.0 + x.value()));
  }
};

}  // namespace uuvsmc::verify::formulas
