#include "uuvsmc/model/thrusters.hpp"

#include <cmath>
#include <cstddef>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"

namespace uuvsmc::model {
namespace {

// |‖d‖ − 1| accepted for a thrust direction: round-off of cos/sin of a YAML angle is ~1e-16, a typo is ≫ 1e-9.
constexpr double kUnitTolerance = 1e-9;
// Singular values of B below this fraction of the largest count as zero when computing its rank. A B with
// σ_min/σ_max < 1e-10 would make B⁺ amplify commands by > 1e10: useless for allocation even if formally full rank.
constexpr double kRankTolerance = 1e-10;

std::string ThrusterField(int i, const char* member) {
  return "thrusters[" + std::to_string(i) + "]." + member;
}

}  // namespace

ThrusterLayout::ThrusterLayout(const std::array<Thruster, kThrusters>& thrusters, double max_thrust)
    : thrusters_(thrusters), max_thrust_(max_thrust) {
  if (!std::isfinite(max_thrust) || max_thrust <= 0.0) {
    throw InputError("thrusters.max_thrust", FormatValue(max_thrust), "a positive finite thrust (N)");
  }
  for (int i = 0; i < kThrusters; ++i) {
    const Thruster& t = thrusters_[static_cast<std::size_t>(i)];
    if (!t.position.allFinite()) {
      for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(t.position[k])) {
          throw InputError(ThrusterField(i, "position"), FormatValue(t.position[k]), "finite (m)");
        }
      }
    }
    const double norm = t.direction.norm();
    if (!std::isfinite(norm) || std::fabs(norm - 1.0) > kUnitTolerance) {
      throw InputError(ThrusterField(i, "direction"), "norm " + FormatValue(norm), "a finite unit vector");
    }
    // b_i = [d_i; r_i × d_i]   [Paper, Eq. (10)], docs/equations.md §4.1
    b_.col(i).head<3>() = t.direction;
    b_.col(i).tail<3>() = t.position.cross(t.direction);
  }
  const Eigen::JacobiSVD<Matrix6x8> svd(b_);
  const auto& sigma = svd.singularValues();  // descending
  int rank = 0;
  for (int k = 0; k < kDof; ++k) {
    if (sigma[k] > kRankTolerance * sigma[0]) ++rank;
  }
  if (rank < kDof) {
    throw InputError("thrusters.configuration", "rank " + std::to_string(rank),
                     "rank 6: the thrusters must span all six DOFs");
  }
  // B⁺ = Bᵀ (B Bᵀ)⁻¹   docs/equations.md §4.4; (B Bᵀ)⁻¹ B via Cholesky, B Bᵀ ≻ 0 since rank B = 6.
  const Matrix6 bbt = b_ * b_.transpose();
  b_pinv_ = bbt.llt().solve(b_).transpose();
}

ThrusterLayout ThrusterLayout::Paper() {
  // [Paper, Table 1] positions (m) and installation angles; directions by the convention of docs/equations.md §4.1:
  // horizontal d = [cos α, sin α, 0], vertical d = [0, sin γ, cos γ]; a positive angle turns toward starboard.
  struct Row {
    double x, y, z, angle_deg;
    bool vertical;
  };
  constexpr Row kTable[kThrusters] = {
      {1.250, -0.960, -0.185, 35.0, false},   {1.250, 0.960, -0.185, -35.0, false},
      {-1.250, -0.960, -0.185, 145.0, false}, {-1.250, 0.960, -0.185, 215.0, false},
      {0.925, -0.678, -0.875, 10.0, true},    {0.925, 0.678, -0.875, -10.0, true},
      {-0.925, -0.678, -0.875, 10.0, true},   {-0.925, 0.678, -0.875, -10.0, true},
  };
  constexpr double kMaxThrust = 3600.0;  // N   [Paper, Sec. 5.1]
  std::array<Thruster, kThrusters> thrusters;
  for (std::size_t i = 0; i < thrusters.size(); ++i) {
    const Row& row = kTable[i];
    const double a = DegToRad(row.angle_deg);
    thrusters[i].position = Vector3(row.x, row.y, row.z);
    thrusters[i].direction = row.vertical ? Vector3(0.0, std::sin(a), std::cos(a))
                                          : Vector3(std::cos(a), std::sin(a), 0.0);
  }
  return ThrusterLayout(thrusters, kMaxThrust);
}

Allocation Allocate(const ThrusterLayout& layout, const Vector6& tau_command) noexcept {
  Allocation out;
  const double limit = layout.max_thrust();
  out.u_command.noalias() = layout.pseudo_inverse() * tau_command;  // u = B⁺ τ   docs/equations.md §4.4
  for (int i = 0; i < kThrusters; ++i) {
    const double ui = out.u_command[i];
    // sat_{u_max}(u_i)   [Paper, Sec. 5.1]; a NaN command passes through as NaN for the caller to detect.
    if (ui > limit) {
      out.u[i] = limit;
      out.saturated_mask = static_cast<std::uint8_t>(out.saturated_mask | (1U << i));
    } else if (ui < -limit) {
      out.u[i] = -limit;
      out.saturated_mask = static_cast<std::uint8_t>(out.saturated_mask | (1U << i));
    } else {
      out.u[i] = ui;
    }
  }
  out.tau_applied.noalias() = layout.configuration() * out.u;  // τ = B u   [Paper, Eq. (10)]
  return out;
}

}  // namespace uuvsmc::model
