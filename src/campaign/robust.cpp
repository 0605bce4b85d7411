// The experiments of robust tuning from a campaign file and their Theorem 2 report (docs/tuning.md "Robust
// objectives"): each sample built as a campaign builds it (SampleExperiment), the plant's parameters and the
// scenario kept for the tuner's evaluators; Theorem 2 by CertifySliding with the sample's plant as the vehicle.
#include "uuvsmc/campaign/robust.hpp"

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/campaign/sample.hpp"
#include "uuvsmc/campaign/sampling.hpp"
#include "uuvsmc/core/status.hpp"

namespace uuvsmc::campaign {

RobustExperiments LoadRobustExperiments(const campaign::CampaignSpec& spec, std::int64_t first, std::int64_t count) {
  if (!spec.sweep.empty()) {
    throw InputError("campaign.sweep", spec.sweep.front().field.path, "no sweep section with tune --robust");
  }
  for (const VaryEntry& v : spec.vary) {
    const FieldKind k = v.field.kind;
    if (k == FieldKind::kControllerGain || k == FieldKind::kObserverGain || k == FieldKind::kNoiseSeed) {
      throw InputError("campaign.vary." + v.field.path, v.field.path,
                       "plant.*, current.*, disturbance.*, eta0[i] or v_r0[i] (tune chooses the controller's gains, "
                       "keeps the paper's observer gains and runs without noise)");
    }
  }
  if (!spec.base.controller.empty() && spec.base.controller != "fstsmc") {
    throw InputError("campaign.base.controller", spec.base.controller, "fstsmc (the controller tune synthesises)");
  }
  if (!spec.base.gains.empty() && spec.base.gains != "paper") {
    throw InputError("campaign.base.gains", spec.base.gains, "paper (tune chooses the controller's gains)");
  }
  if (count < 1 || first < 0 || first > spec.samples - count) {
    throw InputError("--robust-samples", std::to_string(count),
                     "an integer in [1, " + std::to_string(spec.samples) + "] (the campaign's samples)");
  }
  const app::Experiment base = BuildBaseExperiment(spec.base, spec.base_dir);
  const std::vector<std::vector<double>> points = SweepPoints(spec);
  RobustExperiments out;
  out.scenario = base.scenario;
  out.scenario.default_observer = base.observer;
  out.vehicle = base.vehicle.vehicle.params;
  out.layout = base.vehicle.vehicle.layout;
  out.vehicle_name = base.vehicle.vehicle.name;
  for (std::int64_t i = first; i < first + count; ++i) {
    const app::Experiment ex = SampleExperiment(spec, base, SampleValues(spec, base, points, i));
    tune::RobustSample s;
    s.index = i;
    s.scenario = ex.scenario;
    s.scenario.default_observer = ex.observer;
    s.plant = ex.PlantParams();
    out.samples.push_back(std::move(s));
  }
  return out;
}

std::vector<SampleCertification> CertifyRobustSamples(const std::vector<tune::RobustSample>& samples,
                                                      const model::ThrusterLayout& layout,
                                                      const control::FstsmcGains& gains) {
  std::vector<SampleCertification> out;
  for (const tune::RobustSample& s : samples) {
    app::Experiment ex;
    ex.scenario = s.scenario;
    ex.controller = "fstsmc";
    ex.observer = s.scenario.default_observer;
    ex.gains.fstsmc = gains;
    // The theorem's vehicle constants (L_k, M_D of Theorem 1's Y) from the sample's plant.
    ex.vehicle.vehicle.params = s.plant;
    ex.vehicle.vehicle.layout = layout;
    ex.vehicle.vehicle.name = "sample " + std::to_string(s.index);
    const SlidingCertificate c = CertifySliding(ex);
    SampleCertification r;
    r.index = s.index;
    r.proven = c.proven;
    r.t3_max = c.proven ? c.t3.maxCoeff() : std::numeric_limits<double>::quiet_NaN();
    r.ultimate_s_max = c.proven ? c.ultimate_s.maxCoeff() : std::numeric_limits<double>::quiet_NaN();
    out.push_back(r);
  }
  return out;
}

}  // namespace uuvsmc::campaign
