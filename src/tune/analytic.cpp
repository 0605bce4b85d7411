// The analytic parts of the gain-synthesis problem (docs/tuning.md): the controller-scope constraints of verify and
// the Lemma 4 bound objective, with exact derivatives. Per DOF the six local variables are
// (log C, log K₁, log K₂, log K₃, log K₄, m); matrix entries are forward-mode dual numbers (Eigen AutoDiff) in
// them, computed by the templates of verify/formulas.hpp (Π, Π₁, Π₂, the gain condition, b₃, c₃, V(0) and Lemma 4's
// time: the code verify runs at doubles, with the powers of verify/formulas_autodiff.hpp), and a simple eigenvalue λ of a symmetric A(θ) with unit eigenvector v has ∂λ/∂θ = vᵀ(∂A/∂θ)v.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstddef>
#include <limits>
#include <unsupported/Eigen/AutoDiff>

#include "uuvsmc/tune/tune.hpp"
#include "uuvsmc/verify/formulas.hpp"
#include "uuvsmc/verify/formulas_autodiff.hpp"
#include "uuvsmc/verify/matrices.hpp"

namespace uuvsmc::tune {
namespace {

constexpr int kLocal = 6;  // log C, log K₁ … log K₄, m
using Derivs = Eigen::Matrix<double, kLocal, 1>;
using Ad = Eigen::AutoDiffScalar<Derivs>;
using AdMatrix3 = Eigen::Matrix<Ad, 3, 3>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct AdGains {
  Ad c, k1, k2, k3, k4, m;
};

Ad Variable(double value, int index) { return Ad(value, kLocal, index); }

/// The gains of DOF i as dual numbers in the local variables: k = exp(log k), so ∂k/∂log k = k.
AdGains LocalGains(const Eigen::VectorXd& x, int i) {
  AdGains g;
  Ad* k[kGainsPerDof] = {&g.c, &g.k1, &g.k2, &g.k3, &g.k4};
  for (int j = 0; j < kGainsPerDof; ++j) {
    const double v = std::exp(x[kGainsPerDof * i + j]);
    *k[j] = Ad(v, Derivs::Unit(kLocal, j) * v);
  }
  g.m = Variable(x[kMIndex], 5);
  return g;
}

/// The gains of DOF i for the formulas of verify/formulas.hpp, the same templates verify evaluates at doubles and
/// in intervals.
verify::formulas::ControllerGains<Ad> Scalars(const AdGains& g) { return {g.m, g.k1, g.k2, g.k3, g.k4}; }

AdMatrix3 ToMatrix(const verify::formulas::Array3<Ad>& a) {
  AdMatrix3 p;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p(r, c) = a[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  }
  return p;
}

AdMatrix3 PiAd(const AdGains& g) { return ToMatrix(verify::formulas::Pi(Scalars(g))); }    // [Paper, Eq. (45)]
AdMatrix3 Pi1Ad(const AdGains& g) { return ToMatrix(verify::formulas::Pi1(Scalars(g))); }  // [Paper, Eq. (46)]
AdMatrix3 Pi2Ad(const AdGains& g) { return ToMatrix(verify::formulas::Pi2(Scalars(g))); }  // [Paper, Eq. (46)]

struct Extremes {
  Ad min, max;
};

/// λ_min and λ_max of a symmetric matrix of dual numbers: values by the symmetric eigen solver, derivatives
/// ∂λ = vᵀ(∂A)v (exact where the eigenvalue is simple).
Extremes EigenExtremes(const AdMatrix3& a) {
  Matrix3 v;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) v(r, c) = a(r, c).value();
  }
  const Eigen::SelfAdjointEigenSolver<Matrix3> es(v);
  Extremes out;
  for (int which = 0; which < 2; ++which) {
    const int col = which == 0 ? 0 : 2;
    const Vector3 u = es.eigenvectors().col(col);
    Derivs d = Derivs::Zero();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) d += u[r] * u[c] * a(r, c).derivatives();
    }
    (which == 0 ? out.min : out.max) = Ad(es.eigenvalues()[col], d);
  }
  return out;
}

struct DofQuantities {
  Extremes pi, pi1, pi2;
  Ad gain_condition_relative;  // GC/(m²K₃K₄)
  Ad b3, c3;
};

DofQuantities Quantities(const AdGains& g) {
  DofQuantities q;
  q.pi = EigenExtremes(PiAd(g));
  q.pi1 = EigenExtremes(Pi1Ad(g));
  q.pi2 = EigenExtremes(Pi2Ad(g));
  // docs/equations.md §7.4 (boxed), divided by m²K₃K₄: 1 − K₂²[m³K₃/(m−1) + (2m−1)²K₁²]/(m²K₃K₄)
  const verify::formulas::GainConditionSides<Ad> sides = verify::formulas::GainConditionTerms(Scalars(g));
  q.gain_condition_relative = 1.0 - sides.rhs / sides.lhs;
  // b₃ = λ_min(Π)^(1/(2m−2)) λ_min(Π₁)/λ_max(Π), c₃ = λ_min(Π₂)/λ_max(Π)  [Paper, after Eq. (53)], corrected (50)
  if (q.pi.min.value() > 0.0) {
    q.b3 = verify::formulas::B3(q.pi.min, q.pi1.min, q.pi.max, g.m);
  } else {
    q.b3 = Ad(kNaN, Derivs::Constant(kNaN));
  }
  q.c3 = verify::formulas::C3(q.pi2.min, q.pi.max);
  return q;
}

/// The smallest generalized eigenvalue t of (A, B), B ≻ 0 (t = λ_min(B⁻¹A)), as a dual number: value by the
/// generalized symmetric solver, whose eigenvectors satisfy vᵀBv = 1, and ∂t = vᵀ(∂A − t∂B)v (exact where t is
/// simple). NaN when B is not positive definite.
Ad GeneralizedMin(const AdMatrix3& a, const AdMatrix3& b) {
  Matrix3 av;
  Matrix3 bv;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      av(r, c) = a(r, c).value();
      bv(r, c) = b(r, c).value();
    }
  }
  if (!(Eigen::SelfAdjointEigenSolver<Matrix3>(bv, Eigen::EigenvaluesOnly).eigenvalues()[0] > 0.0)) {
    return Ad(kNaN, Derivs::Constant(kNaN));
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix3> es(av, bv);
  const double t = es.eigenvalues()[0];
  const Vector3 v = es.eigenvectors().col(0);
  Derivs d = Derivs::Zero();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) d += v[r] * v[c] * (a(r, c).derivatives() - t * b(r, c).derivatives());
  }
  return Ad(t, d);
}

/// The six local variables of DOF i in x: columns of the global Jacobian.
int GlobalIndex(int i, int local) { return local < kGainsPerDof ? kGainsPerDof * i + local : kMIndex; }

}  // namespace

void EvaluateConstraints(const Eigen::VectorXd& x, const Margins& margins, const verify::BoundAssumptions& as,
                         Eigen::VectorXd* g, Eigen::MatrixXd* jac) {
  (void)as;  // b₃, c₃ do not depend on the assumptions (Y and κ enter d₃ and the bound only)
  g->resize(kConstraints);
  if (jac != nullptr) jac->setZero(kConstraints, kVariables);
  for (int i = 0; i < kDof; ++i) {
    const DofQuantities q = Quantities(LocalGains(x, i));
    const Ad rows[kConstraintsPerDof] = {q.pi.min - margins.eigen,  q.pi1.min - margins.eigen,
                                         q.pi2.min - margins.eigen, q.gain_condition_relative - margins.gain_condition,
                                         q.b3 - margins.lemma4,     q.c3 - margins.lemma4};
    for (int r = 0; r < kConstraintsPerDof; ++r) {
      const int row = kConstraintsPerDof * i + r;
      (*g)[row] = rows[r].value();
      if (jac != nullptr) {
        for (int l = 0; l < kLocal; ++l) (*jac)(row, GlobalIndex(i, l)) += rows[r].derivatives()[l];
      }
    }
  }
}

double BoundObjective(const Eigen::VectorXd& x, const Vector6& e0, const Vector6& e0_dot,
                      const verify::BoundAssumptions& as, Eigen::VectorXd* grad) {
  if (grad != nullptr) grad->setZero(kVariables);
  double total = 0.0;
  for (int i = 0; i < kDof; ++i) {
    const AdGains g = LocalGains(x, i);
    const DofQuantities q = Quantities(g);
    if (!(q.b3.value() > 0.0 && q.c3.value() > 0.0)) return kNaN;
    // s(0) = ė(0) + C e(0) [Paper, Eq. (36)], z(0) = 0; V = ξᵀΠξ, ξ = [⌈s⌋^((m−1)/m), s, 0]  [Paper, Eq. (45)]
    const Ad s = e0_dot[i] + g.c * e0[i];
    if (s.value() == 0.0) continue;  // V(0) = 0: T₃ = 0 with zero gradient
    const Ad v0 = verify::formulas::LyapunovV(verify::formulas::Pi(Scalars(g)), verify::formulas::Xi(s, Ad(0.0), g.m));
    // Lemma 4 (corrected), a = (2m−3)/(2m−2), κ₁ = f·b₃, κ₂ = f·c₃ (as verify::ComputeControllerConstants):
    //   T₃ = ln[1 + (c−κ₂)V₀^(1−a)/(b−κ₁)] / ((c−κ₂)(1−a))  [Paper, Lemma 4], docs/equations.md §7.6
    const Ad fraction(as.kappa_fraction);
    const Ad t = verify::formulas::Lemma4Time(q.b3, q.c3, verify::formulas::Lemma4Exponent(g.m),
                                              verify::formulas::Kappa(fraction, q.b3),
                                              verify::formulas::Kappa(fraction, q.c3), v0);
    total += t.value();
    if (grad != nullptr) {
      for (int l = 0; l < kLocal; ++l) (*grad)[GlobalIndex(i, l)] += t.derivatives()[l];
    }
  }
  return total;
}

double CertifiedRateObjective(const Eigen::VectorXd& x, Eigen::VectorXd* grad) {
  if (grad != nullptr) grad->setZero(kVariables);
  double total = 0.0;
  for (int i = 0; i < kDof; ++i) {
    const AdGains g = LocalGains(x, i);
    const verify::formulas::ControllerGains<Ad> k = Scalars(g);
    // Certify mode's closed-form split (docs/certify.md "Theorem 2", proofs/vdot_family.md): V̇ ≤ −t₁(…)V^(a₃) −
    // t₂V + …, t₁ = λ_min(Π⁻¹Π₁(a,b,c)), t₂ = λ_min(Π⁻¹Π₂(a,b,c)), both > 0 for every positive gain set, m > 2.
    const verify::formulas::SplitMultipliers<Ad> split = verify::formulas::ClosedFormSplit(k);
    const AdMatrix3 pi = ToMatrix(verify::formulas::Pi(k));
    const Ad t1 = GeneralizedMin(ToMatrix(verify::formulas::Pi1Family(k, split)), pi);
    const Ad t2 = GeneralizedMin(ToMatrix(verify::formulas::Pi2Family(k, split)), pi);
    if (!(t1.value() > 0.0 && t2.value() > 0.0)) return kNaN;
    const Ad f = 1.0 / t1 + 1.0 / t2;
    total += f.value();
    if (grad != nullptr) {
      for (int l = 0; l < kLocal; ++l) (*grad)[GlobalIndex(i, l)] += f.derivatives()[l];
    }
  }
  return total;
}

}  // namespace uuvsmc::tune
