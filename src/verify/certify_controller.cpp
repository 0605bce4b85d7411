// Theorem 2 (FSTSMC) in certify mode (include/uuvsmc/verify/certify_controller.hpp, docs/certify.md "Theorem 2",
// proofs/vdot_family.md).
#include "uuvsmc/verify/certify_controller.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/verify/bounds.hpp"
#include "uuvsmc/verify/exact.hpp"
#include "uuvsmc/verify/formulas.hpp"
#include "uuvsmc/verify/reduced_sim.hpp"
#include "split_optimizer.hpp"

namespace uuvsmc::verify {

namespace {

using exact::Rational;
using RGains = formulas::ControllerGains<Rational>;
using RArray3 = formulas::Array3<Rational>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kReference =
    "proofs/vdot_family.md; docs/equations.md §7.4–§7.6 [Paper, Eqs. (44)–(53)]";

std::string G(double x) { return fmt::format("{:.6g}", x); }

void CheckRange(const std::string& field, double x, bool ok, const std::string& allowed) {
  if (!(std::isfinite(x) && ok)) throw InputError(field, FormatValue(x), allowed);
}

RArray3 Minus(const RArray3& a, const Rational& t, const RArray3& b) {
  RArray3 out = a;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) out[i][j] = a[i][j] - t * b[i][j];
  }
  return out;
}

RArray3 IdentityR() {
  RArray3 out{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) out[i][j] = Rational(i == j ? 1 : 0);
  }
  return out;
}

/// exact::ScaledMinEigenvalue of the double image of a.
double ScaledMargin(const RArray3& a) {
  std::vector<double> flat;
  for (const auto& row : a) {
    for (const Rational& x : row) flat.push_back(exact::ToDouble(x));
  }
  return exact::ScaledMinEigenvalue(flat, 3);
}

bool IsPd(const RArray3& a) { return exact::DecidePositiveDefinite(a).positive_definite; }

Matrix3 ToMatrix(const RArray3& a) {
  Matrix3 out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out(i, j) = exact::ToDouble(a[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
  }
  return out;
}

ExactMatrix ToExact(const std::string& name, const RArray3& a, const std::string& claim) {
  ExactMatrix out{name, 3, 3, {}, claim};
  for (const auto& row : a) {
    for (const Rational& x : row) out.entries.push_back(exact::ToString(x));
  }
  return out;
}

ExactNumber Number(const std::string& name, const Rational& q) {
  const double d = exact::ToDouble(q);
  return {name, exact::ToString(q), d, d};
}

/// x > 0 rounded down to `digits` significant decimal digits, as an exact rational (a short certificate number).
Rational ShortBelow(double x, int digits) {
  const int e = static_cast<int>(std::floor(std::log10(x)));
  const int shift = digits - 1 - e;
  Rational scale(1);
  for (int i = 0; i < std::abs(shift); ++i) scale *= 10;
  const Rational scaled = shift >= 0 ? Rational(exact::FromDouble(x) * scale) : Rational(exact::FromDouble(x) / scale);
  const boost::multiprecision::mpz_int fl = numerator(scaled) / denominator(scaled);  // floor (scaled > 0)
  return shift >= 0 ? Rational(Rational(fl) / scale) : Rational(Rational(fl) * scale);
}

/// x rounded towards 0 to `digits` significant digits (0 for x = 0), as an exact rational.
Rational ShortRational(double x, int digits) {
  if (x == 0.0) return Rational(0);
  const Rational r = ShortBelow(std::abs(x), digits);
  return x > 0.0 ? r : Rational(-r);
}

/// The largest short rational t found with A − tB ≻ 0 exactly (B ≻ 0): the double estimate of
/// λ_min(B⁻¹A), computed in the scaling D = diag(B)^(−½), backed off until the exact test passes.
std::optional<Rational> CertifiedRate(const RArray3& a, const RArray3& b) {
  const Matrix3 ad = ToMatrix(a), bd = ToMatrix(b);
  Vector3 d;
  for (int i = 0; i < 3; ++i) d[i] = bd(i, i) > 0.0 ? 1.0 / std::sqrt(bd(i, i)) : 1.0;
  const Matrix3 as = d.asDiagonal() * ad * d.asDiagonal();
  const Matrix3 bs = d.asDiagonal() * bd * d.asDiagonal();
  double estimate = kNaN;
  if (as.allFinite() && bs.allFinite()) {
    const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix3> es(as, bs, Eigen::EigenvaluesOnly);
    if (es.info() == Eigen::Success) estimate = es.eigenvalues()(0);
  }
  if (!(std::isfinite(estimate) && estimate > 0.0)) {
    // λ_min(A)/λ_max(B) ≤ λ_min(B⁻¹A) in the same scaling, a cruder start.
    const Eigen::SelfAdjointEigenSolver<Matrix3> ea(as, Eigen::EigenvaluesOnly), eb(bs, Eigen::EigenvaluesOnly);
    estimate = ea.eigenvalues()(0) / eb.eigenvalues()(2);
  }
  if (!(std::isfinite(estimate) && estimate > 0.0)) estimate = 1.0;
  static constexpr std::array<double, 4> kBackOff = {1.0 - 1e-6, 1.0 - 1e-4, 0.99, 0.9};
  for (const double f : kBackOff) {
    const Rational t = ShortBelow(estimate * f, 6);
    if (t > 0 && IsPd(Minus(a, t, b))) return t;
  }
  double x = estimate * 0.5;
  for (int k = 0; k < 400 && x > 0.0 && std::isfinite(x); ++k, x *= 0.5) {
    const Rational t = ShortBelow(x, 6);
    if (t > 0 && IsPd(Minus(a, t, b))) return t;
  }
  return std::nullopt;
}

/// The exact analysis of one DOF: the closed-form split (proofs/vdot_family.md), its rates and ℓ ≤ λ_min(Π).
struct DofCertificate {
  bool proven{false};
  std::string reason;
  double margin{kNaN};
  std::optional<ProofCertificate> certificate;
  // The certified constants (doubles of the exact rationals), for the bounds.
  double ell{kNaN}, t1{kNaN}, t2{kNaN};
  Matrix3 pi{Matrix3::Zero()};
};

/// One split's exact rates, when both matrices are positive definite and the rates are found.
struct SplitRates {
  formulas::SplitMultipliers<Rational> abc;
  RArray3 pi1, pi2;
  Rational t1, t2;
};

std::optional<SplitRates> RatesOf(const RGains& rg, const RArray3& pi, const formulas::SplitMultipliers<Rational>& abc) {
  SplitRates out{abc, formulas::Pi1Family(rg, abc), formulas::Pi2Family(rg, abc), Rational(0), Rational(0)};
  if (!IsPd(out.pi1) || !IsPd(out.pi2)) return std::nullopt;
  const std::optional<Rational> t1 = CertifiedRate(out.pi1, pi);
  const std::optional<Rational> t2 = CertifiedRate(out.pi2, pi);
  if (!t1 || !t2) return std::nullopt;
  out.t1 = *t1;
  out.t2 = *t2;
  return out;
}

Rational MinRate(const SplitRates& r) { return r.t1 < r.t2 ? r.t1 : r.t2; }

DofCertificate CertifyDof(const DofGains& g, double y, bool optimise) {
  DofCertificate out;
  const RGains rg{exact::FromDouble(g.m), exact::FromDouble(g.k1), exact::FromDouble(g.k2), exact::FromDouble(g.k3),
                  exact::FromDouble(g.k4)};
  const RArray3 pi = formulas::Pi(rg);  // [Paper, Eq. (45)]
  out.pi = ToMatrix(pi);
  if (!IsPd(pi)) {
    out.reason = "Pi of eq. (45) is not positive definite (exact LDLᵀ)";
    return out;
  }
  // The closed-form member (proofs/vdot_family.md), then the search for the largest common rate from it.
  const formulas::SplitMultipliers<Rational> closed = formulas::ClosedFormSplit(rg);
  std::optional<SplitRates> best = RatesOf(rg, pi, closed);
  std::string which = "the closed-form split a = (m−1)/m k1²k2, b = −2k1k2², c = k1k2";
  if (optimise) {
    const std::array<double, 3> start = {exact::ToDouble(closed.a), exact::ToDouble(closed.b), exact::ToDouble(closed.c)};
    const std::optional<std::array<double, 3>> opt = detail::MaximiseCommonRate(
        ToMatrix(formulas::Pi1(rg)), ToMatrix(formulas::Pi2(rg)), out.pi, start);
    if (opt) {
      const formulas::SplitMultipliers<Rational> q{ShortRational((*opt)[0], 12), ShortRational((*opt)[1], 12),
                                                   ShortRational((*opt)[2], 12)};
      const std::optional<SplitRates> r = RatesOf(rg, pi, q);
      if (r && (!best || MinRate(*r) > MinRate(*best))) {
        best = r;
        which = "the split of largest common rate (Ipopt over (a, b, c), rationalised to 12 digits)";
      }
    }
  }
  if (!best) {
    const formulas::SplitMultipliers<Rational> c0 = closed;
    const bool pd = IsPd(formulas::Pi1Family(rg, c0)) && IsPd(formulas::Pi2Family(rg, c0));
    out.margin = std::min(ScaledMargin(formulas::Pi1Family(rg, c0)), ScaledMargin(formulas::Pi2Family(rg, c0)));
    out.reason = pd ? "no positive rational rate t with Pi1(a,b,c) − t Pi ≻ 0 and Pi2(a,b,c) − t Pi ≻ 0 was found"
                    : "the closed-form split Pi1(a,b,c), Pi2(a,b,c) is not positive definite (exact LDLᵀ)";
    return out;
  }
  const std::optional<Rational> ell = CertifiedRate(pi, IdentityR());
  if (!ell) {
    out.reason = "no positive rational l with Pi − l I ≻ 0 was found";
    return out;
  }
  out.margin = std::min(ScaledMargin(best->pi1), ScaledMargin(best->pi2));
  out.proven = true;
  out.ell = exact::ToDouble(*ell);
  out.t1 = exact::ToDouble(best->t1);
  out.t2 = exact::ToDouble(best->t2);
  ProofCertificate c;
  c.kind = "decomposition-lmi";
  c.numbers = {Number("k1", rg.k1),
               Number("k2", rg.k2),
               Number("k3", rg.k3),
               Number("k4", rg.k4),
               Number("m", rg.m),
               Number("C", exact::FromDouble(g.c)),
               Number("a", best->abc.a),
               Number("b", best->abc.b),
               Number("c", best->abc.c),
               Number("t1", best->t1),
               Number("t2", best->t2),
               Number("l", *ell),
               Number("Y", exact::FromDouble(y))};
  c.matrices = {ToExact("Pi", pi, "positive_definite"),
                ToExact("Pi1abc", best->pi1, "positive_definite"),
                ToExact("Pi2abc", best->pi2, "positive_definite"),
                ToExact("Pi1abc_minus_t1Pi", Minus(best->pi1, best->t1, pi), "positive_definite"),
                ToExact("Pi2abc_minus_t2Pi", Minus(best->pi2, best->t2, pi), "positive_definite"),
                ToExact("Pi_minus_lI", Minus(pi, *ell, IdentityR()), "positive_definite")};
  out.certificate = std::move(c);
  out.reason = "Pi, Pi1(a,b,c), Pi2(a,b,c) ≻ 0 for " + which + ", with rates t1 = " + G(out.t1) +
               ", t2 = " + G(out.t2) + " (exact LDLᵀ)";
  return out;
}

/// CertifyDof memoised per thread on its inputs, bit for bit (the certificate is a function of them alone): a
/// campaign certifying many samples of one gain set under one Y pays the split search once per thread
/// (docs/campaigns.md "bound_ok"). The last 16 distinct inputs are kept.
DofCertificate CachedCertifyDof(const DofGains& g, double y, bool optimise) {
  using Key = std::array<std::uint64_t, 8>;
  const Key key{std::bit_cast<std::uint64_t>(g.m),  std::bit_cast<std::uint64_t>(g.k1),
                std::bit_cast<std::uint64_t>(g.k2), std::bit_cast<std::uint64_t>(g.k3),
                std::bit_cast<std::uint64_t>(g.k4), std::bit_cast<std::uint64_t>(g.c),
                std::bit_cast<std::uint64_t>(y),    optimise ? 1u : 0u};
  constexpr std::size_t kEntries = 16;
  thread_local std::vector<std::pair<Key, DofCertificate>> cache;
  for (const auto& [k, cert] : cache) {
    if (k == key) return cert;
  }
  // Ipopt's sequential MUMPS is not thread-safe: one split search at a time (a campaign certifies on its threads).
  static std::mutex search_mutex;
  DofCertificate cert;
  {
    const std::lock_guard<std::mutex> lock(search_mutex);
    cert = CertifyDof(g, y, optimise);
  }
  if (cache.size() >= kEntries) cache.erase(cache.begin());
  cache.emplace_back(key, cert);
  return cert;
}

/// Lemma 4's constants of one DOF from a certificate (docs/equations.md §7.6, rounded towards the safe side).
struct Lemma4Constants {
  double a3{0.0}, b{0.0}, c{0.0}, d{0.0}, kappa1{0.0}, kappa2{0.0};
  double v_q{0.0};  ///< Q₃ = {V < v_q}; 0 when d = 0
  double s_ultimate{0.0};  ///< max |s| over {V ≤ v_q}
};

double Down(double x) { return x * (1.0 - 1e-12); }
double Up(double x) { return x * (1.0 + 1e-12); }

Lemma4Constants ConstantsOf(const DofGains& g, const DofCertificate& cert, double y, double kappa_fraction) {
  Lemma4Constants k;
  k.a3 = Lemma4Exponent(g.m);
  k.b = Down(cert.t1 * std::pow(cert.ell, 1.0 / (2.0 * g.m - 2.0)));
  k.c = Down(cert.t2);
  const double zeta_norm = std::sqrt(g.k1 * g.k1 + g.k2 * g.k2 + 4.0);
  k.d = Up(y * zeta_norm / std::sqrt(cert.ell));
  k.kappa1 = kappa_fraction * k.b;
  k.kappa2 = kappa_fraction * k.c;
  if (k.d > 0.0) {
    // κ₁X^(2a−1) + κ₂X = d in X = V^½, increasing in X: bisection, keep the upper end.
    const double p = 2.0 * k.a3 - 1.0;
    double hi = std::max(k.d / k.kappa2, std::pow(k.d / k.kappa1, 1.0 / p));
    double lo = 0.0;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (k.kappa1 * std::pow(mid, p) + k.kappa2 * mid < k.d) lo = mid; else hi = mid;
    }
    k.v_q = Up(hi * hi);
    // max ξ₂ = s over {ξᵀΠξ ≤ v_q} is √(v_q (Π⁻¹)₂₂); via ξ₁: |s|^((m−1)/m) ≤ √(v_q (Π⁻¹)₁₁).
    const Matrix3 inv = cert.pi.inverse();
    const double via_s = std::sqrt(k.v_q * inv(1, 1));
    const double via_xi1 = std::pow(k.v_q * inv(0, 0), g.m / (2.0 * g.m - 2.0));
    k.s_ultimate = Up(std::min(via_s, via_xi1));
  }
  return k;
}

/// max V over the initial box |s| ≤ s0, |z| ≤ z0: ξ = (⌈s⌋^((m−1)/m), s, z) lies in the box
/// [−s0^((m−1)/m), s0^((m−1)/m)] × [−s0, s0] × [−z0, z0] (each coordinate monotone in s or z), and the convex
/// quadratic V = ξᵀΠξ takes its maximum over a box at one of its 8 vertices.
double InitialV(const DofGains& g, const Matrix3& pi, double s0, double z0) {
  const double x1 = std::pow(s0, (g.m - 1.0) / g.m);
  double v = 0.0;
  for (const double a : {-1.0, 1.0}) {
    for (const double b : {-1.0, 1.0}) {
      for (const double c : {-1.0, 1.0}) {
        const Vector3 xi(a * x1, b * s0, c * z0);
        v = std::max(v, xi.dot(pi * xi));
      }
    }
  }
  return Up(v);
}

// ----------------------------------------------------------------------------------------------------------------
// Reduced loop (44) under bang-bang Γ̇

/// How Γ̇ = ±Y is chosen at each step (held over the step, so the input is admissible: |Γ̇| ≤ Y).
struct Policy {
  enum class Kind { kSignZ, kSignS, kSignZPlusS, kRandom } kind{Kind::kSignZ};
  std::vector<double> switch_times;  ///< kRandom: Γ̇ flips sign at these times (starting at +Y)
  std::string Describe() const {
    switch (kind) {
      case Kind::kSignZ: return "Gammadot = Y sgn(z)";
      case Kind::kSignS: return "Gammadot = Y sgn(s)";
      case Kind::kSignZPlusS: return "Gammadot = Y sgn(z + k2 s)";
      case Kind::kRandom: return "Gammadot = ±Y, random switching times";
    }
    return "";
  }
};

double PolicyGammaDot(const Policy& p, const DofGains& g, double y, double s, double z, double t, std::size_t& next) {
  switch (p.kind) {
    case Policy::Kind::kSignZ: return z >= 0.0 ? y : -y;
    case Policy::Kind::kSignS: return s >= 0.0 ? y : -y;
    case Policy::Kind::kSignZPlusS: return z + g.k2 * s >= 0.0 ? y : -y;
    case Policy::Kind::kRandom:
      while (next < p.switch_times.size() && p.switch_times[next] <= t) ++next;
      return next % 2 == 0 ? y : -y;
  }
  return 0.0;
}

std::vector<Policy> Policies(int runs, double horizon, std::uint64_t seed, int dof) {
  std::vector<Policy> out;
  const Policy::Kind fixed[] = {Policy::Kind::kSignZ, Policy::Kind::kSignS, Policy::Kind::kSignZPlusS};
  for (const Policy::Kind k : fixed) {
    if (static_cast<int>(out.size()) < runs) out.push_back(Policy{k, {}});
  }
  std::mt19937_64 rng(seed + static_cast<std::uint64_t>(dof));
  std::exponential_distribution<double> gap(20.0 / horizon);
  while (static_cast<int>(out.size()) < runs) {
    Policy p{Policy::Kind::kRandom, {}};
    for (double t = gap(rng); t < horizon && p.switch_times.size() < 1000; t += gap(rng)) p.switch_times.push_back(t);
    out.push_back(std::move(p));
  }
  return out;
}

/// One run of the reduced loop: entry into {V ≤ v_target}, max |s| after it, |s| at the end.
struct Run {
  double entry_time{kNaN};     ///< NaN: not within the horizon
  double max_s_after{0.0};     ///< max |s| from the entry to the end of the horizon
  double final_s{0.0};
  double horizon{0.0};
  bool diverged{false};
};

/// RK4 at step h with Γ̇ held over each step (continuous-time reduced loop).
Run SimulateContinuous(const DofGains& g, double y, const Policy& policy, double v_target,
                       double s0, double z0, double h, long steps) {
  Run run;
  ReducedLoopState x{s0, z0};
  std::size_t next = 0;
  double t = 0.0;
  auto v_of = [&](const ReducedLoopState& st) { return LyapunovV(g, st.s, st.z); };
  for (long k = 0; k <= steps; ++k) {
    if (!(std::isfinite(x.s) && std::isfinite(x.z)) || std::abs(x.s) > 1e150) {
      run.diverged = true;
      break;
    }
    if (std::isnan(run.entry_time) && v_of(x) <= v_target) run.entry_time = t;
    if (!std::isnan(run.entry_time)) run.max_s_after = std::max(run.max_s_after, std::abs(x.s));
    run.final_s = std::abs(x.s);
    if (k == steps) break;
    const double gd = PolicyGammaDot(policy, g, y, x.s, x.z, t, next);
    const auto f = [&](const ReducedLoopState& st) {
      return ReducedLoopRhs(g, st, t, GammaDotProfile::kConstant, gd);  // [Paper, Eq. (44)], Γ̇ = gd
    };
    const ReducedLoopState k1 = f(x);
    const ReducedLoopState k2 = f({x.s + 0.5 * h * k1.s, x.z + 0.5 * h * k1.z});
    const ReducedLoopState k3 = f({x.s + 0.5 * h * k2.s, x.z + 0.5 * h * k2.z});
    const ReducedLoopState k4 = f({x.s + h * k3.s, x.z + h * k3.z});
    x.s += h / 6.0 * (k1.s + 2.0 * k2.s + 2.0 * k3.s + k4.s);
    x.z += h / 6.0 * (k1.z + 2.0 * k2.z + 2.0 * k3.z + k4.z);
    t += h;
  }
  run.horizon = t;
  return run;
}

/// The sampled loop at the controller period dt: the control terms −k₁⌈s_k⌋^((m−1)/m) − k₂s_k − ζ_k held over
/// the period, ζ_{k+1} = ζ_k + dt(k₃⌈s_k⌋^((m−2)/m) + k₄s_k) as control::Fstsmc advances it, and the lumped Γ
/// with Γ̇ = ±Y held over the period, so s_{k+1} = s_k + dt(u_k + Γ_k) + ½Γ̇_k dt² exactly (z = Γ − ζ).
Run SimulateSampled(const DofGains& g, double y, const Policy& policy, double v_target, double s0, double z0,
                    double dt, long steps) {
  Run run;
  double s = s0, zeta = -z0, gamma = 0.0, t = 0.0;
  std::size_t next = 0;
  for (long k = 0; k <= steps; ++k) {
    const double z = gamma - zeta;
    if (!(std::isfinite(s) && std::isfinite(z)) || std::abs(s) > 1e150) {
      run.diverged = true;
      break;
    }
    if (std::isnan(run.entry_time) && LyapunovV(g, s, z) <= v_target) run.entry_time = t;
    if (!std::isnan(run.entry_time)) run.max_s_after = std::max(run.max_s_after, std::abs(s));
    run.final_s = std::abs(s);
    if (k == steps) break;
    const double gd = PolicyGammaDot(policy, g, y, s, z, t, next);
    const double u = -g.k1 * SignedPow(s, (g.m - 1.0) / g.m) - g.k2 * s;
    const double zeta_dot = g.k3 * SignedPow(s, (g.m - 2.0) / g.m) + g.k4 * s;
    s += dt * (u - zeta + gamma) + 0.5 * gd * dt * dt;
    zeta += dt * zeta_dot;
    gamma += gd * dt;
    t += dt;
  }
  run.horizon = t;
  return run;
}

/// A step that RK4 resolves for the linear part of (44) (eigenvalues of [−k₂ 1; −k₄ 0]).
double StableStep(const DofGains& g, double dt_max) {
  const double rate = g.k2 + std::sqrt(g.k4) + g.k1 + std::sqrt(g.k3);
  return std::min(dt_max, 0.5 / std::max(rate, 1e-300));
}

/// Falsification of a DOF whose gains are not all positive: Γ̇ ≡ 0 from a few states (including, for K₄ < 0,
/// beyond the spurious equilibria |s| = (k₃/−k₄)^(m/2) with ṡ = 0, and for K₁ < 0 close to s = 0); a run whose
/// |s| grows tenfold refutes convergence.
std::optional<Counterexample> FindDivergence(const DofGains& g, const Theorem2Options& o) {
  if (!(std::isfinite(g.k1) && std::isfinite(g.k2) && std::isfinite(g.k3) && std::isfinite(g.k4) &&
        std::isfinite(g.m) && g.m > 1.0)) {
    return std::nullopt;
  }
  std::vector<double> s_starts = {1e-2, 1.0, 1e2};
  if (g.k4 < 0.0 && g.k3 > 0.0) s_starts.push_back(2.0 * std::pow(g.k3 / -g.k4, g.m / 2.0));
  // K₁ < 0: near s = 0 the term −k₁⌈s⌋^((m−1)/m) pushes outwards and dominates k₂s for |s| < (|k₁|/k₂)^m.
  if (g.k1 < 0.0 && g.k2 > 0.0) s_starts.push_back(1e-3 * std::pow(-g.k1 / g.k2, g.m));
  // A step that resolves the linear part; the runs start away from s = 0, where the fractional terms are smooth.
  const double h = 0.2 * StableStep(DofGains{g.m, std::abs(g.k1), std::abs(g.k2), std::abs(g.k3), std::abs(g.k4), g.c},
                                    1.0);
  const Policy zero_input{Policy::Kind::kSignZ, {}};
  for (const double s0 : s_starts) {
    for (const bool on_manifold : {false, true}) {
      // on_manifold: z₀ with ṡ(0) = 0
      const double z0 = on_manifold ? g.k1 * SignedPow(s0, (g.m - 1.0) / g.m) + g.k2 * s0 : 0.0;
      const Run run = SimulateContinuous(g, 0.0, zero_input, -1.0, s0, z0, h, o.max_steps);
      if (run.diverged || run.final_s >= 10.0 * std::abs(s0)) {
        Counterexample ce;
        ce.description = fmt::format(
            "reduced loop (44), Gammadot = 0, RK4 step {} s: |s| grows from {} to {} by t = {} s", G(h), G(s0),
            run.diverged ? std::string("beyond 1e150") : G(run.final_s), G(run.horizon));
        ce.state = {s0, z0};
        ce.time = run.horizon;
        ce.value = run.diverged ? 1e150 : run.final_s;
        ce.limit = std::abs(s0);
        ce.confirmed_by_simulation = true;
        return ce;
      }
    }
  }
  return std::nullopt;
}

bool Positive(double x) { return std::isfinite(x) && x > 0.0; }

/// Why the full closed loop (control::Fstsmc with the 6-DOF plant, `uuvsmc simulate`) cannot confirm a
/// counterexample of these gains: control::Fstsmc takes only gains that FstsmcGains::Validate accepts (m > 2 and
/// C, K₁…K₄ positive), and rejects the others as bad input (`simulate` exits 2). Empty when it accepts them.
/// docs/certify.md "Theorem 2: falsification in the reduced and the full loop".
std::string FullLoopRejection(const control::FstsmcGains& gains) {
  try {
    gains.Validate();
  } catch (const InputError& e) {
    return fmt::format("full loop not simulated: control::Fstsmc rejects these gains as bad input ({}), so the "
                       "counterexample is of the reduced loop (44), the model Theorem 2 is stated for",
                       e.what());
  }
  return {};
}

}  // namespace

void Theorem2Options::Validate() const {
  CheckRange("theorem2.reduced_dt", reduced_dt, reduced_dt > 0.0 && reduced_dt <= 1.0, "a step in (0, 1] s");
  CheckRange("theorem2.sample_dt", sample_dt, sample_dt > 0.0 && sample_dt <= 1.0, "a period in (0, 1] s");
  if (falsification_runs < 0 || falsification_runs > 1000) {
    throw InputError("theorem2.falsification_runs", std::to_string(falsification_runs), "an integer in [0, 1000]");
  }
  if (max_steps < 100 || max_steps > 100000000) {
    throw InputError("theorem2.max_steps", std::to_string(max_steps), "an integer in [100, 1e8]");
  }
}

TheoremReport CertifyTheorem2(const control::FstsmcGains& gains, const CertifyAssumptions& assumptions,
                              const Theorem2Options& options) {
  options.Validate();
  if (!assumptions.gamma_dot_bound) {
    throw InputError("assumptions.gamma_dot_bound", "unset", "Y ≥ 0 per DOF (derived by the caller when not given)");
  }
  const Vector6& y_all = *assumptions.gamma_dot_bound;
  for (int i = 0; i < kDof; ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    CheckRange("assumptions.gamma_dot_bound" + idx, y_all[i], y_all[i] >= 0.0, "a finite value ≥ 0");
    CheckRange("assumptions.s0_bound" + idx, assumptions.s0_bound[i], assumptions.s0_bound[i] >= 0.0,
               "a finite value ≥ 0");
    CheckRange("assumptions.z0_bound" + idx, assumptions.z0_bound[i], assumptions.z0_bound[i] >= 0.0,
               "a finite value ≥ 0");
  }
  CheckRange("assumptions.kappa_fraction", assumptions.kappa_fraction,
             assumptions.kappa_fraction > 0.0 && assumptions.kappa_fraction < 1.0, "a fraction in (0, 1)");

  TheoremReport report;
  report.id = "theorem2";
  report.statement =
      "Per DOF i, every solution of the reduced loop (44) with |Gammadot_i| ≤ Y_i from |s_i(0)| ≤ s0_bound_i, "
      "|z_i(0)| ≤ z0_bound_i enters Q3 = {V ≤ V_Q} by T3 and stays in it, so |s_i| ≤ ultimate_s for t ≥ T3 "
      "(practical convergence for Y_i > 0; finite-time convergence to s_i = 0 when Y_i = 0); on s = 0 the "
      "tracking error obeys de/dt = −C_s e and decays exponentially (up to the current estimation error). "
      "Continuous time: the sampled controller is simulated, not covered (bound ultimate_s_sampled).";

  // m > 2: the law is continuous and Lemma 4's exponent a₃ = (2m−3)/(2m−2) lies in (½, 1).
  const bool m_ok = std::isfinite(gains.m) && gains.m > 2.0;
  {
    Condition c;
    c.id = "theorem2.m_gt_2";
    c.reference = "docs/equations.md §7.6 [Paper, Lemma 4, Eq. (53)]";
    c.verdict = m_ok ? Verdict::kProven : Verdict::kInconclusive;
    c.margin = std::isfinite(gains.m) ? (gains.m - 2.0) / gains.m : kNaN;
    c.reason = m_ok ? "m = " + G(gains.m) + " > 2: a3 = " + G(Lemma4Exponent(gains.m)) + " in (1/2, 1)"
                    : "m = " + G(gains.m) + " ≤ 2: Lemma 4 (corrected) needs a3 = (2m−3)/(2m−2) in (1/2, 1); the "
                      "theorem's argument does not apply (which is not a counterexample)";
    report.conditions.push_back(std::move(c));
  }

  double y_max = 0.0;
  for (int i = 0; i < kDof; ++i) {
    const DofGains g = DofOf(gains, i);
    const double y = y_all[i];
    y_max = std::max(y_max, y);
    // Gains positive.
    const bool positive = Positive(g.k1) && Positive(g.k2) && Positive(g.k3) && Positive(g.k4) && Positive(g.c);
    {
      Condition c;
      c.id = "theorem2.gains_positive";
      c.dof = i;
      c.reference = "docs/equations.md §6 [Paper, Eq. (41)]";
      c.margin = std::min({g.k1, g.k2, g.k3, g.k4, g.c}) / std::max({std::abs(g.k1), std::abs(g.k2), std::abs(g.k3),
                                                                    std::abs(g.k4), std::abs(g.c), 1e-300});
      if (positive) {
        c.verdict = Verdict::kProven;
        c.reason = "K1..K4 and C of this DOF are positive";
      } else if (const std::optional<Counterexample> ce = FindDivergence(g, options); ce) {
        c.verdict = Verdict::kRefuted;
        c.counterexample = ce;
        const std::string full = FullLoopRejection(gains);
        if (!full.empty()) c.counterexample->description += "; " + full;
        c.reason = "a gain is not positive and the reduced loop (44) diverges: " + c.counterexample->description;
      } else {
        c.verdict = Verdict::kInconclusive;
        c.reason = "a gain is not positive (K1..K4, C must be > 0) and no diverging trajectory was found";
      }
      report.conditions.push_back(std::move(c));
    }

    Condition dec;
    dec.id = "theorem2.decomposition";
    dec.dof = i;
    dec.reference = kReference;
    DofCertificate cert;
    if (positive && std::isfinite(g.m) && g.m > 1.0) {
      cert = CachedCertifyDof(g, y, options.optimise_split);
      dec.margin = cert.margin;
      dec.reason = cert.reason;
      if (cert.proven && m_ok) {
        dec.verdict = Verdict::kProven;
        dec.certificate = cert.certificate;
      } else if (cert.proven) {
        dec.verdict = Verdict::kInconclusive;
        dec.reason += "; but m ≤ 2, so Lemma 4 does not apply";
      }
    } else {
      dec.margin = kNaN;
      dec.reason = "not evaluated: the gains of this DOF are not all positive or m ≤ 1";
    }

    // Bounds from the initial set, and the simulated counterparts.
    CertifiedBound t3{"T3", i, std::nullopt, "s", "", std::nullopt};
    CertifiedBound us{"ultimate_s", i, std::nullopt, "", "", std::nullopt};
    CertifiedBound uss{"ultimate_s_sampled", i, std::nullopt, "", "", std::nullopt};
    const double s0 = assumptions.s0_bound[i], z0 = assumptions.z0_bound[i];
    if (cert.proven && m_ok) {
      const Lemma4Constants k = ConstantsOf(g, cert, y, assumptions.kappa_fraction);
      const double v0 = InitialV(g, cert.pi, s0, z0);
      const TimeBound tb = y > 0.0 ? Lemma4Time(k.b, k.c, k.d, k.a3, k.kappa1, k.kappa2, v0)
                                   : Lemma3Time(k.c, k.b, k.a3, v0);
      t3.value = tb.value;
      t3.meaning = y > 0.0 ? fmt::format("time for V = xi^T Pi xi to enter Q3 = {{V < {}}} from V(0) ≤ {} (|s(0)| ≤ "
                                         "{}, |z(0)| ≤ {}), Lemma 4 with b = {}, c = {}, d = {}, a3 = {}",
                                         G(k.v_q), G(v0), G(s0), G(z0), G(k.b), G(k.c), G(k.d), G(k.a3))
                           : fmt::format("time to s = z = 0 (Y = 0) from V(0) ≤ {} (|s(0)| ≤ {}, |z(0)| ≤ {}), "
                                         "Lemma 3 with b = {}, c = {}, a3 = {}",
                                         G(v0), G(s0), G(z0), G(k.c), G(k.b), G(k.a3));
      us.value = k.s_ultimate;
      us.meaning = y > 0.0 ? fmt::format("max |s| over Q3 = {{V ≤ {}}}, which the trajectory does not leave after T3",
                                         G(k.v_q))
                           : "s = 0 after T3 (Y = 0)";
      uss.value = k.s_ultimate;
      uss.meaning = fmt::format(
          "the continuous-time bound ultimate_s against the max |s| of the loop sampled at dt = {} s (control terms "
          "and zeta held over the period, zeta advanced at dt as control::Fstsmc), after it enters Q3; the theorem "
          "is continuous-time and does not cover the sampled loop: this is a measurement, not a bound",
          G(options.sample_dt));
      if (options.simulate && options.falsification_runs > 0) {
        const double t3v = tb.value.value_or(0.0);
        const double settle = 20.0 / std::max(k.c, 1e-300);
        const double h = StableStep(g, options.reduced_dt);
        const double horizon = std::max(2.0 * t3v, std::min(settle, 1e6));
        const long steps = std::min(options.max_steps, static_cast<long>(std::ceil(horizon / h)));
        const long sampled_steps =
            std::min(options.max_steps, static_cast<long>(std::ceil(horizon / options.sample_dt)));
        const double v_target = y > 0.0 ? k.v_q : kVFloorFraction * v0;
        const std::vector<Policy> policies = Policies(options.falsification_runs, horizon, options.seed, i);
        double worst_entry = 0.0, worst_s = 0.0, worst_sampled = 0.0;
        bool all_entered = true, any_sampled_diverged = false, sampled_entered = true;
        for (const double ss : {-1.0, 1.0}) {
          for (const double zs : {-1.0, 1.0}) {
            for (const Policy& p : policies) {
              const Run r = SimulateContinuous(g, y, p, v_target, ss * s0, zs * z0, h, steps);
              if (std::isnan(r.entry_time)) all_entered = false;
              else worst_entry = std::max(worst_entry, r.entry_time);
              worst_s = std::max(worst_s, r.max_s_after);
              const Run rs = SimulateSampled(g, y, p, v_target, ss * s0, zs * z0, options.sample_dt, sampled_steps);
              any_sampled_diverged = any_sampled_diverged || rs.diverged;
              if (std::isnan(rs.entry_time)) sampled_entered = false;
              worst_sampled = std::max(worst_sampled, rs.max_s_after);
            }
          }
        }
        const double simulated_horizon = static_cast<double>(steps) * h;
        if (all_entered) t3.simulated = worst_entry;
        t3.meaning += fmt::format("; simulated: the latest entry over {} bang-bang runs from the 4 corners "
                                  "(RK4, step {} s, horizon {} s{})",
                                  4 * policies.size(), G(h), G(simulated_horizon),
                                  all_entered ? "" : "; some runs did not enter within the horizon");
        us.simulated = worst_s;
        us.meaning += fmt::format("; simulated: the max |s| after entry over the same runs, to t = {} s",
                                  G(simulated_horizon));
        uss.simulated = worst_sampled;
        if (any_sampled_diverged || !sampled_entered) {
          uss.meaning += any_sampled_diverged ? "; the sampled loop diverged in some run" :
                                                "; the sampled loop did not enter Q3 in some run";
        }
      }
    } else if (options.simulate && options.falsification_runs > 0 && positive && std::isfinite(g.m) && g.m > 1.0) {
      // Inconclusive: the worst trajectory of the falsification search, |s| at the end of the horizon.
      const double h = StableStep(g, options.reduced_dt);
      const long steps = options.max_steps;
      const double horizon = static_cast<double>(steps) * h;
      const std::vector<Policy> policies = Policies(options.falsification_runs, horizon, options.seed, i);
      Counterexample worst;
      worst.value = -1.0;
      const double start_s = s0 > 0.0 ? s0 : 1.0, start_z = z0;
      for (const double ss : {-1.0, 1.0}) {
        for (const Policy& p : policies) {
          const Run r = SimulateContinuous(g, y, p, -1.0, ss * start_s, start_z, h, steps);
          const double v = r.diverged ? 1e150 : r.final_s;
          if (v > worst.value) {
            worst.value = v;
            worst.state = {ss * start_s, start_z};
            worst.time = r.horizon;
            worst.description = "reduced loop (44), " + p.Describe() + ", RK4 step " + G(h) + " s: |s| at the end of "
                                "the horizon";
          }
        }
      }
      worst.limit = start_s;
      worst.confirmed_by_simulation = false;
      if (const std::string full = FullLoopRejection(gains); !full.empty()) worst.description += "; " + full;
      dec.counterexample = worst;
    }
    report.conditions.push_back(std::move(dec));
    report.bounds.push_back(std::move(t3));
    report.bounds.push_back(std::move(us));
    report.bounds.push_back(std::move(uss));
  }

  report.inverse_margins.push_back(
      InverseMargin{"gamma_dot_bound", y_max, std::nullopt, "largest"});  // Y enters T3 and Q3 only

  std::vector<Verdict> verdicts;
  for (const Condition& c : report.conditions) verdicts.push_back(c.verdict);
  report.verdict = Combine(verdicts);
  return report;
}

}  // namespace uuvsmc::verify
