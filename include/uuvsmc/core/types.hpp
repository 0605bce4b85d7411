/// @file
/// Fixed-size Eigen aliases used throughout uuvsmc. Every hot-path quantity has a compile-time size, so nothing on
/// the control step allocates.
#pragma once

#include <Eigen/Core>

namespace uuvsmc {

using Vector3 = Eigen::Matrix<double, 3, 1>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Vector12 = Eigen::Matrix<double, 12, 1>;
using Matrix3 = Eigen::Matrix<double, 3, 3>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// Number of degrees of freedom (x, y, z, φ, θ, ψ).
inline constexpr int kDof = 6;

/// Capacity of a thruster layout: a layout has 1 … kMaxThrusters thrusters (model::ThrusterLayout). The
/// thruster-sized types below keep their coefficients inline (fixed capacity, run-time size), so they never allocate.
inline constexpr int kMaxThrusters = 16;
/// One value per thruster (n ≤ kMaxThrusters), inline storage.
using ThrusterVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxThrusters, 1>;
/// The configuration matrix B, 6 × n.
using ConfigurationMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxThrusters>;
/// A right inverse of B (the allocation matrix), n × 6.
using AllocationMatrix = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::ColMajor, kMaxThrusters, 6>;

/// Names of the six DOFs, in the order of every 6-vector (η, ν, τ) and of every metrics array.
inline constexpr const char* kDofNames[kDof] = {"x", "y", "z", "phi", "theta", "psi"};

}  // namespace uuvsmc
