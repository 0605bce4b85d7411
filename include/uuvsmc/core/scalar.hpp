/// @file
/// The scalar functions of the templated kernels (kinematics, vehicle terms, FSTSMC, allocation, plant, the
/// tracking terms), so that one template serves `double` and the forward-mode `Dual` of core/dual.hpp: a kernel
/// calls ScalarOps<S>::Sin(x) etc. ScalarOps<double> is the plain double function, so a kernel instantiated for
/// double computes what the former double code computed, bit for bit; ScalarOps<Dual> (core/dual.hpp) computes
/// its value by the same double function and the derivative by the chain rule.
#pragma once

#include <cmath>
#include <type_traits>

#include <Eigen/Core>

namespace uuvsmc {

template <class S>
struct ScalarOps;

template <>
struct ScalarOps<double> {
  static double Value(double x) noexcept { return x; }
  static double Constant(double v) noexcept { return v; }
  /// The value v with the derivatives of x (for double: v).
  static double WithValue(double /*x*/, double v) noexcept { return v; }
  static double Abs(double x) noexcept { return std::fabs(x); }
  static double Pow(double x, double y) noexcept { return std::pow(x, y); }
  static double Sin(double x) noexcept { return std::sin(x); }
  static double Cos(double x) noexcept { return std::cos(x); }
  static double Exp(double x) noexcept { return std::exp(x); }
  static double Sqrt(double x) noexcept { return std::sqrt(x); }
  static double Log(double x) noexcept { return std::log(x); }
};

/// Fixed-size vectors and matrices of a scalar type S (double or Dual).
template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Vec6 = Eigen::Matrix<S, 6, 1>;
template <class S>
using Vec12 = Eigen::Matrix<S, 12, 1>;
template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using Mat6 = Eigen::Matrix<S, 6, 6>;

/// The value of a scalar (itself for double).
template <class S>
[[nodiscard]] inline double ValueOf(const S& x) noexcept {
  return ScalarOps<S>::Value(x);
}

/// The values of a fixed-size vector (a copy for double).
template <class S, int N>
[[nodiscard]] inline Eigen::Matrix<double, N, 1> ValuesOf(const Eigen::Matrix<S, N, 1>& v) noexcept {
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) out[i] = ScalarOps<S>::Value(v[i]);
  return out;
}

/// A vector of S with the values of v and zero derivatives (v itself for double).
template <class S, int N>
[[nodiscard]] inline Eigen::Matrix<S, N, 1> Lift(const Eigen::Matrix<double, N, 1>& v) noexcept {
  Eigen::Matrix<S, N, 1> out;
  for (int i = 0; i < N; ++i) out[i] = ScalarOps<S>::Constant(v[i]);
  return out;
}

/// True when every value is finite (Eigen's allFinite for double).
template <class Derived>
[[nodiscard]] inline bool AllFiniteOf(const Eigen::MatrixBase<Derived>& m) noexcept {
  using S = typename Derived::Scalar;
  if constexpr (std::is_same_v<S, double>) {
    return m.allFinite();
  } else {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      for (Eigen::Index i = 0; i < m.rows(); ++i) {
        if (!std::isfinite(ScalarOps<S>::Value(m(i, j)))) return false;
      }
    }
    return true;
  }
}

}  // namespace uuvsmc
