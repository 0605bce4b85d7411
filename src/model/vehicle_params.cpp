#include "uuvsmc/model/vehicle_params.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"

namespace uuvsmc::model {
namespace {

// Relative asymmetry ‖A − Aᵀ‖_max / max(1, ‖A‖_max) accepted for a matrix that must be symmetric: a few ulps of
// round-off from a YAML round trip or a rotation of the inertia tensor, nothing a typo would produce.
constexpr double kSymmetryTolerance = 1e-12;
// Eigenvalue floor, relative to the largest |eigenvalue|, below which M_A counts as indefinite. Eigen's
// self-adjoint solver is accurate to ~n·ε·‖A‖, so a genuinely PSD matrix never falls below this.
constexpr double kSemidefiniteTolerance = 1e-12;

std::string Field(const char* name) { return std::string("vehicle.") + name; }

void RequirePositiveFinite(double x, const char* name) {
  if (!std::isfinite(x) || x <= 0.0) throw InputError(Field(name), FormatValue(x), "a positive finite number");
}

// Names the first non-finite element: "vehicle.r_g[1]" for a vector, "vehicle.added_mass(2,5)" for a matrix.
template <typename Derived>
void RequireFinite(const Eigen::MatrixBase<Derived>& a, const char* name, const char* allowed) {
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      const double x = a(r, c);
      if (std::isfinite(x)) continue;
      std::string field = Field(name);  // appended piecewise (GCC 12 -Wrestrict false positive on operator+)
      if (a.cols() == 1) {
        field.append("[").append(std::to_string(r)).append("]");
      } else {
        field.append("(").append(std::to_string(r)).append(",").append(std::to_string(c)).append(")");
      }
      throw InputError(field, FormatValue(x), allowed);
    }
  }
}

template <int N>
void RequireSymmetric(const Eigen::Matrix<double, N, N>& a, const char* name, const char* allowed) {
  const double asymmetry = (a - a.transpose()).cwiseAbs().maxCoeff();
  const double scale = std::max(1.0, a.cwiseAbs().maxCoeff());
  if (asymmetry > kSymmetryTolerance * scale) {
    throw InputError(Field(name), "asymmetry " + FormatValue(asymmetry), allowed);
  }
}

template <int N>
double MinEigenvalue(const Eigen::Matrix<double, N, N>& a) {
  const Eigen::Matrix<double, N, N> sym = 0.5 * (a + a.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> solver(sym, Eigen::EigenvaluesOnly);
  return solver.eigenvalues().minCoeff();  // ascending order; minCoeff is explicit
}

template <int N>
double MaxAbsEigenvalue(const Eigen::Matrix<double, N, N>& a) {
  const Eigen::Matrix<double, N, N> sym = 0.5 * (a + a.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> solver(sym, Eigen::EigenvaluesOnly);
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

void RequireNonNegative(const Vector6& d, const char* name) {
  constexpr const char* kAllowed = "finite and >= 0";
  RequireFinite(d, name, kAllowed);
  for (int i = 0; i < kDof; ++i) {
    if (d[i] < 0.0) throw InputError(Field(name) + "[" + std::to_string(i) + "]", FormatValue(d[i]), kAllowed);
  }
}

}  // namespace

void VehicleParams::Validate() const {
  RequirePositiveFinite(mass, "mass");

  constexpr const char* kInertiaAllowed = "symmetric positive definite, finite (kg*m^2)";
  RequireFinite(inertia_cg, "inertia_cg", kInertiaAllowed);
  RequireSymmetric(inertia_cg, "inertia_cg", kInertiaAllowed);
  const double inertia_min = MinEigenvalue(inertia_cg);
  if (!(inertia_min > 0.0)) {
    throw InputError(Field("inertia_cg"), "min eigenvalue " + FormatValue(inertia_min), kInertiaAllowed);
  }

  RequireFinite(r_g, "r_g", "finite (m)");
  RequireFinite(r_b, "r_b", "finite (m)");
  RequirePositiveFinite(weight, "weight");
  RequirePositiveFinite(buoyancy, "buoyancy");

  constexpr const char* kAddedMassAllowed = "symmetric positive semi-definite, finite (docs/equations.md §3.1)";
  RequireFinite(added_mass, "added_mass", kAddedMassAllowed);
  RequireSymmetric(added_mass, "added_mass", kAddedMassAllowed);
  const double added_min = MinEigenvalue(added_mass);
  if (added_min < -kSemidefiniteTolerance * MaxAbsEigenvalue(added_mass)) {
    throw InputError(Field("added_mass"), "min eigenvalue " + FormatValue(added_min), kAddedMassAllowed);
  }

  // D_L dissipative: νᵀ D_L ν ≥ 0 for every ν, i.e. D_L + D_Lᵀ ⪰ 0 (so each diagonal entry ≥ 0, named first).
  constexpr const char* kLinearAllowed = "finite and >= 0 (N*s/m, N*m*s/rad)";
  RequireFinite(linear_damping, "linear_damping", kLinearAllowed);
  for (int i = 0; i < kDof; ++i) {
    if (linear_damping(i, i) < 0.0) {
      throw InputError(Field("linear_damping") + "(" + std::to_string(i) + "," + std::to_string(i) + ")",
                       FormatValue(linear_damping(i, i)), kLinearAllowed);
    }
  }
  const Matrix6 damping_sym = linear_damping + linear_damping.transpose();
  const double damping_min = MinEigenvalue(damping_sym);
  if (damping_min < -kSemidefiniteTolerance * MaxAbsEigenvalue(damping_sym)) {
    throw InputError(Field("linear_damping"), "min eigenvalue of D_L + D_L^T " + FormatValue(damping_min),
                     "dissipative: D_L + D_L^T positive semi-definite");
  }
  RequireNonNegative(quadratic_damping, "quadratic_damping");
  RequirePositiveFinite(gravity, "g");
}

void VehiclePerturbation::Validate() const {
  const auto check = [](double r, const char* name) {
    if (!std::isfinite(r) || r <= -1.0) {
      throw InputError(std::string("plant_perturbation.") + name, FormatValue(r),
                       "a finite relative change > -1 (the plant's field is the nominal's times 1 + r)");
    }
  };
  check(mass, "mass");
  check(inertia, "inertia");
  check(added_mass, "added_mass");
  check(linear_damping, "linear_damping");
  check(quadratic_damping, "quadratic_damping");
}

VehicleParams VehiclePerturbation::Apply(const VehicleParams& p) const {
  Validate();
  VehicleParams out = p;
  out.mass = p.mass * (1.0 + mass);
  out.inertia_cg = p.inertia_cg * (1.0 + inertia);
  out.added_mass = p.added_mass * (1.0 + added_mass);
  out.linear_damping = p.linear_damping * (1.0 + linear_damping);
  out.quadratic_damping = p.quadratic_damping * (1.0 + quadratic_damping);
  out.Validate();
  return out;
}

VehicleParams VehicleParams::Paper() {
  constexpr double kGravity = 9.81;  // m/s², docs/equations.md §3.2, register item 11 (§11)
  VehicleParams p;
  p.mass = 4187.5;                                          // [Paper, Sec. 5.1]
  p.inertia_cg = Vector3(2038.0, 3587.0, 3587.0).asDiagonal();  // [Paper, Sec. 5.1]
  p.r_g = Vector3::Zero();                                  // [Paper, Sec. 5.1]
  p.r_b = Vector3(0.0, 0.0, -0.493);                        // [Paper, Sec. 5.1] CB 0.493 m above CG
  p.weight = p.mass * kGravity;                             // W = m g (docs/equations.md §3.2 [A])
  p.buoyancy = p.weight;                                    // W = B, neutral trim (docs/equations.md §3.2 [A])
  // Positive matrices of (8) (docs/equations.md §3.1 [C]): M_A = −diag(X_u̇, …), D_L = −diag(X_u, …), D_N likewise.
  Vector6 added;
  added << 3261.35, 4664.31, 7471.75, 1664.00, 4118.17, 3708.41;  // [Paper, Sec. 5.1]
  p.added_mass = added.asDiagonal();
  Vector6 linear;
  linear << 3610.00, 2462.99, 4566.59, 9810.00, 5220.90, 5841.54;             // [Paper, Sec. 5.1]
  p.linear_damping = linear.asDiagonal();
  p.quadratic_damping << 952.00, 2442.78, 530.46, 890.00, 1876.00, 2085.52;   // [Paper, Sec. 5.1]
  p.gravity = kGravity;
  return p;
}

VehicleParams VehicleParams::BlueRov2Heavy() {
  // von Benzon, Sørensen, Uth, Jouffroy, Liniger, Pedersen, "An Open-Source Benchmark Simulator: Control of a
  // BlueROV2 Underwater Robot", J. Mar. Sci. Eng. 10(12):1898, 2022, Table A1 (Heavy configuration), as transcribed
  // in the public ports ViktorNfa/bluerov2_dynamics (BlueROV2.py, fossen/BlueROV2_thrust.py). docs/vehicles.md
  // records the readings: positive M_A, D_L, D_N in Eq. (8) whatever sign a table prints; ρ and g of Table A1.
  constexpr double kGravity = 9.82;     // m/s², [von Benzon 2022, Table A1]
  constexpr double kRho = 1000.0;       // kg/m³, fresh water [von Benzon 2022, Table A1]
  constexpr double kVolume = 0.0134;    // m³, displaced volume ∇ [von Benzon 2022, Table A1]
  VehicleParams p;
  p.gravity = kGravity;
  p.mass = 13.5;                                            // kg [von Benzon 2022, Table A1]
  p.inertia_cg = Vector3(0.26, 0.23, 0.37).asDiagonal();    // I_x, I_y, I_z, kg m² [von Benzon 2022, Table A1]
  p.r_g = Vector3::Zero();                                  // CO at the CG [von Benzon 2022, Table A1]
  p.r_b = Vector3(0.0, 0.0, -0.01);                         // z_b = −0.01 m, CB above CG [von Benzon 2022, Table A1]
  p.weight = p.mass * kGravity;                             // W = m g = 132.57 N
  p.buoyancy = kRho * kGravity * kVolume;                   // B = ρ g ∇ = 131.5880 N (slightly heavy)
  Vector6 added;                                            // −X_u̇, −Y_v̇, −Z_ẇ, −K_ṗ, −M_q̇, −N_ṙ [von Benzon 2022, Table A1]
  added << 6.36, 7.12, 18.68, 0.189, 0.135, 0.222;
  p.added_mass = added.asDiagonal();
  Vector6 linear;                                           // −X_u, −Y_v, −Z_w, −K_p, −M_q, −N_r [von Benzon 2022, Table A1]
  linear << 13.7, 0.0, 33.0, 0.0, 0.8, 0.0;
  p.linear_damping = linear.asDiagonal();
  // −X_u|u|, −Y_v|v|, −Z_w|w|, −K_p|p|, −M_q|q|, −N_r|r| [von Benzon 2022, Table A1]
  p.quadratic_damping << 141.0, 217.0, 190.0, 1.19, 0.47, 1.5;
  return p;
}

}  // namespace uuvsmc::model
