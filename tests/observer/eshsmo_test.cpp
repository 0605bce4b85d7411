// ESHSMO [Paper, Eq. (12)], component form of docs/equations.md §5.2: steps from known states against the right-hand
// side written out here, and convergence of v̂_f and τ̂_MD on an open-loop plant into a band that scales with β₂Δt.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include "../control/reference_model.hpp"
#include "../control/samples.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/eshsmo.hpp"
#include "open_loop.hpp"

namespace {

using uuvsmc::StepStatus;
using uuvsmc::Vector12;
using uuvsmc::Vector6;
using uuvsmc::observer::Eshsmo;
using uuvsmc::observer::EshsmoGains;
using namespace uuvsmc_test;

uuvsmc::model::Vehicle PaperVehicle() { return uuvsmc::model::Vehicle(uuvsmc::model::VehicleParams::Paper()); }

/// The observer state, advanced by the hand-written right-hand side (forward Euler).
struct RefState {
  Vector6 eta_hat, v_hat, v_f_hat{Vector6::Zero()}, tau_md_hat{Vector6::Zero()};
  Vector6 int_eta{Vector6::Zero()}, int_v{Vector6::Zero()};
  Vector6 v_f_hat_dot{Vector6::Zero()};
};

void RefStep(RefState* x, const EshsmoGains& g, const Vector6& eta, const Vector6& v, const Vector6& tau,
             double dt) {
  const Vector6 m = RefMassDiagonal();
  const Vector6 e_eta = RefPoseError(eta, x->eta_hat);
  const Vector6 e_v = v - x->v_hat;
  // η̂̇ = J(η̂)v̂_r + v̂_f + l₁e_η + β₁sgn(e_η)
  const Vector6 d_eta = RefJ(x->eta_hat) * x->v_hat + x->v_f_hat + g.l1 * e_eta + g.beta1 * RefSgn(e_eta);
  // v̂̇_r = −M⁻¹f(v̂_r, η̂) + M⁻¹τ + τ̂_MD + l₁e_v + β₁sgn(e_v)
  const Vector6 d_v = (tau - RefF(x->v_hat, x->eta_hat)).cwiseQuotient(m) + x->tau_md_hat + g.l1 * e_v +
                      g.beta1 * RefSgn(e_v);
  // v̂̇_f = l₂e_η + β₂sgn(e_η) + β₃∫sgn(e_η),  τ̂̇_MD = l₂e_v + β₂sgn(e_v) + β₃∫sgn(e_v)
  const Vector6 d_vf = g.l2 * e_eta + g.beta2 * RefSgn(e_eta) + g.beta3 * x->int_eta;
  const Vector6 d_tau = g.l2 * e_v + g.beta2 * RefSgn(e_v) + g.beta3 * x->int_v;
  x->eta_hat += dt * d_eta;
  x->v_hat += dt * d_v;
  x->v_f_hat += dt * d_vf;
  x->tau_md_hat += dt * d_tau;
  x->int_eta += dt * RefSgn(e_eta);
  x->int_v += dt * RefSgn(e_v);
  x->v_f_hat_dot = d_vf;
}

void CheckBandScaling(const Signals& sig) {
  constexpr double kBeta2 = 20.0;
  constexpr double kDtCoarse = 1e-3;
  constexpr double kDtFine = 5e-4;
  constexpr double kTWindow = 8.0;  // after sliding on e₁ the reduced error decays at ≥ 0.53/s (docs/equations.md §5.2)
  constexpr double kTEnd = 12.0;
  const auto vehicle = PaperVehicle();
  Eshsmo coarse_observer(vehicle, EshsmoGains{});  // the paper's l₁ = 10, l₂ = 1, β₁ = 2, β₂ = 20, β₃ = 10
  Eshsmo fine_observer(vehicle, EshsmoGains{});
  const BandResult coarse = RunBand(vehicle, coarse_observer, sig, kDtCoarse, kTWindow, kTEnd);
  const BandResult fine = RunBand(vehicle, fine_observer, sig, kDtFine, kTWindow, kTEnd);
  BOOST_TEST_MESSAGE("dt " << kDtCoarse << ": current max/rms " << coarse.current_max << "/" << coarse.current_rms
                           << ", disturbance max/rms " << coarse.disturbance_max << "/" << coarse.disturbance_rms);
  BOOST_TEST_MESSAGE("dt " << kDtFine << ": current max/rms " << fine.current_max << "/" << fine.current_rms
                           << ", disturbance max/rms " << fine.disturbance_max << "/" << fine.disturbance_rms);
  // Converged into a band of the order β₂Δt: docs/equations.md §5.2 [V] measures an RMS error of (0.6–0.7)β₂Δt for the
  // sign-term chattering under forward Euler, so the RMS must lie in [0.25, 1]·β₂Δt. The peak is bounded by
  // 2β₂Δt: each step moves v̂_f (τ̂_MD) by β₂Δt sgn(e) plus O(Δt) terms, and the discrete sliding cycle reverses
  // the sign within two steps. Both are far below the initial errors (x̂₂(0) = 0).
  const double band = kBeta2 * kDtCoarse;
  BOOST_TEST(coarse.current_rms <= band);
  BOOST_TEST(coarse.current_rms >= 0.25 * band);
  BOOST_TEST(coarse.disturbance_rms <= band);
  BOOST_TEST(coarse.disturbance_rms >= 0.25 * band);
  BOOST_TEST(coarse.current_max <= 2.0 * band);
  BOOST_TEST(coarse.disturbance_max <= 2.0 * band);
  BOOST_TEST(coarse.current_max <= 0.2 * coarse.current_initial);
  BOOST_TEST(coarse.disturbance_max <= 0.5 * coarse.disturbance_initial);
  // Sign-term chattering is first order in Δt: halving Δt halves the band (ideal ratio 2).
  const double ratio_c = coarse.current_rms / fine.current_rms;
  const double ratio_d = coarse.disturbance_rms / fine.disturbance_rms;
  BOOST_TEST_MESSAGE("band ratios (rms): current " << ratio_c << ", disturbance " << ratio_d);
  BOOST_TEST(ratio_c >= 1.6);
  BOOST_TEST(ratio_c <= 2.5);
  BOOST_TEST(ratio_d >= 1.6);
  BOOST_TEST(ratio_d <= 2.5);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(eshsmo)

BOOST_AUTO_TEST_CASE(steps_match_hand_written_rhs) {
  const auto vehicle = PaperVehicle();
  EshsmoGains gains;
  gains.l1 = 7.0;  // distinct values, so a swapped gain shows
  gains.l2 = 1.5;
  gains.beta1 = 2.5;
  gains.beta2 = 18.0;
  gains.beta3 = 11.0;
  Eshsmo observer(vehicle, gains);
  const Vector6 eta0 = V6(1.0, -2.0, 3.0, 0.1, -0.2, 0.5);
  const Vector6 v0 = V6(0.3, -0.1, 0.05, 0.02, -0.01, 0.04);
  observer.Reset(eta0, v0);
  RefState ref{eta0, v0};
  constexpr double kDt = 1e-3;
  // Three steps with measurements that give mixed error signs; in the first, e_η[2] and e_v[4] are exactly 0
  // (sgn(0) = 0 must contribute nothing).
  const Vector6 eta_meas[3] = {eta0 + V6(0.01, -0.02, 0.0, 0.003, -0.001, 0.002),
                               eta0 + V6(0.02, 0.01, -0.01, 0.0, 0.002, -0.001),
                               eta0 + V6(-0.01, 0.03, 0.005, -0.002, 0.001, 0.004)};
  const Vector6 v_meas[3] = {v0 + V6(0.05, -0.04, 0.03, 0.01, 0.0, -0.02), v0 + V6(-0.02, 0.01, 0.02, -0.01, 0.03, 0.0),
                             v0 + V6(0.01, -0.03, -0.01, 0.02, -0.01, 0.01)};
  const Vector6 tau = V6(1500.0, -800.0, 400.0, 200.0, -300.0, 600.0);
  for (int k = 0; k < 3; ++k) {
    BOOST_REQUIRE(observer.Step(eta_meas[k], v_meas[k], tau, kDt) == StepStatus::kOk);
    RefStep(&ref, gains, eta_meas[k], v_meas[k], tau, kDt);
    constexpr double kTol = 1e-12;  // the same arithmetic in another order: round-off only
    CheckClose(observer.eta_hat(), ref.eta_hat, kTol);
    CheckClose(observer.v_r_hat(), ref.v_hat, kTol);
    CheckClose(observer.v_f_hat(), ref.v_f_hat, kTol);
    CheckClose(observer.tau_md_hat(), ref.tau_md_hat, kTol);
    CheckClose(observer.sgn_integral_eta(), ref.int_eta, kTol);
    CheckClose(observer.sgn_integral_v(), ref.int_v, kTol);
    CheckClose(observer.estimate().v_f_hat_dot, ref.v_f_hat_dot, kTol);
    CheckClose(observer.estimate().v_f_hat, ref.v_f_hat, kTol);
    CheckClose(observer.estimate().tau_md_hat, ref.tau_md_hat, kTol);
    // τ̂_D = M₀ τ̂_MD in newtons.
    CheckClose(observer.tau_d_hat(), RefMassDiagonal().cwiseProduct(ref.tau_md_hat), kTol);
    if (k == 0) {  // sgn(0) = 0: the zero error components added nothing to their ∫sgn
      BOOST_TEST(observer.sgn_integral_eta()[2] == 0.0);
      BOOST_TEST(observer.sgn_integral_v()[4] == 0.0);
      BOOST_TEST(observer.sgn_integral_eta()[0] == kDt);
    }
  }
}

BOOST_AUTO_TEST_CASE(reset_sets_initial_conditions) {
  const auto vehicle = PaperVehicle();
  Eshsmo observer(vehicle, EshsmoGains{});
  const Vector6 eta0 = V6(1.0, 2.0, 3.0, 0.1, 0.2, 0.3);
  const Vector6 v0 = V6(0.1, 0.2, 0.3, 0.01, 0.02, 0.03);
  BOOST_REQUIRE(observer.Step(eta0, v0, Vector6::Constant(100.0), 1e-3) == StepStatus::kOk);
  observer.Reset(eta0, v0);
  BOOST_TEST((observer.eta_hat() == eta0));
  BOOST_TEST((observer.v_r_hat() == v0));
  BOOST_TEST((observer.v_f_hat() == Vector6::Zero()));
  BOOST_TEST((observer.tau_md_hat() == Vector6::Zero()));
  BOOST_TEST((observer.estimate().v_f_hat_dot == Vector6::Zero()));
  BOOST_TEST((observer.sgn_integral_eta() == Vector6::Zero()));
}

BOOST_AUTO_TEST_CASE(constant_current_and_disturbance_band_scales_with_dt) {
  CheckBandScaling(Signals{false});
}

BOOST_AUTO_TEST_CASE(slowly_varying_current_and_disturbance_band_scales_with_dt) {
  CheckBandScaling(Signals{true});
}

BOOST_AUTO_TEST_CASE(statuses_singularity_and_non_finite) {
  const auto vehicle = PaperVehicle();
  Eshsmo observer(vehicle, EshsmoGains{});
  Vector6 eta0 = V6(0.0, 0.0, 0.0, 0.0, std::numbers::pi / 2.0, 0.0);  // θ̂ = 90°: J(η̂) undefined
  observer.Reset(eta0, Vector6::Zero());
  BOOST_TEST(static_cast<int>(observer.Step(eta0, Vector6::Zero(), Vector6::Zero(), 1e-3)) ==
             static_cast<int>(StepStatus::kEulerSingularity));
  BOOST_TEST((observer.eta_hat() == eta0));  // unchanged on failure
  observer.Reset(Vector6::Zero(), Vector6::Zero());
  Vector6 bad = Vector6::Zero();
  bad[1] = std::numeric_limits<double>::infinity();
  BOOST_TEST(static_cast<int>(observer.Step(bad, Vector6::Zero(), Vector6::Zero(), 1e-3)) ==
             static_cast<int>(StepStatus::kNonFinite));
  BOOST_TEST(static_cast<int>(observer.Step(Vector6::Zero(), Vector6::Zero(), Vector6::Zero(), -1e-3)) ==
             static_cast<int>(StepStatus::kNonFinite));
  BOOST_TEST((observer.v_f_hat() == Vector6::Zero()));
}

BOOST_AUTO_TEST_SUITE_END()
