// The search over the valid splits of V̇ for the largest common rate (src/verify/split_optimizer.hpp), with Ipopt.
#include "split_optimizer.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace uuvsmc::verify::detail {

namespace {

constexpr int kN = 16;  // α, β, γ, t, L₁ (6), L₂ (6)
constexpr int kM = 12;  // the lower triangles of M₁ − L₁L₁ᵀ and M₂ − L₂L₂ᵀ
constexpr int kRows[6] = {0, 1, 1, 2, 2, 2};
constexpr int kCols[6] = {0, 0, 1, 0, 1, 2};

/// The scaled problem: with D = diag(Π)^(−½), P = DΠD, A₁ = DΠ₁D, A₂ = DΠ₂D and (α, β, γ) = (a D₀D₁, b D₁²,
/// c D₁D₂), M₁ = A₁ + αS₁₂ + βS₂₂ + γS₂₃ − tP and M₂ = A₂ + ρ(−2αS₁₁ − (β/2)S₁₂ − γS₁₃) − tP, ρ = D₀/D₁.
struct Scaled {
  Matrix3 a1, a2, p;
  Vector3 d;
  double rho{1.0};

  [[nodiscard]] Matrix3 M(int k, const double* x) const {
    Matrix3 m = (k == 0 ? a1 : a2) - x[3] * p;
    if (k == 0) {
      m(0, 1) += x[0];
      m(1, 0) += x[0];
      m(1, 1) += x[1];
      m(1, 2) += x[2];
      m(2, 1) += x[2];
    } else {
      m(0, 0) -= 2.0 * rho * x[0];
      m(0, 1) -= 0.5 * rho * x[1];
      m(1, 0) -= 0.5 * rho * x[1];
      m(0, 2) -= rho * x[2];
      m(2, 0) -= rho * x[2];
    }
    return m;
  }
  /// ∂M_k(i, j)/∂(α, β, γ, t).
  [[nodiscard]] std::array<double, 4> Dm(int k, int i, int j) const {
    std::array<double, 4> out{0.0, 0.0, 0.0, -p(i, j)};
    if (k == 0) {
      if (i == 1 && j == 0) out[0] = 1.0;
      if (i == 1 && j == 1) out[1] = 1.0;
      if (i == 2 && j == 1) out[2] = 1.0;
    } else {
      if (i == 0 && j == 0) out[0] = -2.0 * rho;
      if (i == 1 && j == 0) out[1] = -0.5 * rho;
      if (i == 2 && j == 0) out[2] = -rho;
    }
    return out;
  }
};

double LEntry(const double* l, int i, int j) {
  if (j > i) return 0.0;
  for (int e = 0; e < 6; ++e) {
    if (kRows[e] == i && kCols[e] == j) return l[e];
  }
  return 0.0;
}

class RateTnlp : public Ipopt::TNLP {
 public:
  RateTnlp(const Scaled& s, const std::array<double, kN>& x0, std::array<double, kN>* out, bool* ok)
      : s_(s), x0_(x0), out_(out), ok_(ok) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = kN;
    m = kM;
    nnz_jac_g = kN * kM;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    for (Ipopt::Index j = 0; j < n; ++j) {
      x_l[j] = -1e6;
      x_u[j] = 1e6;
    }
    x_l[3] = 0.0;  // t ≥ 0 (the start is feasible with t > 0)
    for (Ipopt::Index r = 0; r < m; ++r) g_l[r] = g_u[r] = 0.0;
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Ipopt::Index j = 0; j < n; ++j) x[j] = x0_[static_cast<std::size_t>(j)];
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = -x[3];
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number* g) override {
    for (Ipopt::Index j = 0; j < n; ++j) g[j] = 0.0;
    g[3] = -1.0;
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    for (int k = 0; k < 2; ++k) {
      const Matrix3 m = s_.M(k, x);
      const double* l = x + 4 + 6 * k;
      for (int e = 0; e < 6; ++e) {
        const int i = kRows[e], j = kCols[e];
        double llt = 0.0;
        for (int q = 0; q <= j; ++q) llt += LEntry(l, i, q) * LEntry(l, j, q);
        g[6 * k + e] = m(i, j) - llt;
      }
    }
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* i_row,
                  Ipopt::Index* j_col, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (int r = 0; r < kM; ++r) {
        for (int c = 0; c < kN; ++c) {
          i_row[r * kN + c] = r;
          j_col[r * kN + c] = c;
        }
      }
      return true;
    }
    std::fill(values, values + kN * kM, 0.0);
    for (int k = 0; k < 2; ++k) {
      const double* l = x + 4 + 6 * k;
      for (int e = 0; e < 6; ++e) {
        const int r = 6 * k + e, i = kRows[e], j = kCols[e];
        const std::array<double, 4> dm = s_.Dm(k, i, j);
        for (int c = 0; c < 4; ++c) values[r * kN + c] = dm[static_cast<std::size_t>(c)];
        // −∂(LLᵀ)(i, j)/∂L(p, q) = −(δ_ip L(j, q) + δ_jp L(i, q))
        for (int f = 0; f < 6; ++f) {
          const int p = kRows[f], q = kCols[f];
          double d = 0.0;
          if (p == i) d += LEntry(l, j, q);
          if (p == j) d += LEntry(l, i, q);
          values[r * kN + 4 + 6 * k + f] = -d;
        }
      }
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    for (Ipopt::Index j = 0; j < n; ++j) (*out_)[static_cast<std::size_t>(j)] = x[j];
    *ok_ = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
  }

 private:
  Scaled s_;
  std::array<double, kN> x0_;
  std::array<double, kN>* out_;
  bool* ok_;
};

}  // namespace

std::optional<std::array<double, 3>> MaximiseCommonRate(const Matrix3& pi1, const Matrix3& pi2, const Matrix3& pi,
                                                        const std::array<double, 3>& start) {
  if (!(pi1.allFinite() && pi2.allFinite() && pi.allFinite())) return std::nullopt;
  Scaled s;
  for (int i = 0; i < 3; ++i) {
    if (!(pi(i, i) > 0.0)) return std::nullopt;
    s.d[i] = 1.0 / std::sqrt(pi(i, i));
  }
  s.a1 = s.d.asDiagonal() * pi1 * s.d.asDiagonal();
  s.a2 = s.d.asDiagonal() * pi2 * s.d.asDiagonal();
  s.p = s.d.asDiagonal() * pi * s.d.asDiagonal();
  s.rho = s.d[0] / s.d[1];
  std::array<double, kN> x0{};
  x0[0] = start[0] * s.d[0] * s.d[1];
  x0[1] = start[1] * s.d[1] * s.d[1];
  x0[2] = start[2] * s.d[1] * s.d[2];
  // t₀: half the smaller generalized eigenvalue at the start, so both matrices stay positive definite.
  double t0 = 1e300;
  for (int k = 0; k < 2; ++k) {
    x0[3] = 0.0;
    const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix3> es(s.M(k, x0.data()), s.p, Eigen::EigenvaluesOnly);
    if (es.info() != Eigen::Success) return std::nullopt;
    t0 = std::min(t0, es.eigenvalues()(0));
  }
  if (!(std::isfinite(t0) && t0 > 0.0)) return std::nullopt;
  x0[3] = 0.5 * t0;
  for (int k = 0; k < 2; ++k) {
    const Eigen::LLT<Matrix3> llt(s.M(k, x0.data()));
    if (llt.info() != Eigen::Success) return std::nullopt;
    const Matrix3 l = llt.matrixL();
    for (int e = 0; e < 6; ++e) x0[static_cast<std::size_t>(4 + 6 * k + e)] = l(kRows[e], kCols[e]);
  }
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Jnlst()->DeleteAllJournals();
  Ipopt::OptionsList& o = *app->Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");
  o.SetStringValue("hessian_approximation", "limited-memory");
  o.SetIntegerValue("max_iter", 200);
  o.SetNumericValue("tol", 1e-10);
  if (app->Initialize() != Ipopt::Solve_Succeeded) return std::nullopt;
  std::array<double, kN> x{};
  bool ok = false;
  Ipopt::SmartPtr<Ipopt::TNLP> nlp = new RateTnlp(s, x0, &x, &ok);
  (void)app->OptimizeTNLP(nlp);
  if (!ok) return std::nullopt;
  const std::array<double, 3> abc = {x[0] / (s.d[0] * s.d[1]), x[1] / (s.d[1] * s.d[1]), x[2] / (s.d[1] * s.d[2])};
  if (!(std::isfinite(abc[0]) && std::isfinite(abc[1]) && std::isfinite(abc[2]))) return std::nullopt;
  return abc;
}

}  // namespace uuvsmc::verify::detail
