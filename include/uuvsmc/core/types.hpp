/// @file
/// Fixed-size Eigen aliases used throughout uuvsmc. Every hot-path quantity has a compile-time size, so nothing on
/// the control step allocates.
#pragma once

#include <Eigen/Core>

namespace uuvsmc {

using Vector3 = Eigen::Matrix<double, 3, 1>;
using Vector4 = Eigen::Matrix<double, 4, 1>;  ///< a quaternion [w, x, y, z], scalar first
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Vector8 = Eigen::Matrix<double, 8, 1>;
using Vector12 = Eigen::Matrix<double, 12, 1>;
using Vector13 = Eigen::Matrix<double, 13, 1>;  ///< the plant state [p_N, q, v_r] of the quaternion attitude
using Matrix3 = Eigen::Matrix<double, 3, 3>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix6x8 = Eigen::Matrix<double, 6, 8>;
using Matrix8x6 = Eigen::Matrix<double, 8, 6>;

/// Number of degrees of freedom (x, y, z, φ, θ, ψ) and of thrusters of the paper's platform.
inline constexpr int kDof = 6;
inline constexpr int kThrusters = 8;

/// Names of the six DOFs, in the order of every 6-vector (η, ν, τ) and of every metrics array.
inline constexpr const char* kDofNames[kDof] = {"x", "y", "z", "phi", "theta", "psi"};

}  // namespace uuvsmc
