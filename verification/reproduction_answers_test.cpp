// Every cell of Tables 2 and 3 of `uuvsmc reproduce` (its defaults: full horizons, CVODE Adams rtol 1e-8,
// atol 1e-10) against the committed answers (verification/answers/reproduction.json), which fixed-step RK4 with 20
// steps per period computed: a different method, four orders of magnitude more accurate (answers.hpp).
#include <fmt/format.h>

#include <boost/test/unit_test.hpp>

#include "answers.hpp"

namespace {

namespace uv = uuvsmc::verification;

/// The reproduction at its defaults, run once for all test cases (≈ 40 s Release).
struct Fixture {
  Fixture() : answers(uv::LoadAnswers(uv::AnswerFilePath())) {
    reproduction = uuvsmc::app::RunReproduction(uuvsmc::app::ReproduceOptions{});
    for (auto& run : reproduction.runs) std::vector<uuvsmc::sim::LogRow>().swap(run.result.run.log);
    ours = uv::CellsOf(reproduction);
  }
  uv::Answers answers;
  uuvsmc::app::Reproduction reproduction;
  std::vector<uv::AnswerCell> ours;
};

const Fixture& Get() {
  static const Fixture f;
  return f;
}

/// The test run's integrator tolerances: the defaults of sim::SimOptions, which `uuvsmc reproduce` uses.
double Tolerance(const uv::AnswerCell& answer, double switching_floor) {
  const uuvsmc::sim::SimOptions defaults;
  return uv::Tolerance(answer, defaults.rtol, defaults.atol, switching_floor);
}

void CompareTable(const std::string& table) {
  const Fixture& f = Get();
  BOOST_REQUIRE_EQUAL(f.answers.cells.size(), f.ours.size());
  int compared = 0;
  std::array<double, 4> worst_ratio{};
  for (std::size_t i = 0; i < f.ours.size(); ++i) {
    const uv::AnswerCell& a = f.answers.cells[i];
    const uv::AnswerCell& o = f.ours[i];
    BOOST_REQUIRE_EQUAL(a.key, o.key);  // same cells in the same order
    if (a.table != table) continue;
    ++compared;
    BOOST_TEST_CONTEXT(a.key) {
      BOOST_TEST(a.paper == o.paper);  // the published value was transcribed once
      BOOST_TEST(a.value.has_value() == o.value.has_value());
      if (!a.value || !o.value) continue;
      const double d = std::fabs(*o.value - *a.value);
      const double tol = Tolerance(a, f.answers.switching_floor);
      BOOST_TEST(d <= tol, a.key << ": ours " << *o.value << ", answer " << *a.value << ", |diff| " << d
                                 << " > tolerance " << tol);
      BOOST_TEST_MESSAGE(fmt::format("{:<48} ours {:<14.8g} answer {:<14.8g} |diff| {:.3g} tol {:.3g}", a.key, *o.value,
                                     *a.value, d, tol));
      auto& w = worst_ratio[static_cast<std::size_t>(uv::KindOf(a.metric))];
      w = std::max(w, tol > 0.0 ? d / tol : 0.0);
    }
  }
  BOOST_TEST_MESSAGE("switching floor (ESHSMO steady-state cells) " << f.answers.switching_floor);
  // Table 2: 6 rows × 6 DOFs; Table 3: 10 rows × 6 DOFs. Every cell is covered.
  BOOST_TEST(compared == (table == "2" ? 36 : 60));
  for (std::size_t k = 0; k < worst_ratio.size(); ++k) {
    BOOST_TEST_MESSAGE(fmt::format("Table {}: {:<20} largest |diff|/tolerance {:.3g}", table,
                                   uv::ToString(static_cast<uv::CellKind>(k)), worst_ratio[k]));
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(reproduction_answers)

BOOST_AUTO_TEST_CASE(answer_file_describes_the_plan_it_answers) {
  const Fixture& f = Get();
  const auto& meta = f.answers.meta;
  // The answers come from a different method than the test run (CVODE at the defaults below): RK4, many steps.
  const uuvsmc::sim::SimOptions defaults;
  BOOST_TEST((defaults.integrator == uuvsmc::sim::IntegratorKind::kCvode));
  BOOST_TEST(defaults.rtol == 1e-8);
  BOOST_TEST(defaults.atol == 1e-10);
  BOOST_TEST(meta.at("integrator").at("method").get<std::string>() == "rk4");
  BOOST_TEST(meta.at("integrator").at("substeps_per_period").get<int>() >= 10);
  // ... for the plan the reproduction runs now (a changed scenario makes the answers stale: regenerate).
  const auto& runs = meta.at("runs");
  BOOST_REQUIRE_EQUAL(runs.size(), f.reproduction.runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& run = f.reproduction.runs[i];
    BOOST_TEST_CONTEXT(run.id) {
      BOOST_TEST(runs[i].at("id").get<std::string>() == run.id);
      BOOST_TEST(runs[i].at("scenario").get<std::string>() == run.experiment.scenario.name);
      BOOST_TEST(runs[i].at("controller").get<std::string>() == run.experiment.controller);
      BOOST_TEST(runs[i].at("observer").get<std::string>() == run.experiment.observer);
      BOOST_TEST(runs[i].at("t_end").get<double>() == run.experiment.scenario.t_end);
      BOOST_TEST(runs[i].at("dt").get<double>() == run.experiment.scenario.dt);
      BOOST_TEST(runs[i].at("observer_substeps").get<int>() == run.experiment.scenario.observer_substeps);
      BOOST_TEST(run.result.run.status.ok());
    }
  }
}

BOOST_AUTO_TEST_CASE(table2_every_cell_matches_the_answers) { CompareTable("2"); }

BOOST_AUTO_TEST_CASE(table3_every_cell_matches_the_answers) { CompareTable("3"); }

BOOST_AUTO_TEST_SUITE_END()
