#include "uuvsmc/verify/matrices.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "uuvsmc/core/math.hpp"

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

}  // namespace

Matrix2 AbarChannel(const observer::EshsmoGains& gains) noexcept {
  Matrix2 a;
  a << -gains.l1, 1.0, -gains.l2, 0.0;  // [Paper, Eq. (14)]
  return a;
}

Matrix24 Abar(const observer::EshsmoGains& gains) noexcept { return BlockKron(AbarChannel(gains)); }

Matrix2 PChannel(const observer::EshsmoGains& gains, const LyapunovWeights& w) noexcept {
  const double l1 = gains.l1, l2 = gains.l2, lam1 = w.lambda1, lam2 = w.lambda2;
  Matrix2 p;
  // [Paper, Eq. (15)]
  const double p11 = 0.5 / l1 * lam1 + 0.5 / l1 * l2 * lam2;
  const double p12 = -0.5 * lam2;
  const double p22 = 0.5 / (l1 * l2) * lam1 + (0.5 / l1 + 0.5 * l1 / l2) * lam2;
  p << p11, p12, p12, p22;
  return p;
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

double Mu1(const observer::EshsmoGains& gains) noexcept { return gains.beta2 / gains.beta1; }  // [Paper, Eq. (31)]
double Mu2(const observer::EshsmoGains& gains) noexcept { return gains.beta3 / gains.beta1; }  // [Paper, Eq. (31)]

Matrix2 APrime(double mu1, double mu2) noexcept {
  Matrix2 a;
  a << -mu1, 1.0, -mu2, 0.0;  // [Paper, Eq. (31)]
  return a;
}

Matrix2 P1Prime(double mu1, double mu2) noexcept {
  Matrix2 p;
  p << 0.5 * mu1 * mu1 + mu2, -0.5 * mu1, -0.5 * mu1, 1.0;  // [Paper, Eq. (32)]
  return p;
}

Matrix2 P2Prime(double mu1, double mu2) noexcept {
  Matrix2 p;
  p << mu1 * mu2 + mu1 * mu1 * mu1, -mu1 * mu1, -mu1 * mu1, mu1;  // [Paper, Eq. (33)]
  return p;
}

RowVector2 MPrimeDerived(double mu1, double mu2) noexcept {
  RowVector2 m;
  m << mu1 * mu1 + 2.0 * mu2, -mu1;  // docs/equations.md §7.3 (corrected (33))
  return m;
}

RowVector2 MPrimePrinted(double mu1, double mu2) noexcept {
  RowVector2 m;
  m << 2.0 * mu2 + mu2 * mu2, -mu1;  // [Paper, Eq. (33)], as printed
  return m;
}

DofGains DofOf(const control::FstsmcGains& gains, int dof) noexcept {
  return DofGains{gains.m, gains.K1[dof], gains.K2[dof], gains.K3[dof], gains.K4[dof], gains.C[dof]};
}

Matrix3 Pi(const DofGains& g) noexcept {
  const double m = g.m, k1 = g.k1, k2 = g.k2, k3 = g.k3, k4 = g.k4;
  Matrix3 p;
  // [Paper, Eq. (45)]
  p << 2.0 * m / (m - 1.0) * k3 + k1 * k1, k1 * k2, -k1,  //
      k1 * k2, 2.0 * k4 + k2 * k2, -k2,                     //
      -k1, -k2, 2.0;
  return 0.5 * p;
}

Matrix3 Pi1(const DofGains& g) noexcept {
  const double m = g.m, k1 = g.k1, k2 = g.k2, k3 = g.k3, k4 = g.k4;
  Matrix3 p;
  // [Paper, Eq. (46)], reconstructed in docs/equations.md §7.4
  p << k1 * (m * k3 + (m - 1.0) * k1 * k1), 0.0, -(m - 1.0) * k1 * k1,      //
      0.0, k1 * ((3.0 * m - 1.0) * k2 * k2 + m * k4), -(2.0 * m - 1.0) * k1 * k2,  //
      -(m - 1.0) * k1 * k1, -(2.0 * m - 1.0) * k1 * k2, (m - 1.0) * k1;
  return p / m;
}

Matrix3 Pi2(const DofGains& g) noexcept {
  const double m = g.m, k1 = g.k1, k2 = g.k2, k3 = g.k3, k4 = g.k4;
  Matrix3 p;
  // [Paper, Eq. (46)], reconstructed in docs/equations.md §7.4
  p << k2 * (k3 + (3.0 * m - 2.0) / m * k1 * k1), 0.0, 0.0,  //
      0.0, k2 * (k2 * k2 + k4), -k2 * k2,                      //
      0.0, -k2 * k2, k2;
  return p;
}

RowVector3 Zeta(const DofGains& g) noexcept {
  RowVector3 z;
  z << -g.k1, -g.k2, 2.0;  // [Paper, Eq. (46)]
  return z;
}

Vector3 Xi(double s, double z, double m) noexcept {
  Vector3 xi;
  xi << SignedPow(s, (m - 1.0) / m), s, z;  // [Paper, Eq. (45)]
  return xi;
}

double LyapunovV(const DofGains& g, double s, double z) noexcept {
  const Vector3 xi = Xi(s, z, g.m);
  return xi.dot(Pi(g) * xi);  // [Paper, Eq. (45)]
}

double GainCondition(const DofGains& g) noexcept {
  const double m = g.m;
  // docs/equations.md §7.4 (boxed): m²k₃k₄ > k₂²[m³/(m−1) k₃ + (2m−1)² k₁²]
  return m * m * g.k3 * g.k4 -
         g.k2 * g.k2 * (m * m * m / (m - 1.0) * g.k3 + (2.0 * m - 1.0) * (2.0 * m - 1.0) * g.k1 * g.k1);
}

double PaperInequality(const DofGains& g) noexcept {
  const double m = g.m;
  // [Paper, after Eq. (41)], as printed
  return -(m * m * m * g.k3 / (m - 1.0) + (4.0 * m * m - 4.0 * m + 1.0) * g.k1 * g.k1) +
         m * m * g.k3 * g.k4 * g.k2 * g.k2;
}

double Lemma4Exponent(double m) noexcept { return (2.0 * m - 3.0) / (2.0 * m - 2.0); }  // [Paper, after Eq. (53)]

}  // namespace uuvsmc::verify
