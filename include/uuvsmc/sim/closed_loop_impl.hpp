/// @file
/// The body of sim::RunClosedLoop (declared and documented in sim/closed_loop.hpp, which includes this file at
/// its end). A header because the loop is a template over the controller, observer, plant and sink types; the
/// non-template parts (messages, option validation) are in src/sim/closed_loop.cpp, the sinks' in
/// src/sim/log_sinks.cpp.
#pragma once

#include <chrono>
#include <cmath>
#include <cstddef>
#include <exception>
#include <optional>
#include <string>

#include "uuvsmc/control/controller.hpp"
#include "uuvsmc/control/open_loop.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/log_sinks.hpp"
#include "uuvsmc/sim/noise.hpp"
#include "uuvsmc/sim/plant.hpp"
#include "uuvsmc/sim/run_types.hpp"

namespace uuvsmc::sim {
namespace detail {

/// kOk, or why the true state x cannot go on: non-finite, a component beyond the limit of its quantity, or θ at the
/// Euler singularity (only when the plant integrates Euler angles, `euler_attitude`). noexcept and allocation-free.
[[nodiscard]] inline RunStatusCode CheckState(const Vector12& x, const SimOptions::DivergenceLimits& limits,
                                              bool euler_attitude = true) noexcept {
  if (!x.allFinite()) return RunStatusCode::kNonFinite;
  const Vector12 a = x.cwiseAbs();
  if (a.head<3>().maxCoeff() > limits.position || a.segment<3>(3).maxCoeff() > limits.angle ||
      a.segment<3>(6).maxCoeff() > limits.linear_velocity || a.tail<3>().maxCoeff() > limits.angular_velocity) {
    return RunStatusCode::kDiverged;
  }
  if (euler_attitude && std::fabs(std::cos(x[4])) <= model::kEulerCosThreshold) {
    return RunStatusCode::kEulerSingularity;
  }
  return RunStatusCode::kOk;
}

// Failure statuses with their one-line messages (src/sim/closed_loop.cpp). Only called when the run stops.
/// The first component of x beyond the limit of its quantity (its limit in *limit), or −1.
[[nodiscard]] int DivergedComponent(const Vector12& x, const SimOptions::DivergenceLimits& limits,
                                    double* limit) noexcept;
[[nodiscard]] RunStatus StateFailure(RunStatusCode code, double t, const Vector12& x,
                                     const SimOptions::DivergenceLimits& limits);
[[nodiscard]] RunStatus StepFailure(const char* who, StepStatus status, double t, const Vector12& state);
[[nodiscard]] RunStatus NonFiniteValue(const char* what, double t, const Vector12& state);
[[nodiscard]] RunStatus PlantFailure(const PlantStatus& status, const std::string& solver_message);
[[nodiscard]] RunStatus IntegratorSetupFailure(const std::exception& error, const Vector12& state);
[[nodiscard]] RunStatus Completed(double t, const Vector12& state);

/// Number of control periods N = round(t_end/dt): t_end is a whole number of periods (CheckRunLength).
[[nodiscard]] inline long NumberOfPeriods(double t_end, double dt) noexcept {
  return static_cast<long>(std::llround(t_end / dt));
}

/// The loop for one plant type (Rk4Plant, CvodePlant or ArkodePlant); see RunClosedLoop. The sink's Begin and End
/// are RunClosedLoop's.
template <Plant P, control::Controller C, observer::Observer O, LogSink Sink>
void RunLoop(const scenario::Scenario& scenario, const model::Vehicle& vehicle, const model::ThrusterLayout& layout,
             C& controller, O& observer, const SimOptions& options, P& plant, Sink& sink, RunResult* result) {
  const double dt = scenario.dt;
  const int n_sub = scenario.observer_substeps;
  const double h_sub = dt / static_cast<double>(n_sub);
  const long n_periods = NumberOfPeriods(scenario.t_end, dt);
  const Matrix6& m_inv = vehicle.mass_matrix_inverse();
  const bool euler_attitude = options.attitude == AttitudeKind::kEuler;

  Vector12 x0;
  x0 << scenario.eta0, scenario.v_r0;
  if (const PlantStatus s = plant.Reset(0.0, x0); !s.ok()) {
    result->status = PlantFailure(s, plant.solver_message());
    return;
  }

  MeasurementNoise noise(scenario.noise_sigma, options.seed);
  Vector12 y = noise.Measure(x0);  // y_0
  Vector6 tau_previous = Vector6::Zero();
  signals::ControlInput in;
  Vector6 tau_command = Vector6::Zero();
  Vector6 v_f_hat_previous = Vector6::Zero();  // v̂_f at the previous control sample
  const bool fill_quaternion = ReadsQuaternion(sink);  // after Begin (the sink may decide there)

  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;  // == plant.time()
    const Vector12& x = plant.state();

    // 1. The true state.
    if (const RunStatusCode code = CheckState(x, options.divergence, euler_attitude); code != RunStatusCode::kOk) {
      result->status = StateFailure(code, t, x, options.divergence);
      return;
    }
    const Vector6 v_f = scenario.current.Evaluate(t);        // true current, [Paper, Eq. (6)]
    const Vector6 tau_e = scenario.disturbance.Evaluate(t);  // true τ_E, [Paper, Eq. (8)]
    if (!v_f.allFinite()) {
      result->status = NonFiniteValue("current v_f(t)", t, x);
      return;
    }
    if (!tau_e.allFinite()) {
      result->status = NonFiniteValue("disturbance tau_E(t)", t, x);
      return;
    }

    // 2. The measurement y_k (drawn at the end of the previous period, or y_0) and the observer.
    if (!y.allFinite()) {
      result->status = NonFiniteValue("measurement", t, x);
      return;
    }
    const Vector6 eta_meas = y.head<6>();
    const Vector6 v_r_meas = y.tail<6>();
    if (k == 0) {
      observer.Reset(eta_meas, v_r_meas);
    } else if (const StepStatus s = observer.Step(eta_meas, v_r_meas, tau_previous, h_sub); s != StepStatus::kOk) {
      result->status = StepFailure("observer", s, t, x);
      return;
    }

    // 3. Controller and allocation.
    in.t = t;
    in.eta = eta_meas;
    in.v_r = v_r_meas;
    in.ref = scenario.reference->Evaluate(t);
    in.estimate = observer.estimate();
    if (options.vf_dot_feed == SimOptions::VfDotFeed::kPeriodAverage && k > 0) {
      in.estimate.v_f_hat_dot = (in.estimate.v_f_hat - v_f_hat_previous) / dt;
    }
    v_f_hat_previous = in.estimate.v_f_hat;
    if (k == 0) controller.Reset(in);
    if (const StepStatus s = controller.Compute(in, dt, &tau_command); s != StepStatus::kOk) {
      result->status = StepFailure("controller", s, t, x);
      return;
    }
    if (!tau_command.allFinite()) {
      result->status = NonFiniteValue("controller output tau_cmd", t, x);
      return;
    }
    // A direct thruster command (an open-loop thruster schedule) is clipped and applied; τ_cmd is then B u_command.
    const ThrusterVector* u_direct = control::ThrusterCommand(controller);
    if (u_direct != nullptr) tau_command = model::Wrench(layout, *u_direct);
    // Otherwise τ_cmd is allocated: [Paper, Eq. (10)], docs/equations.md §4.4.
    const model::Allocation alloc =
        u_direct != nullptr ? model::Saturate(layout, *u_direct) : model::Allocate(layout, tau_command);
    if (!alloc.u.allFinite() || !alloc.tau_applied.allFinite()) {
      result->status = NonFiniteValue("thrust allocation", t, x);
      return;
    }

    // 4. The sample to the sink.
    LogRow row;
    row.t = t;
    row.eta = x.head<6>();
    row.v_r = x.tail<6>();
    row.eta_d = in.ref.eta_d;
    row.error = PoseError(row.eta, in.ref.eta_d);
    row.v_f = v_f;
    row.v_f_hat = in.estimate.v_f_hat;
    row.tau_md.noalias() = m_inv * tau_e;  // τ_MD = M⁻¹τ_E (docs/equations.md §5.1)
    row.tau_md_hat = in.estimate.tau_md_hat;
    row.tau_command = tau_command;
    row.tau_applied = alloc.tau_applied;
    row.u = alloc.u;
    row.saturated_mask = alloc.saturated_mask;
    if (fill_quaternion) row.q = plant.quaternion();  // else LogRow's default (the sink never reads it)
    sink.OnSample(SampleView{k, row, in, control::SlidingVariable(controller)});
    if (k == n_periods) break;

    // 5.–6. The plant over [t_k, t_{k+1}] with τ_applied held, cut at the observer sub-samples.
    const double t_next = static_cast<double>(k + 1) * dt;
    if (const PlantStatus s = plant.BeginPeriod(alloc.tau_applied, t_next); !s.ok()) {
      result->status = PlantFailure(s, plant.solver_message());
      return;
    }
    for (int j = 1; j <= n_sub; ++j) {
      const double t_sub = j == n_sub ? t_next : t + static_cast<double>(j) * h_sub;
      if (const PlantStatus s = plant.AdvanceTo(t_sub); !s.ok()) {
        result->status = PlantFailure(s, plant.solver_message());
        return;
      }
      y = noise.Measure(plant.state());
      if (j == n_sub) break;  // the last sub-step happens at the next sample, after its state check
      if (!y.allFinite()) {
        result->status = NonFiniteValue("measurement", t_sub, plant.state());
        return;
      }
      if (const StepStatus s = observer.Step(y.head<6>(), y.tail<6>(), alloc.tau_applied, h_sub);
          s != StepStatus::kOk) {
        result->status = StepFailure("observer", s, t_sub, plant.state());
        return;
      }
    }
    tau_previous = alloc.tau_applied;
  }
  result->status = Completed(plant.time(), plant.state());
}

/// Builds a SUNDIALS plant (CvodePlant or ArkodePlant; setup failures become the run's status) and runs the loop.
template <Plant P, control::Controller C, observer::Observer O, LogSink Sink>
void RunWithSundialsPlant(const scenario::Scenario& scenario, const model::Vehicle& vehicle,
                          const model::ThrusterLayout& layout, C& controller, O& observer, const SimOptions& options,
                          const PlantModel& plant_model, Sink& sink, RunResult* result) {
  std::optional<P> plant;
  try {
    plant.emplace(plant_model, options);
  } catch (const std::exception& error) {
    Vector12 x0;
    x0 << scenario.eta0, scenario.v_r0;
    result->status = IntegratorSetupFailure(error, x0);
  }
  if (plant) {
    RunLoop(scenario, vehicle, layout, controller, observer, options, *plant, sink, result);
    result->stats = plant->stats();
  }
}

}  // namespace detail

template <control::Controller C, observer::Observer O, LogSink Sink>
RunResult RunClosedLoop(const scenario::Scenario& scenario, const model::Vehicle& vehicle,
                        const model::ThrusterLayout& layout, C& controller, O& observer, const SimOptions& options,
                        Sink& sink) {
  scenario.Validate();
  options.Validate();
  if constexpr (control::ChecksThrusterCount<C>) controller.CheckThrusterCount(layout.size());
  (void)CheckRunLength(scenario.t_end, scenario.dt, scenario.observer_substeps, "scenario.t_end",
                       "scenario.observer_substeps");
  const auto start = std::chrono::steady_clock::now();
  RunResult result;
  sink.Begin(RunInfo{scenario.dt, detail::NumberOfPeriods(scenario.t_end, scenario.dt), options,
                     vehicle.mass_matrix(), layout.size()});
  const PlantModel plant_model(vehicle, scenario.current, scenario.disturbance);
  if (options.integrator == IntegratorKind::kRk4) {
    Rk4Plant plant(plant_model, scenario.dt / static_cast<double>(options.rk4_substeps), options.attitude);
    detail::RunLoop(scenario, vehicle, layout, controller, observer, options, plant, sink, &result);
    result.stats = plant.stats();
  } else if (options.integrator == IntegratorKind::kArkode) {
    detail::RunWithSundialsPlant<ArkodePlant>(scenario, vehicle, layout, controller, observer, options, plant_model,
                                              sink, &result);
  } else {
    detail::RunWithSundialsPlant<CvodePlant>(scenario, vehicle, layout, controller, observer, options, plant_model,
                                             sink, &result);
  }
  sink.End(result.status);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

template <control::Controller C, observer::Observer O>
RunResult RunClosedLoop(const scenario::Scenario& scenario, const model::Vehicle& vehicle,
                        const model::ThrusterLayout& layout, C& controller, O& observer, const SimOptions& options) {
  FullLog log;
  RunResult result = RunClosedLoop(scenario, vehicle, layout, controller, observer, options, log);
  result.log = log.TakeRows();
  return result;
}

}  // namespace uuvsmc::sim
