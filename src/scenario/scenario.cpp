#include "uuvsmc/scenario/scenario.hpp"

#include <cmath>
#include <numbers>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/scenario/limits.hpp"

namespace uuvsmc::scenario {
namespace {

constexpr double kPi = std::numbers::pi;

void RequireFiniteVector(const std::string& field, const auto& v) {
  for (int i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw InputError(field + "[" + std::to_string(i) + "]", FormatValue(v[i]), "a finite number");
    }
  }
}

}  // namespace

Vector6 Signal6::Evaluate(double t) const noexcept {
  Vector6 out = offset;
  for (int i = 0; i < 6; ++i) {
    if (amplitude[i] == 0.0) continue;
    double term = amplitude[i] * std::sin(frequency[i] * t + phase[i]);
    if (product) term *= std::sin(frequency[i] * t + phase2[i]);
    out[i] += term;
  }
  return out;
}

void Signal6::Validate(const std::string& prefix) const {
  RequireFiniteVector(prefix + ".offset", offset);
  RequireFiniteVector(prefix + ".amplitude", amplitude);
  RequireFiniteVector(prefix + ".frequency", frequency);
  RequireFiniteVector(prefix + ".phase", phase);
  RequireFiniteVector(prefix + ".phase2", phase2);
}

void Scenario::Validate() const {
  const std::string p = "scenario";
  if (reference == nullptr) throw InputError(p + ".reference", "(none)", "a reference path");
  current.Validate(p + ".current");
  disturbance.Validate(p + ".disturbance");
  RequireFiniteVector(p + ".noise_sigma", noise_sigma);
  for (int i = 0; i < 12; ++i) {
    if (noise_sigma[i] < 0.0) {
      throw InputError(p + ".noise_sigma[" + std::to_string(i) + "]", FormatValue(noise_sigma[i]), "a number >= 0");
    }
  }
  RequireFiniteVector(p + ".eta0", eta0);
  RequireFiniteVector(p + ".v_r0", v_r0);
  if (std::fabs(eta0[4]) >= DegToRad(limits::kMaxPitchDeg)) {
    throw InputError(p + ".eta0[4]", FormatValue(eta0[4]),
                     "a pitch with |theta| < 89 deg = 1.553 rad (angles are in rad; ZYX Euler singular at +-90 deg)");
  }
  if (!(std::isfinite(dt) && dt >= limits::kDtMin && dt <= limits::kDtMax)) {
    throw InputError(p + ".dt", FormatValue(dt), limits::kDtAllowed);
  }
  if (!(std::isfinite(t_end) && t_end > 0.0 && t_end <= limits::kTEndMax)) {
    throw InputError(p + ".t_end", FormatValue(t_end), limits::kTEndAllowed);
  }
  if (t_end < dt) throw InputError(p + ".t_end", FormatValue(t_end), "a horizon of at least one period dt");
  if (observer_substeps < limits::kObserverSubstepsMin || observer_substeps > limits::kObserverSubstepsMax) {
    throw InputError(p + ".observer_substeps", std::to_string(observer_substeps), limits::kObserverSubstepsAllowed);
  }
}

namespace {

Scenario PaperS1() {
  Scenario s;
  s.name = "paper-s1";
  s.description = "Scenario 1 (Table 2): helix of Eq. (54), no current, no disturbance";
  s.reference = std::make_shared<const HelixPath>(Vector6::Zero(), 5.0, 0.05, 0.05);
  // η(0) = [−5, 8, 0.5, −2°, 2°, 2°], angles read as degrees (docs/equations.md §8.1, register item 12).
  s.eta0 << -5.0, 8.0, 0.5, DegToRad(-2.0), DegToRad(2.0), DegToRad(2.0);
  // T_end is not stated; 200 s is read off the paper's own numbers (docs/reproduction.md, register S7): its x, y, z
  // steady-state errors are a ~5.7 ms tracking lag e = −d·η̇_d(t) at t = 200.7 s (Table 3: 202.1 s), and the
  // running RMSE of all six DOFs meets Table 2 at 179–210 s. `t_end: 150` in YAML or `--t-end` restores the former.
  s.t_end = 200.0;
  s.dt = 1e-3;
  s.default_controller = "fstsmc";
  s.default_observer = "none";
  return s;
}

Scenario PaperS1Noise() {
  Scenario s = PaperS1();
  s.name = "paper-s1-noise";
  s.description = "Scenario 1 with Gaussian measurement noise (Fig. 6; sigma of docs/equations.md §8.2)";
  const double ang = DegToRad(0.1);
  s.noise_sigma << 0.01, 0.01, 0.01, ang, ang, ang, 0.01, 0.01, 0.01, ang, ang, ang;
  return s;
}

Scenario PaperS2() {
  Scenario s = PaperS1();
  s.name = "paper-s2";
  s.description = "Scenario 2 (Table 3): helix with time-varying current and lumped disturbance";
  // v_f = [0.3 sin(0.05t + π/3), 0.3 sin(0.05t + π/3), 0, 0, 0, 0] [Paper, Sec. 5.3].
  s.current.amplitude << 0.3, 0.3, 0.0, 0.0, 0.0, 0.0;
  s.current.frequency.setConstant(0.05);
  s.current.phase << kPi / 3.0, kPi / 3.0, 0.0, 0.0, 0.0, 0.0;
  // τ_D = 1000 [cos(.+π/3) sin(.), cos(.+π/4) cos(.), cos(.+π/6) sin(.+π/4), cos(.+π/3) cos(.+π/10),
  //            sin(.) sin(.+π/3), sin(.+π/3) cos(.)], with cos(a) = sin(a + π/2) [Paper, Sec. 5.3].
  s.disturbance.product = true;
  s.disturbance.amplitude.setConstant(1000.0);
  s.disturbance.frequency.setConstant(0.05);
  const double h = kPi / 2.0;
  s.disturbance.phase << kPi / 3.0 + h, kPi / 4.0 + h, kPi / 6.0 + h, kPi / 3.0 + h, 0.0, kPi / 3.0;
  s.disturbance.phase2 << 0.0, h, kPi / 4.0, kPi / 10.0 + h, kPi / 3.0, h;
  s.dt = 1e-3;
  s.observer_substeps = 10;  // observer at 1e-4 s (docs/equations.md §5.2, §8.3)
  s.default_observer = "eshsmo";
  return s;
}

Scenario PoolHeadingDepth() {
  Scenario s;
  s.name = "pool-heading-depth";
  s.description = "Pool experiment E1 analogue (Fig. 13): heading 316 -> 300 deg, depth 1.86 -> 2.86 m";
  Vector6 target;
  target << 0.0, 0.0, 2.86, 0.0, 0.0, DegToRad(300.0);
  s.reference = std::make_shared<const SetpointPath>(target);
  s.eta0 << 0.0, 0.0, 1.86, 0.0, 0.0, DegToRad(316.0);
  s.t_end = 60.0;
  s.default_controller = "fstsmc";
  s.default_observer = "none";
  return s;
}

Scenario PoolStationKeeping() {
  Scenario s;
  s.name = "pool-station-keeping";
  s.description = "Pool experiment E2 analogue (Figs. 15-16): station keeping at the origin in a 0.35 m/s current";
  s.reference = std::make_shared<const SetpointPath>(Vector6::Zero());
  s.current.offset << 0.35, 0.0, 0.0, 0.0, 0.0, 0.0;
  s.eta0 << -1.0, -1.0, 0.0, 0.0, 0.0, 0.0;  // initial offset not stated: (−1 m, −1 m) (docs/equations.md §8.4)
  s.t_end = 60.0;
  s.observer_substeps = 10;
  s.default_controller = "fstsmc";
  s.default_observer = "eshsmo";
  return s;
}

// Demonstrations of the other path kinds on the paper's vehicle, at its scale (the paper's helix: R = 5 m, about
// 0.25 m/s): no current, no disturbance, FSTSMC without an observer.
Scenario DemoLine() {
  Scenario s;
  s.name = "demo-line";
  s.description = "line from (0, 0, 1) m to (10, 5, 3) m at 0.3 m/s mean, yaw toward the end (minimum-jerk)";
  LinePath::Params p;
  p.start << 0.0, 0.0, 1.0, 0.0, 0.0, 0.0;
  p.end << 10.0, 5.0, 3.0, 0.0, 0.0, std::atan2(5.0, 10.0);
  p.speed = 0.3;
  s.reference = std::make_shared<const LinePath>(p);
  s.eta0 << -0.5, 0.5, 0.5, 0.0, 0.0, DegToRad(5.0);
  s.t_end = 60.0;
  s.default_controller = "fstsmc";
  s.default_observer = "none";
  return s;
}

Scenario DemoWaypoints() {
  Scenario s;
  s.name = "demo-waypoints";
  s.description = "five waypoints at 0.3 m/s, yaw along the path (quintic segments, Catmull-Rom velocities)";
  WaypointsPath::Params p;
  const double w[5][3] = {{0.0, 0.0, 1.0}, {10.0, 0.0, 1.0}, {15.0, 5.0, 2.0}, {10.0, 10.0, 2.0}, {0.0, 10.0, 1.0}};
  for (const auto& q : w) p.waypoints.push_back((Vector6() << q[0], q[1], q[2], 0.0, 0.0, 0.0).finished());
  p.speed = 0.3;
  p.heading_from_path = true;
  s.reference = std::make_shared<const WaypointsPath>(p);
  s.eta0 << -0.5, -0.5, 0.5, 0.0, 0.0, 0.0;
  s.t_end = 130.0;
  s.default_controller = "fstsmc";
  s.default_observer = "none";
  return s;
}

Scenario DemoLawnmower() {
  Scenario s;
  s.name = "demo-lawnmower";
  s.description = "survey: 3 rows of 10 m, 3 m apart, at 2 m depth, 0.4 m/s, turns of radius 1.5 m";
  LawnmowerPath::Params p;
  p.row_length = 10.0;
  p.spacing = 3.0;
  p.rows = 3;
  p.depth = 2.0;
  p.speed = 0.4;
  p.turn_radius = 1.5;
  s.reference = std::make_shared<const LawnmowerPath>(p);
  s.eta0 << -0.5, -0.5, 1.5, 0.0, 0.0, 0.0;
  s.t_end = 110.0;
  s.default_controller = "fstsmc";
  s.default_observer = "none";
  return s;
}

// The BlueROV2 Heavy (registry vehicle "bluerov2-heavy", docs/vehicles.md), a 0.46 m × 0.58 m vehicle whose T200
// thrusters give about 1 m/s at most: paths of a few metres flown at 0.2–0.25 m/s, 0.3 m initial offsets, no
// current, no disturbance, FSTSMC without an observer. Gains for it: examples/bluerov2-heavy/gains.yaml (tuned).
Scenario BlueRovHelix() {
  Scenario s;
  s.name = "bluerov2-helix";
  s.description = "BlueROV2 Heavy: helix of radius 2 m at 0.2 m/s, descending 0.02 m/s (the paper's helix scaled)";
  Vector6 center;
  center << 0.0, 0.0, 1.0, 0.0, 0.0, 0.0;
  s.reference = std::make_shared<const HelixPath>(center, 2.0, 0.1, 0.02);
  s.eta0 << 0.3, 2.3, 0.7, 0.0, 0.0, DegToRad(10.0);
  s.t_end = 120.0;
  s.vehicle = "bluerov2-heavy";
  s.default_controller = "fstsmc";
  s.default_observer = "none";
  return s;
}

Scenario BlueRovLawnmower() {
  Scenario s;
  s.name = "bluerov2-lawnmower";
  s.description = "BlueROV2 Heavy survey: 4 rows of 6 m, 1.5 m apart, at 2 m depth, 0.25 m/s, turns of radius 0.75 m";
  LawnmowerPath::Params p;
  p.row_length = 6.0;
  p.spacing = 1.5;
  p.rows = 4;
  p.depth = 2.0;
  p.speed = 0.25;
  p.turn_radius = 0.75;
  s.reference = std::make_shared<const LawnmowerPath>(p);
  s.eta0 << -0.3, -0.3, 1.7, 0.0, 0.0, 0.0;
  s.t_end = 130.0;
  s.vehicle = "bluerov2-heavy";
  s.default_controller = "fstsmc";
  s.default_observer = "none";
  return s;
}

Scenario BlueRovWaypoints() {
  Scenario s;
  s.name = "bluerov2-waypoints";
  s.description = "BlueROV2 Heavy mission: a 4 m square with a 0.5 m depth change at 0.2 m/s, yaw along the path";
  WaypointsPath::Params p;
  const double w[5][3] = {{0.0, 0.0, 1.0}, {4.0, 0.0, 1.0}, {4.0, 4.0, 1.5}, {0.0, 4.0, 1.5}, {0.0, 0.0, 1.0}};
  for (const auto& q : w) p.waypoints.push_back((Vector6() << q[0], q[1], q[2], 0.0, 0.0, 0.0).finished());
  p.speed = 0.2;
  p.heading_from_path = true;
  s.reference = std::make_shared<const WaypointsPath>(p);
  s.eta0 << -0.3, 0.3, 0.7, 0.0, 0.0, 0.0;
  s.t_end = 90.0;
  s.vehicle = "bluerov2-heavy";
  s.default_controller = "fstsmc";
  s.default_observer = "none";
  return s;
}

}  // namespace

const std::vector<Scenario>& BuiltinScenarios() {
  static const std::vector<Scenario> kScenarios = {PaperS1(), PaperS1Noise(), PaperS2(), PoolHeadingDepth(),
                                                   PoolStationKeeping(), DemoLine(), DemoWaypoints(),
                                                   DemoLawnmower(),  BlueRovHelix(),  BlueRovLawnmower(),
                                                   BlueRovWaypoints()};
  return kScenarios;
}

const Scenario& FindBuiltinScenario(const std::string& name) {
  for (const Scenario& s : BuiltinScenarios()) {
    if (s.name == name) return s;
  }
  std::string allowed = "one of";
  for (const Scenario& s : BuiltinScenarios()) allowed += " " + s.name;
  allowed += ", or a YAML scenario file";
  throw InputError("SCENARIO", name, allowed);
}

}  // namespace uuvsmc::scenario
