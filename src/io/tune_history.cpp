// The history document of `uuvsmc tune --history` (docs/tuning.md "History").
#include "uuvsmc/io/tune_history.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "uuvsmc/build_info.hpp"

namespace uuvsmc::io {

namespace {

using nlohmann::json;

json Number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json Vec(const Vector6& v) {
  json a = json::array();
  for (int i = 0; i < 6; ++i) a.push_back(Number(v[i]));
  return a;
}

json Gains(const control::FstsmcGains& g) {
  return {{"m", Number(g.m)}, {"C", Vec(g.C)},   {"K1", Vec(g.K1)},
          {"K2", Vec(g.K2)},  {"K3", Vec(g.K3)}, {"K4", Vec(g.K4)}};
}

json Gains(const observer::EshsmoGains& g) {
  return {{"beta1", Number(g.beta1)}, {"beta2", Number(g.beta2)}, {"beta3", Number(g.beta3)},
          {"l1", Number(g.l1)},       {"l2", Number(g.l2)}};
}

json Terms(const tune::TrackingTerms& t) {
  return {{"rmse", Vec(t.rmse)},
          {"itse", Vec(t.itse)},
          {"total_variation", Number(t.total_variation)},
          {"smooth_saturation", Number(t.smooth_saturation)},
          {"saturation_fraction", Number(t.saturation_fraction)}};
}

json History(const std::vector<tune::IterationInfo>& history) {
  json a = json::array();
  for (const tune::IterationInfo& i : history) {
    a.push_back({{"phase", i.projection ? "projection" : "solve"},
                 {"iteration", i.iteration},
                 {"objective", Number(i.objective)},
                 {"constraint_violation", Number(i.constraint_violation)},
                 {"dual_infeasibility", Number(i.dual_infeasibility)},
                 {"step", Number(i.step)},
                 {"elapsed_s", Number(i.elapsed_s)},
                 {"evaluations", i.evaluations}});
  }
  return a;
}

json Checks(const std::vector<std::string>& passed, const std::vector<std::string>& failed) {
  json a = json::array();
  for (const std::string& c : failed) a.push_back({{"holds", false}, {"text", c}});
  for (const std::string& c : passed) a.push_back({{"holds", true}, {"text", c}});
  return a;
}

template <class Result>
json Outcome(const Result& r) {
  return {{"outcome", tune::ToString(r.outcome)}, {"outcome_reason", r.outcome_reason},
          {"ipopt_status", r.ipopt_status_text},  {"accepted", r.accepted()},
          {"iterations", r.iterations},           {"evaluations", r.evaluations},
          {"wall_time_s", Number(r.wall_time_s)}, {"checks", Checks(r.passed, r.failed)},
          {"history", History(r.history)}};
}

}  // namespace

std::string TuneHistoryPath(const std::string& gains_path) { return gains_path + ".history.json"; }

std::string TuneHistoryJson(const TuneHistoryRun& run) {
  json doc = {{"kind", kTuneHistoryKind},
              {"version", 1},
              {"build", std::string("uuvsmc ") + build_info::kVersion + " (" + build_info::kGitDescribe + ")"},
              {"method", run.method},
              {"accepted", run.accepted},
              {"scenario", run.scenario},
              {"gains_file", run.gains_file}};
  if (run.options != nullptr) {
    doc["objective"] = tune::ToString(run.options->objective);
    doc["constraints"] = tune::ToString(run.options->constraints);
  }
  if (run.controller != nullptr) {
    const tune::TuneResult& r = *run.controller;
    json c = Outcome(r);
    c["projection_iterations"] = r.projection_iterations;
    c["objective_start"] = Number(r.objective_start);
    c["objective_final"] = Number(r.objective_final);
    c["gains"] = {{"start", Gains(r.start)}, {"returned", Gains(r.gains)}, {"paper", Gains(control::FstsmcGains{})}};
    if (r.tracking_reference || r.tracking_start || r.tracking_final) {
      json t = json::object();
      if (r.tracking_reference) t["paper"] = Terms(*r.tracking_reference);
      if (r.tracking_start) t["start"] = Terms(*r.tracking_start);
      if (r.tracking_final) t["returned"] = Terms(*r.tracking_final);
      c["tracking"] = t;
    }
    doc["controller"] = c;
  }
  if (run.observer != nullptr) {
    const tune::ObserverTuneResult& r = *run.observer;
    json o = Outcome(r);
    o["gains"] = {{"start", Gains(r.start)}, {"returned", Gains(r.gains)}, {"paper", Gains(observer::EshsmoGains{})}};
    o["y_start"] = Vec(r.y_start);
    o["y_final"] = Vec(r.y_final);
    doc["observer"] = o;
  }
  return doc.dump(2) + "\n";
}

}  // namespace uuvsmc::io
