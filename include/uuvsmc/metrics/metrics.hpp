/// @file
/// The paper's performance indicators (Tables 2 and 3) and thrust indices, computed from a run's log.
/// The paper does not define them; the definitions adopted are those of docs/equations.md §9, recorded in
/// docs/metrics.md and printed in every report. Angles are reported in degrees.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "uuvsmc/core/types.hpp"
#include "uuvsmc/sim/run_types.hpp"

namespace uuvsmc::metrics {

struct MetricsOptions {
  /// Settling band of the convergence time, relative to |e_i(0)|: the smallest t_c with |e_i(t)| ≤ band·|e_i(0)|
  /// for all t ≥ t_c. The paper's Table 2 FSTSMC times fit 5 % in the 6-DOF model (x, y, z within −3 … 0 %;
  /// 2 % gives +9 … +20 %: docs/reproduction.md, register S12); 2 % is reported beside it.
  double settling_band{0.05};
  double settling_band_alt{0.02};
  /// Steady-state error: mean of the signed error over the last fraction of the run.
  double steady_state_fraction{0.5};
  /// Validates both bands ∈ (0, 1) and the fraction ∈ (0, 1]; throws InputError.
  void Validate() const;
};

using Array6 = std::array<std::optional<double>, 6>;  ///< nullopt: not defined (e.g. never settled)

struct TrackingMetrics {
  Vector6 rmse{Vector6::Zero()};                ///< RMS of e_i over the whole run (m; deg for angles)
  Array6 convergence_time{};                    ///< s, band = settling_band
  Array6 convergence_time_alt{};                ///< s, band = settling_band_alt
  Vector6 steady_state_error{Vector6::Zero()};  ///< mean signed e_i over the last steady_state_fraction of the run
  Vector6 final_error{Vector6::Zero()};         ///< e_i(T_end)
};

struct ObserverMetrics {
  Vector6 current_rmse{Vector6::Zero()};            ///< RMS of v̂_f − v_f (m/s, rad/s)
  Vector6 disturbance_rmse{Vector6::Zero()};        ///< RMS of τ̂_MD − τ_MD, acceleration units (m/s², rad/s²)
  Vector6 disturbance_rmse_force{Vector6::Zero()};  ///< RMS of M₀(τ̂_MD − τ_MD) (N, N·m)
};

struct ThrustMetrics {
  double saturation_fraction{0.0};         ///< fraction of control samples with any thruster at its limit
  ThrusterVector total_variation_per_s;    ///< Σ_k |u_i(k+1) − u_i(k)| / T (N/s), the chattering index; one per thruster
  double energy{0.0};                      ///< ∫ Σ_i u_i² dt (N²·s), a thrust-effort index
};

struct RunMetrics {
  TrackingMetrics tracking;
  std::optional<ObserverMetrics> observer;  ///< present when an observer ran
  ThrustMetrics thrust;
};

/// @pre log is non-empty and sampled at the constant period dt.
[[nodiscard]] TrackingMetrics ComputeTracking(const std::vector<sim::LogRow>& log, const MetricsOptions& options);
[[nodiscard]] ObserverMetrics ComputeObserver(const std::vector<sim::LogRow>& log, const Matrix6& mass_matrix);
[[nodiscard]] ThrustMetrics ComputeThrust(const std::vector<sim::LogRow>& log, double dt);

/// Convergence time of one error history (uniform samples t_k): the smallest t_c with |e(t)| ≤ band·|e(0)| for all
/// t ≥ t_c; nullopt if e(0) = 0 or if the last sample is outside the band.
[[nodiscard]] std::optional<double> ConvergenceTime(const std::vector<double>& t, const std::vector<double>& e,
                                                    double band);

}  // namespace uuvsmc::metrics
