// Reference paths (scenario/path.hpp) against independent references: η̇_d and η̈_d against central finite
// differences of η_d and η̇_d over random parameter sets (fixed seed), continuity of η_d, η̇_d, η̈_d at every join
// (t_join ± 1e-9), waypoints reached at their times, lawnmower rows against their closed form, the table's spline
// against its knots, a hand-computed 3-knot natural spline and linear data, and the YAML round trip of every kind.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <vector>

#include "run_cli.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"
#include "uuvsmc/scenario/path.hpp"
#include "uuvsmc/scenario/scenario.hpp"

namespace {

using uuvsmc::Vector6;
using uuvsmc::scenario::LawnmowerPath;
using uuvsmc::scenario::LinePath;
using uuvsmc::scenario::PathPtr;
using uuvsmc::scenario::ReferencePath;
using uuvsmc::scenario::TablePath;
using uuvsmc::scenario::WaypointsPath;
constexpr double kPi = std::numbers::pi;

double Inf(const Vector6& v) { return v.cwiseAbs().maxCoeff(); }

/// A sampled path with the times where its pieces join (the third derivative may jump there).
struct Case {
  PathPtr path;
  std::vector<double> joins;
  double end{0.0};
};

/// Central differences with h = 1e-4 at random times away from the joins: the truncation error is
/// h²/6 · |f'''| ≈ 1.7e-9 |f'''| and the rounding error ~1e-16 |f| / h, so 1e-6 (1 + |f'|) holds for the
/// moderate parameters drawn below (|f'''| ≲ 100 |f'|), while a wrong derivative is off by O(|f'|).
void CheckDerivatives(const Case& c, std::mt19937& rng) {
  const double h = 1e-4;
  std::uniform_real_distribution<double> when(-1.0, c.end + 1.0);
  int checked = 0;
  for (int k = 0; k < 400; ++k) {
    const double t = when(rng);
    bool near_join = std::fabs(t) < 2e-3 || std::fabs(t - c.end) < 2e-3;
    for (double j : c.joins) near_join = near_join || std::fabs(t - j) < 2e-3;
    if (near_join) continue;
    const auto r = c.path->Evaluate(t);
    const auto p = c.path->Evaluate(t + h);
    const auto m = c.path->Evaluate(t - h);
    const Vector6 d_fd = (p.eta_d - m.eta_d) / (2 * h);
    const Vector6 dd_fd = (p.eta_d_dot - m.eta_d_dot) / (2 * h);
    BOOST_TEST(Inf(d_fd - r.eta_d_dot) <= 1e-6 * (1.0 + Inf(r.eta_d_dot)), c.path->kind() << " t = " << t);
    BOOST_TEST(Inf(dd_fd - r.eta_d_ddot) <= 1e-6 * (1.0 + Inf(r.eta_d_ddot)), c.path->kind() << " t = " << t);
    ++checked;
  }
  BOOST_TEST(checked > 300);
}

/// η_d, η̇_d, η̈_d at t_j − 1e-9 and t_j + 1e-9 differ by at most 2e-9 times the next derivative (bounded by 1e3
/// here) plus rounding; a jump of the acceleration at cruise speed (v²/r ~ 0.01 … 10) is far above 1e-6.
void CheckJoins(const Case& c) {
  for (double tj : c.joins) {
    const auto a = c.path->Evaluate(tj - 1e-9);
    const auto b = c.path->Evaluate(tj + 1e-9);
    BOOST_TEST(Inf(a.eta_d - b.eta_d) <= 1e-6, c.path->kind() << " join " << tj);
    BOOST_TEST(Inf(a.eta_d_dot - b.eta_d_dot) <= 1e-6, c.path->kind() << " join " << tj);
    BOOST_TEST(Inf(a.eta_d_ddot - b.eta_d_ddot) <= 1e-6, c.path->kind() << " join " << tj);
  }
}

Vector6 RandomPose(std::mt19937& rng, double extent) {
  std::uniform_real_distribution<double> pos(-extent, extent);
  std::uniform_real_distribution<double> ang(-1.0, 1.0);
  Vector6 v;
  v << pos(rng), pos(rng), pos(rng), ang(rng), 0.5 * ang(rng), 3.0 * ang(rng);
  return v;
}

Case RandomLine(std::mt19937& rng) {
  LinePath::Params p;
  p.start = RandomPose(rng, 10.0);
  p.end = RandomPose(rng, 10.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (u(rng) < 0.5) {
    p.speed = 0.2 + 1.5 * u(rng);
  } else {
    p.duration = 10.0 + 30.0 * u(rng);
  }
  p.t_start = u(rng) < 0.5 ? 0.0 : 5.0 * u(rng);
  auto path = std::make_shared<const LinePath>(p);
  return {path, {p.t_start, p.t_start + path->period()}, *path->duration()};
}

WaypointsPath::Params RandomWaypointParams(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  WaypointsPath::Params p;
  const int n = 2 + static_cast<int>(6 * u(rng));
  p.heading_from_path = u(rng) < 0.5;
  for (int i = 0; i < n; ++i) {
    Vector6 w = RandomPose(rng, 10.0);
    if (p.heading_from_path) w.tail<3>().setZero();
    p.waypoints.push_back(w);
  }
  if (u(rng) < 0.5) {
    p.speed = 0.3 + u(rng);
  } else {
    double t = 3.0 * u(rng);
    for (int i = 0; i < n; ++i) {
      p.times.push_back(t);
      t += 8.0 + 20.0 * u(rng);
    }
  }
  return p;
}

Case RandomWaypoints(std::mt19937& rng) {
  auto path = std::make_shared<const WaypointsPath>(RandomWaypointParams(rng));
  const auto& times = path->times();
  return {path, std::vector<double>(times.begin(), times.end()), times.back()};
}

LawnmowerPath::Params RandomLawnmowerParams(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  LawnmowerPath::Params p;
  p.origin_x = 20.0 * u(rng) - 10.0;
  p.origin_y = 20.0 * u(rng) - 10.0;
  p.heading = 2.0 * kPi * u(rng) - kPi;
  p.row_length = 2.0 + 28.0 * u(rng);
  p.spacing = 1.0 + 9.0 * u(rng);
  p.rows = 1 + static_cast<int>(5 * u(rng));
  p.depth = 5.0 * u(rng);
  p.speed = 0.1 + 0.9 * u(rng);
  p.turn_radius = u(rng) < 0.3 ? 0.5 * p.spacing : std::max(0.5, (0.1 + 0.4 * u(rng)) * p.spacing);
  p.turn_radius = std::min(p.turn_radius, 0.5 * p.spacing);
  return p;
}

Case RandomLawnmower(std::mt19937& rng) {
  auto path = std::make_shared<const LawnmowerPath>(RandomLawnmowerParams(rng));
  return {path, path->join_times(), *path->duration()};
}

Case RandomTable(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 2 + static_cast<int>(9 * u(rng));
  std::vector<double> times;
  std::vector<Vector6> rows;
  double t = 2.0 * u(rng);
  for (int i = 0; i < n; ++i) {
    times.push_back(t);
    rows.push_back(RandomPose(rng, 3.0));
    t += 2.0 + 5.0 * u(rng);
  }
  auto path = std::make_shared<const TablePath>(times, rows);
  // The interior rows join two cubics; at the first and last row the spline meets the held pose, where η̇_d jumps
  // by design (docs/scenarios.md), so those two are not joins here.
  return {path, std::vector<double>(times.begin() + 1, times.end() - 1), times.back()};
}

}  // namespace

BOOST_AUTO_TEST_SUITE(paths)

BOOST_AUTO_TEST_CASE(derivatives_are_finite_differences_and_joins_are_continuous) {
  std::mt19937 rng(20240211);
  for (int trial = 0; trial < 12; ++trial) {
    for (Case (*make)(std::mt19937&) : {&RandomLine, &RandomWaypoints, &RandomLawnmower, &RandomTable}) {
      const Case c = make(rng);
      CheckDerivatives(c, rng);
      CheckJoins(c);
    }
  }
}

BOOST_AUTO_TEST_CASE(minimum_jerk_law_is_the_quintic_10_15_6) {
  using uuvsmc::scenario::MinimumJerk;
  for (double tau : {0.1, 0.25, 0.5, 0.8}) {
    const MinimumJerk m = MinimumJerk::At(tau);
    const double s = 10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5);
    BOOST_TEST(std::fabs(m.s - s) < 1e-15);
    BOOST_TEST(std::fabs(m.ds - (30 * tau * tau - 60 * std::pow(tau, 3) + 30 * std::pow(tau, 4))) < 1e-14);
    BOOST_TEST(std::fabs(m.dds - (60 * tau - 180 * tau * tau + 120 * std::pow(tau, 3))) < 1e-13);
  }
  BOOST_TEST(MinimumJerk::At(0.5).s == 0.5);
  BOOST_TEST(MinimumJerk::At(-1.0).s == 0.0);
  BOOST_TEST(MinimumJerk::At(2.0).s == 1.0);
  BOOST_TEST(MinimumJerk::At(2.0).ds == 0.0);
}

BOOST_AUTO_TEST_CASE(line_holds_its_ends_and_is_halfway_at_half_time) {
  LinePath::Params p;
  p.start << 1, 2, 3, 0.1, 0.2, 0.3;
  p.end << 4, 6, 3, 0.1, 0.2, 1.3;
  p.speed = 0.5;  // |Δxyz| = 5 m: T = 10 s
  const LinePath line(p);
  BOOST_TEST(line.period() == 10.0);
  BOOST_TEST((line.Evaluate(-1.0).eta_d == p.start));
  BOOST_TEST((line.Evaluate(10.0).eta_d == p.end));
  BOOST_TEST((line.Evaluate(25.0).eta_d_dot == Vector6::Zero()));
  const auto mid = line.Evaluate(5.0);
  BOOST_TEST(Inf(mid.eta_d - 0.5 * (p.start + p.end)) < 1e-14);
  // Peak speed of the minimum-jerk law: 1.875 × the mean (5 m / 10 s).
  BOOST_TEST(std::fabs(mid.eta_d_dot.head<3>().norm() - 1.875 * 0.5) < 1e-14);
}

BOOST_AUTO_TEST_CASE(waypoints_are_reached_at_their_times) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const WaypointsPath::Params p = RandomWaypointParams(rng);
    const WaypointsPath path(p);
    const auto& times = path.times();
    BOOST_TEST_REQUIRE(times.size() == p.waypoints.size());
    double t_expected = 0.0;
    for (std::size_t i = 0; i < p.waypoints.size(); ++i) {
      if (!p.speed) t_expected = p.times[i];
      if (p.speed && i > 0) t_expected += (p.waypoints[i].head<3>() - p.waypoints[i - 1].head<3>()).norm() / *p.speed;
      BOOST_TEST(std::fabs(times[i] - t_expected) <= 1e-12 * (1.0 + t_expected));
      const auto r = path.Evaluate(times[i]);
      const int n = p.heading_from_path ? 3 : 6;
      BOOST_TEST((r.eta_d.head(n) - p.waypoints[i].head(n)).cwiseAbs().maxCoeff() <= 1e-12);
      if (i == 0 || i + 1 == p.waypoints.size()) {
        BOOST_TEST(Inf(r.eta_d_dot) == 0.0);  // at rest at both ends
      } else {
        // Catmull-Rom velocity at an interior waypoint.
        const Vector6 v = (path.Evaluate(times[i + 1]).eta_d - path.Evaluate(times[i - 1]).eta_d) /
                          (times[i + 1] - times[i - 1]);
        BOOST_TEST(Inf(r.eta_d_dot - v) <= 1e-12 * (1.0 + Inf(v)));
        if (p.heading_from_path && r.eta_d_dot.head<2>().norm() > 1e-6) {
          // heading: path: the yaw is the direction of the horizontal velocity there.
          const double direction = std::atan2(r.eta_d_dot[1], r.eta_d_dot[0]);
          BOOST_TEST(std::fabs(uuvsmc::WrapAngle(r.eta_d[5] - direction)) < 1e-12);
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(lawnmower_rows_are_straight_at_the_given_depth_and_spacing) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const LawnmowerPath::Params p = RandomLawnmowerParams(rng);
    const LawnmowerPath path(p);
    const double dx = std::cos(p.heading), dy = std::sin(p.heading);
    const double nx = -dy, ny = dx;  // starboard of the first row
    // Closed form: row k from origin + k·spacing·n (+ L·d when k is odd), along ±d, in L / speed seconds.
    double t_row = 0.0;
    for (int k = 0; k < p.rows; ++k) {
      const auto [t0, t1] = path.row_times(k);
      BOOST_TEST(std::fabs(t0 - t_row) <= 1e-9 * (1.0 + t_row));
      BOOST_TEST(std::fabs((t1 - t0) - p.row_length / p.speed) <= 1e-9 * (t1 - t0));
      const double turn = (kPi * p.turn_radius + std::max(0.0, p.spacing - 2.0 * p.turn_radius)) / p.speed;
      t_row = t1 + turn;
      const double sign = k % 2 == 0 ? 1.0 : -1.0;
      const double sx = p.origin_x + k * p.spacing * nx + (k % 2 == 0 ? 0.0 : p.row_length * dx);
      const double sy = p.origin_y + k * p.spacing * ny + (k % 2 == 0 ? 0.0 : p.row_length * dy);
      const auto mid = path.Evaluate(0.5 * (t0 + t1));
      BOOST_TEST(std::fabs(mid.eta_d[0] - (sx + 0.5 * p.row_length * sign * dx)) < 1e-9);
      BOOST_TEST(std::fabs(mid.eta_d[1] - (sy + 0.5 * p.row_length * sign * dy)) < 1e-9);
      BOOST_TEST(mid.eta_d[2] == p.depth);
      BOOST_TEST(std::fabs(uuvsmc::WrapAngle(mid.eta_d[5] - p.heading - (k % 2 == 0 ? 0.0 : kPi))) < 1e-9);
      // Anywhere on the row: cross-track offset k·spacing, velocity along ±d, no roll, pitch or heave.
      for (double f : {0.1, 0.37, 0.9}) {
        const auto r = path.Evaluate(t0 + f * (t1 - t0));
        const double cross = (r.eta_d[0] - p.origin_x) * nx + (r.eta_d[1] - p.origin_y) * ny;
        BOOST_TEST(std::fabs(cross - k * p.spacing) < 1e-9);
        BOOST_TEST(std::fabs(r.eta_d_dot[0] * nx + r.eta_d_dot[1] * ny) < 1e-12);
        BOOST_TEST(r.eta_d_dot[0] * dx * sign + r.eta_d_dot[1] * dy * sign > 0.0);
        BOOST_TEST(r.eta_d_dot[2] == 0.0);
        BOOST_TEST(r.eta_d[3] == 0.0);
        BOOST_TEST(r.eta_d[4] == 0.0);
      }
    }
    // Holds the end of the last row.
    const auto end = path.Evaluate(*path.duration() + 5.0);
    BOOST_TEST(Inf(end.eta_d_dot) == 0.0);
  }
}

BOOST_AUTO_TEST_CASE(table_spline_matches_its_knots_a_hand_spline_and_linear_data) {
  // Knots (0, 0), (1, 1), (2, 0), natural: M_1 = 6 (−1 − 1) / 4 = −3, so S = 1.5 t − 0.5 t³ on [0, 1].
  std::vector<Vector6> rows(3, Vector6::Zero());
  rows[1][0] = 1.0;
  const TablePath hand({0.0, 1.0, 2.0}, rows);
  for (double t : {0.25, 0.5, 0.9}) {
    const auto r = hand.Evaluate(t);
    BOOST_TEST(std::fabs(r.eta_d[0] - (1.5 * t - 0.5 * t * t * t)) < 1e-15);
    BOOST_TEST(std::fabs(r.eta_d_dot[0] - (1.5 - 1.5 * t * t)) < 1e-15);
    BOOST_TEST(std::fabs(r.eta_d_ddot[0] - (-3.0 * t)) < 1e-15);
    // Symmetric about t = 1.
    const auto m = hand.Evaluate(2.0 - t);
    BOOST_TEST(std::fabs(m.eta_d[0] - r.eta_d[0]) < 1e-15);
    BOOST_TEST(std::fabs(m.eta_d_dot[0] + r.eta_d_dot[0]) < 1e-15);
  }
  BOOST_TEST(hand.Evaluate(1.0).eta_d_ddot[0] == -3.0);
  // Random rows: exact at the knots, held before the first and after the last.
  std::mt19937 rng(3);
  std::vector<double> knots = {0.5, 1.0, 3.0, 3.5, 8.0, 9.0};
  std::vector<Vector6> values;
  for (std::size_t i = 0; i < knots.size(); ++i) values.push_back(RandomPose(rng, 3.0));
  const TablePath table(knots, values);
  for (std::size_t i = 0; i < knots.size(); ++i) BOOST_TEST((table.Evaluate(knots[i]).eta_d == values[i]));
  BOOST_TEST((table.Evaluate(0.0).eta_d == values.front()));
  BOOST_TEST((table.Evaluate(12.0).eta_d == values.back()));
  BOOST_TEST(Inf(table.Evaluate(12.0).eta_d_dot) == 0.0);
  // Linear data a + b t is reproduced everywhere (every M_i = 0).
  std::vector<double> times = {0.0, 0.7, 2.0, 2.5, 4.0};
  std::vector<Vector6> lin;
  Vector6 a, b;
  a << 1, -2, 3, 0.1, -0.2, 0.3;
  b << 0.5, 0.25, -1, 0.01, 0.02, -0.03;
  for (double t : times) lin.push_back(a + t * b);
  const TablePath line(times, lin);
  for (double t : {0.1, 1.0, 2.2, 3.9}) {
    const auto r = line.Evaluate(t);
    BOOST_TEST(Inf(r.eta_d - (a + t * b)) < 1e-14);
    BOOST_TEST(Inf(r.eta_d_dot - b) < 1e-13);
    BOOST_TEST(Inf(r.eta_d_ddot) < 1e-12);
  }
  for (std::size_t i = 0; i < times.size(); ++i) BOOST_TEST((line.Evaluate(times[i]).eta_d == lin[i]));
  BOOST_TEST((line.Evaluate(9.0).eta_d == lin.back()));
}

BOOST_AUTO_TEST_CASE(every_kind_round_trips_through_its_yaml) {
  std::mt19937 rng(5);
  uuvsmc::test::ScratchDir dir("path_yaml");
  // A table file in degrees, read through the scenario parser, relative to the scenario's folder.
  {
    std::ofstream f(dir.path() / "rows.csv");
    f << "t,x,y,z,phi,theta,psi\n0,0,0,1,0,0,0\n2.5,1,0.5,1.5,2,-3,30\n6,3,1,2,0,0,90\n";
  }
  const auto from_file = uuvsmc::io::ParseScenarioYaml(
      "name: t\nreference: {kind: table, file: rows.csv}\n", "test", dir.path());
  const auto r = from_file.reference->Evaluate(2.5);
  BOOST_TEST(r.eta_d[5] == 30.0 * uuvsmc::DegToRad(1.0));  // as the parser converts degrees
  BOOST_TEST(r.eta_d[1] == 0.5);
  std::vector<PathPtr> paths = {from_file.reference};
  for (int i = 0; i < 5; ++i) {
    paths.push_back(RandomLine(rng).path);
    paths.push_back(RandomWaypoints(rng).path);
    paths.push_back(RandomLawnmower(rng).path);
  }
  for (const PathPtr& path : paths) {
    uuvsmc::scenario::Scenario s;
    s.name = "round-trip";
    s.reference = path;
    const std::string yaml = uuvsmc::io::ScenarioToYaml(s);
    const auto back = uuvsmc::io::ParseScenarioYaml(yaml, "round trip");
    BOOST_TEST(back.reference->kind() == path->kind());
    BOOST_TEST(back.reference->ToYaml() == path->ToYaml());
    std::uniform_real_distribution<double> when(-1.0, path->duration().value_or(100.0) + 1.0);
    for (int k = 0; k < 200; ++k) {
      const double t = when(rng);
      const auto x = path->Evaluate(t);
      const auto y = back.reference->Evaluate(t);
      BOOST_TEST((x.eta_d == y.eta_d && x.eta_d_dot == y.eta_d_dot && x.eta_d_ddot == y.eta_d_ddot), yaml);
    }
  }
}

BOOST_AUTO_TEST_CASE(every_builtin_scenario_round_trips_bit_for_bit) {
  for (const auto& s : uuvsmc::scenario::BuiltinScenarios()) {
    const auto back = uuvsmc::io::ParseScenarioYaml(uuvsmc::io::ScenarioToYaml(s), s.name);
    BOOST_TEST(back.name == s.name);
    BOOST_TEST(back.description == s.description);
    BOOST_TEST(back.reference->ToYaml() == s.reference->ToYaml());
    BOOST_TEST((back.eta0 == s.eta0 && back.v_r0 == s.v_r0 && back.noise_sigma == s.noise_sigma));
    BOOST_TEST((back.current.offset == s.current.offset && back.current.amplitude == s.current.amplitude &&
                back.current.frequency == s.current.frequency && back.current.phase == s.current.phase &&
                back.current.phase2 == s.current.phase2 && back.current.product == s.current.product));
    BOOST_TEST((back.disturbance.offset == s.disturbance.offset &&
                back.disturbance.amplitude == s.disturbance.amplitude &&
                back.disturbance.frequency == s.disturbance.frequency &&
                back.disturbance.phase == s.disturbance.phase && back.disturbance.phase2 == s.disturbance.phase2 &&
                back.disturbance.product == s.disturbance.product));
    BOOST_TEST((back.t_end == s.t_end && back.dt == s.dt && back.observer_substeps == s.observer_substeps));
    BOOST_TEST((back.default_controller == s.default_controller && back.default_observer == s.default_observer));
    for (double t = -1.0; t < s.t_end + 5.0; t += 0.731) {
      const auto x = s.reference->Evaluate(t);
      const auto y = back.reference->Evaluate(t);
      BOOST_TEST((x.eta_d == y.eta_d && x.eta_d_dot == y.eta_d_dot && x.eta_d_ddot == y.eta_d_ddot), s.name);
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_parameters_name_their_field) {
  auto message = [](const std::string& reference) {
    try {
      (void)uuvsmc::io::ParseScenarioYaml("name: bad\nreference: " + reference + "\n", "test");
    } catch (const uuvsmc::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  const std::pair<const char*, const char*> cases[] = {
      {"{kind: waypoints, waypoints: [[0, 0, 0, 0, 0, 0]], speed: 1}",
       "reference.waypoints = a list of 1: a list of at least 2 waypoints"},
      {"{kind: waypoints, waypoints: [[0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0]], speed: 1}",
       "reference.waypoints[2] = [1, 0, 0, 0, 0, 0]: a waypoint different from the previous one (waypoint 1)"},
      {"{kind: waypoints, waypoints: [[0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0]], speed: 0}",
       "reference.speed = 0: a number > 0 (m/s)"},
      {"{kind: waypoints, waypoints: [[0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0]], times: [0, 0]}",
       "reference.times[1] = 0: a time greater than the previous waypoint's (0 s)"},
      {"{kind: waypoints, waypoints: [[0, 0, 0], [1, 0, .nan]], speed: 1, heading: path}",
       "reference.waypoints[1][2] = .nan: a finite number"},
      {"{kind: line, start: [0, 0, 0, 0, 0, 0], end: [1, 0, 0, 0, 0, 0], speed: -1}",
       "reference.speed = -1: a number > 0 (m/s)"},
      {"{kind: line, start: [0, 0, 0, 0, 0, 0], end: [0, 0, 0, 0, 0, 0], duration: 3}",
       "reference.end = [0, 0, 0, 0, 0, 0]: a pose different from start"},
      {"{kind: line, start: [0, 0, 0, 0, 0, 0], end: [1, 0, 0, 0, 0, 0], radius: 3}",
       "reference.radius = (unknown key): one of duration, end, kind, speed, start, t_start"},
      {"{kind: lawnmower, row_length: 10, spacing: 3, rows: 2, depth: 1, speed: 0.5, turn_radius: 1.6}",
       "reference.turn_radius = 1.6: a radius of at most spacing / 2 = 1.5 m"},
      {"{kind: lawnmower, row_length: 10, spacing: 3, rows: 2.5, depth: 1, speed: 0.5, turn_radius: 1}",
       "reference.rows = 2.5: an integer in [1, 10000]"},
      {"{kind: lawnmower, row_length: 10, spacing: 3, rows: 2, speed: 0.5, turn_radius: 1}",
       "reference.depth = (missing): the depth of the rows (m, positive down)"},
      {"{kind: setpoint, center: [0, 0, 0, 0, 0, 0], radius: 0}",
       "reference.radius = (unknown key): one of center, kind"},
  };
  for (const auto& [reference, expected] : cases) BOOST_TEST(message(reference) == expected, reference);
}

BOOST_AUTO_TEST_SUITE_END()
