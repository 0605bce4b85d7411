// STISMC baseline (docs/baselines.md §3.2–3.3, reconstructed): σ and τ of the three variants against the law
// written out independently, with the ε and ν integrals advanced by explicit Euler in the test.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "reference_model.hpp"
#include "samples.hpp"
#include "uuvsmc/control/stismc.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"

namespace {

using uuvsmc::StepStatus;
using uuvsmc::Vector6;
using uuvsmc::signals::ControlInput;
using uuvsmc::control::Stismc;
using uuvsmc::control::StismcGains;
using uuvsmc::control::VfDotMode;
using namespace uuvsmc_test;

// As in fstsmc_test.cpp: the reference J̇v is a finite difference accurate to ≈ 1e-10 relative.
constexpr double kLawRelTol = 1e-8;
constexpr double kDt = 1e-3;

StismcGains TestGains(StismcGains::Variant variant) {
  StismcGains g;
  g.variant = variant;
  g.lambda = V6(0.9, 1.1, 1.3, 1.7, 2.0, 2.3);
  g.C = V6(0.8, 1.0, 1.2, 1.5, 2.0, 2.5);
  g.k1 = V6(0.5, 0.6, 0.7, 1.0, 1.1, 1.2);
  g.k2 = V6(0.05, 0.06, 0.07, 0.1, 0.2, 0.3);
  g.vf_dot_mode = VfDotMode::kLiteral;
  return g;
}

Vector6 EDotHat(const ControlInput& in) {
  return RefJ(in.eta) * in.v_r + in.estimate.v_f_hat - in.ref.eta_d_dot;  // ė̂ = J v_r + v̂_f − η̇_d
}

/// σ: ė̂ + 2Λe + Λ²ε (ism, reaching) or ė̂ + C e (paper_like).
Vector6 RefSigma(const ControlInput& in, const StismcGains& g, const Vector6& epsilon) {
  const Vector6 e = RefPoseError(in.eta, in.ref.eta_d);
  if (g.variant == StismcGains::Variant::kPaperLike) return EDotHat(in) + g.C.cwiseProduct(e);
  return EDotHat(in) + 2.0 * g.lambda.cwiseProduct(e) + g.lambda.cwiseProduct(g.lambda).cwiseProduct(epsilon);
}

/// τ = f − M τ̂_MD − M J⁻¹ [J̇v_r + v̂̇_f − η̈_d + (2Λė̂ + Λ²e | Cė̂) + k₁⌈σ⌋^½ + ν].
Vector6 RefTau(const ControlInput& in, const StismcGains& g, const Vector6& epsilon, const Vector6& nu) {
  const Vector6 m = RefMassDiagonal();
  const Vector6 e = RefPoseError(in.eta, in.ref.eta_d);
  const Vector6 sigma = RefSigma(in, g, epsilon);
  const Vector6 surface = g.variant == StismcGains::Variant::kPaperLike
                              ? Vector6(g.C.cwiseProduct(EDotHat(in)))
                              : Vector6(2.0 * g.lambda.cwiseProduct(EDotHat(in)) +
                                        g.lambda.cwiseProduct(g.lambda).cwiseProduct(e));
  const Vector6 bracket = RefJDotTimes(in.eta, in.v_r) + in.estimate.v_f_hat_dot - in.ref.eta_d_ddot + surface +
                          g.k1.cwiseProduct(RefSignedPow(sigma, 0.5)) + nu;
  return RefF(in.v_r, in.eta) - m.cwiseProduct(in.estimate.tau_md_hat) -
         m.cwiseProduct(RefJInverse(in.eta) * bracket);
}

void CheckVariant(StismcGains::Variant variant) {
  const auto vehicle = uuvsmc::model::Vehicle(uuvsmc::model::VehicleParams::Paper());
  const StismcGains g = TestGains(variant);
  Stismc controller(vehicle, g);
  ControlInput first = SampleA();  // the Reset sample, which fixes ε(0)
  first.eta[0] += 0.2;
  first.v_r[1] -= 0.1;
  const ControlInput a = SampleA();
  const ControlInput b = SampleB();
  controller.Reset(first);

  // ε(0): −Λ⁻²(ė̂(0) + 2Λe(0)) for ism, 0 otherwise; ν(0) = 0.
  Vector6 epsilon = Vector6::Zero();
  if (variant == StismcGains::Variant::kIsm) {
    const Vector6 e0 = RefPoseError(first.eta, first.ref.eta_d);
    for (int i = 0; i < 6; ++i) {
      epsilon[i] = -(EDotHat(first)[i] + 2.0 * g.lambda[i] * e0[i]) / (g.lambda[i] * g.lambda[i]);
    }
  }
  Vector6 nu = Vector6::Zero();

  Vector6 tau;
  BOOST_REQUIRE(controller.Compute(a, kDt, &tau) == StepStatus::kOk);
  const Vector6 sigma_a = RefSigma(a, g, epsilon);
  BOOST_REQUIRE((sigma_a.array() < 0.0).count() >= 1);
  BOOST_REQUIRE((sigma_a.array() > 0.0).count() >= 1);
  CheckClose(controller.sigma(), sigma_a, 1e-12);
  CheckClose(tau, RefTau(a, g, epsilon, nu), kLawRelTol);

  // One explicit Euler step of ν̇ = k₂ sgn(σ) and ε̇ = e (ε only for the integral variants).
  nu += kDt * g.k2.cwiseProduct(RefSgn(sigma_a));
  if (variant != StismcGains::Variant::kPaperLike) epsilon += kDt * RefPoseError(a.eta, a.ref.eta_d);

  BOOST_REQUIRE(controller.Compute(b, kDt, &tau) == StepStatus::kOk);
  CheckClose(controller.nu(), nu, 1e-12);
  CheckClose(controller.epsilon(), epsilon, 1e-12);
  const Vector6 sigma_b = RefSigma(b, g, epsilon);
  CheckClose(controller.sigma(), sigma_b, 1e-12);
  CheckClose(tau, RefTau(b, g, epsilon, nu), kLawRelTol);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(stismc)

BOOST_AUTO_TEST_CASE(ism_variant_matches_written_out_law) { CheckVariant(StismcGains::Variant::kIsm); }
BOOST_AUTO_TEST_CASE(reaching_variant_matches_written_out_law) { CheckVariant(StismcGains::Variant::kReaching); }
BOOST_AUTO_TEST_CASE(paper_like_variant_matches_written_out_law) { CheckVariant(StismcGains::Variant::kPaperLike); }

BOOST_AUTO_TEST_CASE(ism_starts_on_the_surface) {
  // ε(0) = −Λ⁻²(ė̂(0) + 2Λe(0)) makes σ(0) = 0 up to round-off (|ė̂|, |e| ≲ 1, so ≲ 1e-15).
  const auto vehicle = uuvsmc::model::Vehicle(uuvsmc::model::VehicleParams::Paper());
  Stismc controller(vehicle, TestGains(StismcGains::Variant::kIsm));
  const ControlInput a = SampleA();
  controller.Reset(a);
  Vector6 tau;
  BOOST_REQUIRE(controller.Compute(a, kDt, &tau) == StepStatus::kOk);
  BOOST_TEST(controller.sigma().cwiseAbs().maxCoeff() <= 1e-14);
  // Reaching has ε(0) = 0, so σ(0) = ė̂(0) + 2Λe(0), far from 0 at this sample.
  Stismc reaching(vehicle, TestGains(StismcGains::Variant::kReaching));
  reaching.Reset(a);
  BOOST_REQUIRE(reaching.Compute(a, kDt, &tau) == StepStatus::kOk);
  BOOST_TEST(reaching.sigma().cwiseAbs().maxCoeff() >= 0.1);
}

BOOST_AUTO_TEST_CASE(default_gains_are_baselines_table_3_4) {
  const StismcGains g;  // docs/baselines.md §3.4
  BOOST_TEST((g.variant == StismcGains::Variant::kIsm));
  BOOST_TEST((g.lambda == V6(1, 1, 1, 2, 2, 2)));
  BOOST_TEST((g.k1 == V6(0.5, 0.5, 0.5, 1, 1, 1)));
  BOOST_TEST((g.k2 == V6(0.05, 0.05, 0.05, 0.1, 0.1, 0.1)));
}

BOOST_AUTO_TEST_SUITE_END()
