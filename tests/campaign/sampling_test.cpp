// The random numbers and sweep points of a campaign (campaign/sampling.hpp) against closed forms: the sample mean
// and variance of each distribution over 10⁵ draws (and the bounds of the uniform and log-uniform), draws that do
// not depend on the order they are made in, grids and log-grids against their formulas, the crossing order of the
// sweep and its index = point × samples + k, the latin hypercube's one point per stratum, and the type-7 quantile
// against hand-computed values.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/campaign/campaign.hpp"
#include "uuvsmc/campaign/sample.hpp"
#include "uuvsmc/campaign/sampling.hpp"
#include "uuvsmc/campaign/spec.hpp"

namespace uc = uuvsmc::campaign;

namespace {

constexpr int kDraws = 100000;

struct Moments {
  double mean{0.0};
  double variance{0.0};
  double min{HUGE_VAL};
  double max{-HUGE_VAL};
};

Moments Sample(const uc::Distribution& d, double base, std::uint32_t stream) {
  std::vector<double> x;
  for (int k = 0; k < kDraws; ++k) x.push_back(uc::Draw(d, base, 7, static_cast<std::uint64_t>(k), stream));
  Moments m;
  for (const double v : x) {
    m.mean += v;
    m.min = std::min(m.min, v);
    m.max = std::max(m.max, v);
  }
  m.mean /= kDraws;
  for (const double v : x) m.variance += (v - m.mean) * (v - m.mean);
  m.variance /= (kDraws - 1);
  return m;
}

/// |got − want| within `sigmas` standard errors `se`.
void CheckWithin(double got, double want, double se, const std::string& what) {
  BOOST_TEST_CONTEXT(what << ": got " << got << ", closed form " << want << ", standard error " << se) {
    BOOST_TEST(std::abs(got - want) <= 5.0 * se);
  }
}

uc::CampaignSpec Parse(const std::string& body) {
  return uc::ParseCampaignYaml("campaign:\n  name: t\n  base: {scenario: paper-s1, integrator: rk4, t_end: 1}\n" + body,
                               "test", {});
}

}  // namespace

BOOST_AUTO_TEST_CASE(uniform_moments_and_bounds) {
  const uc::Distribution d{uc::DistributionKind::kUniform, -0.3, 0.5};
  const Moments m = Sample(d, 0.0, 11);
  const double var = 0.8 * 0.8 / 12.0;  // (b − a)²/12
  CheckWithin(m.mean, 0.1, std::sqrt(var / kDraws), "uniform mean (a + b)/2");
  // Var of the sample variance of a uniform: (μ₄ − σ⁴)/n with μ₄ = (b − a)⁴/80.
  CheckWithin(m.variance, var, std::sqrt((std::pow(0.8, 4) / 80.0 - var * var) / kDraws), "uniform variance");
  BOOST_TEST(m.min >= -0.3);
  BOOST_TEST(m.max <= 0.5);
  BOOST_TEST(m.min < -0.3 + 1e-3);  // 10⁵ draws reach within 10⁻³ of each end (P(miss) = e^(−125))
  BOOST_TEST(m.max > 0.5 - 1e-3);
}

BOOST_AUTO_TEST_CASE(normal_moments) {
  const uc::Distribution d{uc::DistributionKind::kNormal, 2.0, 0.5};
  const Moments m = Sample(d, 0.0, 12);
  CheckWithin(m.mean, 2.0, 0.5 / std::sqrt(kDraws), "normal mean");
  CheckWithin(m.variance, 0.25, 0.25 * std::sqrt(2.0 / kDraws), "normal variance");  // Var(s²) = 2σ⁴/n
}

BOOST_AUTO_TEST_CASE(relative_distributions_scale_the_base_value) {
  const double base = 4.0;
  const Moments u = Sample({uc::DistributionKind::kRelativeUniform, 0.3, 0.0}, base, 13);
  const double var_u = std::pow(2.0 * 0.3 * base, 2) / 12.0;  // uniform on base·[0.7, 1.3]
  CheckWithin(u.mean, base, std::sqrt(var_u / kDraws), "relative_uniform mean");
  CheckWithin(u.variance, var_u, std::sqrt((std::pow(2.0 * 0.3 * base, 4) / 80.0 - var_u * var_u) / kDraws),
              "relative_uniform variance");
  BOOST_TEST(u.min >= base * 0.7);
  BOOST_TEST(u.max <= base * 1.3);
  const Moments n = Sample({uc::DistributionKind::kRelativeNormal, 0.2, 0.0}, base, 14);
  const double var_n = std::pow(0.2 * base, 2);
  CheckWithin(n.mean, base, std::sqrt(var_n / kDraws), "relative_normal mean");
  CheckWithin(n.variance, var_n, var_n * std::sqrt(2.0 / kDraws), "relative_normal variance");
}

BOOST_AUTO_TEST_CASE(log_uniform_moments_and_bounds) {
  const double a = 0.1, b = 10.0, l = std::log(b / a);
  const Moments m = Sample({uc::DistributionKind::kLogUniform, a, b}, 0.0, 15);
  const double mean = (b - a) / l;                     // E[x] of the reciprocal distribution
  const double second = (b * b - a * a) / (2.0 * l);  // E[x²]
  const double var = second - mean * mean;
  const double fourth = (std::pow(b, 4) - std::pow(a, 4)) / (4.0 * l);
  const double third = (std::pow(b, 3) - std::pow(a, 3)) / (3.0 * l);
  const double mu4 = fourth - 4 * mean * third + 6 * mean * mean * second - 3 * std::pow(mean, 4);
  CheckWithin(m.mean, mean, std::sqrt(var / kDraws), "log_uniform mean");
  CheckWithin(m.variance, var, std::sqrt((mu4 - var * var) / kDraws), "log_uniform variance");
  BOOST_TEST(m.min >= a);
  BOOST_TEST(m.max <= b);
  BOOST_TEST(m.min < a * 1.001);
  BOOST_TEST(m.max > b * 0.999);
}

BOOST_AUTO_TEST_CASE(draws_do_not_depend_on_the_order) {
  const uc::Distribution d{uc::DistributionKind::kNormal, 0.0, 1.0};
  std::vector<double> forward, backward(1000);
  for (std::uint64_t k = 0; k < 1000; ++k) forward.push_back(uc::Draw(d, 0.0, 99, k, uc::FieldStream("eta0[5]")));
  for (std::uint64_t k = 1000; k-- > 0;) backward[k] = uc::Draw(d, 0.0, 99, k, uc::FieldStream("eta0[5]"));
  BOOST_TEST(forward == backward);
  // Another seed, sample or field gives another number.
  BOOST_TEST(uc::Draw(d, 0.0, 98, 3, uc::FieldStream("eta0[5]")) != forward[3]);
  BOOST_TEST(uc::Draw(d, 0.0, 99, 4, uc::FieldStream("eta0[5]")) != forward[3]);
  BOOST_TEST(uc::Draw(d, 0.0, 99, 3, uc::FieldStream("eta0[4]")) != forward[3]);
  // 1000 draws are distinct (a 32-bit uniform collides with probability < 10⁻³).
  BOOST_TEST(std::set<double>(forward.begin(), forward.end()).size() == forward.size());
}

BOOST_AUTO_TEST_CASE(grids_cross_in_file_order_with_the_last_fastest) {
  const uc::CampaignSpec spec = Parse(
      "  samples: 3\n  seed: 1\n  sweep:\n    eta0[0]: {grid: [0, 1, 5]}\n    gains.controller.K1: {log_grid: [0.1, 10, 3]}\n"
      "    v_r0[2]: {list: [7, -7]}\n");
  BOOST_TEST(spec.points() == 30);
  BOOST_TEST(spec.total() == 90);
  const std::vector<std::vector<double>> p = uc::SweepPoints(spec);
  BOOST_REQUIRE(p.size() == 30u);
  const std::vector<double> grid{0.0, 0.25, 0.5, 0.75, 1.0}, log_grid{0.1, 1.0, 10.0}, list{7.0, -7.0};
  for (std::size_t i = 0; i < 5; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      for (std::size_t l = 0; l < 2; ++l) {
        const std::vector<double>& q = p[(i * 3 + j) * 2 + l];
        BOOST_TEST(q[0] == grid[i]);
        BOOST_TEST(q[1] == log_grid[j], boost::test_tools::tolerance(1e-15));
        BOOST_TEST(q[2] == list[l]);
      }
    }
  }
  // Sample index = point × samples + k: sample 17 is point 5, k = 2, and takes point 5's values.
  const uuvsmc::app::Experiment base = uc::BuildBaseExperiment(spec.base, spec.base_dir);
  const std::vector<double> v = uc::SampleValues(spec, base, p, 17);
  BOOST_TEST(v == p[5]);
}

BOOST_AUTO_TEST_CASE(latin_hypercube_has_one_point_per_stratum) {
  const int n = 50;
  const uc::CampaignSpec spec = Parse("  samples: 2\n  seed: 5\n  sweep:\n    eta0[0]: {latin_hypercube: [-2, 2, 50]}\n"
                                      "    current.offset[1]: {latin_hypercube: [0, 0.5, 50]}\n");
  BOOST_TEST(spec.points() == n);  // the two axes form one design of n points, not n²
  const std::vector<std::vector<double>> p = uc::SweepPoints(spec);
  BOOST_REQUIRE(p.size() == static_cast<std::size_t>(n));
  const double lo[2] = {-2.0, 0.0}, hi[2] = {2.0, 0.5};
  for (int d = 0; d < 2; ++d) {
    std::vector<int> count(n, 0);
    for (const std::vector<double>& q : p) {
      const double s = (q[static_cast<std::size_t>(d)] - lo[d]) / (hi[d] - lo[d]) * n;
      BOOST_REQUIRE(s > 0.0);
      BOOST_REQUIRE(s < n);
      ++count[static_cast<std::size_t>(std::floor(s))];
    }
    BOOST_TEST(std::all_of(count.begin(), count.end(), [](int c) { return c == 1; }));
  }
  // The two axes are permuted independently (not the diagonal).
  int same = 0;
  for (const std::vector<double>& q : p) {
    same += static_cast<int>(std::floor((q[0] + 2.0) / 4.0 * n)) == static_cast<int>(std::floor(q[1] / 0.5 * n));
  }
  BOOST_TEST(same < n / 2);
}

BOOST_AUTO_TEST_CASE(type7_quantile_against_hand_values) {
  const std::vector<double> x{1.0, 2.0, 4.0, 8.0, 16.0};
  BOOST_TEST(uc::Quantile(x, 0.0) == 1.0);
  BOOST_TEST(uc::Quantile(x, 0.5) == 4.0);
  BOOST_TEST(uc::Quantile(x, 1.0) == 16.0);
  BOOST_TEST(uc::Quantile(x, 0.05) == 1.2);   // h = 0.2: 1 + 0.2·(2 − 1)
  BOOST_TEST(uc::Quantile(x, 0.95) == 14.4, boost::test_tools::tolerance(1e-14));  // h = 3.8: 8 + 0.8·8
  BOOST_TEST(uc::Quantile({3.0}, 0.95) == 3.0);
}
