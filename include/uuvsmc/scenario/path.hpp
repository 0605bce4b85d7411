/// @file
/// Reference paths: the interface the closed loop calls once per control sample, and the built-in kinds
/// (docs/scenarios.md "Reference paths"; how to add one: docs/architecture.md "Reference paths").
///
/// `scenario::ReferencePath` is an abstract class: a user derives from it, implements Evaluate (noexcept, no
/// allocation: it runs in the loop at every sample), kind() and ToYaml(), and puts a
/// `std::shared_ptr<const ReferencePath>` in `Scenario::reference`; the loop, the log, the metrics and every report
/// then use that path and nothing else. A path is immutable once built, so copies of a Scenario share it.
/// The built-in kinds validate their parameters when they are built (each constructor throws InputError naming the
/// field under the prefix it is given, e.g. "reference.waypoints[2]").
#pragma once

#include <concepts>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "uuvsmc/core/signals.hpp"
#include "uuvsmc/core/types.hpp"

namespace uuvsmc::scenario {

/// A reference path: η_d(t), η̇_d(t), η̈_d(t) (NED, m and rad) for every t ≥ 0.
class ReferencePath {
 public:
  ReferencePath() = default;
  ReferencePath(const ReferencePath&) = default;
  ReferencePath& operator=(const ReferencePath&) = default;
  ReferencePath(ReferencePath&&) = default;
  ReferencePath& operator=(ReferencePath&&) = default;
  virtual ~ReferencePath() = default;

  /// The reference at time t (s). Called once per control sample: noexcept, no allocation.
  [[nodiscard]] virtual signals::Reference Evaluate(double t) const noexcept = 0;
  /// The word of `reference.kind` ("helix", "waypoints", …; a user's own path names its own).
  [[nodiscard]] virtual std::string_view kind() const noexcept = 0;
  /// Its parameters as the YAML flow mapping of a scenario file's `reference` key, angles in rad (the file sets
  /// `angle_unit: rad`), numbers in shortest round-trip form: for the built-in kinds, loading it back builds the
  /// same path, bit for bit.
  [[nodiscard]] virtual std::string ToYaml() const = 0;
  /// The time (s) after which the path holds its last pose, or nullopt when it never ends (helix, set-point).
  [[nodiscard]] virtual std::optional<double> duration() const noexcept { return std::nullopt; }
};

/// How a Scenario holds its path: shared and immutable.
using PathPtr = std::shared_ptr<const ReferencePath>;

/// A reference path as the closed loop needs it: anything that gives η_d, η̇_d, η̈_d at time t, noexcept.
template <class P>
concept Path = requires(const P& p, double t) {
  { p.Evaluate(t) } noexcept -> std::same_as<signals::Reference>;
};
static_assert(Path<ReferencePath>);

/// kind helix: x = c_x + R sin(ωt), y = c_y + R cos(ωt), z = c_z + w t, angles = the centre's angles
/// [Paper, Eq. (54)].
class HelixPath final : public ReferencePath {
 public:
  /// @throws InputError (prefix + ".center[i]", ".radius", …) for a non-finite value, R < 0 or |θ_c| ≥ 89°.
  HelixPath(const Vector6& center, double radius, double omega, double descent_rate,
            const std::string& prefix = "reference");
  [[nodiscard]] signals::Reference Evaluate(double t) const noexcept override;
  [[nodiscard]] std::string_view kind() const noexcept override { return "helix"; }
  [[nodiscard]] std::string ToYaml() const override;

  [[nodiscard]] const Vector6& center() const noexcept { return center_; }
  [[nodiscard]] double radius() const noexcept { return radius_; }
  [[nodiscard]] double omega() const noexcept { return omega_; }
  [[nodiscard]] double descent_rate() const noexcept { return descent_rate_; }

 private:
  Vector6 center_;       ///< m, rad
  double radius_;        ///< R, m
  double omega_;         ///< ω, rad/s
  double descent_rate_;  ///< w, m/s (positive is down)
};

/// kind setpoint: η_d ≡ centre, η̇_d = η̈_d = 0.
class SetpointPath final : public ReferencePath {
 public:
  /// @throws InputError (prefix + ".center[i]") for a non-finite value or |θ| ≥ 89°.
  explicit SetpointPath(const Vector6& center, const std::string& prefix = "reference");
  [[nodiscard]] signals::Reference Evaluate(double t) const noexcept override;
  [[nodiscard]] std::string_view kind() const noexcept override { return "setpoint"; }
  [[nodiscard]] std::string ToYaml() const override;
  [[nodiscard]] const Vector6& center() const noexcept { return center_; }

 private:
  Vector6 center_;
};

/// The minimum-jerk time law s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ on τ ∈ [0, 1] (s(0) = 0, s(1) = 1, s', s'' zero at both ends)
/// and its first three derivatives with respect to τ; τ is clamped to [0, 1] (s = 0 or 1, derivatives 0 outside).
struct MinimumJerk {
  double s, ds, dds, ddds;
  [[nodiscard]] static MinimumJerk At(double tau) noexcept;
};

/// kind line: from pose `start` to pose `end` (all six entries interpolated), η_d = start + s(τ)(end − start),
/// τ = (t − t_start)/T with the minimum-jerk law s; holds `start` before t_start and `end` after t_start + T.
/// T is `duration`, or the straight-line distance |end − start|_xyz / `speed` (speed is the mean speed; the peak
/// is 1.875 × speed).
class LinePath final : public ReferencePath {
 public:
  struct Params {
    Vector6 start{Vector6::Zero()};
    Vector6 end{Vector6::Zero()};
    std::optional<double> speed;     ///< m/s, mean speed (exactly one of speed, duration)
    std::optional<double> duration;  ///< s
    double t_start{0.0};             ///< s, ≥ 0
  };
  /// @throws InputError (prefix + ".speed", ".duration", ".end", …) for a non-finite or non-positive speed or
  /// duration, both or neither given, end == start, speed with start and end at the same position, t_start < 0.
  explicit LinePath(const Params& params, const std::string& prefix = "reference");
  [[nodiscard]] signals::Reference Evaluate(double t) const noexcept override;
  [[nodiscard]] std::string_view kind() const noexcept override { return "line"; }
  [[nodiscard]] std::string ToYaml() const override;
  [[nodiscard]] std::optional<double> duration() const noexcept override { return params_.t_start + period_; }
  [[nodiscard]] double period() const noexcept { return period_; }  ///< T, s

 private:
  Params params_;
  double period_{0.0};
};

/// Quintic Hermite segments through knots (t_i, p_i, v_i, a_i), each of the six coordinates separately: the
/// polynomial on [t_i, t_{i+1}] matches position, velocity and acceleration at both ends, so η_d, η̇_d, η̈_d are
/// continuous. Holds the first knot before t_0 and the last after t_n (zero derivatives).
class QuinticSpline {
 public:
  QuinticSpline() = default;
  QuinticSpline(std::vector<double> times, std::vector<Vector6> p, std::vector<Vector6> v, std::vector<Vector6> a);
  [[nodiscard]] signals::Reference Evaluate(double t) const noexcept;
  [[nodiscard]] const std::vector<double>& times() const noexcept { return times_; }

 private:
  std::vector<double> times_;
  std::vector<Vector6> p_, v_, a_;
};

/// kind waypoints: a list of ≥ 2 poses flown through in order, with quintic (minimum-jerk) segments
/// (QuinticSpline): zero velocity and acceleration at the first and last waypoint; at an interior waypoint i the
/// velocity is the Catmull-Rom tangent (p_{i+1} − p_{i−1}) / (t_{i+1} − t_{i−1}) and the acceleration zero.
/// Times: `times` (strictly increasing, t_0 ≥ 0), or from `speed`: t_0 = 0, t_{i+1} = t_i + |p_{i+1} − p_i|_xyz /
/// speed. `heading: path`: the waypoints are positions [x, y, z] (φ = θ = 0) and the yaw at each waypoint is the
/// direction of the horizontal tangent there (the chord to the next waypoint at the first, from the previous at the
/// last; a vertical tangent keeps the previous yaw), unwrapped so that consecutive yaws differ by less than π, and
/// interpolated like the other coordinates.
class WaypointsPath final : public ReferencePath {
 public:
  struct Params {
    std::vector<Vector6> waypoints;  ///< m, rad (with heading_from_path, entries 3..5 are ignored and set to 0)
    std::optional<double> speed;     ///< m/s (exactly one of speed, times)
    std::vector<double> times;       ///< s, one per waypoint
    bool heading_from_path{false};
  };
  /// @throws InputError (prefix + ".waypoints", ".waypoints[i]", ".times[i]", ".speed") for fewer than two
  /// waypoints, a waypoint equal to the previous one (with speed: at the same position), a non-finite value,
  /// non-increasing or negative times, a non-positive speed, both or neither of speed and times.
  explicit WaypointsPath(Params params, const std::string& prefix = "reference");
  [[nodiscard]] signals::Reference Evaluate(double t) const noexcept override { return spline_.Evaluate(t); }
  [[nodiscard]] std::string_view kind() const noexcept override { return "waypoints"; }
  [[nodiscard]] std::string ToYaml() const override;
  [[nodiscard]] std::optional<double> duration() const noexcept override { return spline_.times().back(); }
  /// The time of each waypoint, s.
  [[nodiscard]] const std::vector<double>& times() const noexcept { return spline_.times(); }

 private:
  Params params_;
  QuinticSpline spline_;
};

/// kind lawnmower: `rows` straight survey rows of length `row_length` at depth `depth`, the first from `origin`
/// (x, y) along `heading`, each next one `spacing` to starboard of the previous and flown the opposite way; rows
/// are joined by U-turns of two quarter circles of radius `turn_radius` (≤ spacing / 2) and the straight
/// (spacing − 2·turn_radius) between them. Yaw along the path (unwrapped), φ = θ = 0. Each piece (row, arc,
/// straight) is flown with the minimum-jerk law over its length L in L / speed seconds, so the vehicle comes to
/// rest at every join and η_d, η̇_d, η̈_d are continuous there although the curvature jumps (speed is the mean speed
/// on each piece; the peak is 1.875 × speed). Holds the end of the last row afterwards.
class LawnmowerPath final : public ReferencePath {
 public:
  struct Params {
    double origin_x{0.0}, origin_y{0.0};  ///< m
    double heading{0.0};                  ///< rad, of the first row
    double row_length{0.0};               ///< m
    double spacing{0.0};                  ///< m, between rows
    int rows{0};
    double depth{0.0};        ///< m (z, positive down)
    double speed{0.0};        ///< m/s
    double turn_radius{0.0};  ///< m
  };
  /// @throws InputError (prefix + ".row_length", ".spacing", ".rows", ".speed", ".turn_radius", …) for a non-finite
  /// value, a non-positive length, spacing, speed or turn radius, rows < 1, a turn radius above spacing / 2.
  explicit LawnmowerPath(const Params& params, const std::string& prefix = "reference");
  [[nodiscard]] signals::Reference Evaluate(double t) const noexcept override;
  [[nodiscard]] std::string_view kind() const noexcept override { return "lawnmower"; }
  [[nodiscard]] std::string ToYaml() const override;
  [[nodiscard]] std::optional<double> duration() const noexcept override { return pieces_.back().t1; }
  /// The start time of each piece after the first (where the pieces join), s.
  [[nodiscard]] std::vector<double> join_times() const;
  /// [t_begin, t_end] of row k (0-based), s.
  [[nodiscard]] std::pair<double, double> row_times(int k) const;

 private:
  struct Piece {
    double t0, t1;            ///< s
    double length;            ///< m
    double ax, ay;            ///< line: start; arc: centre
    double ux, uy;            ///< line: unit direction
    double radius;            ///< arc radius (0 for a line)
    double angle0;            ///< arc: polar angle of the start about the centre, rad
    double turn;              ///< arc: +1 (yaw increasing) or −1
    double yaw0;              ///< yaw at the start of the piece (unwrapped), rad
  };
  Params params_;
  std::vector<Piece> pieces_;
  std::vector<int> row_piece_;  ///< index of each row's piece
};

/// kind table: rows (t, x, y, z, φ, θ, ψ) interpolated per coordinate by a natural cubic spline (S'' = 0 at the
/// first and last row), with its analytic first and second derivatives; holds the first row before its time and
/// the last row after its time (zero derivatives).
class TablePath final : public ReferencePath {
 public:
  /// @throws InputError (prefix + …) for fewer than 2 rows or non-increasing times; `source` is what ToYaml
  /// writes as `file:` (the file the rows came from) and `angle_unit` ("deg" or "rad") the unit of its angles.
  TablePath(std::vector<double> times, std::vector<Vector6> rows, std::string source = {},
            std::string angle_unit = "rad", const std::string& prefix = "reference");
  [[nodiscard]] signals::Reference Evaluate(double t) const noexcept override;
  [[nodiscard]] std::string_view kind() const noexcept override { return "table"; }
  [[nodiscard]] std::string ToYaml() const override;
  [[nodiscard]] std::optional<double> duration() const noexcept override { return times_.back(); }

 private:
  std::vector<double> times_;
  std::vector<Vector6> rows_;
  std::vector<Vector6> m_;  ///< second derivatives at the knots
  std::string source_;
  std::string angle_unit_;
};

/// A double in shortest round-trip form (as the YAML emitters write numbers).
[[nodiscard]] std::string RoundTrip(double x);
/// [a, b, …] of RoundTrip values.
[[nodiscard]] std::string RoundTripList(const double* values, int n);

}  // namespace uuvsmc::scenario
