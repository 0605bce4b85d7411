// OnlineMetricsSink: the sums of metrics.cpp, one sample at a time, in the same order.
#include "uuvsmc/metrics/online.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/thrusters.hpp"

namespace uuvsmc::metrics {
namespace {

/// Report scale of DOF i, as metrics.cpp: 1 for positions, rad → deg for angles.
double ReportScale(int i) noexcept { return i < 3 ? 1.0 : RadToDeg(1.0); }

}  // namespace

OnlineMetricsSink::OnlineMetricsSink(const MetricsOptions& options, bool with_observer, int every)
    : options_(options), with_observer_(with_observer), every_(every) {
  options_.Validate();
  if (every < 1) throw InputError("OnlineMetricsSink.every", std::to_string(every), "an integer >= 1");
}

void OnlineMetricsSink::Begin(const sim::RunInfo& info) {
  sample_period_ = info.dt * static_cast<double>(every_);
  mass_matrix_ = info.mass_matrix;
  n_ = 0;
  n_expected_ = info.n_periods / every_ + 1;
  // The window of ComputeTracking for a log of n_expected_ rows.
  const auto n = static_cast<std::size_t>(n_expected_);
  ss_begin_ = static_cast<long>(
      n - std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(options_.steady_state_fraction *
                                                                          static_cast<double>(n)))));
  sum_sq_.setZero();
  ss_sum_.setZero();
  last_error_.setZero();
  for (int i = 0; i < 6; ++i) {
    convergence_[i].Reset(options_.settling_band);
    convergence_alt_[i].Reset(options_.settling_band_alt);
  }
  sum_vf_.setZero();
  sum_md_.setZero();
  sum_force_.setZero();
  saturated_ = 0;
  energy_ = 0.0;
  n_thrusters_ = info.n_thrusters;
  total_variation_.setZero(n_thrusters_);
  last_u_.setZero(n_thrusters_);
}

void OnlineMetricsSink::OnSample(const sim::SampleView& view) noexcept {
  if (view.k % every_ != 0) return;
  const sim::LogRow& row = view.row;
  // Tracking (ComputeTracking).
  for (int i = 0; i < 6; ++i) {
    const double e = ReportScale(i) * row.error[i];
    sum_sq_[i] += e * e;
    if (n_ >= ss_begin_) ss_sum_[i] += e;
    last_error_[i] = e;
    convergence_[i].Add(row.t, e);
    convergence_alt_[i].Add(row.t, e);
  }
  // Observer (ComputeObserver): only metrics() with an observer reads these sums.
  if (with_observer_) {
    const Vector6 dv = row.v_f_hat - row.v_f;
    const Vector6 dmd = row.tau_md_hat - row.tau_md;
    const Vector6 dforce = mass_matrix_ * dmd;
    sum_vf_ += dv.cwiseAbs2();
    sum_md_ += dmd.cwiseAbs2();
    sum_force_ += dforce.cwiseAbs2();
  }
  // Thrust (ComputeThrust).
  if (row.saturated_mask != 0) ++saturated_;
  energy_ += model::ThrustSquaredNorm(row.u) * sample_period_;  // u is held over [t_k, t_k + dt)
  if (n_ == 0) total_variation_.setZero(row.u.size());  // the rows' count; inline capacity: no allocation
  if (n_ > 0) total_variation_ += (row.u - last_u_).cwiseAbs();
  last_u_ = row.u;
  ++n_;
}

void OnlineMetricsSink::End(const sim::RunStatus& /*status*/) noexcept {}

RunMetrics OnlineMetricsSink::metrics() const {
  RunMetrics m;
  if (with_observer_) m.observer = ObserverMetrics{};
  m.thrust.total_variation_per_s.setZero(n_thrusters_);  // one zero per thruster when no sample came
  if (n_ == 0) return m;
  const double n = static_cast<double>(n_);
  TrackingMetrics& t = m.tracking;
  const bool complete = n_ == n_expected_;
  for (int i = 0; i < 6; ++i) {
    t.rmse[i] = std::sqrt(sum_sq_[i] / n);
    t.steady_state_error[i] = complete ? ss_sum_[i] / static_cast<double>(n_ - ss_begin_)
                                       : std::numeric_limits<double>::quiet_NaN();
    t.final_error[i] = last_error_[i];
    t.convergence_time[i] = convergence_[i].value();
    t.convergence_time_alt[i] = convergence_alt_[i].value();
  }
  if (with_observer_) {
    m.observer->current_rmse = (sum_vf_ / n).cwiseSqrt();
    m.observer->disturbance_rmse = (sum_md_ / n).cwiseSqrt();
    m.observer->disturbance_rmse_force = (sum_force_ / n).cwiseSqrt();
  }
  const double duration = n * sample_period_;
  m.thrust.total_variation_per_s = total_variation_ / duration;
  m.thrust.saturation_fraction = static_cast<double>(saturated_) / n;
  m.thrust.energy = energy_;
  return m;
}

}  // namespace uuvsmc::metrics
