#include "uuvsmc/app/certify_defaults.hpp"

#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/assumptions_yaml.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/verify/assumptions.hpp"

namespace uuvsmc::app {

namespace {

std::string VectorText(const Vector6& v) {
  std::string out = "[";
  for (int i = 0; i < kDof; ++i) out += (i ? ", " : "") + FormatValue(v[i]);
  return out + "]";
}

}  // namespace

Vector6 InitialSlidingBound(const scenario::Scenario& scenario, const control::FstsmcGains& gains) {
  const signals::Reference ref = scenario.reference->Evaluate(0.0);
  Matrix6 j = Matrix6::Identity();
  if (model::Jacobian(scenario.eta0, &j) != StepStatus::kOk) {
    throw InputError("eta0", VectorText(scenario.eta0), "an initial attitude away from theta = +-90 deg");
  }
  return (j * scenario.v_r0 - ref.eta_d_dot + gains.C.cwiseProduct(scenario.eta0 - ref.eta_d)).cwiseAbs();
}

verify::CertifyAssumptions DeriveCertifyDefaults(const model::Vehicle& vehicle, const std::string& vehicle_name,
                                                 const scenario::Scenario& scenario,
                                                 const control::FstsmcGains& gains,
                                                 std::array<std::string, 10>* provenance) {
  verify::CertifyAssumptions a;
  const std::string from = "derived from vehicle " + vehicle_name + " and scenario " + scenario.name;
  const verify::DerivedAssumptions derived = verify::DeriveAssumptions(vehicle, scenario);
  // δᵢ per channel (the components whose norm is M_D of eq. (23)) and e₂(0) with x̂₂(0) = 0 from the scenario.
  a.xdot2_bound = verify::DeriveXdot2ComponentBounds(vehicle, scenario);
  (*provenance)[0] = io::AssumptionValueText(a, 0) + ": " + from +
                     " (|A w| of the current per channel, the disturbance's through M^-1; their norm is M_D)";
  a.e2_initial = verify::DeriveE2Initial(vehicle, scenario);
  (*provenance)[1] = io::AssumptionValueText(a, 1) + ": " + from + " (|x2(0)| at t = 0 with x2_hat(0) = 0)";
  a.angular_rate_bound = verify::kDefaultAngularRateBound;
  (*provenance)[2] = io::AssumptionValueText(a, 2) + ": assumed (nothing in the vehicle or scenario bounds omega)";
  a.lipschitz = derived.assumptions.lipschitz;
  (*provenance)[3] = io::AssumptionValueText(a, 3) + ": " + from + " (reported; certify mode's theorems do not use it)";
  a.lambda1 = derived.assumptions.weights.lambda1;
  a.lambda2 = derived.assumptions.weights.lambda2;
  (*provenance)[4] = io::AssumptionValueText(a, 4) + ": default (Lemma 1's weights; reported, not used)";
  a.sgn_integral_bound = derived.assumptions.sgn_integral_bound;
  (*provenance)[5] = io::AssumptionValueText(a, 5) + ": default (reported, not used)";
  (*provenance)[6] = io::AssumptionValueText(a, 6);
  // s(0) of the controller at t = 0: J(η₀)v_r0 − η̇_d(0) + C(η₀ − η_d(0)) (v̂_f(0) = 0); z(0) = 0.
  a.s0_bound = InitialSlidingBound(scenario, gains);
  (*provenance)[7] = io::AssumptionValueText(a, 7) + ": |s(0)| of scenario " + scenario.name +
                     "'s initial state (s = J v_r - eta_d_dot + C e, v_f_hat(0) = 0)";
  a.z0_bound = Vector6::Zero();
  (*provenance)[8] = io::AssumptionValueText(a, 8) + ": the controller's integral state starts at 0";
  (*provenance)[9] = io::AssumptionValueText(a, 9) + ": default";
  return a;
}

}  // namespace uuvsmc::app
