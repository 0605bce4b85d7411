// A second transcription of the BlueROV2 Heavy model, written here from Fossen's equations as a textbook reader
// (and the naive benchmark code) would, with none of the library's model code: M = M_RB + M_A, C_RB(ν) in the
// Lagrangian form of [Fossen 2011, Eq. (3.60)] with r_G = 0, C_A(ν) written out entry by entry for a diagonal M_A
// ([Fossen 2011, Eq. (6.43)]), D(ν) = diag(D_L + D_N|ν|), g(η) component-wise ([Fossen 2011, Eq. (4.15)]), J(η)
// from the ZYX Euler angles ([Fossen 2011, Eqs. (2.18), (2.28)]). A closed loop with the library's PID and thrust
// allocation runs once on the library's plant (sim::RunClosedLoop, RK4) and once on this transcription (a test-
// local RK4 loop of the same schedule); the states agree within 1e-9 relative at every sample.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include <Eigen/LU>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/control/pid.hpp"
#include "uuvsmc/core/signals.hpp"
#include "uuvsmc/model/bluerov2_heavy.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

namespace {

using uuvsmc::Matrix3;
using uuvsmc::Matrix6;
using uuvsmc::Vector12;
using uuvsmc::Vector3;
using uuvsmc::Vector6;

Matrix3 S(const Vector3& a) {
  Matrix3 s;
  s << 0, -a[2], a[1], a[2], 0, -a[0], -a[1], a[0], 0;
  return s;
}

/// The BlueROV2 Heavy of von Benzon et al. 2022, Table A1, transcribed from the numbers (not from the library).
struct Transcription {
  double m = 13.5, ix = 0.26, iy = 0.23, iz = 0.37;
  double xu_dot = 6.36, yv_dot = 7.12, zw_dot = 18.68, kp_dot = 0.189, mq_dot = 0.135, nr_dot = 0.222;
  Vector6 d_l = (Vector6() << 13.7, 0.0, 33.0, 0.0, 0.8, 0.0).finished();
  Vector6 d_n = (Vector6() << 141.0, 217.0, 190.0, 1.19, 0.47, 1.5).finished();
  double w = 13.5 * 9.82, b = 1000.0 * 9.82 * 0.0134, z_b = -0.01;

  Matrix6 M() const {
    Vector6 d;
    d << m + xu_dot, m + yv_dot, m + zw_dot, ix + kp_dot, iy + mq_dot, iz + nr_dot;
    return d.asDiagonal();
  }
  Matrix6 C(const Vector6& nu) const {
    const Vector3 nu2 = nu.tail<3>();
    const Vector3 i_nu2(ix * nu2[0], iy * nu2[1], iz * nu2[2]);
    Matrix6 c_rb = Matrix6::Zero();  // [m S(ν₂), 0; 0, −S(I_g ν₂)]   [Fossen 2011, Eq. (3.60)], r_G = 0
    c_rb.topLeftCorner<3, 3>() = m * S(nu2);
    c_rb.bottomRightCorner<3, 3>() = -S(i_nu2);
    const double u = nu[0], v = nu[1], wv = nu[2], p = nu[3], q = nu[4], r = nu[5];
    Matrix6 c_a = Matrix6::Zero();  // [Fossen 2011, Eq. (6.43)] for M_A = diag(−X_u̇, …), entries written out
    c_a(0, 4) = zw_dot * wv;
    c_a(0, 5) = -yv_dot * v;
    c_a(1, 3) = -zw_dot * wv;
    c_a(1, 5) = xu_dot * u;
    c_a(2, 3) = yv_dot * v;
    c_a(2, 4) = -xu_dot * u;
    c_a(3, 1) = zw_dot * wv;
    c_a(3, 2) = -yv_dot * v;
    c_a(3, 4) = nr_dot * r;
    c_a(3, 5) = -mq_dot * q;
    c_a(4, 0) = -zw_dot * wv;
    c_a(4, 2) = xu_dot * u;
    c_a(4, 3) = -nr_dot * r;
    c_a(4, 5) = kp_dot * p;
    c_a(5, 0) = yv_dot * v;
    c_a(5, 1) = -xu_dot * u;
    c_a(5, 3) = mq_dot * q;
    c_a(5, 4) = -kp_dot * p;
    return c_rb + c_a;
  }
  Matrix6 D(const Vector6& nu) const { return (d_l + d_n.cwiseProduct(nu.cwiseAbs())).asDiagonal(); }
  Vector6 g(const Vector6& eta) const {  // [Fossen 2011, Eq. (4.15)], r_G = 0, r_B = (0, 0, z_b)
    const double sph = std::sin(eta[3]), cph = std::cos(eta[3]), sth = std::sin(eta[4]), cth = std::cos(eta[4]);
    Vector6 g;
    g << (w - b) * sth, -(w - b) * cth * sph, -(w - b) * cth * cph, -z_b * b * cth * sph, -z_b * b * sth, 0.0;
    return g;
  }
  Matrix6 J(const Vector6& eta) const {
    const double sph = std::sin(eta[3]), cph = std::cos(eta[3]), sth = std::sin(eta[4]), cth = std::cos(eta[4]);
    const double sps = std::sin(eta[5]), cps = std::cos(eta[5]);
    Matrix3 r;  // [Fossen 2011, Eq. (2.18)]
    r << cps * cth, -sps * cph + cps * sth * sph, sps * sph + cps * cph * sth,  //
        sps * cth, cps * cph + sph * sth * sps, -cps * sph + sth * sps * cph,   //
        -sth, cth * sph, cth * cph;
    Matrix3 t;  // [Fossen 2011, Eq. (2.28)]
    t << 1, sph * sth / cth, cph * sth / cth, 0, cph, -sph, 0, sph / cth, cph / cth;
    Matrix6 j = Matrix6::Zero();
    j.topLeftCorner<3, 3>() = r;
    j.bottomRightCorner<3, 3>() = t;
    return j;
  }
  Vector12 Derivative(const Vector12& x, const Vector6& tau) const {
    const Vector6 eta = x.head<6>();
    const Vector6 nu = x.tail<6>();
    Vector12 dx;
    dx.head<6>() = J(eta) * nu;
    dx.tail<6>() = M().inverse() * (tau - C(nu) * nu - D(nu) * nu - g(eta));
    return dx;
  }
};

}  // namespace

BOOST_AUTO_TEST_SUITE(bluerov2_transcription)

BOOST_AUTO_TEST_CASE(restoring_matches_fossen_component_form) {
  // g(η) of Eq. (4.15) for r_G = 0, r_B = (0, 0, z_b): K = −z_b B cos θ sin φ, M = −z_b B sin θ, N = 0.
  const Transcription tr;
  const uuvsmc::model::Vehicle lib(uuvsmc::model::VehicleParams::BlueRov2Heavy());
  const Vector6 eta = (Vector6() << 1.0, -2.0, 3.0, 0.3, -0.2, 0.7).finished();
  const Vector6 diff = lib.Restoring(eta) - tr.g(eta);
  BOOST_TEST(diff.cwiseAbs().maxCoeff() <= 1e-12 * tr.w);
}

BOOST_AUTO_TEST_CASE(closed_loop_agrees_with_the_library) {
  using namespace uuvsmc;
  const model::VehicleParams params = model::VehicleParams::BlueRov2Heavy();
  const model::Vehicle vehicle(params);
  const model::ThrusterLayout layout = model::BlueRov2HeavyThrusters();
  const Transcription tr;
  BOOST_TEST((vehicle.mass_matrix() - tr.M()).cwiseAbs().maxCoeff() == 0.0);

  scenario::Scenario sc;
  sc.name = "bluerov2-transcription";
  Vector6 center;
  center << 0.5, 0.0, 1.0, 0.0, 0.0, 0.0;
  sc.reference = std::make_shared<const scenario::HelixPath>(center, 1.0, 0.2, 0.05);
  sc.eta0 << 0.2, -0.3, 0.5, 0.15, -0.1, 0.4;
  sc.v_r0 << 0.3, -0.2, 0.1, 0.2, -0.1, 0.3;
  sc.t_end = 10.0;
  sc.dt = 0.01;
  sim::SimOptions options;
  options.integrator = sim::IntegratorKind::kRk4;
  options.rk4_substeps = 4;

  control::PidGains gains;
  control::Pid library_pid(vehicle, gains);
  observer::NoObserver library_observer;
  const sim::RunResult run =
      sim::RunClosedLoop(sc, vehicle, layout, library_pid, library_observer, options);
  BOOST_REQUIRE(run.status.ok());
  const long n = std::lround(sc.t_end / sc.dt);
  BOOST_REQUIRE(static_cast<long>(run.log.size()) == n + 1);

  // The same schedule on the transcription: sample, PID (on the exact state: no noise, no observer), allocate,
  // hold τ_applied over the period, four RK4 steps.
  control::Pid pid(vehicle, gains);
  Vector12 x;
  x << sc.eta0, sc.v_r0;
  double worst = 0.0;
  double largest_thrust_share = 0.0;
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * sc.dt;
    const sim::LogRow& row = run.log[static_cast<std::size_t>(k)];
    for (int i = 0; i < 6; ++i) {
      worst = std::max(worst, std::fabs(row.eta[i] - x[i]) / std::max(1.0, std::fabs(x[i])));
      worst = std::max(worst, std::fabs(row.v_r[i] - x[6 + i]) / std::max(1.0, std::fabs(x[6 + i])));
    }
    signals::ControlInput in;
    in.t = t;
    in.eta = x.head<6>();
    in.v_r = x.tail<6>();
    in.ref = sc.reference->Evaluate(t);
    if (k == 0) pid.Reset(in);
    Vector6 tau;
    BOOST_REQUIRE(pid.Compute(in, sc.dt, &tau) == StepStatus::kOk);
    const model::Allocation alloc = model::Allocate(layout, tau);
    largest_thrust_share = std::max(largest_thrust_share, alloc.tau_applied.cwiseAbs().maxCoeff());
    if (k == n) break;
    const double h = sc.dt / 4.0;
    for (int s = 0; s < 4; ++s) {
      const Vector12 k1 = tr.Derivative(x, alloc.tau_applied);
      const Vector12 k2 = tr.Derivative(x + 0.5 * h * k1, alloc.tau_applied);
      const Vector12 k3 = tr.Derivative(x + 0.5 * h * k2, alloc.tau_applied);
      const Vector12 k4 = tr.Derivative(x + h * k3, alloc.tau_applied);
      x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
  BOOST_TEST(worst <= 1e-9);
  // The run is not trivial: the vehicle moved and the thrusters worked.
  BOOST_TEST(largest_thrust_share > 1.0);
  BOOST_TEST((run.log.back().eta - run.log.front().eta).head<3>().norm() > 0.5);
}

BOOST_AUTO_TEST_SUITE_END()
