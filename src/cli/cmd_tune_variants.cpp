// `uuvsmc tune --robust CAMPAIGN.yaml [--robust-samples N] [--robust-holdout M] [--risk mean|worst|cvar:ALPHA]`
// (robust tuning over a campaign's sampled experiments) and `uuvsmc tune --method pso [--evaluations N] [--seed S]`
// (pagmo's particle swarm on the nominal problem): docs/tuning.md "Robust objectives", "Global baseline".
#include <algorithm>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/parse.hpp"
#include "uuvsmc/campaign/robust.hpp"
#include "uuvsmc/campaign/spec.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/tune_report.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/tune/pso.hpp"
#include "uuvsmc/tune/robust.hpp"
#include "uuvsmc/verify/assumptions.hpp"

namespace uuvsmc::cli {
namespace {

std::string G(double x) { return fmt::format("{:.6g}", x); }

void RequireWith(const std::string& value, const char* option, const char* mode) {
  if (!value.empty()) throw InputError(option, value, std::string("only with ") + mode);
}

void RequireUnset(const std::string& value, const char* option, const char* allowed) {
  if (!value.empty()) throw InputError(option, value, allowed);
}

std::string CostsLine(const char* label, const std::vector<double>& costs) {
  std::string out = fmt::format("  {:<6}", label);
  for (const double c : costs) out += fmt::format(" {:.6g}", c);
  out += '\n';
  return out;
}

/// max, mean and the risk of costs, one line.
std::string SummaryLine(const char* label, const std::vector<double>& costs, const tune::Risk& risk) {
  return fmt::format("  {:<6} worst {}  mean {}  {} {}\n", label, G(tune::RiskOf(costs, {tune::RiskKind::kWorst})),
                     G(tune::RiskOf(costs, {tune::RiskKind::kMean})), tune::ToString(risk),
                     G(tune::RiskOf(costs, risk)));
}

tune::TuneResult RunRobust(const TuneArgs& args, tune::TuneOptions o, std::ostream& out,
                                          std::ostream& err) {
  if (!args.scenario.empty()) {
    throw InputError("--scenario", args.scenario, "not with --robust (the campaign's base scenario is the nominal)");
  }
  if (!args.vehicle.empty()) {
    throw InputError("--vehicle", args.vehicle, "not with --robust (the campaign's base vehicle is the nominal)");
  }
  if (o.objective != tune::Objective::kTracking) {
    throw InputError("--objective", args.objective, "tracking (with --robust)");
  }
  if (o.constraints != tune::ConstraintSet::kCertify) {
    throw InputError("--constraints", args.constraints, "certify (with --robust)");
  }
  const auto n = static_cast<std::int64_t>(
      args.robust_samples.empty() ? 8 : ParseUnsigned("--robust-samples", args.robust_samples, 1, 1000,
                                                      "an integer in [1, 1000]"));
  const auto m = static_cast<std::int64_t>(
      args.robust_holdout.empty() ? 0 : ParseUnsigned("--robust-holdout", args.robust_holdout, 0, 1000,
                                                      "an integer in [0, 1000]"));
  const tune::Risk risk = tune::ParseRisk(args.risk.empty() ? std::string("worst") : args.risk);
  const campaign::CampaignSpec spec = campaign::LoadCampaignYaml(args.robust, "--robust");
  if (n + m > spec.samples) {
    throw InputError(m > 0 ? "--robust-holdout" : "--robust-samples", std::to_string(m > 0 ? m : n),
                     "training + held-out samples ≤ the campaign's " + std::to_string(spec.samples));
  }
  campaign::RobustExperiments ex = campaign::LoadRobustExperiments(spec, 0, n + m);
  const std::vector<tune::RobustSample> held_out(ex.samples.begin() + n, ex.samples.end());
  ex.samples.resize(static_cast<std::size_t>(n));
  o.scenario = ex.scenario;
  o.vehicle = ex.vehicle;
  o.layout = ex.layout;
  const verify::DerivedAssumptions derived = verify::DeriveAssumptions(model::Vehicle(o.vehicle), o.scenario);
  o.verify.assumptions = derived.assumptions;
  o.Validate();

  out << io::TuneHeaderText(o);
  out << fmt::format("robust: risk {} of the tracking cost over samples 0..{} of campaign {} ({}), each cost "
                     "normalised by that sample's run with the paper's gains; nominal vehicle {}, scenario {}\n",
                     tune::ToString(risk), n - 1, spec.name, args.robust, ex.vehicle_name, o.scenario.name);
  const tune::ProgressCallback progress = [&](const tune::IterationInfo& i) {
    if (args.quiet) return;
    err << io::TuneProgressLine(i);
    err.flush();
  };
  const tune::RobustResult r = tune::RobustTune(o, ex.samples, risk, progress);
  out << fmt::format("Ipopt: {} after {} iterations; {} simulations; wall {:.1f} s\n", r.tune.ipopt_status_text,
                     r.tune.iterations, r.tune.evaluations, r.tune.wall_time_s);
  out << fmt::format("{}: start {}, final {}{}; Ipopt's last iterate: epigraph objective {}, direct {}\n",
                     tune::ToString(risk), G(r.risk_start), G(r.risk_final),
                     r.tune.returned_best_feasible ? " (the best evaluated point, not Ipopt's last iterate)" : "",
                     G(r.epigraph_last), G(r.risk_last));
  if (r.surrogate.active()) {
    out << fmt::format("smooth surrogate (epsilon {}, clip {} N, tv {} N, excess {} N): what Ipopt optimised (its "
                       "last iterate's values above); the start and final risk and the costs are re-simulated on "
                       "the exact loop; final on the surrogate: {}\n",
                       G(r.surrogate.epsilon), G(r.surrogate.clip_width), G(r.surrogate.tv_delta),
                       G(r.surrogate.excess_width), G(r.risk_final_surrogate));
  }
  out << "training costs J_k:\n" << CostsLine("start", r.costs_start) << CostsLine("tuned", r.costs_final);
  if (!held_out.empty()) {
    const std::vector<double> before =
        tune::SampleCosts(held_out, o.vehicle, o.layout, r.tune.start, o.reference, o.weights, o.threads);
    const std::vector<double> after =
        tune::SampleCosts(held_out, o.vehicle, o.layout, r.tune.gains, o.reference, o.weights, o.threads);
    out << fmt::format("held-out samples {}..{}:\n", n, n + m - 1) << SummaryLine("start", before, risk)
        << SummaryLine("tuned", after, risk);
  }
  out << io::TuneReturnedGainsText(o, r.tune);
  const std::vector<campaign::SampleCertification> certification =
      campaign::CertifyRobustSamples(ex.samples, o.layout, r.tune.gains);
  int proven = 0;
  double t3 = 0.0;
  for (const campaign::SampleCertification& c : certification) {
    proven += c.proven ? 1 : 0;
    if (c.proven) t3 = std::max(t3, c.t3_max);
  }
  out << fmt::format("Theorem 2 on the training samples' plants and initial states (observer {}): proven for {} of "
                     "{}{}\n",
                     o.scenario.default_observer, proven, certification.size(),
                     proven > 0 ? ", largest T3 " + G(t3) + " s" : std::string());
  for (const campaign::SampleCertification& c : certification) {
    if (!c.proven) out << fmt::format("  sample {}: not proven\n", c.index);
  }
  return r.tune;
}

tune::TuneResult RunPso(const TuneArgs& args, const tune::TuneOptions& o,
                                       const std::string& vehicle_line, std::ostream& out, std::ostream& err) {
  tune::PsoOptions pso;
  if (!args.evaluations.empty()) {
    pso.evaluations = static_cast<int>(
        ParseUnsigned("--evaluations", args.evaluations, 60, 10'000'000, "an integer in [60, 10000000]"));
  }
  if (!args.seed.empty()) {
    pso.seed = ParseUnsigned("--seed", args.seed, 0, 0xffffffffULL, "an integer in [0, 4294967295]");
  }
  pso.Validate();
  out << io::TuneHeaderText(o) << vehicle_line;
  const tune::ProgressCallback progress = [&](const tune::IterationInfo& i) {
    if (args.quiet) return;
    err << io::TuneProgressLine(i);
    err.flush();
  };
  const tune::TuneResult r = tune::TuneWithPso(o, pso, progress);
  out << fmt::format("PSO (pagmo pso_gen, population {}, seed {}): {} generations; {} objective evaluations; "
                     "wall {:.1f} s\n",
                     pso.population, pso.seed, r.iterations, r.evaluations, r.wall_time_s);
  out << io::TuneResultText(o, r, /*solver_line=*/false);
  return r;
}

}  // namespace

void CheckTuneVariantArgs(const TuneArgs& args) {
  if (!args.method.empty() && args.method != "ipopt" && args.method != "pso") {
    throw InputError("--method", args.method, "one of ipopt, pso");
  }
  const bool pso = args.method == "pso";
  if (args.robust.empty()) {
    RequireWith(args.robust_samples, "--robust-samples", "--robust");
    RequireWith(args.robust_holdout, "--robust-holdout", "--robust");
    RequireWith(args.risk, "--risk", "--robust");
  } else if (pso) {
    throw InputError("--method", args.method, "ipopt (with --robust)");
  }
  if (!pso) {
    RequireWith(args.evaluations, "--evaluations", "--method pso");
    RequireWith(args.seed, "--seed", "--method pso");
  }
  if (!args.risk.empty()) (void)tune::ParseRisk(args.risk);
  // PSO runs the exact loop; robust tuning the surrogate only with --gradient exact, with its default widths
  // (docs/tuning.md "Smooth surrogate", "Robust objectives").
  if (!args.robust.empty() || pso) {
    const char* with = pso ? "unset with --method pso (it runs the exact loop)"
                           : "unset with --robust (the surrogate's default widths come with --gradient exact)";
    RequireUnset(args.smoothing, "--smoothing", with);
    RequireUnset(args.smooth_clip, "--smooth-clip", with);
    RequireUnset(args.smooth_tv, "--smooth-tv", with);
    RequireUnset(args.smooth_excess, "--smooth-excess", with);
    RequireUnset(args.hessian, "--hessian", pso ? "unset with --method pso" : "unset with --robust (its solve uses lbfgs)");
  }
  if ((!args.robust.empty() || pso) && args.target != "controller") {
    throw InputError("--tune", args.target, "controller (with --robust or --method pso)");
  }
}

bool IsTuneVariant(const TuneArgs& args) { return !args.robust.empty() || args.method == "pso"; }

tune::TuneResult RunTuneVariant(const TuneArgs& args, tune::TuneOptions options,
                                               const std::string& vehicle_line, std::ostream& out,
                                               std::ostream& err) {
  if (!args.robust.empty()) return RunRobust(args, std::move(options), out, err);
  return RunPso(args, options, vehicle_line, out, err);
}

}  // namespace uuvsmc::cli
