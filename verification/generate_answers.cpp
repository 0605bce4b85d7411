// uuvsmc_generate_answers FILE: writes the answer file of the reproduction (every cell of Tables 2 and 3).
//
// The plan is `uuvsmc reproduce`'s (app::ReproductionPlan, full horizons); only the integrator differs: fixed-step
// RK4 with kAnswerRk4Substeps steps per control period instead of CVODE at rtol 1e-8. The same plan is also run by
// CVODE Adams at rtol 1e-11 and the largest cell differences between the two tight methods are written into the
// file ("crosscheck"): they bound the answers' own integration error. Run from the repository root:
//   cmake --build build --target uuvsmc_generate_answers
//   build/verification/uuvsmc_generate_answers verification/answers/reproduction.json
#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "answers.hpp"
#include "uuvsmc/build_info.hpp"
#include "uuvsmc/io/output.hpp"

namespace {

using uuvsmc::app::ReproduceOptions;
using uuvsmc::app::Reproduction;
using uuvsmc::app::ReproductionRun;
namespace uv = uuvsmc::verification;

Reproduction RunWith(uuvsmc::sim::IntegratorKind kind, double rtol, double atol, int substeps, double* wall_s) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<ReproductionRun> plan = uuvsmc::app::ReproductionPlan(ReproduceOptions{});
  for (ReproductionRun& run : plan) {
    run.experiment.options.integrator = kind;
    run.experiment.options.rtol = rtol;
    run.experiment.options.atol = atol;
    run.experiment.options.rk4_substeps = substeps;
    run.experiment.options.cvode_max_steps = 1000000;
  }
  Reproduction r = uuvsmc::app::RunPlan(std::move(plan));
  for (ReproductionRun& run : r.runs) std::vector<uuvsmc::sim::LogRow>().swap(run.result.run.log);  // ~0.5 GB
  *wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

nlohmann::json Optional(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: uuvsmc_generate_answers FILE   (e.g. verification/answers/reproduction.json)\n";
    return 2;
  }
  double wall_rk4 = 0.0;
  double wall_cvode = 0.0;
  const Reproduction rk4 = RunWith(uuvsmc::sim::IntegratorKind::kRk4, 1e-8, 1e-10, uv::kAnswerRk4Substeps, &wall_rk4);
  const Reproduction cvode =
      RunWith(uuvsmc::sim::IntegratorKind::kCvode, uv::kCrosscheckRtol, uv::kCrosscheckAtol, 1, &wall_cvode);
  for (const Reproduction* r : {&rk4, &cvode}) {
    for (const ReproductionRun& run : r->runs) {
      if (!run.result.run.status.ok()) {
        std::cerr << "uuvsmc_generate_answers: run " << run.id << " failed: " << run.result.run.status.message << "\n";
        return 1;
      }
    }
  }
  const std::vector<uv::AnswerCell> cells = uv::CellsOf(rk4);
  const std::vector<uv::AnswerCell> check = uv::CellsOf(cvode);

  nlohmann::json j;
  j["what"] =
      "every cell of Tables 2 and 3 of the reproduction (uuvsmc reproduce, full horizons), as answers for "
      "verification/reproduction_answers_test.cpp; angles in degrees, observer RMSE in m/s, m/s^2, rad/s, "
      "rad/s^2";
  j["command"] = uv::kGenerateCommand;
  j["build"] = {{"version", uuvsmc::build_info::kVersion},
                {"git", uuvsmc::build_info::kGitDescribe},
                {"build_type", uuvsmc::build_info::kBuildType},
                {"compiler", uuvsmc::build_info::kCompiler}};
  j["integrator"] = {{"method", "rk4"},
                     {"substeps_per_period", uv::kAnswerRk4Substeps},
                     {"max_step_s", 1e-3 / uv::kAnswerRk4Substeps},
                     {"wall_s", wall_rk4}};
  nlohmann::json diff = nlohmann::json::object();
  const auto d = uv::Distances(cells, check);
  for (std::size_t k = 0; k < d.size(); ++k) {
    diff[uv::ToString(static_cast<uv::CellKind>(k))] = {
        {"max_abs", d[k].max_abs}, {"max_rel", d[k].max_rel}, {"worst_cell", d[k].worst_key}};
  }
  j["crosscheck"] = {{"method", "cvode-adams"},
                     {"rtol", uv::kCrosscheckRtol},
                     {"atol", uv::kCrosscheckAtol},
                     {"wall_s", wall_cvode},
                     {"difference_to_answers", diff}};
  j["runs"] = nlohmann::json::array();
  for (const ReproductionRun& run : rk4.runs) {
    j["runs"].push_back({{"id", run.id},
                         {"scenario", run.experiment.scenario.name},
                         {"controller", run.experiment.controller},
                         {"observer", run.experiment.observer},
                         {"t_end", run.experiment.scenario.t_end},
                         {"dt", run.experiment.scenario.dt},
                         {"observer_substeps", run.experiment.scenario.observer_substeps},
                         {"rk4_steps", run.result.run.stats.steps}});
  }
  j["cells"] = nlohmann::json::array();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const uv::AnswerCell& c = cells[i];
    j["cells"].push_back({{"table", c.table},
                          {"metric", c.metric},
                          {"method", c.method},
                          {"dof", c.dof},
                          {"run", c.run_id},
                          {"paper", c.paper},
                          {"value", Optional(c.value)},
                          {"crosscheck_value", Optional(check[i].value)}});
  }
  uuvsmc::io::WriteFileAtomically(argv[1], j.dump(1) + "\n");
  std::cout << fmt::format("wrote {} ({} cells; RK4 {:.1f} s, CVODE cross-check {:.1f} s)\n", argv[1], cells.size(),
                           wall_rk4, wall_cvode);
  for (std::size_t k = 0; k < d.size(); ++k) {
    std::cout << fmt::format("  {:<20} max |RK4 - CVODE 1e-11| = {:.3g} (rel {:.3g}) at {}\n",
                             uv::ToString(static_cast<uv::CellKind>(k)), d[k].max_abs, d[k].max_rel, d[k].worst_key);
  }
  return 0;
}
