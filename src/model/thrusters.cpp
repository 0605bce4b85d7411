#include "uuvsmc/model/thrusters.hpp"

#include <cmath>
#include <cstddef>
#include <iterator>
#include <string>
#include <utility>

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
// Singular values of B below this fraction of the largest count as zero when computing its range. A B with
// σ_min/σ_max < 1e-10 would make B⁺ amplify commands by > 1e10: useless for allocation even if formally full rank.
constexpr double kRankTolerance = 1e-10;
// A DOF k cannot be moved when the least-squares residual ‖e_k − P e_k‖ (P the projector onto range B) exceeds
// this. When rank B < 6 the squared residuals of the six DOFs sum to 6 − rank ≥ 1, so at least one is ≥ 1/√6.
constexpr double kRangeTolerance = 1e-6;
// The DOF names of the error message, in the order of τ.
constexpr const char* kDofWords[kDof] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

std::string ThrusterField(int i, const char* member) {
  return "thrusters[" + std::to_string(i) + "]." + member;
}

void CheckThruster(int i, const Thruster& t) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(t.position[k])) {
      throw InputError(ThrusterField(i, "position"), FormatValue(t.position[k]), "finite (m)");
    }
  }
  const double norm = t.direction.norm();
  if (!std::isfinite(norm) || std::fabs(norm - 1.0) > kUnitTolerance) {
    throw InputError(ThrusterField(i, "direction"), "norm " + FormatValue(norm), "a finite unit vector");
  }
  if (!std::isfinite(t.min_thrust) || t.min_thrust > 0.0) {
    throw InputError(ThrusterField(i, "min"), FormatValue(t.min_thrust), "a finite thrust <= 0 (N)");
  }
  if (!std::isfinite(t.max_thrust) || t.max_thrust < 0.0) {
    throw InputError(ThrusterField(i, "max"), FormatValue(t.max_thrust), "a finite thrust >= 0 (N)");
  }
  if (t.min_thrust >= t.max_thrust) {
    throw InputError(ThrusterField(i, "min"), FormatValue(t.min_thrust),
                     "less than max = " + FormatValue(t.max_thrust) + " (N)");
  }
  if (!std::isfinite(t.weight) || t.weight <= 0.0) {
    throw InputError(ThrusterField(i, "weight"), FormatValue(t.weight), "a positive finite weight");
  }
}

// Throws naming every DOF whose unit wrench e_k is not in range(B).
void CheckActuatesAllDof(const ConfigurationMatrix& b) {
  const Eigen::MatrixXd bd = b;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(bd, Eigen::ComputeFullU);
  const auto& sigma = svd.singularValues();  // descending, min(6, n) of them
  int rank = 0;
  for (Eigen::Index k = 0; k < sigma.size(); ++k) {
    if (sigma[k] > kRankTolerance * sigma[0]) ++rank;
  }
  if (rank == kDof) return;
  // e_k − P e_k = (I − U_r U_rᵀ) e_k: its norm² is the sum of squares of row k of the left null vectors.
  const Eigen::MatrixXd null_left = svd.matrixU().rightCols(kDof - rank);
  std::string names;
  for (int k = 0; k < kDof; ++k) {
    if (null_left.row(k).norm() > kRangeTolerance) {
      if (!names.empty()) names += ", ";
      names += kDofWords[k];
    }
  }
  throw InputError("thrusters", "rank " + std::to_string(rank) + " of 6", "cannot actuate " + names);
}

}  // namespace

ThrusterLayout::ThrusterLayout(std::vector<Thruster> thrusters) : thrusters_(std::move(thrusters)) {
  const int n = static_cast<int>(thrusters_.size());
  if (n < 1 || n > kMaxThrusters) {
    throw InputError("thrusters", std::to_string(thrusters_.size()) + " thrusters",
                     "1 to " + std::to_string(kMaxThrusters) + " thrusters");
  }
  b_.resize(6, n);
  min_.resize(n);
  max_.resize(n);
  bool unit_weights = true;
  symmetric_ = true;
  for (int i = 0; i < n; ++i) {
    const Thruster& t = thrusters_[static_cast<std::size_t>(i)];
    CheckThruster(i, t);
    // b_i = [d_i; r_i × d_i]   [Paper, Eq. (10)], docs/equations.md §4.1
    b_.col(i).head<3>() = t.direction;
    b_.col(i).tail<3>() = t.position.cross(t.direction);
    min_[i] = t.min_thrust;
    max_[i] = t.max_thrust;
    unit_weights = unit_weights && t.weight == 1.0;
    symmetric_ = symmetric_ && t.min_thrust == -t.max_thrust && t.max_thrust == thrusters_[0].max_thrust;
  }
  CheckActuatesAllDof(b_);
  b_pinv_.resize(n, 6);
  // Each product is evaluated on fixed-size n-column copies, exactly as the former fixed-size 6×8 code did for the
  // paper's layout (Eigen's dynamic-size kernels may sum in another order).
  detail::WithThrusterCount(n, [&](auto count) {
    constexpr int kN = decltype(count)::value;
    const Eigen::Matrix<double, 6, kN> b = b_;
    if (unit_weights) {
      // B⁺ = Bᵀ (B Bᵀ)⁻¹   docs/equations.md §4.4; (B Bᵀ)⁻¹ B via Cholesky, B Bᵀ ≻ 0 since rank B = 6.
      const Matrix6 bbt = b * b.transpose();
      const Eigen::Matrix<double, kN, 6> pinv = bbt.llt().solve(b).transpose();
      b_pinv_ = pinv;
    } else {
      // B_W⁺ = W⁻¹Bᵀ (B W⁻¹ Bᵀ)⁻¹ = ((B W⁻¹ Bᵀ)⁻¹ B W⁻¹)ᵀ, the symmetric B W⁻¹ Bᵀ ≻ 0 by Cholesky.
      Eigen::Matrix<double, 6, kN> bw = b;
      for (int i = 0; i < kN; ++i) bw.col(i) /= thrusters_[static_cast<std::size_t>(i)].weight;
      const Matrix6 bwbt = bw * b.transpose();
      const Eigen::Matrix<double, kN, 6> pinv = bwbt.llt().solve(bw).transpose();
      b_pinv_ = pinv;
    }
  });
}

ThrusterLayout ThrusterLayout::Paper() {
  // [Paper, Table 1] positions (m) and installation angles; directions by the convention of docs/equations.md §4.1:
  // horizontal d = [cos α, sin α, 0], vertical d = [0, sin γ, cos γ]; a positive angle turns toward starboard.
  struct Row {
    double x, y, z, angle_deg;
    bool vertical;
  };
  constexpr Row kTable[8] = {
      {1.250, -0.960, -0.185, 35.0, false},   {1.250, 0.960, -0.185, -35.0, false},
      {-1.250, -0.960, -0.185, 145.0, false}, {-1.250, 0.960, -0.185, 215.0, false},
      {0.925, -0.678, -0.875, 10.0, true},    {0.925, 0.678, -0.875, -10.0, true},
      {-0.925, -0.678, -0.875, 10.0, true},   {-0.925, 0.678, -0.875, -10.0, true},
  };
  constexpr double kMaxThrust = 3600.0;  // N   [Paper, Sec. 5.1]
  std::vector<Thruster> thrusters(std::size(kTable));
  for (std::size_t i = 0; i < thrusters.size(); ++i) {
    const Row& row = kTable[i];
    const double a = DegToRad(row.angle_deg);
    thrusters[i].position = Vector3(row.x, row.y, row.z);
    thrusters[i].direction = row.vertical ? Vector3(0.0, std::sin(a), std::cos(a))
                                          : Vector3(std::cos(a), std::sin(a), 0.0);
    thrusters[i].min_thrust = -kMaxThrust;
    thrusters[i].max_thrust = kMaxThrust;
  }
  return ThrusterLayout(std::move(thrusters));
}

Allocation Allocate(const ThrusterLayout& layout, const Vector6& tau_command) noexcept {
  return detail::AllocateOf<double>(layout, tau_command);
}

Allocation Saturate(const ThrusterLayout& layout, const ThrusterVector& u_command) noexcept {
  Allocation out;
  out.u_command = u_command;
  detail::SaturateInto(layout, &out);
  return out;
}

Vector6 Wrench(const ThrusterLayout& layout, const ThrusterVector& u) noexcept {
  Vector6 tau = Vector6::Zero();
  detail::WithThrusterCount(layout.size(), [&](auto count) {
    constexpr int kN = decltype(count)::value;
    const Eigen::Matrix<double, 6, kN> b = layout.configuration();
    const Eigen::Matrix<double, kN, 1> v = u;
    tau.noalias() = b * v;
  });
  return tau;
}

double ThrustSquaredNorm(const ThrusterVector& u) noexcept {
  double sum = 0.0;
  detail::WithThrusterCount(static_cast<int>(u.size()), [&](auto count) {
    constexpr int kN = decltype(count)::value;
    const Eigen::Matrix<double, kN, 1> fixed = u;
    sum = fixed.squaredNorm();
  });
  return sum;
}

double ThrustSum(const ThrusterVector& v) noexcept {
  double sum = 0.0;
  detail::WithThrusterCount(static_cast<int>(v.size()), [&](auto count) {
    constexpr int kN = decltype(count)::value;
    const Eigen::Matrix<double, kN, 1> fixed = v;
    sum = fixed.sum();
  });
  return sum;
}

}  // namespace uuvsmc::model
