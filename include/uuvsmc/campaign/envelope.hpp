/// @file
/// The tracking-error envelope of a campaign (docs/campaigns.md "Envelope"). Every ok sample records, online, the
/// largest tracking error |e_i| = |η_i − η_d,i| (angles wrapped, in deg for φ, θ, ψ; m for x, y, z) in each of M
/// equal time buckets over [0, t_end] (EnvelopeSink: O(M) memory, nothing allocated per control sample); the
/// campaign stores these series (table `series` of the store, one BLOB per ok sample), and from them computes, per
/// bucket and DOF, the minimum, P5, P50, P95 and maximum over the ok samples (type-7 percentiles), written as
/// envelope.csv. The series are a pure function of the sample, so the envelope is the same whatever the thread
/// count, the MPI ranks or the shards.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "uuvsmc/sim/log_sinks.hpp"

namespace uuvsmc::campaign {

/// Buckets of the envelope's time grid (M for a run of at least as many control periods).
inline constexpr long kEnvelopeBuckets = 200;

/// M = min(kEnvelopeBuckets, N) buckets for a run of N control periods (samples k = 0 … N): every bucket holds at
/// least one sample.
[[nodiscard]] constexpr long EnvelopeBucketCount(long n_periods) noexcept {
  return n_periods < kEnvelopeBuckets ? n_periods : kEnvelopeBuckets;
}

/// The bucket of sample k: j = min(M − 1, ⌊k·M/N⌋), i.e. t_k = kΔt in [j·T/M, (j + 1)·T/M) with T = NΔt, the last
/// bucket closed (it holds t = T).
[[nodiscard]] constexpr long EnvelopeBucket(long k, long n_periods, long buckets) noexcept {
  const long j = k * buckets / n_periods;
  return j < buckets - 1 ? j : buckets - 1;
}

/// A log sink recording max |e_i| per bucket of the time grid. Begin allocates the 6·M maxima; OnSample is
/// noexcept and allocation-free; a sample whose error is NaN makes its bucket NaN.
class EnvelopeSink {
 public:
  static constexpr bool kReadsQuaternion = false;
  void Begin(const sim::RunInfo& info);
  void OnSample(const sim::SampleView& view) noexcept {
    const auto j = static_cast<std::size_t>(EnvelopeBucket(view.k, n_periods_, buckets_));
    for (std::size_t i = 0; i < 6; ++i) {
      const double a = std::abs(view.row.error[static_cast<Eigen::Index>(i)]);
      double& m = max_[i * static_cast<std::size_t>(buckets_) + j];
      if (!(a <= m) && !std::isnan(m)) m = a;  // a NaN a replaces m (NaN <= m is false), and a NaN m stays
    }
  }
  void End(const sim::RunStatus& /*status*/) noexcept {}
  [[nodiscard]] long buckets() const noexcept { return buckets_; }
  /// The series: the bucket maxima, DOF-major (value[d·M + j], d = x, y, z, φ, θ, ψ), in m and deg, rounded to
  /// float32 (what the store keeps). Empty before Begin.
  [[nodiscard]] std::vector<float> Series() const;

 private:
  long n_periods_{1};
  long buckets_{0};
  std::vector<double> max_;  ///< 6·M, rad for the angles
};

/// The type-7 quantile (Hyndman and Fan; h = (n − 1)p, f = ⌊h⌋, x_f + (h − f)(x_{f+1} − x_f) of the sorted values)
/// by selection (std::nth_element, O(n)) instead of a sort: the same number as campaign::Quantile of the sorted
/// values, bit for bit. `values` (non-empty) is reordered. NaN for an empty vector.
[[nodiscard]] double SelectQuantile(std::vector<double>& values, double p);

/// The envelope over the ok samples of a campaign.
struct Envelope {
  long buckets{0};            ///< M
  double t_end{0.0};          ///< T = NΔt (s), the horizon of every sample
  std::int64_t samples{0};    ///< ok samples it is taken over
  /// Per DOF d and bucket j (index d·M + j): min, P5, P50, P95, max of the samples' bucket maxima.
  std::vector<std::array<double, 5>> stats;
  /// The nominal run's series (the base experiment: every varied and swept field at its base value), 6·M values as
  /// float32 like the samples'; empty when it did not end ok.
  std::vector<float> nominal;
};

/// The envelope of `series` (each one sample's EnvelopeSink::Series, 6·buckets values) for a horizon `t_end`.
/// @throws std::invalid_argument when a series has another length, or there is none.
[[nodiscard]] Envelope ComputeEnvelope(const std::vector<std::vector<float>>& series, long buckets, double t_end);

/// envelope.csv: a header, then one row per bucket j: t (its midpoint), t_from, t_to (s), then per DOF
/// D_min, D_p5, D_p50, D_p95, D_max, D_nominal (D = x, y, z in m; phi, theta, psi in deg; D_nominal empty without
/// a nominal series); numbers in shortest round-trip form.
[[nodiscard]] std::string EnvelopeCsv(const Envelope& envelope);

/// A series as its BLOB in the store: the float32 values little-endian, in order.
[[nodiscard]] std::string EncodeSeries(const std::vector<float>& series);
/// The series of a BLOB. @throws std::invalid_argument when its size is not a multiple of 4.
[[nodiscard]] std::vector<float> DecodeSeries(std::string_view blob);

}  // namespace uuvsmc::campaign
