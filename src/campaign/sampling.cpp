#include "uuvsmc/campaign/sampling.hpp"

#include <Random123/philox.h>
#include <Random123/uniform.hpp>

#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <stdexcept>

namespace uuvsmc::campaign {

std::uint32_t FieldStream(const std::string& path) noexcept {
  std::uint32_t h = 2166136261u;
  for (const char c : path) {
    h ^= static_cast<std::uint8_t>(c);
    h *= 16777619u;
  }
  return h;
}

PhiloxWords Philox(std::uint64_t seed, std::uint64_t k, std::uint32_t stream, std::uint32_t block) noexcept {
  r123::Philox4x32 rng;
  const r123::Philox4x32::ctr_type counter = {{static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k >> 32),
                                               stream, block}};
  const r123::Philox4x32::key_type key = {{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)}};
  const r123::Philox4x32::ctr_type out = rng(counter, key);
  return PhiloxWords{{out[0], out[1], out[2], out[3]}};
}

double Uniform01(std::uint64_t seed, std::uint64_t k, std::uint32_t stream) noexcept {
  return r123::u01<double>(Philox(seed, k, stream).w[0]);
}

namespace {

double StandardNormal(double u) { return boost::math::quantile(boost::math::normal_distribution<double>(0.0, 1.0), u); }

}  // namespace

double Draw(const Distribution& d, double base, std::uint64_t seed, std::uint64_t k, std::uint32_t stream) {
  if (d.kind == DistributionKind::kPerSample) {
    const PhiloxWords w = Philox(seed, k, stream);
    const std::uint64_t bits = (static_cast<std::uint64_t>(w.w[0]) << 32 | w.w[1]) >> 11;  // 53 bits
    return static_cast<double>(bits);
  }
  const double u = Uniform01(seed, k, stream);
  switch (d.kind) {
    case DistributionKind::kUniform: return d.a + (d.b - d.a) * u;
    case DistributionKind::kNormal: return d.a + d.b * StandardNormal(u);
    case DistributionKind::kRelativeUniform: return base * (1.0 + d.a * (2.0 * u - 1.0));
    case DistributionKind::kRelativeNormal: return base * (1.0 + d.a * StandardNormal(u));
    case DistributionKind::kLogUniform: {
      const double la = std::log(d.a);
      return std::exp(la + (std::log(d.b) - la) * u);
    }
    case DistributionKind::kPerSample: break;
  }
  throw std::logic_error("campaign::Draw: unknown distribution");
}

namespace {

/// The values of one grid axis (not a latin hypercube).
std::vector<double> AxisValues(const Grid& g) {
  std::vector<double> v;
  if (g.kind == GridKind::kList) return g.values;
  const int n = g.n;
  for (int j = 0; j < n; ++j) {
    const double f = n == 1 ? 0.0 : static_cast<double>(j) / static_cast<double>(n - 1);
    if (g.kind == GridKind::kGrid) {
      v.push_back(j == n - 1 && n > 1 ? g.b : g.a + (g.b - g.a) * f);
    } else {
      const double la = std::log(g.a);
      v.push_back(j == n - 1 && n > 1 ? g.b : std::exp(la + (std::log(g.b) - la) * f));
    }
  }
  return v;
}

}  // namespace

std::vector<std::vector<double>> SweepPoints(const CampaignSpec& spec) {
  const std::size_t m = spec.sweep.size();
  // Factors: each non-LHS axis alone; all LHS axes as one factor (at the position of the first).
  struct Factor {
    std::vector<std::size_t> axes;
    std::vector<std::vector<double>> points;  ///< [point][axis of the factor]
  };
  std::vector<Factor> factors;
  std::ptrdiff_t lhs_factor = -1;
  for (std::size_t j = 0; j < m; ++j) {
    const SweepEntry& e = spec.sweep[j];
    if (e.grid.kind == GridKind::kLatinHypercube) {
      if (lhs_factor < 0) {
        lhs_factor = static_cast<std::ptrdiff_t>(factors.size());
        factors.push_back({});
      }
      factors[static_cast<std::size_t>(lhs_factor)].axes.push_back(j);
      continue;
    }
    Factor f;
    f.axes = {j};
    for (const double x : AxisValues(e.grid)) f.points.push_back({x});
    factors.push_back(std::move(f));
  }
  if (lhs_factor >= 0) {
    Factor& f = factors[static_cast<std::size_t>(lhs_factor)];
    const int n = spec.sweep[f.axes.front()].grid.n;
    f.points.assign(static_cast<std::size_t>(n), std::vector<double>(f.axes.size()));
    for (std::size_t d = 0; d < f.axes.size(); ++d) {
      const SweepEntry& e = spec.sweep[f.axes[d]];
      const std::uint32_t stream = FieldStream(e.field.path);
      std::vector<int> perm(static_cast<std::size_t>(n));
      std::iota(perm.begin(), perm.end(), 0);
      for (int i = n - 1; i > 0; --i) {  // Fisher–Yates: swap i with a uniform index in [0, i]
        const double u = r123::u01<double>(Philox(spec.seed, static_cast<std::uint64_t>(i), stream, 1).w[0]);
        const int r = std::min(i, static_cast<int>(u * static_cast<double>(i + 1)));
        std::swap(perm[static_cast<std::size_t>(i)], perm[static_cast<std::size_t>(r)]);
      }
      for (int j = 0; j < n; ++j) {
        const double u = r123::u01<double>(Philox(spec.seed, static_cast<std::uint64_t>(j), stream, 2).w[0]);
        f.points[static_cast<std::size_t>(j)][d] =
            e.grid.a + (e.grid.b - e.grid.a) * (static_cast<double>(perm[static_cast<std::size_t>(j)]) + u) /
                           static_cast<double>(n);
      }
    }
  }
  std::vector<std::vector<double>> points{std::vector<double>(m)};
  for (const Factor& f : factors) {
    std::vector<std::vector<double>> next;
    for (const std::vector<double>& p : points) {
      for (const std::vector<double>& q : f.points) {
        std::vector<double> r = p;
        for (std::size_t d = 0; d < f.axes.size(); ++d) r[f.axes[d]] = q[d];
        next.push_back(std::move(r));
      }
    }
    points = std::move(next);
  }
  return points;
}

}  // namespace uuvsmc::campaign
