/// @file
/// Test-only open-loop plant for the observer tests: the true (6) + (8) with a known applied wrench, a current
/// v_f(t) and a disturbance τ_D(t), integrated by classic RK4 at the observer step, with the observer stepping
/// over each interval with the measurement at its end (as the closed loop does).
#pragma once

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../control/reference_model.hpp"
#include "../control/samples.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/vehicle.hpp"

namespace uuvsmc_test {

using uuvsmc::Vector12;

// ---------------------------------------------------------------------------------------------------------------
// Open-loop true plant (6) + (8) with a known applied wrench, current v_f(t) and disturbance τ_D(t), RK4.
struct Signals {
  bool varying{false};
  Vector6 CurrentAt(double t) const {
    if (!varying) return V6(0.2, -0.15, 0.05, 0.0, 0.0, 0.0);
    const double c = 0.3 * std::sin(0.05 * t + std::numbers::pi / 3.0);  // scenario 2 [Paper, Sec. 5.2]
    return V6(c, c, 0.0, 0.0, 0.0, 0.0);
  }
  Vector6 DisturbanceAt(double t) const {
    if (!varying) return V6(500.0, -400.0, 300.0, 200.0, -150.0, 100.0);
    constexpr double kPi = std::numbers::pi;
    const double w = 0.05 * t;  // scenario 2's τ_D (docs/equations.md §8.3), N and N·m
    return 1000.0 * V6(std::cos(w + kPi / 3) * std::sin(w), std::cos(w + kPi / 4) * std::cos(w),
                       std::cos(w + kPi / 6) * std::sin(w + kPi / 4), std::cos(w + kPi / 3) * std::cos(w + kPi / 10),
                       std::sin(w) * std::sin(w + kPi / 3), std::sin(w + kPi / 3) * std::cos(w));
  }
};

inline Vector12 PlantDerivative(const uuvsmc::model::Vehicle& vehicle, const Signals& sig, double t, const Vector12& x,
                         const Vector6& tau) {
  uuvsmc::Matrix6 j;
  BOOST_REQUIRE(uuvsmc::model::Jacobian(x.head<6>(), &j) == uuvsmc::StepStatus::kOk);
  Vector12 dx;
  dx.head<6>() = j * x.tail<6>() + sig.CurrentAt(t);
  dx.tail<6>() = vehicle.Acceleration(x.tail<6>(), x.head<6>(), tau + sig.DisturbanceAt(t));
  return dx;
}

struct BandResult {
  double current_max{0.0}, current_rms{0.0};          ///< |v̂_f − v_f| over the window
  double disturbance_max{0.0}, disturbance_rms{0.0};  ///< |τ̂_MD − M⁻¹τ_D| over the window
  double current_initial{0.0}, disturbance_initial{0.0};
};

/// Runs plant + ESHSMO at step dt up to t_end and measures the estimation error over [t_window, t_end]. The
/// observer steps over each interval with the measurement at its end, as the closed loop does.
template <class Observer>
BandResult RunBand(const uuvsmc::model::Vehicle& vehicle, Observer& observer, const Signals& sig, double dt,
                   double t_window, double t_end) {
  const Vector6 tau_applied = V6(800.0, -500.0, 300.0, 100.0, -200.0, 400.0);
  Vector12 x;
  x.head<6>() = V6(1.0, -2.0, 3.0, 0.05, -0.03, 0.7);
  x.tail<6>() = V6(0.1, 0.05, -0.02, 0.0, 0.01, 0.02);
  observer.Reset(x.head<6>(), x.tail<6>());
  const Vector6 m = RefMassDiagonal();
  BandResult r;
  r.current_initial = sig.CurrentAt(0.0).cwiseAbs().maxCoeff();
  r.disturbance_initial = sig.DisturbanceAt(0.0).cwiseQuotient(m).cwiseAbs().maxCoeff();
  const int steps = static_cast<int>(std::lround(t_end / dt));
  double sum_c = 0.0, sum_d = 0.0;
  int count = 0;
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    const Vector12 k1 = PlantDerivative(vehicle, sig, t, x, tau_applied);
    const Vector12 k2 = PlantDerivative(vehicle, sig, t + 0.5 * dt, x + 0.5 * dt * k1, tau_applied);
    const Vector12 k3 = PlantDerivative(vehicle, sig, t + 0.5 * dt, x + 0.5 * dt * k2, tau_applied);
    const Vector12 k4 = PlantDerivative(vehicle, sig, t + dt, x + dt * k3, tau_applied);
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    BOOST_REQUIRE(observer.Step(x.head<6>(), x.tail<6>(), tau_applied, dt) == uuvsmc::StepStatus::kOk);
    const double t_next = t + dt;
    if (t_next >= t_window) {
      const Vector6 current_error = observer.v_f_hat() - sig.CurrentAt(t_next);
      const Vector6 disturbance_error = observer.tau_md_hat() - sig.DisturbanceAt(t_next).cwiseQuotient(m);
      r.current_max = std::max(r.current_max, current_error.cwiseAbs().maxCoeff());
      r.disturbance_max = std::max(r.disturbance_max, disturbance_error.cwiseAbs().maxCoeff());
      sum_c += current_error.squaredNorm() / 6.0;
      sum_d += disturbance_error.squaredNorm() / 6.0;
      ++count;
    }
  }
  r.current_rms = std::sqrt(sum_c / count);
  r.disturbance_rms = std::sqrt(sum_d / count);
  return r;
}

}  // namespace uuvsmc_test
