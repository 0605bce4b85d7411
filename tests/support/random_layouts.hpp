/// @file
/// Random thruster layouts for the tests: n thrusters at random positions in a 2 m box, random unit directions,
/// asymmetric limits and random weights, kept only when B is well conditioned (judged by the test's own SVD).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "uuvsmc/model/thrusters.hpp"

namespace uuvsmc::test {

/// σ_max/σ_min of the 6×n matrix with columns [d_i; r_i × d_i], computed here from the thrusters (not by the
/// library).
inline double ConditionNumber(const std::vector<model::Thruster>& thrusters) {
  Eigen::MatrixXd b(6, static_cast<Eigen::Index>(thrusters.size()));
  for (std::size_t i = 0; i < thrusters.size(); ++i) {
    const auto& t = thrusters[i];
    b.col(static_cast<Eigen::Index>(i)) << t.direction, t.position.cross(t.direction);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(b);
  const auto& s = svd.singularValues();
  return s.size() < 6 ? std::numeric_limits<double>::infinity() : s[0] / s[5];
}

/// A random layout of n thrusters whose B has condition number at most max_condition (drawn again until it has).
inline std::vector<model::Thruster> RandomThrusters(int n, std::mt19937_64& rng, double max_condition = 100.0) {
  std::uniform_real_distribution<double> position(-1.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> forward(20.0, 200.0);
  std::uniform_real_distribution<double> reverse_fraction(0.3, 1.0);
  std::uniform_real_distribution<double> log_weight(std::log(0.2), std::log(5.0));
  for (;;) {
    std::vector<model::Thruster> t(static_cast<std::size_t>(n));
    for (auto& th : t) {
      th.position = Vector3(position(rng), position(rng), position(rng));
      Vector3 d(normal(rng), normal(rng), normal(rng));
      th.direction = d / d.norm();
      th.max_thrust = forward(rng);
      th.min_thrust = -reverse_fraction(rng) * th.max_thrust;
      th.weight = std::exp(log_weight(rng));
    }
    if (ConditionNumber(t) <= max_condition) return t;
  }
}

}  // namespace uuvsmc::test
