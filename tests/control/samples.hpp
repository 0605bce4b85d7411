/// @file
/// Shared test inputs for the control and observer tests: two non-trivial control samples and a component-wise
/// comparison with a relative tolerance.
#pragma once

#include <boost/test/unit_test.hpp>

#include <cmath>

#include "reference_model.hpp"
#include "uuvsmc/control/controller.hpp"
#include "uuvsmc/core/types.hpp"

namespace uuvsmc_test {

using uuvsmc::signals::ControlInput;

inline Vector6 V6(double a, double b, double c, double d, double e, double f) {
  Vector6 v;
  v << a, b, c, d, e, f;
  return v;
}

/// A non-trivial sample: pose away from zero, velocities, a reference with derivatives and observer estimates.
inline ControlInput SampleA() {
  ControlInput in;
  in.t = 3.0;
  in.eta = V6(1.2, -0.7, 2.3, 0.1, -0.15, 0.8);
  in.v_r = V6(0.4, -0.2, 0.1, 0.05, -0.03, 0.08);
  in.ref.eta_d = V6(1.0, -0.5, 2.5, 0.0, 0.02, 0.5);
  in.ref.eta_d_dot = V6(0.25, -0.1, 0.05, 0.0, 0.0, 0.02);
  in.ref.eta_d_ddot = V6(-0.01, -0.012, 0.0, 0.0, 0.0, 0.001);
  in.estimate.v_f_hat = V6(0.1, 0.2, 0.0, 0.0, 0.0, 0.0);
  in.estimate.tau_md_hat = V6(0.01, -0.02, 0.005, 0.02, -0.01, 0.03);
  in.estimate.v_f_hat_dot = V6(0.5, -0.4, 0.1, 0.0, 0.02, -0.03);
  return in;
}

/// A second sample, with a heading error across ±π (ψ = 3.0, ψ_d = −3.1: wrapped error −0.183 rad).
inline ControlInput SampleB() {
  ControlInput in = SampleA();
  in.t = 3.001;
  in.eta = V6(1.1, -0.9, 2.6, -0.05, 0.1, 3.0);
  in.v_r = V6(-0.3, 0.25, -0.15, -0.04, 0.06, -0.1);
  in.ref.eta_d = V6(1.3, -0.4, 2.4, 0.03, -0.02, -3.1);
  in.estimate.v_f_hat = V6(-0.05, 0.15, 0.01, 0.0, 0.0, 0.0);
  in.estimate.v_f_hat_dot = V6(-0.2, 0.3, 0.0, 0.01, 0.0, 0.02);
  return in;
}

/// |actual_i − expected_i| ≤ rel_tol · max(1, max_j |expected_j|) for every component.
inline void CheckClose(const Vector6& actual, const Vector6& expected, double rel_tol) {
  const double tol = rel_tol * Scale(expected);
  for (int i = 0; i < 6; ++i) BOOST_TEST(std::fabs(actual[i] - expected[i]) <= tol, "component " << i << ": "
                                                                                     << actual[i] << " vs "
                                                                                     << expected[i]);
}

}  // namespace uuvsmc_test
