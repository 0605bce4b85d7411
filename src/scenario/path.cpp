#include "uuvsmc/scenario/path.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/scenario/limits.hpp"

namespace uuvsmc::scenario {
namespace {

constexpr double kPi = std::numbers::pi;

void RequireFinite(const std::string& field, double value) {
  if (!std::isfinite(value)) throw InputError(field, FormatValue(value), "a finite number");
}

void RequireFinitePose(const std::string& field, const Vector6& v) {
  for (int i = 0; i < 6; ++i) RequireFinite(field + "[" + std::to_string(i) + "]", v[i]);
  if (std::fabs(v[4]) >= DegToRad(limits::kMaxPitchDeg)) {
    throw InputError(field + "[4]", FormatValue(v[4]),
                     "a pitch with |theta| < 89 deg (ZYX Euler angles are singular at +-90 deg)");
  }
}

void RequirePositive(const std::string& field, double value, const char* unit) {
  RequireFinite(field, value);
  if (!(value > 0.0)) throw InputError(field, FormatValue(value), std::string("a number > 0 (") + unit + ")");
}

std::string PoseYaml(const Vector6& v) { return RoundTripList(v.data(), 6); }

}  // namespace

std::string RoundTrip(double x) { return fmt::format("{}", x); }

std::string RoundTripList(const double* values, int n) {
  std::string out = "[";
  for (int i = 0; i < n; ++i) out += (i == 0 ? "" : ", ") + RoundTrip(values[i]);
  return out + "]";
}

// ---------------------------------------------------------------------------------------------------------------
// helix, setpoint

HelixPath::HelixPath(const Vector6& center, double radius, double omega, double descent_rate,
                     const std::string& prefix)
    : center_(center), radius_(radius), omega_(omega), descent_rate_(descent_rate) {
  RequireFinitePose(prefix + ".center", center_);
  RequireFinite(prefix + ".radius", radius_);
  RequireFinite(prefix + ".omega", omega_);
  RequireFinite(prefix + ".descent_rate", descent_rate_);
  if (radius_ < 0.0) throw InputError(prefix + ".radius", FormatValue(radius_), "a number >= 0");
}

signals::Reference HelixPath::Evaluate(double t) const noexcept {
  signals::Reference ref;
  ref.eta_d = center_;
  // [Paper, Eq. (54)]: x_d = R sin(ωt), y_d = R cos(ωt), z_d = w t (plus the centre).
  const double s = std::sin(omega_ * t);
  const double c = std::cos(omega_ * t);
  ref.eta_d[0] += radius_ * s;
  ref.eta_d[1] += radius_ * c;
  ref.eta_d[2] += descent_rate_ * t;
  ref.eta_d_dot[0] = radius_ * omega_ * c;
  ref.eta_d_dot[1] = -radius_ * omega_ * s;
  ref.eta_d_dot[2] = descent_rate_;
  ref.eta_d_ddot[0] = -radius_ * omega_ * omega_ * s;
  ref.eta_d_ddot[1] = -radius_ * omega_ * omega_ * c;
  return ref;
}

std::string HelixPath::ToYaml() const {
  return fmt::format("{{kind: helix, center: {}, radius: {}, omega: {}, descent_rate: {}}}", PoseYaml(center_),
                     RoundTrip(radius_), RoundTrip(omega_), RoundTrip(descent_rate_));
}

SetpointPath::SetpointPath(const Vector6& center, const std::string& prefix) : center_(center) {
  RequireFinitePose(prefix + ".center", center_);
}

signals::Reference SetpointPath::Evaluate(double /*t*/) const noexcept {
  signals::Reference ref;
  ref.eta_d = center_;
  return ref;
}

std::string SetpointPath::ToYaml() const { return fmt::format("{{kind: setpoint, center: {}}}", PoseYaml(center_)); }

// ---------------------------------------------------------------------------------------------------------------
// line

MinimumJerk MinimumJerk::At(double tau) noexcept {
  if (!(tau > 0.0)) return {0.0, 0.0, 0.0, 0.0};
  if (tau >= 1.0) return {1.0, 0.0, 0.0, 0.0};
  const double u = 1.0 - tau;
  return {tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau), 30.0 * tau * tau * u * u,
          60.0 * tau * u * (1.0 - 2.0 * tau), 60.0 * (1.0 - 6.0 * tau + 6.0 * tau * tau)};
}

LinePath::LinePath(const Params& params, const std::string& prefix) : params_(params) {
  RequireFinitePose(prefix + ".start", params_.start);
  RequireFinitePose(prefix + ".end", params_.end);
  RequireFinite(prefix + ".t_start", params_.t_start);
  if (params_.t_start < 0.0) throw InputError(prefix + ".t_start", FormatValue(params_.t_start), "a time >= 0 s");
  if (params_.speed.has_value() == params_.duration.has_value()) {
    throw InputError(prefix + (params_.speed ? ".duration" : ".speed"),
                     params_.speed ? "(given with speed)" : "(missing)", "exactly one of speed (m/s) and duration (s)");
  }
  if (params_.end == params_.start) {
    throw InputError(prefix + ".end", PoseYaml(params_.end), "a pose different from start");
  }
  if (params_.duration) {
    RequirePositive(prefix + ".duration", *params_.duration, "s");
    period_ = *params_.duration;
  } else {
    RequirePositive(prefix + ".speed", *params_.speed, "m/s");
    const double distance = (params_.end.head<3>() - params_.start.head<3>()).norm();
    if (!(distance > 0.0)) {
      throw InputError(prefix + ".end", PoseYaml(params_.end),
                       "a position different from start's when speed is given (use duration for a turn on the spot)");
    }
    period_ = distance / *params_.speed;
  }
  if (!std::isfinite(period_)) throw InputError(prefix + ".speed", FormatValue(*params_.speed), "a larger speed");
}

signals::Reference LinePath::Evaluate(double t) const noexcept {
  signals::Reference ref;
  const double tau = (t - params_.t_start) / period_;
  if (tau >= 1.0) {
    ref.eta_d = params_.end;
    return ref;
  }
  const MinimumJerk mj = MinimumJerk::At(tau);
  const Vector6 delta = params_.end - params_.start;
  ref.eta_d = params_.start + mj.s * delta;
  ref.eta_d_dot = (mj.ds / period_) * delta;
  ref.eta_d_ddot = (mj.dds / (period_ * period_)) * delta;
  return ref;
}

std::string LinePath::ToYaml() const {
  std::string out = fmt::format("{{kind: line, start: {}, end: {}", PoseYaml(params_.start), PoseYaml(params_.end));
  if (params_.speed) out += ", speed: " + RoundTrip(*params_.speed);
  if (params_.duration) out += ", duration: " + RoundTrip(*params_.duration);
  if (params_.t_start != 0.0) out += ", t_start: " + RoundTrip(params_.t_start);
  return out + "}";
}

// ---------------------------------------------------------------------------------------------------------------
// quintic segments, waypoints

QuinticSpline::QuinticSpline(std::vector<double> times, std::vector<Vector6> p, std::vector<Vector6> v,
                             std::vector<Vector6> a)
    : times_(std::move(times)), p_(std::move(p)), v_(std::move(v)), a_(std::move(a)) {}

signals::Reference QuinticSpline::Evaluate(double t) const noexcept {
  signals::Reference ref;
  if (!(t > times_.front())) {
    ref.eta_d = p_.front();
    return ref;
  }
  if (t >= times_.back()) {
    ref.eta_d = p_.back();
    return ref;
  }
  // The segment [t_i, t_{i+1}) holding t.
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const auto i = static_cast<std::size_t>(it - times_.begin()) - 1;
  const double h = times_[i + 1] - times_[i];
  const double tau = (t - times_[i]) / h;
  // Hermite quintic in τ: p(0) = p0, p'(0) = v0 h, p''(0) = a0 h², and the same at τ = 1.
  const Vector6 dp = p_[i + 1] - p_[i];
  const Vector6 v0 = v_[i] * h;
  const Vector6 v1 = v_[i + 1] * h;
  const Vector6 a0 = a_[i] * (h * h);
  const Vector6 a1 = a_[i + 1] * (h * h);
  const Vector6 c3 = 10.0 * dp - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1;
  const Vector6 c4 = -15.0 * dp + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1;
  const Vector6 c5 = 6.0 * dp - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1;
  const double t2 = tau * tau;
  const double t3 = t2 * tau;
  ref.eta_d = p_[i] + tau * v0 + (0.5 * t2) * a0 + t3 * c3 + (t3 * tau) * c4 + (t3 * t2) * c5;
  ref.eta_d_dot = (v0 + tau * a0 + (3.0 * t2) * c3 + (4.0 * t3) * c4 + (5.0 * t3 * tau) * c5) / h;
  ref.eta_d_ddot = (a0 + (6.0 * tau) * c3 + (12.0 * t2) * c4 + (20.0 * t3) * c5) / (h * h);
  return ref;
}

WaypointsPath::WaypointsPath(Params params, const std::string& prefix) : params_(std::move(params)) {
  const std::vector<Vector6>& w = params_.waypoints;
  const std::string wp = prefix + ".waypoints";
  if (w.size() < 2) throw InputError(wp, "a list of " + std::to_string(w.size()), "a list of at least 2 waypoints");
  for (std::size_t i = 0; i < w.size(); ++i) {
    RequireFinitePose(wp + "[" + std::to_string(i) + "]", w[i]);
    if (params_.heading_from_path && w[i].tail<3>() != Eigen::Vector3d::Zero()) {
      throw InputError(wp + "[" + std::to_string(i) + "]", PoseYaml(w[i]),
                       "a position [x, y, z] when heading is path (roll and pitch 0, yaw along the path)");
    }
  }
  for (std::size_t i = 1; i < w.size(); ++i) {
    if (w[i] == w[i - 1]) {
      throw InputError(wp + "[" + std::to_string(i) + "]", PoseYaml(w[i]),
                       "a waypoint different from the previous one (waypoint " + std::to_string(i - 1) + ")");
    }
  }
  std::vector<double> t(w.size(), 0.0);
  if (params_.speed.has_value() == !params_.times.empty()) {
    throw InputError(prefix + (params_.speed ? ".times" : ".speed"), params_.speed ? "(given with speed)" : "(missing)",
                     "exactly one of speed (m/s) and times (s, one per waypoint)");
  }
  if (params_.speed) {
    RequirePositive(prefix + ".speed", *params_.speed, "m/s");
    for (std::size_t i = 1; i < w.size(); ++i) {
      const double distance = (w[i].head<3>() - w[i - 1].head<3>()).norm();
      if (!(distance > 0.0)) {
        throw InputError(wp + "[" + std::to_string(i) + "]", PoseYaml(w[i]),
                         "a position different from the previous waypoint's when speed is given (use times for a "
                         "turn on the spot)");
      }
      t[i] = t[i - 1] + distance / *params_.speed;
      if (!std::isfinite(t[i])) throw InputError(prefix + ".speed", FormatValue(*params_.speed), "a larger speed");
    }
  } else {
    if (params_.times.size() != w.size()) {
      throw InputError(prefix + ".times", "a list of " + std::to_string(params_.times.size()),
                       "one time per waypoint (" + std::to_string(w.size()) + ")");
    }
    for (std::size_t i = 0; i < w.size(); ++i) {
      const std::string f = prefix + ".times[" + std::to_string(i) + "]";
      RequireFinite(f, params_.times[i]);
      if (i == 0 && params_.times[0] < 0.0) throw InputError(f, FormatValue(params_.times[0]), "a time >= 0 s");
      if (i > 0 && !(params_.times[i] > params_.times[i - 1])) {
        throw InputError(f, FormatValue(params_.times[i]),
                         "a time greater than the previous waypoint's (" + FormatValue(params_.times[i - 1]) + " s)");
      }
      t[i] = params_.times[i];
    }
  }
  std::vector<Vector6> p = w;
  if (params_.heading_from_path) {
    // Yaw at each waypoint: the direction of the horizontal tangent (the chord at the ends), unwrapped; a waypoint
    // with a vertical tangent keeps the previous yaw (those before the first horizontal tangent take its yaw).
    std::vector<std::optional<double>> direction(w.size());
    for (std::size_t i = 0; i < w.size(); ++i) {
      const std::size_t a = i == 0 ? 0 : i - 1;
      const std::size_t b = i + 1 == w.size() ? i : i + 1;
      const double dx = w[b][0] - w[a][0];
      const double dy = w[b][1] - w[a][1];
      if (std::hypot(dx, dy) > 1e-9) direction[i] = std::atan2(dy, dx);
    }
    const auto first = std::find_if(direction.begin(), direction.end(), [](const auto& d) { return d.has_value(); });
    double yaw = first == direction.end() ? 0.0 : **first;
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (direction[i]) yaw += WrapAngle(*direction[i] - yaw);
      p[i][5] = yaw;
    }
  }
  std::vector<Vector6> v(w.size(), Vector6::Zero());
  std::vector<Vector6> acc(w.size(), Vector6::Zero());
  for (std::size_t i = 1; i + 1 < w.size(); ++i) v[i] = (p[i + 1] - p[i - 1]) / (t[i + 1] - t[i - 1]);
  spline_ = QuinticSpline(std::move(t), std::move(p), std::move(v), std::move(acc));
}

std::string WaypointsPath::ToYaml() const {
  std::string out = "{kind: waypoints, waypoints: [";
  for (std::size_t i = 0; i < params_.waypoints.size(); ++i) {
    out += (i == 0 ? "" : ", ") + RoundTripList(params_.waypoints[i].data(), params_.heading_from_path ? 3 : 6);
  }
  out += "]";
  if (params_.speed) out += ", speed: " + RoundTrip(*params_.speed);
  if (!params_.times.empty()) {
    out += ", times: " + RoundTripList(params_.times.data(), static_cast<int>(params_.times.size()));
  }
  if (params_.heading_from_path) out += ", heading: path";
  return out + "}";
}

// ---------------------------------------------------------------------------------------------------------------
// lawnmower

LawnmowerPath::LawnmowerPath(const Params& params, const std::string& prefix) : params_(params) {
  const Params& q = params_;
  RequireFinite(prefix + ".origin[0]", q.origin_x);
  RequireFinite(prefix + ".origin[1]", q.origin_y);
  RequireFinite(prefix + ".heading", q.heading);
  RequireFinite(prefix + ".depth", q.depth);
  RequirePositive(prefix + ".row_length", q.row_length, "m");
  RequirePositive(prefix + ".spacing", q.spacing, "m");
  RequirePositive(prefix + ".speed", q.speed, "m/s");
  RequirePositive(prefix + ".turn_radius", q.turn_radius, "m");
  if (q.rows < 1 || q.rows > 10000) {
    throw InputError(prefix + ".rows", std::to_string(q.rows), "an integer in [1, 10000]");
  }
  if (q.turn_radius > 0.5 * q.spacing) {
    throw InputError(prefix + ".turn_radius", FormatValue(q.turn_radius),
                     "a radius of at most spacing / 2 = " + FormatValue(0.5 * q.spacing) + " m");
  }
  const double dx = std::cos(q.heading);
  const double dy = std::sin(q.heading);
  const double nx = -dy;  // starboard of the first row: the heading turned by +90 deg
  const double ny = dx;
  const double r = q.turn_radius;
  double t = 0.0;
  double yaw = q.heading;
  auto add_line = [&](double ax, double ay, double ux, double uy, double length) {
    const double duration = length / q.speed;
    pieces_.push_back(Piece{t, t + duration, length, ax, ay, ux, uy, 0.0, 0.0, 0.0, yaw});
    t += duration;
  };
  auto add_arc = [&](double cx, double cy, double angle0, double turn) {
    const double length = r * kPi / 2.0;
    const double duration = length / q.speed;
    pieces_.push_back(Piece{t, t + duration, length, cx, cy, 0.0, 0.0, r, angle0, turn, yaw});
    t += duration;
    yaw += turn * kPi / 2.0;
  };
  for (int k = 0; k < q.rows; ++k) {
    const double along = (k % 2 == 0) ? 1.0 : -1.0;
    const double sx = q.origin_x + k * q.spacing * nx + (k % 2 == 0 ? 0.0 : q.row_length * dx);
    const double sy = q.origin_y + k * q.spacing * ny + (k % 2 == 0 ? 0.0 : q.row_length * dy);
    row_piece_.push_back(static_cast<int>(pieces_.size()));
    add_line(sx, sy, along * dx, along * dy, q.row_length);
    if (k + 1 == q.rows) break;
    // U-turn toward starboard of the first row: quarter circle, straight, quarter circle.
    const double ex = sx + q.row_length * along * dx;
    const double ey = sy + q.row_length * along * dy;
    const double turn = along;  // yaw increases after an even row, decreases after an odd one
    add_arc(ex + r * nx, ey + r * ny, std::atan2(-ny, -nx), turn);
    const double straight = q.spacing - 2.0 * r;
    if (straight > 1e-9 * q.spacing) {
      add_line(ex + r * nx + r * along * dx, ey + r * ny + r * along * dy, nx, ny, straight);
    }
    add_arc(ex + (q.spacing - r) * nx, ey + (q.spacing - r) * ny, std::atan2(along * dy, along * dx), turn);
  }
}

signals::Reference LawnmowerPath::Evaluate(double t) const noexcept {
  signals::Reference ref;
  // The piece holding t: the last one that starts at or before t (the first before the start).
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t, [](double x, const Piece& p) { return x < p.t0; });
  const Piece& p = it == pieces_.begin() ? pieces_.front() : *(it - 1);
  const double period = p.t1 - p.t0;
  const MinimumJerk mj = MinimumJerk::At((t - p.t0) / period);
  const double sigma = p.length * mj.s;
  const double sigma_dot = p.length * mj.ds / period;
  const double sigma_ddot = p.length * mj.dds / (period * period);
  ref.eta_d[2] = params_.depth;
  if (p.radius == 0.0) {
    ref.eta_d[0] = p.ax + sigma * p.ux;
    ref.eta_d[1] = p.ay + sigma * p.uy;
    ref.eta_d_dot[0] = sigma_dot * p.ux;
    ref.eta_d_dot[1] = sigma_dot * p.uy;
    ref.eta_d_ddot[0] = sigma_ddot * p.ux;
    ref.eta_d_ddot[1] = sigma_ddot * p.uy;
    ref.eta_d[5] = p.yaw0;
    return ref;
  }
  const double alpha = p.angle0 + p.turn * sigma / p.radius;
  const double alpha_dot = p.turn * sigma_dot / p.radius;
  const double alpha_ddot = p.turn * sigma_ddot / p.radius;
  const double c = std::cos(alpha);
  const double s = std::sin(alpha);
  ref.eta_d[0] = p.ax + p.radius * c;
  ref.eta_d[1] = p.ay + p.radius * s;
  ref.eta_d_dot[0] = -p.radius * s * alpha_dot;
  ref.eta_d_dot[1] = p.radius * c * alpha_dot;
  ref.eta_d_ddot[0] = -p.radius * (c * alpha_dot * alpha_dot + s * alpha_ddot);
  ref.eta_d_ddot[1] = p.radius * (-s * alpha_dot * alpha_dot + c * alpha_ddot);
  ref.eta_d[5] = p.yaw0 + p.turn * sigma / p.radius;
  ref.eta_d_dot[5] = alpha_dot;
  ref.eta_d_ddot[5] = alpha_ddot;
  return ref;
}

std::vector<double> LawnmowerPath::join_times() const {
  std::vector<double> out;
  for (std::size_t i = 1; i < pieces_.size(); ++i) out.push_back(pieces_[i].t0);
  return out;
}

std::pair<double, double> LawnmowerPath::row_times(int k) const {
  const Piece& p = pieces_.at(static_cast<std::size_t>(row_piece_.at(static_cast<std::size_t>(k))));
  return {p.t0, p.t1};
}

std::string LawnmowerPath::ToYaml() const {
  const Params& q = params_;
  return fmt::format(
      "{{kind: lawnmower, origin: [{}, {}], heading: {}, row_length: {}, spacing: {}, rows: {}, depth: {}, speed: {}, "
      "turn_radius: {}}}",
      RoundTrip(q.origin_x), RoundTrip(q.origin_y), RoundTrip(q.heading), RoundTrip(q.row_length),
      RoundTrip(q.spacing), q.rows, RoundTrip(q.depth), RoundTrip(q.speed), RoundTrip(q.turn_radius));
}

// ---------------------------------------------------------------------------------------------------------------
// table

TablePath::TablePath(std::vector<double> times, std::vector<Vector6> rows, std::string source,
                     std::string angle_unit, const std::string& prefix)
    : times_(std::move(times)), rows_(std::move(rows)), source_(std::move(source)), angle_unit_(std::move(angle_unit)) {
  if (times_.size() != rows_.size() || times_.size() < 2) {
    throw InputError(prefix + ".file", std::to_string(times_.size()) + " rows", "a table of at least 2 rows");
  }
  for (std::size_t i = 0; i < times_.size(); ++i) {
    const std::string f = prefix + ".file row " + std::to_string(i + 1);
    RequireFinite(f + " t", times_[i]);
    RequireFinitePose(f, rows_[i]);
    if (i > 0 && !(times_[i] > times_[i - 1])) {
      throw InputError(f + " t", FormatValue(times_[i]),
                       "a time greater than the previous row's (" + FormatValue(times_[i - 1]) + " s)");
    }
  }
  // Natural cubic spline: h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (Δ_i − Δ_{i-1}), M_0 = M_n = 0,
  // solved by the Thomas algorithm.
  const std::size_t n = times_.size() - 1;
  m_.assign(n + 1, Vector6::Zero());
  if (n >= 2) {
    std::vector<double> diag(n + 1, 0.0);
    std::vector<double> upper(n + 1, 0.0);
    std::vector<Vector6> rhs(n + 1, Vector6::Zero());
    for (std::size_t i = 1; i < n; ++i) {
      const double h0 = times_[i] - times_[i - 1];
      const double h1 = times_[i + 1] - times_[i];
      diag[i] = 2.0 * (h0 + h1);
      upper[i] = h1;
      rhs[i] = 6.0 * ((rows_[i + 1] - rows_[i]) / h1 - (rows_[i] - rows_[i - 1]) / h0);
      if (i > 1) {
        const double factor = h0 / diag[i - 1];
        diag[i] -= factor * upper[i - 1];
        rhs[i] -= factor * rhs[i - 1];
      }
    }
    for (std::size_t i = n - 1; i >= 1; --i) {
      m_[i] = (rhs[i] - upper[i] * m_[i + 1]) / diag[i];
      if (i == 1) break;
    }
  }
}

signals::Reference TablePath::Evaluate(double t) const noexcept {
  signals::Reference ref;
  if (!(t > times_.front())) {
    ref.eta_d = rows_.front();
    return ref;
  }
  if (t >= times_.back()) {
    ref.eta_d = rows_.back();
    return ref;
  }
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const auto i = static_cast<std::size_t>(it - times_.begin()) - 1;
  const double h = times_[i + 1] - times_[i];
  const double d = t - times_[i];
  // S = y_i + b d + c d² + e d³ on [t_i, t_{i+1}): exact at the knot.
  const Vector6 b = (rows_[i + 1] - rows_[i]) / h - (h / 6.0) * (2.0 * m_[i] + m_[i + 1]);
  const Vector6 c = 0.5 * m_[i];
  const Vector6 e = (m_[i + 1] - m_[i]) / (6.0 * h);
  ref.eta_d = rows_[i] + d * b + (d * d) * c + (d * d * d) * e;
  ref.eta_d_dot = b + (2.0 * d) * c + (3.0 * d * d) * e;
  ref.eta_d_ddot = 2.0 * c + (6.0 * d) * e;
  return ref;
}

std::string TablePath::ToYaml() const {
  std::string quoted = "\"";
  for (const char ch : source_) {
    if (ch == '"' || ch == '\\') quoted += '\\';
    quoted += ch;
  }
  quoted += "\"";
  return fmt::format("{{kind: table, file: {}, angle_unit: {}}}", quoted, angle_unit_);
}

}  // namespace uuvsmc::scenario
