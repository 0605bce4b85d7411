/// @file
/// The experiments of robust tuning from a campaign file (docs/tuning.md "Robust objectives"): the nominal
/// experiment and samples of the `vary` section as tune::RobustSample, and Theorem 2 certified on each sample's
/// plant and initial state (campaign::CertifySliding's assumptions).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "uuvsmc/campaign/spec.hpp"
#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/tune/robust.hpp"

namespace uuvsmc::campaign {

/// The experiments a robust tune simulates, from a campaign file: the nominal vehicle and layout (the base's
/// vehicle), the base scenario (t_end and dt as the base sets them), and samples first … first + count − 1.
struct RobustExperiments {
  scenario::Scenario scenario;  ///< the base's (the nominal experiment's)
  model::VehicleParams vehicle{model::VehicleParams::Paper()};
  model::ThrusterLayout layout{model::ThrusterLayout::Paper()};
  std::string vehicle_name;
  std::vector<tune::RobustSample> samples;
};
/// @throws InputError naming the campaign key for what a robust tune cannot honour: a sweep section, a varied
///         controller or observer gain or noise seed (the tuner chooses the gains, runs without noise seeds of its
///         own), a base controller other than fstsmc, base gains other than the paper's; count < 1, first < 0 or
///         first + count > the campaign's samples ("--robust-samples"); and as campaign::SampleExperiment.
[[nodiscard]] RobustExperiments LoadRobustExperiments(const campaign::CampaignSpec& spec, std::int64_t first,
                                                      std::int64_t count);

/// Theorem 2 (certify mode, campaign::CertifySliding's defaults) for one sample's vehicle and initial state.
struct SampleCertification {
  std::int64_t index{0};
  bool proven{false};
  double t3_max{0.0};          ///< max over DOFs of T₃ (s); NaN unless proven
  double ultimate_s_max{0.0};  ///< max over DOFs of the ultimate bound on |s| after T₃; NaN unless proven
};

/// Theorem 2 for each sample's vehicle and initial state with `gains`, observer = the sample scenario's default
/// (campaign::CertifySliding's assumptions: Y from Theorem 1 under ESHSMO, else the assumed 0.05).
[[nodiscard]] std::vector<SampleCertification> CertifyRobustSamples(const std::vector<tune::RobustSample>& samples,
                                                                   const model::ThrusterLayout& layout,
                                                                   const control::FstsmcGains& gains);

}  // namespace uuvsmc::campaign
