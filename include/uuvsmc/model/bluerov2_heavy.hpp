/// @file
/// The BlueROV2 in its Heavy configuration (Blue Robotics): the thruster layout; the rigid-body and hydrodynamic
/// parameters are model::VehicleParams::BlueRov2Heavy(). docs/vehicles.md "bluerov2-heavy" cites every number.
#pragma once

#include "uuvsmc/model/thrusters.hpp"

namespace uuvsmc::model {

/// Eight Blue Robotics T200 thrusters at 16 V: four horizontal ones at 45° in the corners (x, y, z) =
/// (±0.156, ±0.111, 0.085) m and four vertical ones at (±0.12, ±0.218, 0) m (Wu 2018, Table 4.2), thrust limits
/// 5.25 kgf forward, 4.1 kgf reverse (Blue Robotics T200 data at 16 V), unit weights.
[[nodiscard]] ThrusterLayout BlueRov2HeavyThrusters();

}  // namespace uuvsmc::model
