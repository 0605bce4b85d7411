#include "uuvsmc/metrics/metrics.hpp"

#include <cmath>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/thrusters.hpp"

namespace uuvsmc::metrics {
namespace {

/// Report scale of DOF i: 1 for positions, rad → deg for angles.
double ReportScale(int i) { return i < 3 ? 1.0 : RadToDeg(1.0); }

}  // namespace

void MetricsOptions::Validate() const {
  for (const auto& [name, value] : {std::pair{"metrics.settling_band", settling_band},
                                    std::pair{"metrics.settling_band_alt", settling_band_alt}}) {
    if (!(std::isfinite(value) && value > 0.0 && value < 1.0)) {
      throw InputError(name, FormatValue(value), "a relative band in (0, 1)");
    }
  }
  if (!(std::isfinite(steady_state_fraction) && steady_state_fraction > 0.0 && steady_state_fraction <= 1.0)) {
    throw InputError("metrics.steady_state_fraction", FormatValue(steady_state_fraction), "a fraction in (0, 1]");
  }
}

std::optional<double> ConvergenceTime(const std::vector<double>& t, const std::vector<double>& e, double band) {
  if (e.empty() || e.front() == 0.0) return std::nullopt;
  const double limit = band * std::fabs(e.front());
  if (std::fabs(e.back()) > limit) return std::nullopt;
  // Scan backwards for the last sample outside the band; t_c is the sample after it.
  for (std::size_t k = e.size(); k-- > 0;) {
    if (std::fabs(e[k]) > limit) return t[k + 1];
  }
  return t.front();
}

TrackingMetrics ComputeTracking(const std::vector<sim::LogRow>& log, const MetricsOptions& options) {
  options.Validate();
  TrackingMetrics m;
  const std::size_t n = log.size();
  if (n == 0) return m;
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = log[k].t;
  const std::size_t ss_begin = n - std::max<std::size_t>(
                                       1, static_cast<std::size_t>(std::floor(options.steady_state_fraction *
                                                                                static_cast<double>(n))));
  std::vector<double> e(n);
  for (int i = 0; i < 6; ++i) {
    const double scale = ReportScale(i);
    double sum_sq = 0.0;
    double ss_sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      e[k] = scale * log[k].error[i];
      sum_sq += e[k] * e[k];
      if (k >= ss_begin) ss_sum += e[k];
    }
    m.rmse[i] = std::sqrt(sum_sq / static_cast<double>(n));
    m.steady_state_error[i] = ss_sum / static_cast<double>(n - ss_begin);
    m.final_error[i] = e.back();
    m.convergence_time[i] = ConvergenceTime(t, e, options.settling_band);
    m.convergence_time_alt[i] = ConvergenceTime(t, e, options.settling_band_alt);
  }
  return m;
}

ObserverMetrics ComputeObserver(const std::vector<sim::LogRow>& log, const Matrix6& mass_matrix) {
  ObserverMetrics m;
  if (log.empty()) return m;
  Vector6 sum_vf = Vector6::Zero();
  Vector6 sum_md = Vector6::Zero();
  Vector6 sum_force = Vector6::Zero();
  for (const sim::LogRow& row : log) {
    const Vector6 dv = row.v_f_hat - row.v_f;
    const Vector6 dmd = row.tau_md_hat - row.tau_md;
    const Vector6 dforce = mass_matrix * dmd;
    sum_vf += dv.cwiseAbs2();
    sum_md += dmd.cwiseAbs2();
    sum_force += dforce.cwiseAbs2();
  }
  const double n = static_cast<double>(log.size());
  m.current_rmse = (sum_vf / n).cwiseSqrt();
  m.disturbance_rmse = (sum_md / n).cwiseSqrt();
  m.disturbance_rmse_force = (sum_force / n).cwiseSqrt();
  return m;
}

ThrustMetrics ComputeThrust(const std::vector<sim::LogRow>& log, double dt) {
  ThrustMetrics m;
  if (log.empty()) return m;
  std::size_t saturated = 0;
  m.total_variation_per_s.setZero(log.front().u.size());
  for (std::size_t k = 0; k < log.size(); ++k) {
    if (log[k].saturated_mask != 0) ++saturated;
    m.energy += model::ThrustSquaredNorm(log[k].u) * dt;  // u is held over [t_k, t_k + dt)
    if (k > 0) m.total_variation_per_s += (log[k].u - log[k - 1].u).cwiseAbs();
  }
  const double duration = static_cast<double>(log.size()) * dt;
  m.total_variation_per_s /= duration;
  m.saturation_fraction = static_cast<double>(saturated) / static_cast<double>(log.size());
  return m;
}

}  // namespace uuvsmc::metrics
