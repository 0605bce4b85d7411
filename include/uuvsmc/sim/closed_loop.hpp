/// @file
/// The hybrid closed loop of docs/architecture.md: a continuous plant (η, v_r) integrated by CVODE (adaptive,
/// error-controlled) or fixed-step RK4, driven by a digital observer + controller + allocator at a fixed period
/// with zero-order-hold thrust.
///
/// The loop itself, RunClosedLoop, is a function template over the controller, observer and log-sink types,
/// constrained by the concepts control::Controller (control/controller.hpp), observer::Observer
/// (observer/observer.hpp) and sim::LogSink (sim/log_sinks.hpp); inside, it is a template over the plant, sim::Plant
/// (sim/plant.hpp). Every call on the control step is static. Its body lives in sim/closed_loop_impl.hpp, which
/// this header includes at its end, so including closed_loop.hpp is all a caller needs. The measurement noise is
/// in sim/noise.hpp; the option, log and result types in sim/run_types.hpp.
#pragma once

#include "uuvsmc/control/controller.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/log_sinks.hpp"  // LogSink, FullLog, DecimatedLog, StreamingCsvLog, TeeSink
#include "uuvsmc/sim/run_types.hpp"  // SimOptions, LogRow, RunStatus, IntegratorStats, RunResult

namespace uuvsmc::sim {

/// Runs one closed-loop experiment (docs/architecture.md, "Data flow"), handing every control sample to `sink`;
/// the body is in sim/closed_loop_impl.hpp. The contracts of the controller, the observer and the sink are the
/// concepts control::Controller, observer::Observer and sim::LogSink; RunResult::log stays empty (the sink holds
/// what was kept).
///
/// sink.Begin(RunInfo{dt, N, options, M, n}) is called before the plant is set up, where N = ⌊t_end/dt⌋ and n =
/// layout.size(). Then at each
/// control sample t_k = k·dt, k = 0 … N:
///  1. the true state x(t_k) = [η; v_r] is checked (finite, |x_i| ≤ its SimOptions::divergence limit, |cos θ| >
///     model::kEulerCosThreshold);
///  2. y_k = x(t_k) + noise (sim/noise.hpp) is measured; at k = 0 the observer is Reset(y_0), for k ≥ 1 it takes the
///     last of its `scenario.observer_substeps` = n steps of length dt/n (see 6.);
///  3. the controller gets ControlInput{t_k, y_k, reference(t_k), observer estimate} (Reset before the first
///     Compute) and returns τ_cmd; Allocate gives u = sat(B⁺τ_cmd) and τ_applied = B u;
///  4. sink.OnSample(SampleView{k, row, input, sliding variable}) with the LogRow of the sample (true state, η_d,
///     wrapped error, true v_f and M⁻¹τ_E(t_k), their estimates, τ_cmd, τ_applied, u, saturation mask), the
///     controller's input and, if the controller offers one, its sliding variable (control::SlidingVariable);
///  5. for k < N the plant is advanced over [t_k, t_{k+1}] with τ_applied held (ZOH; CVODE is re-initialised at
///     t_k because the input jumps there);
///  6. the observer sub-steps: the interval is cut at t_k + j·dt/n, j = 1 … n; after the plant reaches each cut
///     the state is measured (fresh noise) and the observer steps once over the sub-interval just ended with that
///     measurement and τ_applied, the wrench actually applied over it (docs/equations.md §4.4). The step that ends at
///     t_{k+1} uses y_{k+1} and happens in 2. of the next sample, so for n = 1 the observer steps once per period
///     with the newest measurement and the previous period's applied wrench.
/// The run stops at the first failure with RunStatus {code, t, state, message naming what failed and when}; the
/// sink has then seen the samples before it, all finite. sink.End(status) is called once, after the run, whatever
/// its outcome.
///
/// The per-sample path does not allocate (every quantity has a fixed size; FullLog, DecimatedLog and
/// metrics::OnlineMetricsSink reserve in Begin); only a failure message allocates.
/// @throws InputError from scenario.Validate() or options.Validate(), and whatever sink.Begin throws; numerical
///         failures never throw.
template <control::Controller C, observer::Observer O, LogSink Sink>
[[nodiscard]] RunResult RunClosedLoop(const scenario::Scenario& scenario, const model::Vehicle& vehicle,
                                      const model::ThrusterLayout& layout, C& controller, O& observer,
                                      const SimOptions& options, Sink& sink);

/// The same run with the default sink, FullLog: RunResult::log holds every SimOptions::log_every-th sample (every
/// sample by default; reserved up front, N/log_every + 1 rows).
template <control::Controller C, observer::Observer O>
[[nodiscard]] RunResult RunClosedLoop(const scenario::Scenario& scenario, const model::Vehicle& vehicle,
                                      const model::ThrusterLayout& layout, C& controller, O& observer,
                                      const SimOptions& options);

}  // namespace uuvsmc::sim

#include "uuvsmc/sim/closed_loop_impl.hpp"
