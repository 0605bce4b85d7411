// The PSO baseline (docs/tuning.md "Global baseline"): on the projection objective Σ(x − x_ref)² over the box,
// whose minimiser is x_ref clipped into the bounds (closed form), pagmo's swarm gets within 10⁻³ of it in every free
// variable; the same seed gives the same result bit for bit, another seed a different swarm.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/tune/pso.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace tune = uuvsmc::tune;

namespace {

/// Projection onto the box of C (K₁…K₄ fixed): the reference's C lies outside the bounds in three DOFs.
tune::TuneOptions ProjectionOptions() {
  tune::TuneOptions o;
  o.objective = tune::Objective::kProjection;
  for (int j = 1; j < tune::kGainsPerDof; ++j) o.bounds.Fix(j, o.start);
  o.bounds.lower[0] << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  o.bounds.upper[0] << 2.0, 3.0, 4.0, 5.0, 6.0, 7.0;
  o.reference.C << 0.01, 2.5, 9.0, 1.0, 0.2, 50.0;  // below, inside, above, inside, below, above
  return o;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(tune_pso)

BOOST_AUTO_TEST_CASE(projection_onto_a_box_reaches_the_closed_form) {
  const tune::TuneOptions o = ProjectionOptions();
  tune::PsoOptions p;
  p.evaluations = 4000;
  p.population = 20;
  p.seed = 3;
  const tune::TuneResult r = tune::TuneWithPso(o, p);
  for (int i = 0; i < uuvsmc::kDof; ++i) {
    const double expected = std::log(std::clamp(o.reference.C[i], o.bounds.lower[0][i], o.bounds.upper[0][i]));
    BOOST_TEST(std::abs(std::log(r.gains.C[i]) - expected) < 1e-3, "C[" << i << "] = " << r.gains.C[i]);
  }
  // the objective at the closed-form minimiser: Σ over the clipped DOFs of (log bound − log C_ref)²
  double f_min = 0.0;
  for (int i = 0; i < uuvsmc::kDof; ++i) {
    const double c = std::clamp(o.reference.C[i], o.bounds.lower[0][i], o.bounds.upper[0][i]);
    f_min += std::pow(std::log(c) - std::log(o.reference.C[i]), 2);
  }
  BOOST_TEST(r.objective_final >= f_min - 1e-12);
  BOOST_TEST(r.objective_final - f_min < 1e-5);
  BOOST_TEST(r.evaluations <= p.evaluations + 1);
  BOOST_TEST(r.verified);  // positive gains, m = 3: certify mode proves Theorem 2
  BOOST_TEST((r.gains.K4 - o.start.K4).cwiseAbs().maxCoeff() < 1e-15);  // fixed (exp(log K₄) rounds)
}

BOOST_AUTO_TEST_CASE(same_seed_same_result_bit_for_bit) {
  tune::TuneOptions o = ProjectionOptions();
  tune::PsoOptions p;
  p.evaluations = 400;
  p.seed = 11;
  const tune::TuneResult a = tune::TuneWithPso(o, p);
  o.threads = 1;  // the batch's spread over threads does not matter either
  const tune::TuneResult b = tune::TuneWithPso(o, p);
  BOOST_TEST((a.gains.C - b.gains.C).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST(a.objective_final == b.objective_final);
  BOOST_TEST(a.history.size() == b.history.size());
  p.seed = 12;
  const tune::TuneResult c = tune::TuneWithPso(o, p);
  BOOST_TEST((a.gains.C - c.gains.C).cwiseAbs().maxCoeff() > 0.0);
}

BOOST_AUTO_TEST_CASE(invalid_options_are_refused) {
  const tune::TuneOptions o = ProjectionOptions();
  tune::PsoOptions p;
  p.population = 2;
  BOOST_CHECK_THROW((void)tune::TuneWithPso(o, p), uuvsmc::InputError);
  p.population = 20;
  p.evaluations = 59;
  BOOST_CHECK_THROW((void)tune::TuneWithPso(o, p), uuvsmc::InputError);
  p.evaluations = 100;
  p.seed = 1ULL << 32;
  BOOST_CHECK_THROW((void)tune::TuneWithPso(o, p), uuvsmc::InputError);
}

BOOST_AUTO_TEST_SUITE_END()
