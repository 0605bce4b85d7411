/// @file
/// Bridge to the thruster layout of branch thrusters (per-thruster limits and weights); replaced by that API on
/// merge.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/thrusters.hpp"

namespace uuvsmc {
inline constexpr int kMaxThrusters = 16;
}  // namespace uuvsmc

namespace uuvsmc::model {

struct ThrusterSpec {
  Vector3 position{Vector3::Zero()};
  Vector3 direction{Vector3::UnitX()};
  double min_thrust{-1.0};
  double max_thrust{1.0};
  double weight{1.0};
};

inline ThrusterLayout MakeLayout(const std::vector<ThrusterSpec>& specs) {
  if (specs.size() != static_cast<std::size_t>(kThrusters)) {
    throw InputError("thrusters", "a list of " + std::to_string(specs.size()), "exactly 8 thrusters");
  }
  std::array<Thruster, kThrusters> t;
  double limit = specs[0].max_thrust;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    t[i].position = specs[i].position;
    t[i].direction = specs[i].direction;
    limit = std::min({limit, specs[i].max_thrust, -specs[i].min_thrust});
  }
  return ThrusterLayout(t, limit);
}

inline int LayoutSize(const ThrusterLayout& /*layout*/) { return kThrusters; }

inline ThrusterSpec SpecOf(const ThrusterLayout& layout, int i) {
  const Thruster& t = layout.thrusters()[static_cast<std::size_t>(i)];
  return ThrusterSpec{t.position, t.direction, -layout.max_thrust(), layout.max_thrust(), 1.0};
}

}  // namespace uuvsmc::model
