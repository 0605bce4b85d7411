/// @file
/// Physical parameters of a 6-DOF underwater vehicle in Fossen's form [Paper, Sec. 2 and 5.1], [Fossen 2011].
#pragma once

#include "uuvsmc/core/types.hpp"

namespace uuvsmc::model {

/// Parameters of M ν̇_r + C(ν_r)ν_r + D(ν_r)ν_r + g(η) = τ [Paper, Eq. (8)]. SI units; body frame B (x forward,
/// y starboard, z down) with origin CO; inertial frame N is NED. Hydrodynamic matrices are the *positive* matrices
/// that appear in (8) (docs/equations.md §3.1, register item 10): M_A = −diag(X_u̇, …), D_L = −diag(X_u, …).
struct VehicleParams {
  double mass{0.0};                         ///< m, kg
  Matrix3 inertia_cg{Matrix3::Zero()};      ///< I_g, inertia about the CG expressed in B, kg·m²
  Vector3 r_g{Vector3::Zero()};             ///< r_G, CG position in B from CO, m
  Vector3 r_b{Vector3::Zero()};             ///< r_B, CB position in B from CO, m
  double weight{0.0};                       ///< W = m g, N
  double buoyancy{0.0};                     ///< buoyancy force (Fossen's B), N
  Matrix6 added_mass{Matrix6::Zero()};      ///< M_A, symmetric positive semi-definite, kg and kg·m
  Vector6 linear_damping{Vector6::Zero()};  ///< diagonal of D_L, ≥ 0 (N·s/m, N·m·s/rad)
  Vector6 quadratic_damping{Vector6::Zero()};  ///< diagonal d_N of D_N(ν) = diag(d_N,i |ν_i|), ≥ 0

  /// Throws InputError naming the first invalid field: mass, weight, buoyancy must be positive and finite, I_g
  /// symmetric positive definite, M_A symmetric positive semi-definite, damping coefficients ≥ 0, all finite.
  void Validate() const;

  /// The paper's platform [Paper, Sec. 5.1]; W = B = m g with g = 9.81 m/s² (docs/equations.md §3.2, item 11).
  [[nodiscard]] static VehicleParams Paper();
};

}  // namespace uuvsmc::model
