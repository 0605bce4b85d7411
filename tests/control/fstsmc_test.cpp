// FSTSMC [Paper, Eqs. (34)–(41)] against the law written out independently (tests/control/reference_model.hpp),
// and in closed loop with the exact model: the realised ṡ follows the reaching law (40), and on s = 0 the error
// decays as ė = −C e.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "reference_model.hpp"
#include "samples.hpp"
#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"

namespace {

using uuvsmc::StepStatus;
using uuvsmc::Vector12;
using uuvsmc::Vector6;
using uuvsmc::signals::ControlInput;
using uuvsmc::control::Fstsmc;
using uuvsmc::control::FstsmcGains;
using uuvsmc::control::VfDotMode;
using namespace uuvsmc_test;

// τ is a few 10⁴ N; the reference J̇v carries a finite-difference error ≈ 1e-10 relative (reference_model.hpp),
// so agreement to 1e-8 of the largest component is well above round-off and far below any formula error.
constexpr double kLawRelTol = 1e-8;

uuvsmc::model::Vehicle PaperVehicle() { return uuvsmc::model::Vehicle(uuvsmc::model::VehicleParams::Paper()); }

/// Non-default gains so that every term of (41) is visible at the sample.
FstsmcGains TestGains() {
  FstsmcGains g;
  g.m = 3.0;
  g.C = V6(0.8, 1.0, 1.2, 1.5, 2.0, 2.5);
  g.K1 = V6(0.5, 0.6, 0.7, 0.8, 0.9, 1.0);
  g.K2 = V6(0.3, 0.2, 0.1, 5.0, 4.0, 3.0);
  g.K3 = V6(0.4, 0.3, 0.2, 0.5, 0.6, 0.7);
  g.K4 = V6(0.2, 0.25, 0.3, 0.35, 0.4, 0.45);
  g.vf_dot_mode = VfDotMode::kLiteral;
  return g;
}

/// s = J(η)v_r + v̂_f − η̇_d + C(η − η_d) [Paper, Eq. (37)], written out.
Vector6 RefSlidingVariable(const ControlInput& in, const FstsmcGains& g) {
  return RefJ(in.eta) * in.v_r + in.estimate.v_f_hat - in.ref.eta_d_dot +
         g.C.cwiseProduct(RefPoseError(in.eta, in.ref.eta_d));
}

/// τ of (41) as boxed in docs/equations.md §6, for a given ζ and v̂̇_f.
Vector6 RefFstsmcTau(const ControlInput& in, const FstsmcGains& g, const Vector6& zeta, const Vector6& vf_dot) {
  const Vector6 m = RefMassDiagonal();
  const Vector6 e_dot_hat = RefJ(in.eta) * in.v_r + in.estimate.v_f_hat - in.ref.eta_d_dot;
  const Vector6 s = e_dot_hat + g.C.cwiseProduct(RefPoseError(in.eta, in.ref.eta_d));
  const Vector6 j_inv_a = RefJInverse(in.eta) * (RefJDotTimes(in.eta, in.v_r) + vf_dot - in.ref.eta_d_ddot);
  const Vector6 j_inv_b = RefJInverse(in.eta) * g.C.cwiseProduct(e_dot_hat);
  const Vector6 j_inv_c =
      RefJInverse(in.eta) * (g.K1.cwiseProduct(RefSignedPow(s, (g.m - 1.0) / g.m)) + g.K2.cwiseProduct(s));
  const Vector6 j_inv_d = RefJInverse(in.eta) * zeta;
  return RefF(in.v_r, in.eta) - m.cwiseProduct(in.estimate.tau_md_hat) - m.cwiseProduct(j_inv_a) -
         m.cwiseProduct(j_inv_b) - m.cwiseProduct(j_inv_c) - m.cwiseProduct(j_inv_d);
}

// ---------------------------------------------------------------------------------------------------------------
// Plant for the closed-loop tests: η̇ = J(η)v_r, v̇_r = M⁻¹(τ − f), exact model, no current or disturbance, τ held
// over each control period (ZOH), classic RK4 with `substeps` steps per period. τ_cmd is applied directly, with
// no thruster allocation, so nothing saturates and (41) acts unmodified. Uses the library's model
// (Vehicle::Acceleration, Jacobian), which tests/model checks separately.
struct Plant {
  const uuvsmc::model::Vehicle& vehicle;
  Vector12 Derivative(const Vector12& x, const Vector6& tau) const {
    uuvsmc::Matrix6 j;
    BOOST_REQUIRE(uuvsmc::model::Jacobian(x.head<6>(), &j) == StepStatus::kOk);
    Vector12 dx;
    dx.head<6>() = j * x.tail<6>();
    dx.tail<6>() = vehicle.Acceleration(x.tail<6>(), x.head<6>(), tau);
    return dx;
  }
  void Advance(Vector12* x, const Vector6& tau, double dt, int substeps) const {
    const double h = dt / substeps;
    for (int i = 0; i < substeps; ++i) {
      const Vector12 k1 = Derivative(*x, tau);
      const Vector12 k2 = Derivative(*x + 0.5 * h * k1, tau);
      const Vector12 k3 = Derivative(*x + 0.5 * h * k2, tau);
      const Vector12 k4 = Derivative(*x + h * k3, tau);
      *x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
};

/// The paper's helix (54), written out.
uuvsmc::signals::Reference Helix(double t) {
  uuvsmc::signals::Reference r;
  r.eta_d = V6(5.0 * std::sin(0.05 * t), 5.0 * std::cos(0.05 * t), 0.05 * t, 0.0, 0.0, 0.0);
  r.eta_d_dot = V6(0.25 * std::cos(0.05 * t), -0.25 * std::sin(0.05 * t), 0.05, 0.0, 0.0, 0.0);
  r.eta_d_ddot = V6(-0.0125 * std::sin(0.05 * t), -0.0125 * std::cos(0.05 * t), 0.0, 0.0, 0.0, 0.0);
  return r;
}

struct ReachingRun {
  double max_deviation{0.0};  ///< max over samples and DOFs of |Δs/Δt − (−K₁⌈s⌋^((m−1)/m) − K₂s − ζ)|
  double max_law{0.0};        ///< max |reaching law| seen, the scale of the comparison
  int sign_changes{0};        ///< samples where some component of s changed sign
};

/// Closed loop FSTSMC + exact plant; compares the realised finite difference (s_{k+1} − s_k)/Δt with the reaching
/// law (40) evaluated at sample k from s_k and ζ_k (the values that entered τ_k).
ReachingRun RunReaching(double dt, double t_end) {
  const auto vehicle = PaperVehicle();
  FstsmcGains gains = TestGains();
  Fstsmc controller(vehicle, gains);
  Plant plant{vehicle};
  Vector12 x;
  const auto ref0 = Helix(0.0);
  x.head<6>() = ref0.eta_d + V6(0.3, -0.2, 0.15, 0.03, -0.025, 0.04);
  x.tail<6>() = V6(0.05, 0.1, -0.05, 0.01, 0.02, -0.015);
  ControlInput in;
  in.eta = x.head<6>();
  in.v_r = x.tail<6>();
  in.ref = ref0;
  controller.Reset(in);
  ReachingRun run;
  const int steps = static_cast<int>(std::lround(t_end / dt));
  Vector6 prev_s = Vector6::Zero(), prev_law = Vector6::Zero();
  Vector6 zeta = Vector6::Zero();  // ζ_k accumulated here by explicit Euler, independently of the controller
  for (int k = 0; k <= steps; ++k) {
    in.t = k * dt;
    in.eta = x.head<6>();
    in.v_r = x.tail<6>();
    in.ref = Helix(in.t);
    Vector6 tau;
    BOOST_REQUIRE(controller.Compute(in, dt, &tau) == StepStatus::kOk);
    const Vector6 s = RefSlidingVariable(in, gains);  // s written out, not the controller's accessor
    if (k > 0) {
      const Vector6 realised = (s - prev_s) / dt;
      run.max_deviation = std::max(run.max_deviation, (realised - prev_law).cwiseAbs().maxCoeff());
      run.max_law = std::max(run.max_law, prev_law.cwiseAbs().maxCoeff());
      for (int i = 0; i < 6; ++i) run.sign_changes += (s[i] * prev_s[i] < 0.0) ? 1 : 0;
    }
    // (40): ṡ = −K₁⌈s⌋^((m−1)/m) − K₂s − ζ, with ζ_k = Σ_{j<k} Δt (K₃⌈s_j⌋^((m−2)/m) + K₄s_j) (explicit Euler).
    BOOST_REQUIRE((controller.zeta() - zeta).cwiseAbs().maxCoeff() <= 1e-12);
    prev_law = -gains.K1.cwiseProduct(RefSignedPow(s, (gains.m - 1.0) / gains.m)) - gains.K2.cwiseProduct(s) - zeta;
    zeta += dt * (gains.K3.cwiseProduct(RefSignedPow(s, (gains.m - 2.0) / gains.m)) + gains.K4.cwiseProduct(s));
    prev_s = s;
    plant.Advance(&x, tau, dt, 4);
  }
  return run;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(fstsmc)

BOOST_AUTO_TEST_CASE(law_matches_written_out_formula_at_two_samples) {
  const auto vehicle = PaperVehicle();
  const FstsmcGains gains = TestGains();
  Fstsmc controller(vehicle, gains);
  const ControlInput a = SampleA();
  const ControlInput b = SampleB();
  controller.Reset(a);
  constexpr double kDt = 1e-3;

  // Sample A, ζ_0 = 0.
  Vector6 tau_a;
  BOOST_REQUIRE(controller.Compute(a, kDt, &tau_a) == StepStatus::kOk);
  const Vector6 s_a = RefSlidingVariable(a, gains);
  BOOST_REQUIRE((s_a.array() < 0.0).count() >= 2);  // the sample exercises the odd extension of ⌈·⌋
  BOOST_REQUIRE((s_a.array() > 0.0).count() >= 2);
  CheckClose(controller.s(), s_a, 1e-12);
  CheckClose(tau_a, RefFstsmcTau(a, gains, Vector6::Zero(), a.estimate.v_f_hat_dot), kLawRelTol);

  // ζ_1 = Δt (K₃⌈s_a⌋^((m−2)/m) + K₄ s_a), one explicit Euler step.
  const Vector6 zeta_1 =
      kDt * (gains.K3.cwiseProduct(RefSignedPow(s_a, (gains.m - 2.0) / gains.m)) + gains.K4.cwiseProduct(s_a));
  CheckClose(controller.zeta_next(), zeta_1, 1e-12);

  // Sample B (heading error across ±π) with ζ_1.
  Vector6 tau_b;
  BOOST_REQUIRE(controller.Compute(b, kDt, &tau_b) == StepStatus::kOk);
  BOOST_TEST(controller.error()[5] == 3.0 + 3.1 - 2.0 * std::numbers::pi, boost::test_tools::tolerance(1e-12));
  CheckClose(controller.zeta(), zeta_1, 1e-12);
  CheckClose(tau_b, RefFstsmcTau(b, gains, zeta_1, b.estimate.v_f_hat_dot), kLawRelTol);
}

BOOST_AUTO_TEST_CASE(paper_gains_law_matches_written_out_formula) {
  const auto vehicle = PaperVehicle();
  FstsmcGains gains;  // the paper's values, K₂ = diag(0.01, 0.01, 0.01, 100, 100, 100)
  gains.vf_dot_mode = VfDotMode::kLiteral;
  Fstsmc controller(vehicle, gains);
  const ControlInput a = SampleA();
  controller.Reset(a);
  Vector6 tau;
  BOOST_REQUIRE(controller.Compute(a, 1e-3, &tau) == StepStatus::kOk);
  CheckClose(tau, RefFstsmcTau(a, gains, Vector6::Zero(), a.estimate.v_f_hat_dot), kLawRelTol);
}

BOOST_AUTO_TEST_CASE(vf_dot_modes_literal_filtered_omit) {
  const auto vehicle = PaperVehicle();
  constexpr double kDt = 2e-3;
  constexpr double kTf = 0.05;
  ControlInput first = SampleA();
  first.estimate.v_f_hat_dot = V6(1.0, -2.0, 0.5, 0.0, 0.1, -0.1);  // x₀, the filter's start
  const ControlInput in = SampleB();                                 // x₁
  for (const VfDotMode mode : {VfDotMode::kLiteral, VfDotMode::kFiltered, VfDotMode::kOmit}) {
    FstsmcGains gains = TestGains();
    gains.vf_dot_mode = mode;
    gains.vf_dot_filter_time_constant = kTf;
    Fstsmc controller(vehicle, gains);
    controller.Reset(first);
    Vector6 tau;
    BOOST_REQUIRE(controller.Compute(in, kDt, &tau) == StepStatus::kOk);
    Vector6 expected_feed;
    if (mode == VfDotMode::kLiteral) expected_feed = in.estimate.v_f_hat_dot;
    if (mode == VfDotMode::kOmit) expected_feed = Vector6::Zero();
    if (mode == VfDotMode::kFiltered) {
      // Exact ZOH discretisation of T_f ẏ = x − y from y₀ = x₀: y₁ = x₀ + (1 − e^(−Δt/T_f))(x₁ − x₀).
      const double a = 1.0 - std::exp(-kDt / kTf);
      expected_feed = first.estimate.v_f_hat_dot + a * (in.estimate.v_f_hat_dot - first.estimate.v_f_hat_dot);
    }
    CheckClose(controller.v_f_hat_dot_used(), expected_feed, 1e-12);
    CheckClose(tau, RefFstsmcTau(in, gains, Vector6::Zero(), expected_feed), kLawRelTol);
  }
}

BOOST_AUTO_TEST_CASE(filtered_feed_converges_to_a_constant_input) {
  // After n samples of a constant x from y₀ = 0: y_n = x (1 − e^(−nΔt/T_f)).
  const auto vehicle = PaperVehicle();
  FstsmcGains gains = TestGains();
  gains.vf_dot_mode = VfDotMode::kFiltered;
  gains.vf_dot_filter_time_constant = 0.05;
  Fstsmc controller(vehicle, gains);
  ControlInput in = SampleA();
  const Vector6 x = in.estimate.v_f_hat_dot;
  in.estimate.v_f_hat_dot.setZero();
  controller.Reset(in);
  in.estimate.v_f_hat_dot = x;
  constexpr double kDt = 1e-3;
  constexpr int kSamples = 100;
  Vector6 tau;
  for (int k = 0; k < kSamples; ++k) BOOST_REQUIRE(controller.Compute(in, kDt, &tau) == StepStatus::kOk);
  CheckClose(controller.v_f_hat_dot_used(), x * (1.0 - std::exp(-kSamples * kDt / 0.05)), 1e-12);
}

BOOST_AUTO_TEST_CASE(realised_sdot_follows_reaching_law_40) {
  // With the exact model and τ held over the period, ṡ(t_k⁺) equals (40) exactly; the finite difference over one
  // period differs by ≈ (Δt/2) s̈ during the hold, which is O(Δt): the deviation must be small against the law
  // and halve with Δt.
  constexpr double kTEnd = 3.0;
  const ReachingRun coarse = RunReaching(1e-3, kTEnd);
  const ReachingRun fine = RunReaching(5e-4, kTEnd);
  BOOST_TEST_MESSAGE("max |Δs/Δt − law|: " << coarse.max_deviation << " (dt 1e-3), " << fine.max_deviation
                                           << " (dt 5e-4); max |law| " << coarse.max_law);
  BOOST_TEST(coarse.max_law > 0.05);  // the law is exercised, not just s ≈ 0
  // Hold error bound ½Δt·|s̈_hold| with |s̈_hold| ≲ (max D_L,ii/M_ii ≈ 2.7 /s)·|ṡ| plus the slow terms: a 1%
  // relative bound at Δt = 1e-3 has a 4× margin over (Δt/2)·2.7·(1 + coupling).
  BOOST_TEST(coarse.max_deviation <= 1e-2 * coarse.max_law);
  const double ratio = coarse.max_deviation / fine.max_deviation;
  BOOST_TEST(ratio >= 1.6);  // first order in Δt: ideal ratio 2
  BOOST_TEST(ratio <= 2.5);
}

BOOST_AUTO_TEST_CASE(on_the_surface_error_decays_as_minus_c_e) {
  // Start on s = 0 (v_r(0) = J⁻¹(η̇_d − C e₀)) with ζ(0) = 0: the reaching law keeps s ≡ 0, so e(t) = e₀ e^(−Ct).
  const auto vehicle = PaperVehicle();
  const FstsmcGains gains = TestGains();
  Fstsmc controller(vehicle, gains);
  Plant plant{vehicle};
  constexpr double kDt = 1e-3;
  constexpr double kTEnd = 2.0;
  const Vector6 e0 = V6(0.4, -0.3, 0.2, 0.05, -0.04, 0.03);
  const auto ref0 = Helix(0.0);
  Vector12 x;
  x.head<6>() = ref0.eta_d + e0;
  x.tail<6>() = RefJInverse(x.head<6>()) * (ref0.eta_d_dot - gains.C.cwiseProduct(e0));
  ControlInput in;
  in.eta = x.head<6>();
  in.v_r = x.tail<6>();
  in.ref = ref0;
  BOOST_REQUIRE(RefSlidingVariable(in, gains).cwiseAbs().maxCoeff() < 1e-15);
  controller.Reset(in);
  const int steps = static_cast<int>(std::lround(kTEnd / kDt));
  double max_s = 0.0;
  double max_error_deviation = 0.0;
  for (int k = 0; k <= steps; ++k) {
    in.t = k * kDt;
    in.eta = x.head<6>();
    in.v_r = x.tail<6>();
    in.ref = Helix(in.t);
    const Vector6 e = RefPoseError(in.eta, in.ref.eta_d);
    Vector6 expected;
    for (int i = 0; i < 6; ++i) expected[i] = e0[i] * std::exp(-gains.C[i] * in.t);
    max_error_deviation = std::max(max_error_deviation, (e - expected).cwiseAbs().maxCoeff());
    max_s = std::max(max_s, RefSlidingVariable(in, gains).cwiseAbs().maxCoeff());
    Vector6 tau;
    BOOST_REQUIRE(controller.Compute(in, kDt, &tau) == StepStatus::kOk);
    plant.Advance(&x, tau, kDt, 4);
  }
  BOOST_TEST_MESSAGE("on-surface run: max |s| " << max_s << ", max |e − e0 exp(−Ct)| " << max_error_deviation);
  // The hold perturbs s by O(Δt²·s̈_hold) per period and the reaching law pulls it back; |e − e₀e^(−Ct)| ≤
  // max|s|/min C. Both are bounded here by 1e-4 of |e₀| (0.4), far below the decay itself (e falls by e^(−2C)).
  BOOST_TEST(max_s <= 1e-4);
  BOOST_TEST(max_error_deviation <= 1e-4 * e0.cwiseAbs().maxCoeff());
}

BOOST_AUTO_TEST_CASE(statuses_singularity_and_non_finite) {
  const auto vehicle = PaperVehicle();
  Fstsmc controller(vehicle, TestGains());
  ControlInput in = SampleA();
  controller.Reset(in);
  const Vector6 sentinel = Vector6::Constant(-123.0);
  Vector6 tau = sentinel;
  in.eta[4] = std::numbers::pi / 2.0;  // θ = 90°: T(Θ) singular
  BOOST_TEST(static_cast<int>(controller.Compute(in, 1e-3, &tau)) ==
             static_cast<int>(StepStatus::kEulerSingularity));
  BOOST_TEST((tau == sentinel));
  in = SampleA();
  in.v_r[2] = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST(static_cast<int>(controller.Compute(in, 1e-3, &tau)) == static_cast<int>(StepStatus::kNonFinite));
  in = SampleA();
  BOOST_TEST(static_cast<int>(controller.Compute(in, 0.0, &tau)) == static_cast<int>(StepStatus::kNonFinite));
  BOOST_TEST((tau == sentinel));
  BOOST_TEST((controller.zeta_next() == Vector6::Zero()));  // failures leave ζ untouched
}

BOOST_AUTO_TEST_SUITE_END()
