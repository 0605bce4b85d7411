// Theorem 1 in certify mode: sliding invariance of e₁ = 0 and the L1 peak bound of the reduced system (31)
// (include/uuvsmc/verify/certify_observer.hpp, proofs/observer_sliding.md).
#include "uuvsmc/verify/certify_observer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/observer/eshsmo.hpp"
#include "uuvsmc/verify/exact.hpp"

namespace uuvsmc::verify {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------------------------
// Floating-point closed forms of g and ∫|g| (search and reports only).

/// The roots in floating point, by the sign of the double discriminant.
struct FloatRoots {
  bool complex{false};
  double a{0.0}, b{0.0};          // real: −a, −b (a ≤ b)
  double sigma{0.0}, omega{0.0};  // complex
  double t0{0.0};                 // first zero of g
};

FloatRoots Roots(double mu1, double mu2) noexcept {
  FloatRoots r;
  const double disc = mu1 * mu1 - 4.0 * mu2;
  if (disc >= 0.0) {
    const double root_d = std::sqrt(disc);
    r.b = 0.5 * (mu1 + root_d);
    r.a = mu2 / r.b;
    r.t0 = (r.b - r.a) > 1e-12 * r.b ? std::log(r.b / r.a) / (r.b - r.a) : 1.0 / r.a;
  } else {
    r.complex = true;
    r.sigma = 0.5 * mu1;
    r.omega = 0.5 * std::sqrt(-disc);
    r.t0 = std::atan2(r.omega, r.sigma) / r.omega;
  }
  return r;
}

double G(const FloatRoots& r, double t) noexcept {
  if (r.complex) return std::exp(-r.sigma * t) * (std::cos(r.omega * t) - r.sigma / r.omega * std::sin(r.omega * t));
  if (r.b - r.a > 1e-12 * r.b) return (r.b * std::exp(-r.b * t) - r.a * std::exp(-r.a * t)) / (r.b - r.a);
  return (1.0 - r.a * t) * std::exp(-r.a * t);
}

/// F(t) = ∫₀ᵗ g.
double F(const FloatRoots& r, double t) noexcept {
  if (r.complex) return std::exp(-r.sigma * t) * std::sin(r.omega * t) / r.omega;
  if (r.b - r.a > 1e-12 * r.b) return (std::exp(-r.a * t) - std::exp(-r.b * t)) / (r.b - r.a);
  return t * std::exp(-r.a * t);
}

/// ∫₀ᵗ |g| from F at the zeros of g (one zero t0 for real roots; t0 + kπ/ω for complex ones, where
/// F(t_k) = (−1)ᵏ e^(−σt_k)/√μ₂ and the completed lobes sum to a geometric series: O(1) for every t).
double AbsIntegral(const FloatRoots& r, double t) noexcept {
  if (t <= r.t0) return std::fabs(F(r, t));
  if (!r.complex) return 2.0 * F(r, r.t0) - F(r, t);
  const double period = std::numbers::pi / r.omega;
  const double k = std::floor((t - r.t0) / period);  // completed lobes after t0
  const double rho = std::exp(-r.sigma * period);
  const double f0 = std::fabs(F(r, r.t0));           // e^(−σt0)/√μ₂
  // Σ_{j=1..k} (|F(t_j)| + |F(t_{j−1})|) = f0 (1 + ρ) (1 − ρᵏ)/(1 − ρ).
  const double lobes = f0 * (1.0 + rho) * (1.0 - std::pow(rho, k)) / (1.0 - rho);
  const double last = r.t0 + k * period;
  return f0 + lobes + std::fabs(F(r, t) - F(r, last));
}

/// sgn g(s), with sgn(0) = +1 (a zero of g has measure zero).
double SgnG(const FloatRoots& r, double s) noexcept { return G(r, s) >= 0.0 ? 1.0 : -1.0; }

/// ∫₀ˣ sgn g(s) ds, from the zeros of g (the completed lobes after t0 alternate −, +, …: O(1)).
double SgnGIntegral(const FloatRoots& r, double x) noexcept {
  if (x <= r.t0) return x;
  if (!r.complex) return 2.0 * r.t0 - x;
  const double period = std::numbers::pi / r.omega;
  const double k = std::floor((x - r.t0) / period);
  const bool odd = std::fmod(k, 2.0) == 1.0;
  const double completed = odd ? -period : 0.0;
  const double sign = odd ? 1.0 : -1.0;  // the sign of g on the current lobe
  return r.t0 + completed + sign * (x - r.t0 - k * period);
}

// ---------------------------------------------------------------------------------------------------------------
// The bang-bang input attaining the peak at T: ẋ₂(τ) = δ sgn g(T − τ) on [0, T], 0 after; e₂(0) = e₀ sgn g(T).

struct BangBang {
  FloatRoots roots;
  double delta{0.0};
  double t_peak{0.0};
  double x2_0{0.0};  ///< x₂(0) = e₂(0) (x̂₂(0) = 0)

  [[nodiscard]] double Rate(double t) const noexcept { return t < t_peak ? delta * SgnG(roots, t_peak - t) : 0.0; }
  /// x₂(t) = x₂(0) + ∫₀ᵗ ẋ₂ = x₂(0) + δ (S(T) − S(T − t)), S = ∫₀ sgn g.
  [[nodiscard]] double X2(double t) const noexcept {
    const double s = std::min(t, t_peak);
    return x2_0 + delta * (SgnGIntegral(roots, t_peak) - SgnGIntegral(roots, t_peak - s));
  }
};

BangBang MakeBangBang(double mu1, double mu2, double e2_0, double delta, double t_peak) noexcept {
  BangBang in;
  in.roots = Roots(mu1, mu2);
  in.delta = delta;
  in.t_peak = t_peak;
  in.x2_0 = e2_0 * SgnG(in.roots, t_peak);
  return in;
}

/// The reduced system (31) under the input, RK4 at step h; max |e₂| and when.
struct ReducedRun {
  double max_e2{0.0};
  double at{0.0};
};

ReducedRun SimulateReduced(double mu1, double mu2, const BangBang& in, double t_end, double h) noexcept {
  double e2 = in.x2_0;
  double q = 0.0;
  ReducedRun out{std::fabs(e2), 0.0};
  const long n = static_cast<long>(std::ceil(t_end / h));
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * h;
    const auto rhs = [&](double tt, double x, double y, double* dx, double* dy) {
      *dx = -mu1 * x - mu2 * y + in.Rate(tt);
      *dy = x;
    };
    double k1x, k1y, k2x, k2y, k3x, k3y, k4x, k4y;
    rhs(t, e2, q, &k1x, &k1y);
    rhs(t + 0.5 * h, e2 + 0.5 * h * k1x, q + 0.5 * h * k1y, &k2x, &k2y);
    rhs(t + 0.5 * h, e2 + 0.5 * h * k2x, q + 0.5 * h * k2y, &k3x, &k3y);
    rhs(t + h, e2 + h * k3x, q + h * k3y, &k4x, &k4y);
    e2 += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    q += h / 6.0 * (k1y + 2.0 * k2y + 2.0 * k3y + k4y);
    if (std::fabs(e2) > out.max_e2) out = {std::fabs(e2), t + h};
  }
  return out;
}

/// observer::Eshsmo (forward Euler at dt) on a plant whose x₂ is zero except channel `channel`, which follows the
/// input; the plant (η̇ = J(η)v_r + v_f, v̇_r = M⁻¹(τ − f(v_r, η)) + τ_MD, τ = 0, from rest at η = 0) by RK4 at the
/// same step, measured exactly at every step.
struct ObserverRun {
  double max_e2{0.0};       ///< sup_k |e₂,c(t_k)|
  double max_e2_tail{0.0};  ///< sup over t_k ≥ tail_from
  double max_e1{0.0};       ///< sup_k |e₁,c(t_k)|
  bool completed{false};
};

ObserverRun SimulateObserver(const model::Vehicle& vehicle, const observer::EshsmoGains& gains, int channel,
                             const BangBang& in, double t_end, double dt, double tail_from) {
  observer::Eshsmo obs(vehicle, gains);
  Vector6 eta = Vector6::Zero();
  Vector6 v_r = Vector6::Zero();
  obs.Reset(eta, v_r);
  const auto x2_at = [&](double t, Vector6* v_f, Vector6* tau_md) {
    v_f->setZero();
    tau_md->setZero();
    const double x2 = in.X2(t);
    if (channel < kDof) (*v_f)[channel] = x2;
    else (*tau_md)[channel - kDof] = x2;
  };
  const auto plant = [&](double t, const Vector6& e, const Vector6& v, Vector6* de, Vector6* dv) -> bool {
    Vector6 v_f, tau_md;
    x2_at(t, &v_f, &tau_md);
    Matrix6 j;
    if (model::Jacobian(e, &j) != StepStatus::kOk) return false;
    *de = j * v + v_f;
    *dv = vehicle.Acceleration(v, e, Vector6::Zero()) + tau_md;
    return true;
  };
  ObserverRun out;
  const long n = static_cast<long>(std::ceil(t_end / dt));
  const Vector6 zero = Vector6::Zero();
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * dt;
    Vector6 v_f, tau_md;
    x2_at(t, &v_f, &tau_md);
    const double e1 = channel < kDof ? eta[channel] - obs.eta_hat()[channel]
                                     : v_r[channel - kDof] - obs.v_r_hat()[channel - kDof];
    const double e2 = channel < kDof ? v_f[channel] - obs.v_f_hat()[channel]
                                     : tau_md[channel - kDof] - obs.tau_md_hat()[channel - kDof];
    out.max_e1 = std::max(out.max_e1, std::fabs(e1));
    out.max_e2 = std::max(out.max_e2, std::fabs(e2));
    if (t >= tail_from) out.max_e2_tail = std::max(out.max_e2_tail, std::fabs(e2));
    if (k == n) break;
    if (obs.Step(eta, v_r, zero, dt) != StepStatus::kOk) return out;
    Vector6 k1e, k1v, k2e, k2v, k3e, k3v, k4e, k4v;
    if (!plant(t, eta, v_r, &k1e, &k1v) ||
        !plant(t + 0.5 * dt, eta + 0.5 * dt * k1e, v_r + 0.5 * dt * k1v, &k2e, &k2v) ||
        !plant(t + 0.5 * dt, eta + 0.5 * dt * k2e, v_r + 0.5 * dt * k2v, &k3e, &k3v) ||
        !plant(t + dt, eta + dt * k3e, v_r + dt * k3v, &k4e, &k4v)) {
      return out;
    }
    eta += dt / 6.0 * (k1e + 2.0 * k2e + 2.0 * k3e + k4e);
    v_r += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  }
  out.completed = true;
  return out;
}

constexpr std::array<const char*, 12> kChannelNames{"x/v_f,x", "y/v_f,y", "z/v_f,z", "phi/v_f,phi", "theta/v_f,theta",
                                                    "psi/v_f,psi", "u/tau_MD,u", "v/tau_MD,v", "w/tau_MD,w",
                                                    "p/tau_MD,p", "q/tau_MD,q", "r/tau_MD,r"};

ExactNumber Exact(const std::string& name, const exact::Rational& q) {
  const double d = exact::ToDouble(q);
  return {name, exact::ToString(q), d, d};
}
ExactNumber Enclosure(const std::string& name, const std::array<double, 2>& x) { return {name, "", x[0], x[1]}; }

struct ExactMu {
  exact::Rational mu1, mu2, disc;
};

ExactMu ExactMus(const observer::EshsmoGains& g) {
  const exact::Rational b1 = exact::FromDouble(g.beta1);
  const exact::Rational mu1 = exact::FromDouble(g.beta2) / b1;
  const exact::Rational mu2 = exact::FromDouble(g.beta3) / b1;
  return {mu1, mu2, mu1 * mu1 - 4 * mu2};
}

double AutoHorizon(const Theorem1Options& o, double decay) noexcept {
  if (o.horizon > 0.0) return o.horizon;
  if (!(decay > 0.0)) return kMaxTheorem1Horizon;
  return std::clamp(12.0 / decay, 1.0, kMaxTheorem1Horizon);
}

}  // namespace

double ImpulseResponse(double mu1, double mu2, double t) noexcept { return G(Roots(mu1, mu2), t); }

double ImpulseResponseAbsIntegral(double mu1, double mu2, double t) noexcept {
  return AbsIntegral(Roots(mu1, mu2), t);
}

WorstCasePeak FindWorstCasePeak(double mu1, double mu2, double e2_0, double delta, double horizon,
                                double dt) noexcept {
  const FloatRoots r = Roots(mu1, mu2);
  WorstCasePeak best{e2_0, 0.0};
  const long n = static_cast<long>(std::ceil(horizon / dt));
  for (long k = 1; k <= n; ++k) {
    const double t = std::min(horizon, static_cast<double>(k) * dt);
    const double value = std::fabs(G(r, t)) * e2_0 + delta * AbsIntegral(r, t);
    if (value > best.peak) best = {value, t};
  }
  return best;
}

void Theorem1Options::Validate() const {
  const auto require = [](const std::string& field, double x, bool ok, const char* allowed) {
    if (!(std::isfinite(x) && ok)) throw InputError(field, FormatValue(x), allowed);
  };
  for (std::size_t i = 0; i < sampling_dts.size(); ++i) {
    require(fmt::format("theorem1.sampling_dts[{}]", i), sampling_dts[i],
            sampling_dts[i] > 0.0 && sampling_dts[i] <= 0.01, "a step in (0, 0.01] s");
  }
  require("theorem1.horizon", horizon, horizon == 0.0 || (horizon >= 1e-3 && horizon <= kMaxTheorem1Horizon),
          "0 (automatic) or a horizon in [0.001, 60] s");
  require("theorem1.counterexample_dt", counterexample_dt, counterexample_dt > 0.0 && counterexample_dt <= 1e-3,
          "a step in (0, 0.001] s");
}

TheoremReport CertifyTheorem1(const observer::EshsmoGains& gains, const CertifyAssumptions& assumptions,
                              const Theorem1Options& options) {
  gains.Validate();
  options.Validate();
  ValidateObserverAssumptions(assumptions);
  const SlidingNorms sn = ComputeSlidingNorms(gains);
  const ExactMu ex = ExactMus(gains);
  const double mu1 = gains.beta2 / gains.beta1;
  const double mu2 = gains.beta3 / gains.beta1;
  const double beta1 = gains.beta1;
  const double horizon = AutoHorizon(options, sn.decay_rate);
  const model::Vehicle vehicle(options.vehicle);

  TheoremReport rep;
  rep.id = "theorem1";
  rep.statement =
      "ESHSMO from x1_hat(0) = x1(0), x2_hat(0) = 0, int sgn(0) = 0, for every input with |dx2_i/dt| <= delta_i and "
      "|e2_i(0)| <= e2_initial_i: e1 = 0 for all t >= 0 (sliding from t = 0, exact), and |e2_i(t)| <= |g(t)| "
      "|e2_i(0)| + delta_i ||g||_1, an ultimate bound delta_i ||g||_1 approached exponentially (rate decay_rate); "
      "e3 = -mu2 int e2 stays bounded. Not finite-time convergence of e2 or e3 (docs/equations.md 7.7); continuous "
      "time (the sampled observer: ultimate_e2_sampled) [proofs/observer_sliding.md]";

  Condition hurwitz;
  hurwitz.id = "theorem1.hurwitz";
  hurwitz.reference = "proofs/observer_sliding.md §2, [Paper, Eq. (31)]";
  const bool hurwitz_ok = ex.mu1 > 0 && ex.mu2 > 0;
  hurwitz.verdict = hurwitz_ok ? Verdict::kProven : Verdict::kRefuted;
  // Positive gains give a Hurwitz polynomial for every value: no scale-free distance to the boundary exists.
  hurwitz.margin = hurwitz_ok ? 1.0 : -1.0;
  hurwitz.reason = fmt::format("s^2 + mu1 s + mu2 with mu1 = beta2/beta1 = {}, mu2 = beta3/beta1 = {} (exact): {}",
                               FormatValue(mu1), FormatValue(mu2),
                               hurwitz_ok ? "both positive, Hurwitz" : "not Hurwitz");
  if (hurwitz_ok) {
    ProofCertificate c;
    c.kind = "hurwitz-2";
    c.numbers = {Exact("mu1", ex.mu1), Exact("mu2", ex.mu2)};
    hurwitz.certificate = c;
  }
  rep.conditions.push_back(hurwitz);

  int worst_channel = 0;
  double worst_ratio = -kInf;
  double scale_limit = kInf;
  for (int ch = 0; ch < 12; ++ch) {
    const double delta = assumptions.xdot2_bound[ch];
    const double e0 = assumptions.e2_initial[ch];
    Condition c;
    c.id = "theorem1.sliding_invariance";
    c.channel = ch;
    c.dof = ch % kDof;
    c.reference = "proofs/observer_sliding.md §1-§3, [Paper, Eqs. (13), (31)]";
    // The simple sufficient bound e₀ + δ‖g‖₁, and where it fails the split one (never larger).
    const std::array<double, 2> simple = PeakBoundEnclosure(e0, delta, sn);
    const std::array<double, 2> split = SplitPeakBoundEnclosure(e0, delta, sn);
    const bool use_split = !(simple[1] < beta1) && split[1] < beta1;
    const std::array<double, 2> bound = use_split ? split : simple;
    const double ratio = bound[1] / beta1;
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst_channel = ch;
    }
    if (delta > 0.0 && sn.enclosed) scale_limit = std::min(scale_limit, (beta1 - e0) / (delta * sn.l1_hi));
    c.margin = sn.enclosed ? (beta1 - bound[1]) / beta1 : std::numeric_limits<double>::quiet_NaN();
    if (sn.enclosed && bound[1] < beta1) {
      c.verdict = Verdict::kProven;
      c.reason = fmt::format("channel {}: {} <= {} < beta1 = {} ({} roots, ||g||_1 in [{}, {}])", kChannelNames[ch],
                             use_split ? "max(e2_0 + delta F(t*), e2_0 sup_{t>=t*}|g| + delta ||g||_1)"
                                       : "e2_0 + delta ||g||_1",
                             FormatValue(bound[1]), FormatValue(beta1), ToString(sn.root_case), FormatValue(sn.l1_lo),
                             FormatValue(sn.l1_hi));
      ProofCertificate cert;
      cert.kind = use_split ? "sliding-l1-split" : "sliding-l1";
      cert.numbers = {Exact("beta1", exact::FromDouble(gains.beta1)),
                      Exact("beta2", exact::FromDouble(gains.beta2)),
                      Exact("beta3", exact::FromDouble(gains.beta3)),
                      Exact("mu1", ex.mu1),
                      Exact("mu2", ex.mu2),
                      Exact("discriminant", ex.disc),
                      Exact("delta", exact::FromDouble(delta)),
                      Exact("e2_0", exact::FromDouble(e0)),
                      Enclosure("g_l1", {sn.l1_lo, sn.l1_hi})};
      if (use_split) {
        cert.numbers.push_back(Enclosure("g_lobe", {sn.lobe_lo, sn.lobe_hi}));
        cert.numbers.push_back(Enclosure("g_tail", {sn.tail_lo, sn.tail_hi}));
      }
      cert.numbers.push_back(Enclosure("bound", bound));
      c.certificate = cert;
    } else {
      // The sharp worst-case peak (floating point, for the search): the bang-bang input of its time attains it.
      const double dt_grid = std::max(horizon / 2e5, 1e-5);
      const WorstCasePeak peak = FindWorstCasePeak(mu1, mu2, e0, delta, horizon, dt_grid);
      // The input's T: the first grid time where the peak passes halfway from β₁ to its maximum (a shorter
      // counterexample than the maximum itself, with the same clear violation).
      double t_input = peak.time;
      if (peak.peak > beta1) {
        const FloatRoots roots = Roots(mu1, mu2);
        const double level = beta1 + 0.5 * (peak.peak - beta1);
        for (double t = 0.0; t < peak.time; t += dt_grid) {
          if (std::fabs(G(roots, t)) * e0 + delta * AbsIntegral(roots, t) >= level) {
            t_input = t;
            break;
          }
        }
      }
      Counterexample cx;
      const BangBang in = MakeBangBang(mu1, mu2, e0, delta, t_input);
      cx.state = {0.0, in.x2_0, 0.0, t_input, delta};  // e₁(0), e₂(0), q(0), T, δ
      cx.limit = beta1;
      cx.time = t_input;
      cx.value = std::fabs(G(in.roots, t_input)) * e0 + delta * AbsIntegral(in.roots, t_input);
      bool confirmed = false;
      std::string sims;
      if (peak.peak > beta1 * (1.0 + 1e-3) && options.simulate_counterexamples) {
        const double h = options.counterexample_dt;
        const double t_end = t_input + std::max(0.25 * t_input, 200.0 * h);
        const ReducedRun red = SimulateReduced(mu1, mu2, in, t_end, h);
        const ObserverRun full = SimulateObserver(vehicle, gains, ch, in, t_end, h, 0.0);
        const double band = 4.0 * h * beta1;  // the discrete sliding band is below 2 h beta1 while |e2| < beta1
        const bool reduced_ok = red.max_e2 >= beta1;
        const bool full_ok = full.max_e2 >= beta1 && full.max_e1 > band;
        confirmed = reduced_ok && full_ok;
        cx.value = red.max_e2;
        cx.time = red.at;
        sims = fmt::format("; reduced system (31), RK4 h = {} s: max|e2| = {} at t = {} s; observer::Eshsmo at "
                           "dt = {} s on a plant with that x2: max|e2| = {}, max|e1| = {} (sliding band {})",
                           FormatValue(h), FormatValue(red.max_e2), FormatValue(red.at), FormatValue(h),
                           FormatValue(full.max_e2), FormatValue(full.max_e1), FormatValue(band));
      }
      cx.description = fmt::format(
          "channel {}: e1(0) = 0, e2(0) = {}, q(0) = 0; input dx2/dt(tau) = {} sgn g({} - tau) on [0, {}] s, 0 "
          "after (worst-case peak sup_t(|g(t)| e2_0 + delta int_0^t |g|) = {} at t = {} s on a grid of {} s){}",
          kChannelNames[ch], FormatValue(in.x2_0), FormatValue(delta), FormatValue(t_input), FormatValue(t_input),
          FormatValue(peak.peak), FormatValue(peak.time), FormatValue(dt_grid), sims);
      cx.confirmed_by_simulation = confirmed;
      c.counterexample = cx;
      if (confirmed) {
        c.verdict = Verdict::kRefuted;
        c.margin = (beta1 - peak.peak) / beta1;  // the worst case found (floating point)
        c.reason = fmt::format("channel {}: the bang-bang input drives |e2| to {} >= beta1 = {} and e1 leaves 0 "
                               "(confirmed on the reduced system and on observer::Eshsmo)",
                               kChannelNames[ch], FormatValue(cx.value), FormatValue(beta1));
      } else {
        c.verdict = Verdict::kInconclusive;
        c.reason = !sn.enclosed
                       ? fmt::format("channel {}: ||g||_1 could not be enclosed (roots too close to repeated)",
                                     kChannelNames[ch])
                       : fmt::format("channel {}: the bounds e2_0 + delta ||g||_1 <= {} and max(e2_0 + delta F(t*), "
                                     "e2_0 sup_(t>=t*)|g| + delta ||g||_1) <= {} are not below beta1 = {}, and the "
                                     "worst-case peak {} was not confirmed above beta1 by simulation",
                                     kChannelNames[ch], FormatValue(simple[1]), FormatValue(split[1]),
                                     FormatValue(beta1), FormatValue(peak.peak));
      }
    }
    rep.conditions.push_back(c);

    CertifiedBound ult;
    ult.id = "ultimate_e2";
    ult.dof = ch;
    ult.unit = ch < kDof ? "m/s or rad/s (v_f)" : "m/s^2 or rad/s^2 (tau_MD)";
    ult.meaning = fmt::format("channel {}: limsup |e2| <= delta ||g||_1 while e1 = 0 slides (upper end of the "
                              "enclosure)",
                              kChannelNames[ch]);
    if (sn.enclosed || delta == 0.0) ult.value = UltimateBoundEnclosure(delta, sn)[1];
    rep.bounds.push_back(ult);
    CertifiedBound pk;
    pk.id = "peak_e2";
    pk.dof = ch;
    pk.unit = ult.unit;
    pk.meaning = fmt::format("channel {}: sup_t |e2| <= max(e2_0 + delta F(t*), e2_0 sup_(t>=t*)|g| + delta "
                             "||g||_1) <= e2_0 + delta ||g||_1 (valid when the channel's sliding condition is proven)",
                             kChannelNames[ch]);
    if (sn.enclosed || delta == 0.0) pk.value = split[1];
    rep.bounds.push_back(pk);
  }

  CertifiedBound decay;
  decay.id = "decay_rate";
  decay.unit = "1/s";
  decay.meaning = fmt::format("g decays as exp(-rate t) ({} roots; times (1 + rate t) when repeated): "
                              "|e2(t)| - delta int_0^t|g| <= |g(t)| |e2(0)|",
                              ToString(sn.root_case));
  if (sn.enclosed) decay.value = sn.decay_rate;
  rep.bounds.push_back(decay);

  std::vector<Verdict> verdicts;
  for (const Condition& c : rep.conditions) verdicts.push_back(c.verdict);
  rep.verdict = Combine(verdicts);

  if (options.sampling_study && sn.enclosed && rep.verdict == Verdict::kProven) {
    const int ch = worst_channel;
    const double delta = assumptions.xdot2_bound[ch];
    const double e0 = assumptions.e2_initial[ch];
    const BangBang in = MakeBangBang(mu1, mu2, e0, delta, horizon);
    const double tail_from = 0.95 * horizon;
    double tail_g = 0.0;  // sup |g| on [0.95 T, T], floating point
    for (int k = 0; k <= 1000; ++k) {
      tail_g = std::max(tail_g, std::fabs(G(in.roots, tail_from + (horizon - tail_from) * k / 1000.0)));
    }
    for (const double dt : options.sampling_dts) {
      const ObserverRun run = SimulateObserver(vehicle, gains, ch, in, horizon, dt, tail_from);
      CertifiedBound b;
      b.id = "ultimate_e2_sampled";
      b.dof = ch;
      b.unit = ch < kDof ? "m/s or rad/s (v_f)" : "m/s^2 or rad/s^2 (tau_MD)";
      b.value = UltimateBoundEnclosure(delta, sn)[1] + e0 * tail_g;
      b.simulated = run.max_e2_tail;
      b.meaning = fmt::format(
          "channel {} (the smallest margin), observer step dt = {} s (forward Euler, observer::Eshsmo on the "
          "paper-form plant): sup |e2| over t in [{}, {}] s under the worst-case bang-bang input for T = {} s, "
          "against the continuous-time ultimate bound delta ||g||_1 + e2_0 sup|g| on that window; over the whole "
          "run sup|e2| = {} (certified peak {}), max|e1| = {} (continuous time: 0). Covered: this input and "
          "step only; the sampled observer is not proven (its e1 chatters at O(beta1 dt), its e2 at O(beta2 dt)){}",
          kChannelNames[ch], FormatValue(dt), FormatValue(tail_from), FormatValue(horizon), FormatValue(horizon),
          FormatValue(run.max_e2), FormatValue(SplitPeakBoundEnclosure(e0, delta, sn)[1]), FormatValue(run.max_e1),
          run.completed ? "" : "; the run stopped early");
      rep.bounds.push_back(b);
    }
  }

  InverseMargin im;
  im.assumption = "xdot2_scale";
  im.current = 1.0;
  im.direction = "largest";
  if (std::isfinite(scale_limit)) im.limit = std::max(0.0, scale_limit);
  rep.inverse_margins.push_back(im);
  return rep;
}

}  // namespace uuvsmc::verify
