/// @file
/// Gaussian measurement noise of the closed loop [Paper, Sec. 5.2], docs/equations.md §8.2: y = x + σ ∘ n with
/// n ~ N(0, I₁₂), added to what the controller and the observer see, never to the plant.
///
/// The stream is fixed and documented so that a seed reproduces a run on any standard library (std::normal_
/// distribution's algorithm is implementation-defined, std::mt19937_64's output is not):
///  - engine: std::mt19937_64 seeded with SimOptions::seed (its default seeding, engine(seed));
///  - each draw a of the engine gives a 53-bit uniform: u = (a >> 11) · 2⁻⁵³ ∈ [0, 1);
///  - standard normals come in Box–Muller pairs from two consecutive draws a, b:
///      r = √(−2 ln(1 − u_a)),  n₀ = r cos(2π u_b),  n₁ = r sin(2π u_b)   (1 − u_a ∈ (0, 1], so ln is finite);
///  - one measurement uses 12 draws → 6 pairs, components (0,1), (2,3), …, (10,11) in the order x, y, z, φ, θ, ψ,
///    u, v, w, p, q, r;
///  - when every σ is zero nothing is drawn and y = x exactly;
///  - the closed loop measures once per observer sub-sample, i.e. scenario.observer_substeps times per control
///    period (sim/closed_loop.hpp), so a period uses 12·observer_substeps draws.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "uuvsmc/core/types.hpp"

namespace uuvsmc::sim {

class MeasurementNoise {
 public:
  /// @param sigma standard deviations of η (m, rad) then v_r (m/s, rad/s); entries ≥ 0 (scenario.noise_sigma).
  MeasurementNoise(const Vector12& sigma, std::uint64_t seed) : sigma_(sigma), engine_(seed) {
    enabled_ = (sigma_.array() != 0.0).any();
  }

  /// y = x + σ ∘ n for the next 12 standard normals of the stream. noexcept, allocation-free.
  [[nodiscard]] Vector12 Measure(const Vector12& x) noexcept {
    if (!enabled_) return x;
    Vector12 y = x;
    for (int i = 0; i < 12; i += 2) {
      const double ua = Uniform(engine_());
      const double ub = Uniform(engine_());
      const double r = std::sqrt(-2.0 * std::log(1.0 - ua));
      const double angle = 2.0 * std::numbers::pi * ub;
      y[i] += sigma_[i] * r * std::cos(angle);
      y[i + 1] += sigma_[i + 1] * r * std::sin(angle);
    }
    return y;
  }

  [[nodiscard]] bool enabled() const noexcept { return enabled_; }
  [[nodiscard]] const Vector12& sigma() const noexcept { return sigma_; }

 private:
  static double Uniform(std::uint64_t a) noexcept {
    return static_cast<double>(a >> 11) * 0x1.0p-53;  // [0, 1), 53 random bits
  }

  Vector12 sigma_;
  std::mt19937_64 engine_;
  bool enabled_{false};
};

}  // namespace uuvsmc::sim
