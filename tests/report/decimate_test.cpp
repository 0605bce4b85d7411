// Decimation for display (report/decimate.hpp), as a property over random series: the global minimum and maximum
// of every series are kept (and the minimum and maximum of every bucket, checked against a brute-force scan), the
// output length is bounded by 2·buckets + 2, the indices ascend strictly (so the times they select are monotone),
// and short series are kept whole.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "uuvsmc/report/decimate.hpp"

namespace {

using uuvsmc::report::MinMaxDecimate;
using uuvsmc::report::StrideDecimate;

std::vector<double> RandomSeries(std::mt19937_64& rng, std::size_t n, int shape) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> y(n);
  double walk = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    walk += normal(rng);
    switch (shape) {
      case 0: y[i] = normal(rng); break;                                     // white noise
      case 1: y[i] = walk; break;                                            // random walk
      case 2: y[i] = std::sin(0.001 * static_cast<double>(i)) + 1e-3 * normal(rng); break;
      default: y[i] = std::round(normal(rng));                               // many ties
    }
  }
  return y;
}

}  // namespace

BOOST_AUTO_TEST_CASE(min_max_decimation_keeps_the_extremes_bounds_the_length_and_keeps_time_monotone) {
  std::mt19937_64 rng(20240213);
  std::uniform_int_distribution<std::size_t> length(0, 60000);
  std::uniform_int_distribution<std::size_t> bucket_count(1, 700);
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = trial < 8 ? static_cast<std::size_t>(trial) : length(rng);
    const std::size_t buckets = bucket_count(rng);
    std::vector<double> y = RandomSeries(rng, n, trial % 4);
    if (trial % 5 == 0 && n > 10) y[n / 3] = std::numeric_limits<double>::quiet_NaN();  // a gap
    const std::vector<std::size_t> keep = MinMaxDecimate(y, buckets);
    BOOST_TEST_CONTEXT("trial " << trial << ", n " << n << ", buckets " << buckets) {
      BOOST_TEST(keep.size() <= std::max(n, std::size_t{0}));
      if (n <= 2 * buckets + 2) {
        BOOST_TEST(keep.size() == n);
      } else {
        BOOST_TEST(keep.size() <= 2 * buckets + 2);
        BOOST_TEST(keep.front() == 0U);
        BOOST_TEST(keep.back() == n - 1);
      }
      for (std::size_t i = 1; i < keep.size(); ++i) BOOST_TEST(keep[i - 1] < keep[i]);
      for (const std::size_t i : keep) BOOST_TEST(i < n);
      if (n == 0) continue;
      // The global extremes over the finite values, found by a plain scan, are among the kept values.
      double lo = std::numeric_limits<double>::infinity();
      double hi = -std::numeric_limits<double>::infinity();
      for (const double v : y) {
        if (std::isfinite(v)) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      }
      double kept_lo = std::numeric_limits<double>::infinity();
      double kept_hi = -std::numeric_limits<double>::infinity();
      for (const std::size_t i : keep) {
        if (std::isfinite(y[i])) {
          kept_lo = std::min(kept_lo, y[i]);
          kept_hi = std::max(kept_hi, y[i]);
        }
      }
      BOOST_TEST(kept_lo == lo);
      BOOST_TEST(kept_hi == hi);
    }
  }
}

BOOST_AUTO_TEST_CASE(every_bucket_keeps_its_own_min_and_max) {
  // 1000 samples, 10 buckets over samples 1…998 (99 or 100 each): each bucket's min and max are kept.
  std::mt19937_64 rng(7);
  const std::vector<double> y = RandomSeries(rng, 1000, 0);
  const std::vector<std::size_t> keep = MinMaxDecimate(y, 10);
  BOOST_TEST(keep.size() <= 22U);
  for (std::size_t b = 0; b < 10; ++b) {
    const std::size_t begin = 1 + b * 998 / 10;
    const std::size_t end = 1 + (b + 1) * 998 / 10;
    const auto [mn, mx] = std::minmax_element(y.begin() + static_cast<long>(begin), y.begin() + static_cast<long>(end));
    BOOST_TEST((std::find(keep.begin(), keep.end(), static_cast<std::size_t>(mn - y.begin())) != keep.end()));
    BOOST_TEST((std::find(keep.begin(), keep.end(), static_cast<std::size_t>(mx - y.begin())) != keep.end()));
  }
}

BOOST_AUTO_TEST_CASE(stride_decimation_is_bounded_and_ends_at_the_last_sample) {
  for (std::size_t n : {0UL, 1UL, 2UL, 5UL, 4000UL, 4001UL, 20001UL, 200001UL}) {
    for (std::size_t m : {2UL, 3UL, 100UL, 4000UL}) {
      const std::vector<std::size_t> keep = StrideDecimate(n, m);
      BOOST_TEST_CONTEXT("n " << n << ", max " << m) {
        if (n == 0) {
          BOOST_TEST(keep.empty());
          continue;
        }
        BOOST_TEST(keep.size() <= std::max<std::size_t>(m, 1));
        BOOST_TEST(keep.front() == 0U);
        BOOST_TEST(keep.back() == n - 1);
        if (n <= m) BOOST_TEST(keep.size() == n);
        for (std::size_t i = 1; i < keep.size(); ++i) BOOST_TEST(keep[i - 1] < keep[i]);
      }
    }
  }
}
