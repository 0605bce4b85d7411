/// @file
/// Decimation of long series for display (docs/report.md "Decimation"): min/max per bucket, so that every peak a
/// reader could see at full resolution is still drawn, and the global extremes are always kept.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace uuvsmc::report {

/// The indices of `y` kept for display, ascending (so the times they select stay monotone). A series of at most
/// 2·buckets + 2 samples is kept whole. A longer one keeps its first and last sample and, in each of `buckets`
/// equal runs of the samples between them, the index of the smallest and of the largest finite value (one index
/// when they coincide; the run's first index when it holds no finite value, so a NaN gap stays visible). Hence:
/// the global minimum and maximum are kept, and the result has at most 2·buckets + 2 indices.
/// @pre buckets ≥ 1.
[[nodiscard]] std::vector<std::size_t> MinMaxDecimate(std::span<const double> y, std::size_t buckets);

/// Every `stride`-th index of [0, n) and n − 1, with stride the least one giving at most max_points indices
/// (for a 3D path, where min/max per axis has no meaning). @pre max_points ≥ 2.
[[nodiscard]] std::vector<std::size_t> StrideDecimate(std::size_t n, std::size_t max_points);

}  // namespace uuvsmc::report
