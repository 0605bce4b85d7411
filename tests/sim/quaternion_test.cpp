// The quaternion attitude option (SimOptions::attitude = AttitudeKind::kQuaternion, sim/plant.hpp): the plant's
// attitude against the closed form of a free rotation at constant body rate, the paper-s1 closed loop against the
// Euler plant (the same ODE in other coordinates), an open-loop pitch through ±90° (the Euler plant stops at the
// singularity, the quaternion plant runs on), and the trajectory.csv columns of both modes.
#include <boost/test/unit_test.hpp>

#include <fmt/format.h>

#include <cmath>
#include <vector>
#include <numbers>
#include <sstream>
#include <string>

#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"
#include "uuvsmc/sim/plant.hpp"
#include "test_controllers.hpp"

namespace uuvsmc::sim {
namespace {

const model::Vehicle& PaperVehicle() {
  static const model::Vehicle kVehicle(model::VehicleParams::Paper());
  return kVehicle;
}

/// q₀ ⊗ [cos(|ω|t/2), sin(|ω|t/2) ω/|ω|]: the attitude after turning at the constant body rate ω for t seconds.
Vector4 FreeRotation(const Vector4& q0, const Vector3& omega, double t) {
  const double half = 0.5 * omega.norm() * t;
  Vector4 turn;
  turn << std::cos(half), std::sin(half) * omega.normalized();
  return model::QuaternionProduct(q0, turn);
}

/// The largest |q − q(t)| of a plant driven period by period over [0, n·dt] with `tau` held.
template <class P>
double WorstFreeRotationError(P& plant, const Vector12& x0, const Vector6& tau, double dt, int n) {
  const Vector4 q0 = model::QuaternionFromEuler(Vector3(x0.segment<3>(3)));
  const Vector3 omega = x0.tail<3>();
  BOOST_TEST_REQUIRE(plant.Reset(0.0, x0).ok());
  double worst = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double t = k * dt;
    BOOST_TEST_REQUIRE(plant.BeginPeriod(tau, t).ok());
    BOOST_TEST_REQUIRE(plant.AdvanceTo(t).ok());
    worst = std::max(worst, (plant.quaternion() - FreeRotation(q0, omega, t)).cwiseAbs().maxCoeff());
    // The reported Euler angles are those of q (φ and ψ up to whole turns), the translation stays zero.
    const Vector3 theta = model::EulerFromQuaternion(plant.quaternion());
    for (int i : {0, 2}) {
      const double turns = (plant.state()[3 + i] - theta[i]) / (2.0 * std::numbers::pi);
      BOOST_TEST(std::fabs(turns - std::round(turns)) < 1e-12);
    }
    BOOST_TEST(plant.state()[4] == theta[1]);
    const Vector12& x = plant.state();
    BOOST_TEST(x.head<3>().cwiseAbs().maxCoeff() < 1e-12);
  }
  return worst;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(quaternion_attitude)

BOOST_AUTO_TEST_CASE(free_rotation_follows_the_closed_form) {
  // No restoring forces (r_b = r_g = 0, W = B), no current, no disturbance, zero linear velocity, and the held
  // wrench τ = −M v̇_r(τ = 0) that cancels the Coriolis and damping terms of ν = [0, ω]: v̇_r = 0, so the body turns
  // at the constant rate ω about a fixed body axis, through θ = ±90° and back (|ω| t ≈ 7.7 rad in 5 s), and
  // q(t) = q₀ ⊗ [cos(|ω|t/2), sin(|ω|t/2) ω/|ω|].
  model::VehicleParams params = model::VehicleParams::Paper();
  params.r_b.setZero();
  const model::Vehicle vehicle(params);
  const PlantModel plant_model(vehicle, scenario::Signal6{}, scenario::Signal6{});
  Vector12 x0;
  x0 << 0.0, 0.0, 0.0, DegToRad(10.0), DegToRad(20.0), DegToRad(30.0), 0.0, 0.0, 0.0, 0.3, 1.4, -0.6;
  const Vector6 tau = -vehicle.mass_matrix() * vehicle.AccelerationWithDown(x0.tail<6>(), Vector3::UnitZ(),
                                                                            Vector6::Zero());
  const double dt = 1e-3;
  Rk4Plant rk4(plant_model, dt, AttitudeKind::kQuaternion);
  const double rk4_error = WorstFreeRotationError(rk4, x0, tau, dt, 5000);
  BOOST_TEST_MESSAGE("RK4 (h = 1 ms) against the closed form over 5 s: " << rk4_error);
  BOOST_TEST(rk4_error < 1e-10);
  // The adaptive integrators at tight tolerances, on the same ODE.
  SimOptions options;
  options.attitude = AttitudeKind::kQuaternion;
  options.rtol = 1e-12;
  options.atol = 1e-14;
  CvodePlant cvode(plant_model, options);
  const double cvode_error = WorstFreeRotationError(cvode, x0, tau, dt, 5000);
  ArkodePlant arkode(plant_model, options);
  const double arkode_error = WorstFreeRotationError(arkode, x0, tau, dt, 5000);
  BOOST_TEST_MESSAGE("CVODE " << cvode_error << ", ARKODE " << arkode_error << " (rtol 1e-12)");
  BOOST_TEST(cvode_error < 1e-9);
  BOOST_TEST(arkode_error < 1e-9);
}

BOOST_AUTO_TEST_CASE(open_loop_manoeuvre_agrees_with_the_euler_plant) {
  // The smooth open-loop manoeuvre of the plant tests (every term of (6) + (8): held wrench, sinusoidal τ_E,
  // varying current, all angles and velocities non-zero) with an angular current added (an Euler-angle rate in
  // (6), a body rate T⁻¹(Θ) v_f,ang in the quaternion form): both attitude coordinates, RK4 at 1 ms, agree to 1e-10
  // over 10 s, and the quaternion plant's q is q(Θ) of the Euler plant's angles.
  scenario::Signal6 current;
  current.amplitude << 0.2, -0.1, 0.05, 0.02, -0.03, 0.04;
  current.frequency.setConstant(0.3);
  current.phase << 0.0, 0.5, 1.0, 0.2, 0.4, 0.6;
  scenario::Signal6 disturbance;
  disturbance.amplitude << 2000.0, 1500.0, 1000.0, 500.0, 800.0, 1000.0;
  disturbance.frequency << 0.7, 0.9, 0.5, 1.1, 0.6, 0.8;
  disturbance.phase << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  const PlantModel plant_model(PaperVehicle(), current, disturbance);
  const Vector6 tau = (Vector6() << 500.0, -300.0, 200.0, 100.0, -150.0, 250.0).finished();
  Vector12 x0;
  x0 << 0.0, 0.0, 0.0, DegToRad(10.0), DegToRad(-5.0), DegToRad(20.0), 0.5, -0.2, 0.1, 0.05, -0.05, 0.1;
  Rk4Plant euler(plant_model, 1e-3, AttitudeKind::kEuler);
  Rk4Plant quat(plant_model, 1e-3, AttitudeKind::kQuaternion);
  BOOST_TEST_REQUIRE(euler.Reset(0.0, x0).ok());
  BOOST_TEST_REQUIRE(quat.Reset(0.0, x0).ok());
  double worst = 0.0, worst_q = 0.0;
  for (int k = 1; k <= 10000; ++k) {
    const double t = k * 1e-3;
    BOOST_TEST_REQUIRE(euler.BeginPeriod(tau, t).ok());
    BOOST_TEST_REQUIRE(euler.AdvanceTo(t).ok());
    BOOST_TEST_REQUIRE(quat.BeginPeriod(tau, t).ok());
    BOOST_TEST_REQUIRE(quat.AdvanceTo(t).ok());
    worst = std::max(worst, (euler.state() - quat.state()).cwiseAbs().maxCoeff());
    worst_q = std::max(worst_q, (euler.quaternion() - quat.quaternion()).cwiseAbs().maxCoeff());
  }
  BOOST_TEST_MESSAGE("open-loop manoeuvre, Euler against quaternion: " << worst << " in x, " << worst_q << " in q");
  BOOST_TEST(worst < 1e-10);
  BOOST_TEST(worst_q < 1e-10);
}

BOOST_AUTO_TEST_CASE(yaw_keeps_turning_past_a_half_turn) {
  // A free rotation about the vertical at r = 1 rad/s (the set-up of the test above, θ = φ = 0): ψ(t) = ψ₀ + t,
  // continuous through ±180° and whole turns (10 s = 1.6 turns), as the Euler plant's ψ.
  model::VehicleParams params = model::VehicleParams::Paper();
  params.r_b.setZero();
  const model::Vehicle vehicle(params);
  const PlantModel plant_model(vehicle, scenario::Signal6{}, scenario::Signal6{});
  Vector12 x0 = Vector12::Zero();
  x0[5] = DegToRad(170.0);
  x0[11] = 1.0;
  const Vector6 tau = -vehicle.mass_matrix() * vehicle.AccelerationWithDown(x0.tail<6>(), Vector3::UnitZ(),
                                                                            Vector6::Zero());
  for (const AttitudeKind attitude : {AttitudeKind::kEuler, AttitudeKind::kQuaternion}) {
    Rk4Plant plant(plant_model, 1e-3, attitude);
    BOOST_TEST_REQUIRE(plant.Reset(0.0, x0).ok());
    double worst = 0.0;
    for (int k = 1; k <= 10000; ++k) {
      const double t = k * 1e-3;
      BOOST_TEST_REQUIRE(plant.BeginPeriod(tau, t).ok());
      BOOST_TEST_REQUIRE(plant.AdvanceTo(t).ok());
      worst = std::max(worst, std::fabs(plant.state()[5] - (x0[5] + t)));
    }
    BOOST_TEST(worst < 1e-10);
  }
}

BOOST_AUTO_TEST_CASE(paper_s1_agrees_with_the_euler_plant) {
  // The same closed loop (FSTSMC, no observer) with either attitude coordinates integrates the same ODE away from
  // θ = ±90°: η and v_r agree to 1e-7 at every sample, RK4 and CVODE. The logged q is the integrated one (unit norm) and, with Euler angles, q(Θ) of η.
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  scenario::Scenario s = scenario::FindBuiltinScenario("paper-s1");
  s.t_end = 40.0;
  for (const IntegratorKind kind : {IntegratorKind::kRk4, IntegratorKind::kCvode}) {
    const auto run = [&](AttitudeKind attitude) {
      SimOptions o;
      o.integrator = kind;
      o.attitude = attitude;
      control::Fstsmc c(PaperVehicle(), control::FstsmcGains{});
      observer::NoObserver obs;
      return RunClosedLoop(s, PaperVehicle(), layout, c, obs, o);
    };
    const RunResult euler = run(AttitudeKind::kEuler);
    const RunResult quat = run(AttitudeKind::kQuaternion);
    BOOST_TEST_REQUIRE(euler.status.ok(), euler.status.message);
    BOOST_TEST_REQUIRE(quat.status.ok(), quat.status.message);
    BOOST_TEST_REQUIRE(euler.log.size() == quat.log.size());
    double worst = 0.0, worst_norm = 0.0, worst_euler_q = 0.0;
    for (std::size_t k = 0; k < euler.log.size(); ++k) {
      const LogRow& a = euler.log[k];
      const LogRow& b = quat.log[k];
      worst = std::max({worst, (a.eta - b.eta).cwiseAbs().maxCoeff(), (a.v_r - b.v_r).cwiseAbs().maxCoeff()});
      worst_norm = std::max(worst_norm, std::fabs(b.q.norm() - 1.0));
      worst_euler_q = std::max(worst_euler_q,
                               (a.q - model::QuaternionFromEuler(a.eta.segment<3>(3))).cwiseAbs().maxCoeff());
    }
    BOOST_TEST_MESSAGE("integrator " << static_cast<int>(kind) << ": max |Δη|, |Δv_r| = " << worst
                                     << ", max | |q| − 1 | = " << worst_norm);
    BOOST_TEST(worst < 1e-7);
    BOOST_TEST(worst_norm < 1e-9);
    BOOST_TEST(worst_euler_q == 0.0);
  }
}

BOOST_AUTO_TEST_CASE(open_loop_pitch_passes_ninety_degrees_only_with_the_quaternion) {
  // From rest, a constant commanded pitch torque of 50 kN·m (the thrusters' limit raised so that it is applied
  // exactly; the restoring moment is at most B·0.493 m ≈ 20 kN·m): the vehicle pitches over. With Euler angles the
  // run stops with kEulerSingularity where θ reaches 90°; with the quaternion it runs on, the pitch angle of q,
  // 2 atan2(q_y, q_w), passes 90°, and |q| = 1 to 1e-12. Before the singularity both runs agree.
  const model::ThrusterLayout paper_layout = model::ThrusterLayout::Paper();
  std::vector<model::Thruster> strong(paper_layout.thrusters().begin(), paper_layout.thrusters().end());
  for (model::Thruster& t : strong) {
    t.min_thrust = -1e6;
    t.max_thrust = 1e6;
  }
  const model::ThrusterLayout layout(strong);
  scenario::Scenario s = scenario::FindBuiltinScenario("paper-s1");
  s.current = scenario::Signal6{};
  s.disturbance = scenario::Signal6{};
  s.noise_sigma.setZero();
  s.eta0.setZero();
  s.v_r0.setZero();
  s.t_end = 3.0;
  const auto run = [&](AttitudeKind attitude, IntegratorKind kind) {
    SimOptions o;
    o.integrator = kind;
    o.attitude = attitude;
    o.rtol = 1e-10;  // CVODE and ARKODE: global errors well below the 1e-7 of the comparison below
    o.atol = 1e-12;
    test::ConstantWrenchController c{(Vector6() << 0.0, 0.0, 0.0, 0.0, 5e4, 0.0).finished()};
    observer::NoObserver obs;
    return RunClosedLoop(s, PaperVehicle(), layout, c, obs, o);
  };
  for (const IntegratorKind kind : {IntegratorKind::kRk4, IntegratorKind::kCvode, IntegratorKind::kArkode}) {
    const RunResult euler = run(AttitudeKind::kEuler, kind);
    const RunResult quat = run(AttitudeKind::kQuaternion, kind);
    BOOST_TEST(static_cast<int>(euler.status.code) == static_cast<int>(RunStatusCode::kEulerSingularity),
               euler.status.message);
    BOOST_TEST_REQUIRE(quat.status.ok(), quat.status.message);
    BOOST_TEST(quat.log.size() == 3001u);
    // The pitch angle of q (pure pitch: q_x = q_z = 0), 2 atan2(q_y, q_w) made continuous (period 4π), and the
    // first sample at or past 90°. At every sample the reported Euler angles describe the attitude q.
    double t_cross = -1.0, worst_norm = 0.0, worst_off_axis = 0.0, worst_rotation = 0.0, pitch = 0.0;
    bool flipped = false;
    for (const LogRow& row : quat.log) {
      worst_norm = std::max(worst_norm, std::fabs(row.q.norm() - 1.0));
      worst_off_axis = std::max({worst_off_axis, std::fabs(row.q[1]), std::fabs(row.q[3])});
      const double raw = 2.0 * std::atan2(row.q[2], row.q[0]);
      pitch = raw + 4.0 * std::numbers::pi * std::round((pitch - raw) / (4.0 * std::numbers::pi));
      if (t_cross < 0.0 && pitch >= std::numbers::pi / 2) t_cross = row.t;
      worst_rotation = std::max(worst_rotation, (model::Rotation(Vector3(row.eta.segment<3>(3))) -
                                                 model::QuaternionRotation(row.q.normalized())).cwiseAbs().maxCoeff());
      // Past 90° (and before 270°) the ZYX angles have turned: θ = 180° − pitch, φ and ψ at ±180°.
      if (pitch > DegToRad(100.0) && pitch < DegToRad(260.0)) {
        flipped = true;
        BOOST_TEST(std::fabs(row.eta[4] - (std::numbers::pi - pitch)) < 1e-6);
        BOOST_TEST(std::cos(row.eta[3]) < -0.999999);
        BOOST_TEST(std::cos(row.eta[5]) < -0.999999);
      }
    }
    BOOST_TEST_MESSAGE("integrator " << static_cast<int>(kind) << ": Euler stop at t = " << euler.status.t
                                     << " s, quaternion crosses 90 deg at t = " << t_cross << " s, final pitch "
                                     << RadToDeg(pitch) << " deg, max | |q| - 1 | = " << worst_norm
                                     << ", max |R(eta) - R(q)| = " << worst_rotation);
    BOOST_TEST(t_cross > 0.0);
    BOOST_TEST(pitch > DegToRad(120.0));
    BOOST_TEST(flipped);
    BOOST_TEST(worst_off_axis < 1e-12);
    BOOST_TEST(worst_rotation < 1e-12);
    // Renormalised at every period: the drift within one period is RK4's or ERKStep's round-off; CVODE's is at the
    // level of its tolerances (1.7e-10 measured at rtol 1e-10 and pitch rates of a few rad/s; 1.2e-8 at 1e-8).
    BOOST_TEST(worst_norm < (kind == IntegratorKind::kCvode ? 1e-9 : 1e-12));
    // θ reaches |cos θ| = 1e-3 (89.94°) within a sample before the quaternion's crossing.
    BOOST_TEST(std::fabs(euler.status.t - t_cross) <= 2.0 * s.dt);
    BOOST_TEST(std::fabs(RadToDeg(euler.status.state[4]) - 90.0) < 0.5);
    // Before the stop the two runs integrate the same ODE; compared while cos θ ≥ 0.5 (T(Θ) ≤ 2 in norm, before
    // the Euler coordinates steepen near the singularity).
    double worst = 0.0;
    for (std::size_t k = 0; k < euler.log.size() && std::cos(euler.log[k].eta[4]) >= 0.5; ++k) {
      worst = std::max({worst, (euler.log[k].eta - quat.log[k].eta).cwiseAbs().maxCoeff(),
                        (euler.log[k].v_r - quat.log[k].v_r).cwiseAbs().maxCoeff()});
    }
    BOOST_TEST(worst < 1e-7);
  }
}

BOOST_AUTO_TEST_CASE(trajectory_csv_has_quaternion_columns_only_in_quaternion_mode) {
  // The streaming writer and io::TrajectoryCsv of the full log agree byte for byte in both modes; only the
  // quaternion run's header and rows carry q_w, q_x, q_y, q_z, and its q columns are the logged q.
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  scenario::Scenario s = scenario::FindBuiltinScenario("paper-s1");
  s.t_end = 0.05;
  for (const AttitudeKind attitude : {AttitudeKind::kEuler, AttitudeKind::kQuaternion}) {
    const bool quaternion = attitude == AttitudeKind::kQuaternion;
    SimOptions o;
    o.integrator = IntegratorKind::kRk4;
    o.attitude = attitude;
    FullLog full;
    std::ostringstream stream;
    StreamingCsvLog csv(stream, 10);
    TeeSink<FullLog, StreamingCsvLog> both(full, csv);
    control::Fstsmc c(PaperVehicle(), control::FstsmcGains{});
    observer::NoObserver obs;
    const RunResult r = RunClosedLoop(s, PaperVehicle(), layout, c, obs, o, both);
    BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
    const std::string text = stream.str();
    BOOST_TEST(text == io::TrajectoryCsv(full.rows(), 10, quaternion));
    const std::string header = text.substr(0, text.find('\n'));
    const std::string tail = ",saturated_mask,q_w,q_x,q_y,q_z";
    BOOST_TEST((header.size() > tail.size() && header.ends_with(tail)) == quaternion);
    BOOST_TEST(header.ends_with(quaternion ? tail : std::string(",saturated_mask")));
    // The last row's last four fields are the logged q (formatted {:.10g}).
    const std::string last_row = text.substr(text.rfind('\n', text.size() - 2) + 1);
    const Vector4& q = full.rows().back().q;
    const std::string expected = fmt::format(",{:.10g},{:.10g},{:.10g},{:.10g}\n", q[0], q[1], q[2], q[3]);
    BOOST_TEST(last_row.ends_with(expected) == quaternion);
  }
}

BOOST_AUTO_TEST_CASE(attitude_option_is_validated) {
  SimOptions o;
  o.attitude = static_cast<AttitudeKind>(7);
  BOOST_CHECK_THROW(o.Validate(), InputError);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::sim
