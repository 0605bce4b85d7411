/// @file
/// The metrics of metrics/metrics.hpp computed online, as a sim::LogSink: O(1) memory whatever the horizon. On a
/// completed run, metrics() equals ComputeTracking / ComputeObserver / ComputeThrust on the FullLog of the same
/// run (the rows every `every`-th sample, dt·every as the thrust indices' sample period), bit for bit: every sum is
/// accumulated over the same values in the same order (tests/metrics/online_test.cpp).
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "uuvsmc/core/types.hpp"
#include "uuvsmc/metrics/metrics.hpp"
#include "uuvsmc/sim/log_sinks.hpp"
#include "uuvsmc/sim/run_types.hpp"

namespace uuvsmc::metrics {

/// ConvergenceTime of metrics.hpp, online: the smallest t_c with |e(t)| ≤ band·|e(0)| for all later samples is the
/// time of the sample after the last one outside the band, so it is enough to remember that time.
class OnlineConvergence {
 public:
  void Reset(double band) noexcept {
    band_ = band;
    samples_ = 0;
  }
  void Add(double t, double e) noexcept {
    if (samples_++ == 0) {
      undefined_ = e == 0.0;
      limit_ = band_ * std::fabs(e);
      t_c_ = t;
      outside_ = false;
    } else if (outside_) {
      t_c_ = t;  // the sample after an exit from the band (a later exit moves it again)
    }
    outside_ = std::fabs(e) > limit_;
  }
  /// nullopt if there was no sample, e(0) = 0, or the last sample is outside the band.
  [[nodiscard]] std::optional<double> value() const noexcept {
    if (samples_ == 0 || undefined_ || outside_) return std::nullopt;
    return t_c_;
  }

 private:
  double band_{0.0};
  double limit_{0.0};
  double t_c_{0.0};
  long samples_{0};
  bool undefined_{false};
  bool outside_{false};
};

/// The tracking, observer and thrust metrics of one run, online. It takes every `every`-th sample (k = 0, every,
/// …), as a DecimatedLog(every) would keep them.
///
/// The steady-state window is the last ⌊steady_state_fraction · n⌋ (at least 1) of the n = N/every + 1 samples a
/// complete run has, known from Begin; a run that stopped early has no such window, and its steady_state_error is
/// NaN (every other metric is that of the samples seen).
class OnlineMetricsSink {
 public:
  /// @param with_observer metrics() reports ObserverMetrics (as ComputeObserver), as for a run with an observer.
  /// @throws InputError from options.Validate(), or ("OnlineMetricsSink.every") for every < 1.
  explicit OnlineMetricsSink(const MetricsOptions& options, bool with_observer = false, int every = 1);

  /// No metric reads the attitude quaternion: the loop skips LogRow::q (sim::ReadsQuaternion).
  static constexpr bool kReadsQuaternion = false;

  void Begin(const sim::RunInfo& info);
  void OnSample(const sim::SampleView& view) noexcept;
  void End(const sim::RunStatus& status) noexcept;

  /// Samples taken so far.
  [[nodiscard]] long samples() const noexcept { return n_; }
  /// The metrics of the samples taken (all zero, convergence times nullopt, when there were none).
  [[nodiscard]] RunMetrics metrics() const;

 private:
  MetricsOptions options_;
  bool with_observer_;
  int every_;
  double sample_period_{0.0};  ///< dt·every
  Matrix6 mass_matrix_{Matrix6::Zero()};
  long n_{0};
  long n_expected_{0};
  long ss_begin_{0};
  // tracking (report units: m, deg)
  Vector6 sum_sq_{Vector6::Zero()};
  Vector6 ss_sum_{Vector6::Zero()};
  Vector6 last_error_{Vector6::Zero()};
  OnlineConvergence convergence_[6];
  OnlineConvergence convergence_alt_[6];
  // observer
  Vector6 sum_vf_{Vector6::Zero()};
  Vector6 sum_md_{Vector6::Zero()};
  Vector6 sum_force_{Vector6::Zero()};
  // thrust
  long saturated_{0};
  double energy_{0.0};
  int n_thrusters_{0};  ///< RunInfo::n_thrusters (the rows' count replaces it at the first sample)
  ThrusterVector total_variation_;
  ThrusterVector last_u_;
};

static_assert(sim::LogSink<OnlineMetricsSink>);

}  // namespace uuvsmc::metrics
