// The closed loop (sim/closed_loop.hpp): stop conditions, measurement noise, the zero-order hold, the observer
// sub-steps, option validation, and PID tracking of the paper-s1 helix.
#include <boost/test/unit_test.hpp>

#include <cfloat>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "uuvsmc/control/controller.hpp"
#include "uuvsmc/control/pid.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"
#include "test_controllers.hpp"

namespace uuvsmc::sim {
namespace {

const model::Vehicle& PaperVehicle() {
  static const model::Vehicle kVehicle(model::VehicleParams::Paper());
  return kVehicle;
}

const model::ThrusterLayout& PaperLayout() {
  static const model::ThrusterLayout kLayout = model::ThrusterLayout::Paper();
  return kLayout;
}

/// Open loop: τ_cmd = 0.
struct ZeroController {
  void Reset(const signals::ControlInput& /*first*/) noexcept {}
  [[nodiscard]] StepStatus Compute(const signals::ControlInput& /*in*/, double /*dt*/, Vector6* tau_out) noexcept {
    tau_out->setZero();
    return StepStatus::kOk;
  }
};

/// Keeps every measurement the controller is given and the true state of the same sample.
struct MeasurementSink {
  std::vector<Vector12> measured;
  std::vector<Vector12> true_state;
  void Begin(const RunInfo& info) {
    measured.reserve(static_cast<std::size_t>(info.n_periods + 1));
    true_state.reserve(static_cast<std::size_t>(info.n_periods + 1));
  }
  void OnSample(const SampleView& view) noexcept {
    Vector12 y;
    y << view.input.eta, view.input.v_r;
    measured.push_back(y);
    Vector12 x;
    x << view.row.eta, view.row.v_r;
    true_state.push_back(x);
  }
  void End(const RunStatus& /*status*/) noexcept {}
};

using uuvsmc::test::NanAfterController;

/// Records every observer call; estimates stay zero.
struct RecordingObserver {
  int resets{0};
  std::vector<double> h;
  std::vector<Vector6> tau;
  std::vector<Vector12> y;
  signals::ObserverEstimate est;
  void Reset(const Vector6& /*eta0*/, const Vector6& /*v_r0*/) noexcept { ++resets; }
  [[nodiscard]] StepStatus Step(const Vector6& eta, const Vector6& v_r, const Vector6& tau_applied,
                                double dt) noexcept {
    Vector12 m;
    m << eta, v_r;
    y.push_back(m);
    h.push_back(dt);
    tau.push_back(tau_applied);
    return StepStatus::kOk;
  }
  [[nodiscard]] const signals::ObserverEstimate& estimate() const noexcept { return est; }
};

scenario::Scenario Short(const std::string& name, double t_end) {
  scenario::Scenario s = scenario::FindBuiltinScenario(name);
  s.t_end = t_end;
  return s;
}

SimOptions Rk4Options() {
  SimOptions o;
  o.integrator = IntegratorKind::kRk4;
  return o;
}

bool LogIsFinite(const std::vector<LogRow>& log) {
  for (const LogRow& r : log) {
    if (!(std::isfinite(r.t) && r.eta.allFinite() && r.v_r.allFinite() && r.eta_d.allFinite() && r.error.allFinite() &&
          r.v_f.allFinite() && r.v_f_hat.allFinite() && r.tau_md.allFinite() && r.tau_md_hat.allFinite() &&
          r.tau_command.allFinite() && r.tau_applied.allFinite() && r.u.allFinite())) {
      return false;
    }
  }
  return true;
}

bool SameLogs(const std::vector<LogRow>& a, const std::vector<LogRow>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const LogRow& p = a[k];
    const LogRow& q = b[k];
    if (!(p.t == q.t && p.eta == q.eta && p.v_r == q.v_r && p.eta_d == q.eta_d && p.error == q.error &&
          p.v_f == q.v_f && p.v_f_hat == q.v_f_hat && p.tau_md == q.tau_md && p.tau_md_hat == q.tau_md_hat &&
          p.tau_command == q.tau_command && p.tau_applied == q.tau_applied && p.u == q.u &&
          p.saturated_mask == q.saturated_mask)) {
      return false;
    }
  }
  return true;
}

const IntegratorKind kAllIntegrators[] = {IntegratorKind::kCvode, IntegratorKind::kArkode, IntegratorKind::kRk4};

}  // namespace

BOOST_AUTO_TEST_SUITE(closed_loop)

BOOST_AUTO_TEST_CASE(options_are_validated_with_cli_field_names) {
  auto field_of = [](const SimOptions& o) -> std::string {
    try {
      o.Validate();
    } catch (const InputError& e) {
      return e.field();
    }
    return "";
  };
  SimOptions o;
  BOOST_TEST(field_of(o).empty());
  for (const double bad : {0.0, 1.0, -1e-6, std::nan(""), 2.0}) {
    SimOptions b;
    b.rtol = bad;
    BOOST_TEST(field_of(b) == "--rtol");
  }
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::infinity()}) {
    SimOptions b;
    b.atol = bad;
    BOOST_TEST(field_of(b) == "--atol");
  }
  SimOptions b = o;
  b.rk4_substeps = 0;
  BOOST_TEST(field_of(b) == "sim.rk4_substeps");
  b = o;
  b.cvode_max_steps = 0;
  BOOST_TEST(field_of(b) == "sim.cvode_max_steps");
  b = o;
  b.divergence.position = -1.0;
  BOOST_TEST(field_of(b) == "sim.divergence.position");
  b = o;
  b.log_every = 0;
  BOOST_TEST(field_of(b) == "sim.log_every");
  // RunClosedLoop validates before it runs.
  b = o;
  b.rtol = 0.0;
  ZeroController c;
  observer::NoObserver obs;
  BOOST_CHECK_THROW((void)RunClosedLoop(Short("paper-s1", 0.01), PaperVehicle(), PaperLayout(), c, obs, b), InputError);
}

BOOST_AUTO_TEST_CASE(log_has_one_row_per_sample_and_completes) {
  for (const IntegratorKind kind : kAllIntegrators) {
    SimOptions o;
    o.integrator = kind;
    o.log_every = 3;
    control::Pid pid(PaperVehicle(), control::PidGains{});
    observer::NoObserver obs;
    const RunResult r = RunClosedLoop(Short("paper-s1", 0.1), PaperVehicle(), PaperLayout(), pid, obs, o);
    BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
    BOOST_TEST(r.log.size() == 34u);  // samples k = 0 … 100, every third: 0, 3, …, 99
    BOOST_TEST(r.log.back().t == 0.099);
    BOOST_TEST(r.status.t == 0.1);
    BOOST_TEST(r.wall_time_s > 0.0);
    BOOST_TEST(r.stats.steps >= 100);
    if (kind != IntegratorKind::kRk4) BOOST_TEST(r.stats.reinitialisations == 100);
    if (kind == IntegratorKind::kRk4) BOOST_TEST(r.stats.rhs_evals == 4 * r.stats.steps);
  }
}

BOOST_AUTO_TEST_CASE(euler_singularity_stops_the_run_with_time_and_state) {
  // θ(0) = 80°, q(0) = 0.5 rad/s and a 200 kN·m pitch moment (θ̈ ≈ 2e5/7705 ≈ 26 rad/s², far above the 20 kN·m
  // righting moment): θ crosses 90° after about 0.1 s, open loop.
  scenario::Scenario s = Short("paper-s1", 1.0);
  s.eta0 << 0.0, 0.0, 0.0, 0.0, DegToRad(80.0), 0.0;
  s.v_r0 << 0.0, 0.0, 0.0, 0.0, 0.5, 0.0;
  s.disturbance.offset << 0.0, 0.0, 0.0, 0.0, 2e5, 0.0;
  for (const IntegratorKind kind : kAllIntegrators) {
    SimOptions o;
    o.integrator = kind;
    ZeroController c;
    observer::NoObserver obs;
    const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), c, obs, o);
    BOOST_TEST_MESSAGE(r.status.message);
    BOOST_TEST(static_cast<int>(r.status.code) == static_cast<int>(RunStatusCode::kEulerSingularity));
    BOOST_TEST(r.status.t > 0.05);
    BOOST_TEST(r.status.t < 0.2);
    BOOST_TEST(std::fabs(std::cos(r.status.state[4])) <= model::kEulerCosThreshold);
    BOOST_TEST(r.status.state.allFinite());
    BOOST_TEST(r.status.message.find("Euler singularity at t=") != std::string::npos);
    BOOST_TEST(!r.log.empty());
    BOOST_TEST(LogIsFinite(r.log));
    BOOST_TEST(r.log.back().t <= r.status.t);
  }
}

BOOST_AUTO_TEST_CASE(non_finite_disturbance_stops_the_run) {
  // τ_E,x(t) = DBL_MAX + DBL_MAX sin(t) overflows to +inf for every t > 0 (the scenario itself is finite and
  // passes validation); M⁻¹τ_E then holds inf and NaN (0·inf) in the plant's acceleration.
  scenario::Scenario s = Short("paper-s1", 0.05);
  s.disturbance.offset[0] = DBL_MAX;
  s.disturbance.amplitude[0] = DBL_MAX;
  s.disturbance.frequency[0] = 1.0;
  for (const IntegratorKind kind : kAllIntegrators) {
    SimOptions o;
    o.integrator = kind;
    ZeroController c;
    observer::NoObserver obs;
    const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), c, obs, o);
    BOOST_TEST_MESSAGE(r.status.message);
    BOOST_TEST(static_cast<int>(r.status.code) == static_cast<int>(RunStatusCode::kNonFinite));
    BOOST_TEST(r.status.t < 2e-3);
    BOOST_TEST(r.status.message.find("non-finite") != std::string::npos);
    BOOST_TEST(LogIsFinite(r.log));
  }
}

BOOST_AUTO_TEST_CASE(non_finite_control_stops_the_run) {
  for (const IntegratorKind kind : kAllIntegrators) {
    SimOptions o;
    o.integrator = kind;
    NanAfterController c{0.0105};
    observer::NoObserver obs;
    const RunResult r = RunClosedLoop(Short("paper-s1", 0.1), PaperVehicle(), PaperLayout(), c, obs, o);
    BOOST_TEST(static_cast<int>(r.status.code) == static_cast<int>(RunStatusCode::kNonFinite));
    BOOST_TEST(r.status.t == 0.011);  // the first sample at or after 10.5 ms
    BOOST_TEST(r.status.message.find("controller") != std::string::npos);
    BOOST_TEST(r.log.size() == 11u);
    BOOST_TEST(LogIsFinite(r.log));
  }
}

BOOST_AUTO_TEST_CASE(divergence_stops_the_run) {
  // A 100 MN surge force accelerates at ≈ 1.3e4 m/s², past |u| = 50 m/s within 4 ms.
  scenario::Scenario s = Short("paper-s1", 1.0);
  s.disturbance.offset[0] = 1e8;
  for (const IntegratorKind kind : kAllIntegrators) {
    SimOptions o;
    o.integrator = kind;
    o.divergence.linear_velocity = 50.0;
    ZeroController c;
    observer::NoObserver obs;
    const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), c, obs, o);
    BOOST_TEST_MESSAGE(r.status.message);
    BOOST_TEST(static_cast<int>(r.status.code) == static_cast<int>(RunStatusCode::kDiverged));
    BOOST_TEST(r.status.state[6] > 50.0);
    BOOST_TEST(r.status.t < 0.01);
    BOOST_TEST(r.status.message.find("|u|") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(cvode_flag_is_named_in_the_run_status) {
  SimOptions o;
  o.cvode_max_steps = 1;
  control::Pid pid(PaperVehicle(), control::PidGains{});
  observer::NoObserver obs;
  const RunResult r = RunClosedLoop(Short("paper-s1", 0.01), PaperVehicle(), PaperLayout(), pid, obs, o);
  BOOST_TEST_MESSAGE(r.status.message);
  BOOST_TEST(static_cast<int>(r.status.code) == static_cast<int>(RunStatusCode::kIntegratorFailure));
  BOOST_TEST(r.status.message.find("CV_TOO_MUCH_WORK") != std::string::npos);
  BOOST_TEST(r.status.t < 1e-3);
  BOOST_TEST(r.log.size() == 1u);
}

BOOST_AUTO_TEST_CASE(same_seed_same_log_different_seed_different_log) {
  const scenario::Scenario s = Short("paper-s1-noise", 0.2);
  auto run = [&](std::uint64_t seed) {
    SimOptions o = Rk4Options();
    o.seed = seed;
    control::Pid pid(PaperVehicle(), control::PidGains{});
    observer::NoObserver obs;
    RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), pid, obs, o);
    BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
    return r;
  };
  const RunResult a = run(7);
  const RunResult b = run(7);
  const RunResult c = run(8);
  BOOST_TEST(SameLogs(a.log, b.log));
  BOOST_TEST(!SameLogs(a.log, c.log));
  // The noise reaches the controller: the commanded wrench differs already at the first sample.
  BOOST_TEST(a.log[0].tau_command != c.log[0].tau_command);
  // … but not the plant's initial state.
  BOOST_TEST(a.log[0].eta == c.log[0].eta);
}

BOOST_AUTO_TEST_CASE(measurement_noise_has_the_configured_statistics) {
  // y − x over N = 4001 samples per component (4 s at 1 ms), compared with σ of docs/equations.md §8.2. For Gaussian
  // samples the standard error of the sample σ is σ/√(2(N−1)) and that of the mean σ/√N; an independent stream
  // has lag-1 autocorrelation and pair correlation with standard error 1/√N. Each check allows 5 standard errors
  // (two-sided p ≈ 6e-7 per check, about 3e-5 for the 48 checks; the seed is fixed in any case).
  const scenario::Scenario s = Short("paper-s1-noise", 4.0);
  ZeroController c;
  observer::NoObserver obs;
  MeasurementSink sink;
  SimOptions o = Rk4Options();
  o.seed = 12345;
  const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), c, obs, o, sink);
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  const int n = static_cast<int>(sink.measured.size());
  BOOST_REQUIRE_EQUAL(n, 4001);
  std::vector<Vector12> noise(sink.measured.size());
  for (int k = 0; k < n; ++k) noise[k] = sink.measured[k] - sink.true_state[k];
  const double nn = n;
  for (int i = 0; i < 12; ++i) {
    const double sigma = s.noise_sigma[i];
    double mean = 0.0;
    for (const Vector12& w : noise) mean += w[i];
    mean /= nn;
    double var = 0.0;
    double lag1 = 0.0;
    double pair = 0.0;
    const int partner = i % 2 == 0 ? i + 1 : i - 1;  // the other half of the Box–Muller pair
    double mean_p = 0.0;
    for (const Vector12& w : noise) mean_p += w[partner];
    mean_p /= nn;
    double var_p = 0.0;
    for (int k = 0; k < n; ++k) {
      var += (noise[k][i] - mean) * (noise[k][i] - mean);
      var_p += (noise[k][partner] - mean_p) * (noise[k][partner] - mean_p);
      pair += (noise[k][i] - mean) * (noise[k][partner] - mean_p);
      if (k > 0) lag1 += (noise[k][i] - mean) * (noise[k - 1][i] - mean);
    }
    const double sample_sigma = std::sqrt(var / (nn - 1.0));
    BOOST_TEST_MESSAGE("component " << i << ": sigma " << sample_sigma << " (configured " << sigma << "), mean "
                                    << mean);
    BOOST_TEST(std::fabs(sample_sigma / sigma - 1.0) <= 5.0 / std::sqrt(2.0 * (nn - 1.0)));
    BOOST_TEST(std::fabs(mean) <= 5.0 * sigma / std::sqrt(nn));
    BOOST_TEST(std::fabs(lag1 / var) <= 5.0 / std::sqrt(nn));
    BOOST_TEST(std::fabs(pair / std::sqrt(var * var_p)) <= 5.0 / std::sqrt(nn));
  }
}

BOOST_AUTO_TEST_CASE(no_noise_means_exact_measurements) {
  const scenario::Scenario s = Short("paper-s1", 0.05);
  ZeroController c;
  observer::NoObserver obs;
  MeasurementSink sink;
  const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), c, obs, SimOptions{}, sink);
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  BOOST_REQUIRE_EQUAL(sink.measured.size(), 51u);
  for (std::size_t k = 0; k < sink.measured.size(); ++k) BOOST_TEST(sink.measured[k] == sink.true_state[k]);
}

BOOST_AUTO_TEST_CASE(thrust_is_held_over_each_period_and_equals_b_times_u) {
  // PID on paper-s1 for 0.3 s, thrusters saturated for most of it. (1) τ_applied = B u. (2) The logged state at
  // t_{k+1} is what an independent fine RK4 (written here, 40 steps of 25 µs, error ~1e-17) reaches from the logged
  // state at t_k with the logged τ_applied,k held constant: this can only hold if the plant used exactly that
  // wrench, unchanged, over the whole period. CVODE at rtol 1e-10 is accurate to ~1e-10 per period; 1e-8 allows
  // the relative tolerance on states up to 10 and the interpolation-free stop at t_{k+1}.
  const scenario::Scenario s = Short("paper-s1", 0.3);
  SimOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  control::Pid pid(PaperVehicle(), control::PidGains{});
  observer::NoObserver obs;
  const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), pid, obs, o);
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  const model::Vehicle& vehicle = PaperVehicle();
  const ConfigurationMatrix& b = PaperLayout().configuration();
  auto f = [&](const Vector12& x, const Vector6& tau) {
    Matrix6 j;
    BOOST_REQUIRE(model::Jacobian(x.head<6>(), &j) == StepStatus::kOk);
    Vector12 d;
    d << j * x.tail<6>(), vehicle.mass_matrix_inverse() * (tau - vehicle.F(x.tail<6>(), x.head<6>()));
    return d;
  };
  auto propagate = [&](Vector12 x, const Vector6& tau) {
    const double h = s.dt / 40.0;
    for (int i = 0; i < 40; ++i) {
      const Vector12 k1 = f(x, tau);
      const Vector12 k2 = f(x + 0.5 * h * k1, tau);
      const Vector12 k3 = f(x + 0.5 * h * k2, tau);
      const Vector12 k4 = f(x + h * k3, tau);
      x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    return x;
  };
  int saturated = 0;
  double worst = 0.0;
  double wrong_wrench_smallest = 1e300;
  for (std::size_t k = 0; k + 1 < r.log.size(); ++k) {
    const LogRow& row = r.log[k];
    const Vector6 bu = b * row.u;
    BOOST_TEST((row.tau_applied - bu).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + bu.cwiseAbs().maxCoeff()));
    if (row.saturated_mask != 0) ++saturated;
    Vector12 x0, x1;
    x0 << row.eta, row.v_r;
    x1 << r.log[k + 1].eta, r.log[k + 1].v_r;
    worst = std::max(worst, (propagate(x0, row.tau_applied) - x1).cwiseAbs().maxCoeff());
    // Sensitivity: the next period's wrench, held instead, misses x_{k+1} wherever the wrench changed.
    if ((r.log[k + 1].tau_applied - row.tau_applied).norm() > 10.0) {
      wrong_wrench_smallest =
          std::min(wrong_wrench_smallest, (propagate(x0, r.log[k + 1].tau_applied) - x1).cwiseAbs().maxCoeff());
    }
  }
  BOOST_TEST_MESSAGE("ZOH: worst one-period mismatch " << worst << ", smallest with the wrong wrench "
                                                       << wrong_wrench_smallest);
  BOOST_TEST(worst <= 1e-8);
  BOOST_TEST(saturated > 100);  // the check covered the saturated start
  BOOST_TEST(wrong_wrench_smallest > 1e-8);
}

BOOST_AUTO_TEST_CASE(observer_sub_steps_see_the_applied_wrench_and_fresh_measurements) {
  // n = 4 sub-steps of dt/4 per period; 10 periods → 40 steps. The steps of period k (the four that follow sample
  // k) get τ_applied,k, the wrench logged at sample k, and the last of them gets y_{k+1} (noise-free here, so the
  // logged state at t_{k+1}); the other three get distinct intermediate states.
  scenario::Scenario s = Short("paper-s1", 0.01);
  s.observer_substeps = 4;
  for (const IntegratorKind kind : kAllIntegrators) {
    SimOptions o;
    o.integrator = kind;
    control::Pid pid(PaperVehicle(), control::PidGains{});
    RecordingObserver obs;
    obs.h.reserve(64);
    obs.tau.reserve(64);
    obs.y.reserve(64);
    const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), pid, obs, o);
    BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
    BOOST_REQUIRE_EQUAL(r.log.size(), 11u);
    BOOST_TEST(obs.resets == 1);
    BOOST_REQUIRE_EQUAL(obs.h.size(), 40u);
    for (int k = 0; k < 10; ++k) {
      for (int j = 0; j < 4; ++j) {
        const std::size_t i = static_cast<std::size_t>(4 * k + j);
        BOOST_TEST(obs.h[i] == s.dt / 4.0);
        BOOST_TEST(obs.tau[i] == r.log[k].tau_applied);
        if (j > 0) BOOST_TEST(obs.y[i] != obs.y[i - 1]);
      }
      Vector12 x_next;
      x_next << r.log[k + 1].eta, r.log[k + 1].v_r;
      BOOST_TEST(obs.y[static_cast<std::size_t>(4 * k + 3)] == x_next);
    }
  }
}

BOOST_AUTO_TEST_CASE(pid_tracks_the_paper_s1_helix) {
  // After the last saturated sample t_s the exact computed-torque PID makes each DOF obey the linear error
  // dynamics ë + K_d ė + K_p e + K_i ∫e = 0 (control/pid.hpp). The test propagates that ODE here, with its own
  // RK4 on z = [∫e, e, ė], from the state at t_s taken from the log alone: ∫e as the controller's rectangle sum
  // dt Σ_{j<k} e_j, ė by a central difference of the logged error. The simulated error must follow it until
  // 60 s within 1 % of the error's scale over the window (the zero-order hold acts like a delay of dt/2, whose
  // relative effect is ~K_d dt/2 ≈ 1e-3; the central difference is O(dt²)) plus 1e-6 (rad or m: the ZOH tracking
  // floor, ~1e-7 m on this helix). With poles {−0.2, −1, −1} the position error at 60 s is then below 1e-3 m.
  const scenario::Scenario s = Short("paper-s1", 60.0);
  const control::PidGains gains;
  control::Pid pid(PaperVehicle(), gains);
  observer::NoObserver obs;
  const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), pid, obs, Rk4Options());
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  const double dt = s.dt;
  std::size_t k_s = 0;
  for (std::size_t k = 0; k < r.log.size(); ++k) {
    if (r.log[k].saturated_mask != 0) k_s = k;
  }
  ++k_s;  // the first unsaturated sample after the last saturated one
  BOOST_TEST_MESSAGE("last saturated sample at t = " << r.log[k_s - 1].t << " s");
  BOOST_TEST_REQUIRE(r.log[k_s].t < 20.0);

  for (int i = 0; i < kDof; ++i) {
    double integral = 0.0;
    for (std::size_t j = 0; j < k_s; ++j) integral += dt * r.log[j].error[i];
    Eigen::Vector3d z(integral, r.log[k_s].error[i], (r.log[k_s + 1].error[i] - r.log[k_s - 1].error[i]) / (2.0 * dt));
    Eigen::Matrix3d a;
    a << 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, -gains.ki[i], -gains.kp[i], -gains.kd[i];
    const double scale = std::max(std::fabs(z[1]), 1e-3);
    double worst = 0.0;
    double e_lin = z[1];
    double max_lin = std::fabs(z[1]);
    for (std::size_t k = k_s; k < r.log.size(); ++k) {
      e_lin = z[1];
      max_lin = std::max(max_lin, std::fabs(e_lin));
      worst = std::max(worst, std::fabs(r.log[k].error[i] - e_lin));
      const Eigen::Vector3d k1 = a * z;
      const Eigen::Vector3d k2 = a * (z + 0.5 * dt * k1);
      const Eigen::Vector3d k3 = a * (z + 0.5 * dt * k2);
      const Eigen::Vector3d k4 = a * (z + dt * k3);
      z += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    const double tolerance = 1e-2 * std::max(max_lin, scale) + 1e-6;
    BOOST_TEST_MESSAGE("DOF " << kDofNames[i] << ": max |e_sim - e_lin| = " << worst << ", tolerance " << tolerance
                              << ", e_lin(60) = " << e_lin << ", e_sim(60) = " << r.log.back().error[i]);
    BOOST_TEST(worst <= tolerance);
  }
  BOOST_TEST(r.log.back().error.head<3>().norm() < 1e-3);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::sim
