// Tolerance sweep of the full reproduction (label verification-long, ≈ 40 s Release on an idle machine): every cell of
// Tables 2 and 3 at CVODE rtol 1e-6 and 1e-10 and at RK4 with 1 and 4 steps per control period, against the committed
// answers (RK4, 20 steps per period; answers.hpp). The metrics have converged when the loosest setting is already
// within tolerances of the size its integrator error allows; the table of differences is printed with
// --log_level=message (docs/reproduction.md records it). The default rtol 1e-8 is verify_reproduction's case.
#include <fmt/format.h>

#include <boost/test/unit_test.hpp>

#include "answers.hpp"

namespace {

namespace uv = uuvsmc::verification;

struct Setting {
  const char* name;
  uuvsmc::sim::IntegratorKind kind;
  double rtol;
  int substeps;
  /// The local relative error per control period that uv::Tolerance turns into a tolerance. CVODE: rtol. RK4 with
  /// h = 1 ms/n integrates the plant with the thrust held, whose fastest mode is |λ| ≈ 3 1/s (roll/pitch restoring
  /// 2.3 rad/s, damping ≤ 2.7 1/s): (λh)⁵/120 ≈ 2e-15 per step where the plant is smooth; where a velocity changes
  /// sign the |v|v damping drops the step to O(h³), (λh)³/6 ≈ 5e-9: 1e-8 is taken for both RK4 settings.
  double rtol_equivalent;
};

constexpr Setting kSettings[] = {
    {"CVODE rtol 1e-6", uuvsmc::sim::IntegratorKind::kCvode, 1e-6, 1, 1e-6},
    {"CVODE rtol 1e-10", uuvsmc::sim::IntegratorKind::kCvode, 1e-10, 1, 1e-10},
    {"RK4 1 step/period", uuvsmc::sim::IntegratorKind::kRk4, 1e-8, 1, 1e-8},
    {"RK4 4 steps/period", uuvsmc::sim::IntegratorKind::kRk4, 1e-8, 4, 1e-8},
};

std::vector<uv::AnswerCell> RunAt(const Setting& s) {
  std::vector<uuvsmc::app::ReproductionRun> plan = uuvsmc::app::ReproductionPlan(uuvsmc::app::ReproduceOptions{});
  for (auto& run : plan) {
    run.experiment.options.integrator = s.kind;
    run.experiment.options.rtol = s.rtol;
    run.experiment.options.atol = s.rtol * 1e-2;
    run.experiment.options.rk4_substeps = s.substeps;
  }
  uuvsmc::app::Reproduction r = uuvsmc::app::RunPlan(std::move(plan));
  for (const auto& run : r.runs) BOOST_REQUIRE_MESSAGE(run.result.run.status.ok(), run.id << " failed");
  return uv::CellsOf(r);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(tolerance_sweep)

BOOST_AUTO_TEST_CASE(metrics_have_converged_in_the_integrator_settings) {
  const uv::Answers answers = uv::LoadAnswers(uv::AnswerFilePath());
  for (const Setting& s : kSettings) {
    const std::vector<uv::AnswerCell> cells = RunAt(s);
    BOOST_REQUIRE_EQUAL(cells.size(), answers.cells.size());
    const auto d = uv::Distances(answers.cells, cells);
    for (std::size_t k = 0; k < d.size(); ++k) {
      BOOST_TEST_MESSAGE(fmt::format("{:<20} {:<20} max |diff| {:.3g} (rel {:.3g}) at {}", s.name,
                                     uv::ToString(static_cast<uv::CellKind>(k)), d[k].max_abs, d[k].max_rel,
                                     d[k].worst_key));
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const uv::AnswerCell& a = answers.cells[i];
      BOOST_TEST_CONTEXT(s.name << " " << a.key) {
        BOOST_TEST(a.value.has_value() == cells[i].value.has_value());
        if (!a.value || !cells[i].value) continue;
        BOOST_TEST(std::fabs(*a.value - *cells[i].value) <=
                   uv::Tolerance(a, s.rtol_equivalent, s.rtol_equivalent * 1e-2, answers.switching_floor));
      }
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
