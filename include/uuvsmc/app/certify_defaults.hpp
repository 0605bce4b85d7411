/// @file
/// The derived defaults of certify mode's assumptions (docs/certify.md "Assumptions") from a vehicle, a scenario and
/// the controller's gains: what `uuvsmc verify --mode certify` starts from and what a campaign's bound_ok certifies
/// each sample under (docs/campaigns.md "bound_ok").
#pragma once

#include <array>
#include <string>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/verify/certify_assumptions.hpp"

namespace uuvsmc::app {

/// |s(0)| of the controller at t = 0: |J(η₀)v_r0 − η̇_d(0) + C∘(η₀ − η_d(0))| (v̂_f(0) = 0), the default s0_bound.
/// @throws InputError ("eta0") for an initial attitude at θ = ±90°.
[[nodiscard]] Vector6 InitialSlidingBound(const scenario::Scenario& scenario, const control::FstsmcGains& gains);

/// Every assumption derived from the vehicle and the scenario (gamma_dot_bound left unset: RunCertify derives it),
/// one provenance line per field in `provenance` (the order of CertifyAssumptions).
/// @throws InputError as InitialSlidingBound.
[[nodiscard]] verify::CertifyAssumptions DeriveCertifyDefaults(const model::Vehicle& vehicle,
                                                               const std::string& vehicle_name,
                                                               const scenario::Scenario& scenario,
                                                               const control::FstsmcGains& gains,
                                                               std::array<std::string, 10>* provenance);

}  // namespace uuvsmc::app
