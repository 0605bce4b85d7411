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

  RequireNonNegative(linear_damping, "linear_damping");
  RequireNonNegative(quadratic_damping, "quadratic_damping");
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
  p.linear_damping << 3610.00, 2462.99, 4566.59, 9810.00, 5220.90, 5841.54;    // [Paper, Sec. 5.1]
  p.quadratic_damping << 952.00, 2442.78, 530.46, 890.00, 1876.00, 2085.52;   // [Paper, Sec. 5.1]
  return p;
}

}  // namespace uuvsmc::model
