// FFTESO baseline (docs/baselines.md §4.2, reconstructed): steps against the right-hand side written out here, and
// convergence on the open-loop plant.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include "../control/reference_model.hpp"
#include "../control/samples.hpp"
#include "open_loop.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/ffteso.hpp"

namespace {

using uuvsmc::StepStatus;
using uuvsmc::Vector6;
using uuvsmc::observer::Ffteso;
using uuvsmc::observer::FftesoGains;
using namespace uuvsmc_test;

uuvsmc::model::Vehicle PaperVehicle() { return uuvsmc::model::Vehicle(uuvsmc::model::VehicleParams::Paper()); }

struct RefState {
  Vector6 eta_hat, v_hat, v_f_hat{Vector6::Zero()}, tau_md_hat{Vector6::Zero()}, v_f_hat_dot{Vector6::Zero()};
};

/// η̂̇ = J(η̂)v̂_r + v̂_f + λ₁e_η + k₁⌈e_η⌋^α;  v̂̇_r = M⁻¹(τ − f(v̂_r, η̂)) + τ̂_MD + λ₁e_v + k₁⌈e_v⌋^α;
/// v̂̇_f = λ₂e_η + k₂⌈e_η⌋^(2α−1);  τ̂̇_MD = λ₂e_v + k₂⌈e_v⌋^(2α−1). Forward Euler.
void RefStep(RefState* x, const FftesoGains& g, const Vector6& eta, const Vector6& v, const Vector6& tau, double dt) {
  const Vector6 e_eta = RefPoseError(eta, x->eta_hat);
  const Vector6 e_v = v - x->v_hat;
  const Vector6 d_eta =
      RefJ(x->eta_hat) * x->v_hat + x->v_f_hat + g.lambda1 * e_eta + g.k1 * RefSignedPow(e_eta, g.alpha);
  const Vector6 d_v = (tau - RefF(x->v_hat, x->eta_hat)).cwiseQuotient(RefMassDiagonal()) + x->tau_md_hat +
                      g.lambda1 * e_v + g.k1 * RefSignedPow(e_v, g.alpha);
  const Vector6 d_vf = g.lambda2 * e_eta + g.k2 * RefSignedPow(e_eta, 2.0 * g.alpha - 1.0);
  const Vector6 d_tau = g.lambda2 * e_v + g.k2 * RefSignedPow(e_v, 2.0 * g.alpha - 1.0);
  x->eta_hat += dt * d_eta;
  x->v_hat += dt * d_v;
  x->v_f_hat += dt * d_vf;
  x->tau_md_hat += dt * d_tau;
  x->v_f_hat_dot = d_vf;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(ffteso)

BOOST_AUTO_TEST_CASE(steps_match_hand_written_rhs) {
  const auto vehicle = PaperVehicle();
  FftesoGains gains;
  gains.lambda1 = 8.0;
  gains.lambda2 = 1.5;
  gains.k1 = 2.5;
  gains.k2 = 15.0;
  gains.alpha = 0.7;
  Ffteso observer(vehicle, gains);
  const Vector6 eta0 = V6(1.0, -2.0, 3.0, 0.1, -0.2, 0.5);
  const Vector6 v0 = V6(0.3, -0.1, 0.05, 0.02, -0.01, 0.04);
  observer.Reset(eta0, v0);
  RefState ref{eta0, v0};
  const Vector6 tau = V6(1500.0, -800.0, 400.0, 200.0, -300.0, 600.0);
  const Vector6 d_eta[3] = {V6(0.01, -0.02, 0.0, 0.003, -0.001, 0.002), V6(0.02, 0.01, -0.01, 0.0, 0.002, -0.001),
                            V6(-0.01, 0.03, 0.005, -0.002, 0.001, 0.004)};
  const Vector6 d_v[3] = {V6(0.05, -0.04, 0.03, 0.01, 0.0, -0.02), V6(-0.02, 0.01, 0.02, -0.01, 0.03, 0.0),
                          V6(0.01, -0.03, -0.01, 0.02, -0.01, 0.01)};
  constexpr double kDt = 1e-3;
  for (int k = 0; k < 3; ++k) {
    BOOST_REQUIRE(observer.Step(eta0 + d_eta[k], v0 + d_v[k], tau, kDt) == StepStatus::kOk);
    RefStep(&ref, gains, eta0 + d_eta[k], v0 + d_v[k], tau, kDt);
    constexpr double kTol = 1e-12;  // same arithmetic in another order
    CheckClose(observer.eta_hat(), ref.eta_hat, kTol);
    CheckClose(observer.v_r_hat(), ref.v_hat, kTol);
    CheckClose(observer.v_f_hat(), ref.v_f_hat, kTol);
    CheckClose(observer.tau_md_hat(), ref.tau_md_hat, kTol);
    CheckClose(observer.estimate().v_f_hat_dot, ref.v_f_hat_dot, kTol);
    CheckClose(observer.tau_d_hat(), RefMassDiagonal().cwiseProduct(ref.tau_md_hat), kTol);
  }
}

BOOST_AUTO_TEST_CASE(converges_on_constant_and_slowly_varying_signals) {
  // ESHSMO-matched defaults (docs/baselines.md §4.3). Continuous injections: no sign chattering, so the error after
  // the transient is far below ESHSMO's β₂Δt = 0.02 at Δt = 1e-3 (docs/baselines.md §4.5 reports 2.4e-5 RMS on a
  // scalar current channel); 1e-3 is a 40× margin on that and still 1/200 of the initial error 0.2–0.3.
  const auto vehicle = PaperVehicle();
  for (const bool varying : {false, true}) {
    Ffteso observer(vehicle, FftesoGains{});
    const BandResult r = RunBand(vehicle, observer, Signals{varying}, 1e-3, 10.0, 12.0);
    BOOST_TEST_MESSAGE("FFTESO varying=" << varying << ": current max " << r.current_max << ", disturbance max "
                                         << r.disturbance_max);
    BOOST_TEST(r.current_max <= 1e-3);
    BOOST_TEST(r.disturbance_max <= 1e-3);
  }
}

BOOST_AUTO_TEST_CASE(statuses_singularity_and_non_finite) {
  const auto vehicle = PaperVehicle();
  Ffteso observer(vehicle, FftesoGains{});
  const Vector6 eta0 = V6(0.0, 0.0, 0.0, 0.0, -std::numbers::pi / 2.0, 0.0);
  observer.Reset(eta0, Vector6::Zero());
  BOOST_TEST(static_cast<int>(observer.Step(eta0, Vector6::Zero(), Vector6::Zero(), 1e-3)) ==
             static_cast<int>(StepStatus::kEulerSingularity));
  observer.Reset(Vector6::Zero(), Vector6::Zero());
  Vector6 bad = Vector6::Zero();
  bad[5] = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST(static_cast<int>(observer.Step(Vector6::Zero(), Vector6::Zero(), bad, 1e-3)) ==
             static_cast<int>(StepStatus::kNonFinite));
  BOOST_TEST((observer.eta_hat() == Vector6::Zero()));
}

BOOST_AUTO_TEST_SUITE_END()
