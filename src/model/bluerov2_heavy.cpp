#include "uuvsmc/model/bluerov2_heavy.hpp"

#include <cmath>
#include <vector>

namespace uuvsmc::model {

ThrusterLayout BlueRov2HeavyThrusters() {
  // Limits: Blue Robotics T200 at 16 V, maximum thrust 5.25 kgf forward and 4.1 kgf reverse, in N with standard
  // gravity (docs/vehicles.md "bluerov2-heavy").
  constexpr double kStandardGravity = 9.80665;  // m/s², kgf → N
  constexpr double kForward = 5.25 * kStandardGravity;  // 51.485 N
  constexpr double kReverse = -4.1 * kStandardGravity;  // −40.207 N
  const double h = 1.0 / std::sqrt(2.0);
  // Positions: Wu 2018 (Flinders University thesis, Table 4.2), as transcribed by von Benzon et al. 2022 and the
  // port ViktorNfa/bluerov2_dynamics (BlueROV2.py: r1234 = [0.156, 0.111, 0.085], r5678 = [0.12, 0.218, 0]
  // turned by 0, 5.05, 1.91, π and 0, 4.15, 1.01, π rad, i.e. mirrored into the four corners; the exact mirror
  // images are used here). Directions: the port's e1234 = [1, −1, 0]/√2 turned by 0, π/2, 3π/2, π (one port turns
  // the third by 3π/4, which would point it sideways: not used), and −e_z (thrust up) for the vertical thrusters.
  const std::vector<Thruster> thrusters{
      {Vector3(0.156, 0.111, 0.085), Vector3(h, -h, 0.0), kReverse, kForward, 1.0},     // T1 front starboard
      {Vector3(0.156, -0.111, 0.085), Vector3(h, h, 0.0), kReverse, kForward, 1.0},     // T2 front port
      {Vector3(-0.156, 0.111, 0.085), Vector3(-h, -h, 0.0), kReverse, kForward, 1.0},   // T3 rear starboard
      {Vector3(-0.156, -0.111, 0.085), Vector3(-h, h, 0.0), kReverse, kForward, 1.0},   // T4 rear port
      {Vector3(0.12, 0.218, 0.0), Vector3(0.0, 0.0, -1.0), kReverse, kForward, 1.0},    // T5 vertical
      {Vector3(0.12, -0.218, 0.0), Vector3(0.0, 0.0, -1.0), kReverse, kForward, 1.0},   // T6 vertical
      {Vector3(-0.12, 0.218, 0.0), Vector3(0.0, 0.0, -1.0), kReverse, kForward, 1.0},   // T7 vertical
      {Vector3(-0.12, -0.218, 0.0), Vector3(0.0, 0.0, -1.0), kReverse, kForward, 1.0},  // T8 vertical
  };
  return ThrusterLayout(thrusters);
}

}  // namespace uuvsmc::model
