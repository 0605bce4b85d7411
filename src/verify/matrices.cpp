#include "uuvsmc/verify/matrices.hpp"

#include <Eigen/LU>
#include <array>
#include <cstddef>
#include <cmath>
#include <limits>

#include "uuvsmc/verify/formulas.hpp"

namespace uuvsmc::verify {

namespace {

constexpr int kN = kObserverChannels;

/// The 24×24 matrix [a b; c d] ⊗ I₁₂ in the ordering e = [e₁; e₂].
Matrix24 BlockKron(const Matrix2& block) noexcept {
  Matrix24 out = Matrix24::Zero();
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      out.block<kN, kN>(i * kN, j * kN) = block(i, j) * Eigen::Matrix<double, kN, kN>::Identity();
    }
  }
  return out;
}

/// The double instantiation of a formula (verify/formulas.hpp) as a fixed-size Eigen matrix or row.
template <std::size_t N>
Eigen::Matrix<double, static_cast<int>(N), static_cast<int>(N)> ToMatrix(
    const formulas::SquareArray<double, N>& a) noexcept {
  Eigen::Matrix<double, static_cast<int>(N), static_cast<int>(N)> out;
  for (std::size_t i = 0; i < N; ++i) {
    for (std::size_t j = 0; j < N; ++j) out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = a[i][j];
  }
  return out;
}

template <std::size_t N>
Eigen::Matrix<double, 1, static_cast<int>(N)> ToRow(const std::array<double, N>& a) noexcept {
  Eigen::Matrix<double, 1, static_cast<int>(N)> out;
  for (std::size_t j = 0; j < N; ++j) out[static_cast<Eigen::Index>(j)] = a[j];
  return out;
}

formulas::ControllerGains<double> Scalars(const DofGains& g) noexcept { return {g.m, g.k1, g.k2, g.k3, g.k4}; }

}  // namespace

Matrix2 AbarChannel(const observer::EshsmoGains& gains) noexcept {
  return ToMatrix(formulas::AbarChannel(gains.l1, gains.l2));  // [Paper, Eq. (14)]
}

Matrix24 Abar(const observer::EshsmoGains& gains) noexcept { return BlockKron(AbarChannel(gains)); }

Matrix2 PChannel(const observer::EshsmoGains& gains, const LyapunovWeights& w) noexcept {
  return ToMatrix(formulas::PChannel(gains.l1, gains.l2, w.lambda1, w.lambda2));  // [Paper, Eq. (15)]
}

Matrix24 PClosedForm(const observer::EshsmoGains& gains, const LyapunovWeights& w) noexcept {
  return BlockKron(PChannel(gains, w));
}

Matrix24 LambdaMatrix(const LyapunovWeights& w) noexcept {
  Matrix2 l = Matrix2::Zero();
  l(0, 0) = w.lambda1;  // [Paper, Lemma 1]
  l(1, 1) = w.lambda2;
  return BlockKron(l);
}

Eigen::MatrixXd SolveLyapunov(const Eigen::MatrixXd& a, const Eigen::MatrixXd& q) {
  const Eigen::Index n = a.rows();
  // Column-major vec: vec(AᵀX) = (I ⊗ Aᵀ) vec X and vec(XA) = (Aᵀ ⊗ I) vec X.
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n * n, n * n);
  const Eigen::MatrixXd at = a.transpose();
  for (Eigen::Index i = 0; i < n; ++i) {
    k.block(i * n, i * n, n, n) += at;  // I ⊗ Aᵀ
    for (Eigen::Index j = 0; j < n; ++j) {
      if (at(i, j) != 0.0) k.block(i * n, j * n, n, n).diagonal().array() += at(i, j);  // Aᵀ ⊗ I
    }
  }
  const Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(q.data(), n * n);
  // Partial pivoting (blocked, ~10× faster than full pivoting at n² = 576). Singular or numerically singular
  // systems (a zero pivot, a tiny condition estimate, or a solution that does not satisfy the system) give NaN.
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(k);
  const double rcond = lu.rcond();
  const Eigen::VectorXd pivots = lu.matrixLU().diagonal().cwiseAbs();
  const double pivot_ratio = pivots.minCoeff() / pivots.maxCoeff();  // a zero pivot is skipped by Eigen, not flagged
  const Eigen::VectorXd x = lu.solve(rhs);
  const double residual = (k * x - rhs).norm();
  constexpr double kSingular = 1e3 * std::numeric_limits<double>::epsilon();
  if (!(rcond > kSingular) || !(pivot_ratio > kSingular) || !x.allFinite() ||
      !(residual <= 1e-10 * (k.norm() * x.norm() + rhs.norm()))) {
    return Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::quiet_NaN());
  }
  return Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
}

double Mu1(const observer::EshsmoGains& gains) noexcept {
  return formulas::Mu1(gains.beta1, gains.beta2);  // [Paper, Eq. (31)]
}
double Mu2(const observer::EshsmoGains& gains) noexcept {
  return formulas::Mu2(gains.beta1, gains.beta3);  // [Paper, Eq. (31)]
}

Matrix2 APrime(double mu1, double mu2) noexcept { return ToMatrix(formulas::APrime(mu1, mu2)); }  // [Paper, Eq. (31)]

Matrix2 P1Prime(double mu1, double mu2) noexcept {
  return ToMatrix(formulas::P1Prime(mu1, mu2));  // [Paper, Eq. (32)]
}

Matrix2 P2Prime(double mu1, double mu2) noexcept {
  return ToMatrix(formulas::P2Prime(mu1, mu2));  // [Paper, Eq. (33)]
}

RowVector2 MPrimeDerived(double mu1, double mu2) noexcept {
  return ToRow(formulas::MPrimeDerived(mu1, mu2));  // docs/equations.md §7.3 (corrected (33))
}

RowVector2 MPrimePrinted(double mu1, double mu2) noexcept {
  return ToRow(formulas::MPrimePrinted(mu1, mu2));  // [Paper, Eq. (33)], as printed
}

DofGains DofOf(const control::FstsmcGains& gains, int dof) noexcept {
  return DofGains{gains.m, gains.K1[dof], gains.K2[dof], gains.K3[dof], gains.K4[dof], gains.C[dof]};
}

Matrix3 Pi(const DofGains& g) noexcept { return ToMatrix(formulas::Pi(Scalars(g))); }  // [Paper, Eq. (45)]

Matrix3 Pi1(const DofGains& g) noexcept {
  return ToMatrix(formulas::Pi1(Scalars(g)));  // [Paper, Eq. (46)], reconstructed in docs/equations.md §7.4
}

Matrix3 Pi2(const DofGains& g) noexcept {
  return ToMatrix(formulas::Pi2(Scalars(g)));  // [Paper, Eq. (46)], reconstructed in docs/equations.md §7.4
}

RowVector3 Zeta(const DofGains& g) noexcept { return ToRow(formulas::Zeta(Scalars(g))); }  // [Paper, Eq. (46)]

Vector3 Xi(double s, double z, double m) noexcept {
  const std::array<double, 3> xi = formulas::Xi(s, z, m);  // [Paper, Eq. (45)]
  return Vector3(xi[0], xi[1], xi[2]);
}

double LyapunovV(const DofGains& g, double s, double z) noexcept {
  return formulas::LyapunovV(formulas::Pi(Scalars(g)), formulas::Xi(s, z, g.m));  // [Paper, Eq. (45)]
}

double GainCondition(const DofGains& g) noexcept {
  return formulas::GainCondition(Scalars(g));  // docs/equations.md §7.4 (boxed)
}

double PaperInequality(const DofGains& g) noexcept {
  return formulas::PaperInequality(Scalars(g));  // [Paper, after Eq. (41)], as printed
}

double Lemma4Exponent(double m) noexcept { return formulas::Lemma4Exponent(m); }  // [Paper, after Eq. (53)]

}  // namespace uuvsmc::verify
