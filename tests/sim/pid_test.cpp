// The PID baseline (control/pid.hpp): gain validation, and the control law checked through what it does to the
// plant: the task-space acceleration it produces, computed here by finite differences of η̇ = J(η)v_r.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/control/pid.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

namespace uuvsmc::control {
namespace {

const model::Vehicle& PaperVehicle() {
  static const model::Vehicle kVehicle(model::VehicleParams::Paper());
  return kVehicle;
}

std::string FieldOf(const PidGains& g) {
  try {
    g.Validate();
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

ControlInput GenericInput() {
  ControlInput in;
  in.t = 3.0;
  in.eta << 1.0, 2.0, 3.0, 0.2, -0.3, 3.0;  // ψ − ψ_d crosses ±π: the wrapped error is small
  in.v_r << 0.3, -0.2, 0.1, 0.05, 0.04, -0.06;
  in.ref.eta_d << 1.5, 1.0, 2.5, 0.1, -0.2, -3.1;
  in.ref.eta_d_dot << 0.2, -0.1, 0.05, 0.0, 0.01, 0.02;
  in.ref.eta_d_ddot << -0.01, 0.02, 0.0, 0.001, 0.0, -0.002;
  in.estimate.v_f_hat << 0.1, -0.05, 0.0, 0.0, 0.0, 0.0;
  in.estimate.tau_md_hat << 0.02, -0.01, 0.005, 0.01, -0.02, 0.003;
  return in;
}

/// η̈ of the true plant η̇ = J(η)v_r + v_f, v̇_r = M⁻¹(τ − f) + τ_MD for a constant v_f, by a central difference
/// of η̇ along the first-order motion (η ± hη̇, v ± hv̇); error O(h²).
Vector6 TaskAcceleration(const ControlInput& in, const Vector6& tau, const Vector6& v_f, const Vector6& tau_md) {
  const model::Vehicle& veh = PaperVehicle();
  Matrix6 j;
  BOOST_REQUIRE(model::Jacobian(in.eta, &j) == StepStatus::kOk);
  const Vector6 eta_dot = j * in.v_r + v_f;
  const Vector6 v_dot = veh.Acceleration(in.v_r, in.eta, tau) + tau_md;
  constexpr double kH = 1e-5;
  Matrix6 jp, jm;
  BOOST_REQUIRE(model::Jacobian(in.eta + kH * eta_dot, &jp) == StepStatus::kOk);
  BOOST_REQUIRE(model::Jacobian(in.eta - kH * eta_dot, &jm) == StepStatus::kOk);
  return (jp * (in.v_r + kH * v_dot) - jm * (in.v_r - kH * v_dot)) / (2.0 * kH);
}

// Central difference at h = 1e-5: truncation ~h²|d³(Jv)/dt³| ≈ 1e-11, round-off ~ε|Jv|/h ≈ 1e-11.
constexpr double kFdTolerance = 1e-7;

}  // namespace

BOOST_AUTO_TEST_SUITE(pid)

BOOST_AUTO_TEST_CASE(default_gains_are_valid_and_place_the_documented_poles) {
  const PidGains g;
  BOOST_TEST(FieldOf(g).empty());
  // (s + 0.2)(s + 1)² = s³ + 2.2 s² + 1.4 s + 0.2 and (s + 0.5)(s + 2)² = s³ + 4.5 s² + 6 s + 2.
  for (int i = 0; i < 6; ++i) {
    const double p1 = i < 3 ? 0.2 : 0.5;
    const double p2 = i < 3 ? 1.0 : 2.0;
    BOOST_TEST(g.kd[i] == p1 + 2.0 * p2, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(g.kp[i] == 2.0 * p1 * p2 + p2 * p2, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(g.ki[i] == p1 * p2 * p2, boost::test_tools::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(invalid_gains_name_the_entry) {
  PidGains g;
  g.kp[2] = 0.0;
  BOOST_TEST(FieldOf(g) == "controller.kp[2]");
  g = PidGains{};
  g.ki[5] = -1.0;
  BOOST_TEST(FieldOf(g) == "controller.ki[5]");
  g = PidGains{};
  g.kd[0] = std::numeric_limits<double>::infinity();
  BOOST_TEST(FieldOf(g) == "controller.kd[0]");
  g = PidGains{};
  g.kd[1] = std::nan("");
  BOOST_TEST(FieldOf(g) == "controller.kd[1]");
  // Routh–Hurwitz: K_i ≥ K_d K_p makes s³ + K_d s² + K_p s + K_i unstable.
  g = PidGains{};
  g.ki[3] = g.kd[3] * g.kp[3];
  BOOST_TEST(FieldOf(g) == "controller.ki[3]");
  BOOST_CHECK_THROW(Pid(PaperVehicle(), g), InputError);
}

BOOST_AUTO_TEST_CASE(control_law_imposes_the_pid_error_dynamics) {
  // With the true plant equal to the nominal model, true current v_f = v̂_f and true τ_MD = τ̂_MD, the law must give
  // η̈ = η̈_d − K_d ė − K_p e − K_i ∫e with ė = Jv_r + v_f − η̇_d (v_f constant, so it adds nothing to η̈).
  const PidGains g;
  Pid pid(PaperVehicle(), g);
  ControlInput in = GenericInput();
  pid.Reset(in);
  Vector6 tau;
  BOOST_REQUIRE(pid.Compute(in, 0.01, &tau) == StepStatus::kOk);
  Matrix6 j;
  BOOST_REQUIRE(model::Jacobian(in.eta, &j) == StepStatus::kOk);
  const Vector6 e = PoseError(in.eta, in.ref.eta_d);
  BOOST_TEST(std::fabs(e[5]) < 0.2);  // wrapped: 3.0 − (−3.1) − 2π
  const Vector6 e_dot = j * in.v_r + in.estimate.v_f_hat - in.ref.eta_d_dot;
  Vector6 expected = in.ref.eta_d_ddot - g.kd.cwiseProduct(e_dot) - g.kp.cwiseProduct(e);  // ∫e = 0 at the first sample
  Vector6 actual = TaskAcceleration(in, tau, in.estimate.v_f_hat, in.estimate.tau_md_hat);
  BOOST_TEST((actual - expected).cwiseAbs().maxCoeff() <= kFdTolerance);
  BOOST_TEST((pid.integral() - 0.01 * e).cwiseAbs().maxCoeff() <= 1e-15);

  // Second sample, same input: now ∫e = dt·e enters.
  BOOST_REQUIRE(pid.Compute(in, 0.01, &tau) == StepStatus::kOk);
  expected -= g.ki.cwiseProduct(0.01 * e);
  actual = TaskAcceleration(in, tau, in.estimate.v_f_hat, in.estimate.tau_md_hat);
  BOOST_TEST((actual - expected).cwiseAbs().maxCoeff() <= kFdTolerance);
  BOOST_TEST((pid.integral() - 0.02 * e).cwiseAbs().maxCoeff() <= 1e-15);

  // Reset clears the integral.
  pid.Reset(in);
  BOOST_TEST(pid.integral() == Vector6::Zero());
}

BOOST_AUTO_TEST_CASE(singular_or_non_finite_input_returns_a_status_and_changes_nothing) {
  Pid pid(PaperVehicle(), PidGains{});
  ControlInput in = GenericInput();
  pid.Reset(in);
  Vector6 tau;
  BOOST_REQUIRE(pid.Compute(in, 0.01, &tau) == StepStatus::kOk);
  const Vector6 integral = pid.integral();
  Vector6 out = Vector6::Constant(42.0);
  ControlInput singular = in;
  singular.eta[4] = DegToRad(90.0);
  BOOST_TEST(static_cast<int>(pid.Compute(singular, 0.01, &out)) == static_cast<int>(StepStatus::kEulerSingularity));
  ControlInput bad = in;
  bad.v_r[2] = std::nan("");
  BOOST_TEST(static_cast<int>(pid.Compute(bad, 0.01, &out)) == static_cast<int>(StepStatus::kNonFinite));
  BOOST_TEST(static_cast<int>(pid.Compute(in, 0.0, &out)) == static_cast<int>(StepStatus::kNonFinite));
  BOOST_TEST(out == Vector6::Constant(42.0));
  BOOST_TEST(pid.integral() == integral);
}

BOOST_AUTO_TEST_CASE(zero_ki_and_kd_are_a_pd_and_a_p_controller) {
  // K_i = 0 (PD) and K_i = K_d = 0 (P) are valid; negative or non-finite entries are not.
  PidGains pd;
  pd.ki.setZero();
  BOOST_TEST(FieldOf(pd).empty());
  PidGains p = pd;
  p.kd.setZero();
  BOOST_TEST(FieldOf(p).empty());
  PidGains bad = pd;
  bad.ki[4] = -0.0 - 1e-9;
  BOOST_TEST(FieldOf(bad) == "controller.ki[4]");
  bad = p;
  bad.kd[2] = -1.0;
  BOOST_TEST(FieldOf(bad) == "controller.kd[2]");
  bad = p;
  bad.ki[0] = std::nan("");
  BOOST_TEST(FieldOf(bad) == "controller.ki[0]");
  // K_d = 0 with K_i > 0 is s³ + K_p s + K_i: not Hurwitz, still rejected.
  bad = p;
  bad.ki[1] = 0.1;
  BOOST_TEST(FieldOf(bad) == "controller.ki[1]");
}

BOOST_AUTO_TEST_CASE(p_and_pd_runs_command_the_hand_computed_first_wrench) {
  // A set-point 1 m ahead, 0.5 m deeper, from η = 0 with surge u = 0.2 m/s, no current, disturbance or noise.
  // At η = 0, ν = (u, 0, …): J = I, J̇ = 0, C(ν)ν = 0 (M₁₁ diagonal, no angular rate), D(ν)ν = (X_u + X_|u|u u) u
  // in surge only and g(0) has only the moments −(y_g W − y_b B), x_g W − x_b B (Fossen 2011, Eq. 4.6). So the
  // first command is τ = M a + D(ν)ν + g(0) with a = −K_p e − K_d ė, e = −(1, 0, 0.5, 0, 0, 0), ė = (u, 0, …), and
  // M a = [m a₁; m r_g × a₁] + M_A a for a purely translational a.
  const model::VehicleParams vp = model::VehicleParams::Paper();
  scenario::Scenario s;
  s.name = "pid-first-step";
  Vector6 center;
  center << 1.0, 0.0, 0.5, 0.0, 0.0, 0.0;
  s.reference = std::make_shared<const scenario::SetpointPath>(center);
  s.v_r0 << 0.2, 0.0, 0.0, 0.0, 0.0, 0.0;
  s.dt = 0.01;
  s.t_end = 0.02;
  PidGains pd;
  pd.ki.setZero();
  PidGains p = pd;
  p.kd.setZero();
  for (const PidGains& g : {p, pd}) {
    Pid pid(PaperVehicle(), g);
    observer::NoObserver obs;
    const sim::RunResult r = sim::RunClosedLoop(s, PaperVehicle(), model::ThrusterLayout::Paper(), pid, obs,
                                                sim::SimOptions{});
    BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
    BOOST_TEST_REQUIRE(r.log.size() >= 2u);
    const double u = 0.2;
    Vector6 a = Vector6::Zero();
    a[0] = g.kp[0] * 1.0 - g.kd[0] * u;
    a[2] = g.kp[2] * 0.5;
    const Vector3 a1 = a.head<3>();
    Vector6 expected = Vector6::Zero();
    expected.head<3>() = vp.mass * a1;
    expected.tail<3>() = vp.mass * vp.r_g.cross(a1);
    expected += vp.added_mass * a;
    expected[0] += (vp.linear_damping(0, 0) + vp.quadratic_damping[0] * u) * u;
    expected[3] += -(vp.r_g[1] * vp.weight - vp.r_b[1] * vp.buoyancy);
    expected[4] += vp.r_g[0] * vp.weight - vp.r_b[0] * vp.buoyancy;
    const Vector6 tau = r.log[0].tau_command;
    BOOST_TEST((tau - expected).cwiseAbs().maxCoeff() <= 1e-9 * expected.cwiseAbs().maxCoeff(),
               "tau = " << tau.transpose() << ", expected " << expected.transpose());
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::control
