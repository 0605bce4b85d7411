#include "uuvsmc/report/decimate.hpp"

#include <cmath>

namespace uuvsmc::report {

std::vector<std::size_t> MinMaxDecimate(std::span<const double> y, std::size_t buckets) {
  const std::size_t n = y.size();
  std::vector<std::size_t> keep;
  if (n <= 2 * buckets + 2) {
    keep.resize(n);
    for (std::size_t i = 0; i < n; ++i) keep[i] = i;
    return keep;
  }
  keep.reserve(2 * buckets + 2);
  keep.push_back(0);
  const std::size_t inner = n - 2;  // samples 1 … n − 2, split into `buckets` runs
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t begin = 1 + b * inner / buckets;
    const std::size_t end = 1 + (b + 1) * inner / buckets;
    std::size_t lo = n;
    std::size_t hi = n;
    for (std::size_t i = begin; i < end; ++i) {
      if (!std::isfinite(y[i])) continue;
      if (lo == n || y[i] < y[lo]) lo = i;
      if (hi == n || y[i] > y[hi]) hi = i;
    }
    if (lo == n) {
      keep.push_back(begin);
    } else if (lo == hi) {
      keep.push_back(lo);
    } else {
      keep.push_back(lo < hi ? lo : hi);
      keep.push_back(lo < hi ? hi : lo);
    }
  }
  keep.push_back(n - 1);
  return keep;
}

std::vector<std::size_t> StrideDecimate(std::size_t n, std::size_t max_points) {
  std::vector<std::size_t> keep;
  if (n == 0) return keep;
  const std::size_t stride = n <= max_points ? 1 : (n - 2) / (max_points - 1) + 1;
  for (std::size_t i = 0; i < n; i += stride) keep.push_back(i);
  if (keep.back() != n - 1) keep.push_back(n - 1);
  return keep;
}

}  // namespace uuvsmc::report
