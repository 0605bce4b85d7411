// Independent reference computations for the verify tests: written out here, separately from the library, so that
// the library's results are compared against a second algorithm.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace uuvsmc_verify_test {

using Sym3 = std::array<std::array<double, 3>, 3>;

/// Eigenvalues of a symmetric 3×3 matrix in ascending order, by the trigonometric closed form of the
/// characteristic cubic (O. K. Smith, CACM 4(4), 1961), not by iteration.
inline std::array<double, 3> SymmetricEigenvalues3(const Sym3& a) {
  const double p1 = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
  const double q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
  const double p2 = (a[0][0] - q) * (a[0][0] - q) + (a[1][1] - q) * (a[1][1] - q) + (a[2][2] - q) * (a[2][2] - q) +
                    2.0 * p1;
  const double p = std::sqrt(p2 / 6.0);
  if (p == 0.0) return {q, q, q};
  Sym3 b{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) b[i][j] = (a[i][j] - (i == j ? q : 0.0)) / p;
  }
  const double detb = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1]) -
                      b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0]) +
                      b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
  const double r = std::clamp(detb / 2.0, -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  const double largest = q + 2.0 * p * std::cos(phi);
  const double smallest = q + 2.0 * p * std::cos(phi + 2.0 * std::numbers::pi / 3.0);
  const double middle = 3.0 * q - largest - smallest;
  return {smallest, middle, largest};
}

/// Eigenvalues of a symmetric 2×2 matrix [a b; b d], ascending.
inline std::array<double, 2> SymmetricEigenvalues2(double a, double b, double d) {
  const double h = 0.5 * (a + d);
  const double r = std::hypot(0.5 * (a - d), b);
  return {h - r, h + r};
}

/// Determinant of a 3×3 matrix by cofactors.
inline double Det3(const Sym3& a) {
  return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

/// The smallest eigenvalue as det(A)/(λ_mid λ_max): the closed form above has an absolute error of order ε‖A‖,
/// which for a small eigenvalue of a matrix with a large spread (Π, Π₂ with K₂ = 100) is a large relative error;
/// the two large eigenvalues and the cofactor determinant carry no such cancellation.
inline double SmallestEigenvalueAccurate(const Sym3& a) {
  const std::array<double, 3> e = SymmetricEigenvalues3(a);
  return Det3(a) / (e[1] * e[2]);
}

/// Π₁ of docs/equations.md §7.4, typed again from the document.
inline Sym3 HandPi1(double m, double k1, double k2, double k3, double k4) {
  const double a11 = k1 * (m * k3 + (m - 1.0) * k1 * k1) / m;
  const double a13 = -(m - 1.0) * k1 * k1 / m;
  const double a22 = k1 * ((3.0 * m - 1.0) * k2 * k2 + m * k4) / m;
  const double a23 = -(2.0 * m - 1.0) * k1 * k2 / m;
  const double a33 = (m - 1.0) * k1 / m;
  return {{{a11, 0.0, a13}, {0.0, a22, a23}, {a13, a23, a33}}};
}

/// Π of eq. (45), typed again from the paper.
inline Sym3 HandPi(double m, double k1, double k2, double k3, double k4) {
  return {{{0.5 * (2.0 * m / (m - 1.0) * k3 + k1 * k1), 0.5 * k1 * k2, -0.5 * k1},
           {0.5 * k1 * k2, 0.5 * (2.0 * k4 + k2 * k2), -0.5 * k2},
           {-0.5 * k1, -0.5 * k2, 1.0}}};
}

/// Π₂ of docs/equations.md §7.4, typed again from the document.
inline Sym3 HandPi2(double m, double k1, double k2, double k3, double k4) {
  return {{{k2 * (k3 + (3.0 * m - 2.0) / m * k1 * k1), 0.0, 0.0},
           {0.0, k2 * (k2 * k2 + k4), -k2 * k2},
           {0.0, -k2 * k2, k2}}};
}

inline double SignedPowRef(double x, double a) { return x == 0.0 ? 0.0 : std::copysign(std::pow(std::abs(x), a), x); }

}  // namespace uuvsmc_verify_test
