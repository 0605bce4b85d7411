/// @file
/// Thruster geometry, the 6×n configuration matrix B and the weighted minimum-norm allocation with per-thruster
/// saturation [Paper, Eq. (10), Table 1], convention of docs/equations.md §4 (see docs/conventions.md for why this
/// sign). A layout has 1 … kMaxThrusters thrusters; the thruster-sized types keep their coefficients inline, so
/// Allocate never allocates.
#pragma once

#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "uuvsmc/core/scalar.hpp"
#include "uuvsmc/core/types.hpp"

namespace uuvsmc::model {

/// One thruster: position in B, the unit direction of its thrust for a positive command, its thrust range and its
/// weight in the allocation's cost.
struct Thruster {
  Vector3 position{Vector3::Zero()};    ///< m, in B
  Vector3 direction{Vector3::UnitX()};  ///< unit thrust direction for a positive command
  double min_thrust{-1.0};              ///< N, most negative thrust (reverse); min_thrust <= 0
  double max_thrust{1.0};               ///< N, largest forward thrust; max_thrust >= 0; min_thrust < max_thrust
  double weight{1.0};                   ///< > 0: cost weight w_i of the weighted minimum-norm allocation
};

/// n thrusters (1 ≤ n ≤ kMaxThrusters); column i of B is [d_i; r_i × d_i]   docs/equations.md §4.1.
class ThrusterLayout {
 public:
  /// @throws InputError naming "thrusters" (count 0 or > kMaxThrusters), "thrusters[i].position" (non-finite),
  ///   "thrusters[i].direction" (zero, non-unit or non-finite), "thrusters[i].min"/".max" (min >= max, min > 0,
  ///   max < 0, non-finite), "thrusters[i].weight" (<= 0, non-finite), and "thrusters" for a layout that cannot
  ///   actuate all six DOF, naming the DOF(s) it cannot move (e.g. "cannot actuate roll, pitch").
  explicit ThrusterLayout(std::vector<Thruster> thrusters);

  /// The paper's Table 1: four horizontal thrusters at ±35°/145°/215° to Ox and four vertical ones tilted ±10°
  /// from Oz; ±3600 N each [Paper, Sec. 5.1]; unit weights.
  [[nodiscard]] static ThrusterLayout Paper();

  [[nodiscard]] int size() const noexcept { return static_cast<int>(thrusters_.size()); }
  [[nodiscard]] std::span<const Thruster> thrusters() const noexcept { return thrusters_; }
  /// B, 6 × n.
  [[nodiscard]] const ConfigurationMatrix& configuration() const noexcept { return b_; }
  /// B_W⁺ = W⁻¹Bᵀ(B W⁻¹ Bᵀ)⁻¹, W = diag(w_i), n × 6: the right inverse minimising Σ w_i u_i² (docs/equations.md
  /// §4.4). With unit weights it is B⁺ = Bᵀ(B Bᵀ)⁻¹, computed by that formula.
  [[nodiscard]] const AllocationMatrix& pseudo_inverse() const noexcept { return b_pinv_; }
  [[nodiscard]] const ThrusterVector& min_thrust() const noexcept { return min_; }
  [[nodiscard]] const ThrusterVector& max_thrust() const noexcept { return max_; }
  /// Every min = −max and all maxima equal (the paper's ±u_max).
  [[nodiscard]] bool symmetric_limits() const noexcept { return symmetric_; }

 private:
  std::vector<Thruster> thrusters_;
  ConfigurationMatrix b_;
  AllocationMatrix b_pinv_;
  ThrusterVector min_;
  ThrusterVector max_;
  bool symmetric_{false};
};

/// Result of one allocation: u = sat(B_W⁺ τ_cmd), τ_applied = B u; for a scalar type S (double, or core/dual.hpp's
/// Dual for the tracking objective's exact gradient; Allocation is the double one).
template <class S>
struct AllocationOf {
  using Thrust = Eigen::Matrix<S, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxThrusters, 1>;
  Thrust u_command;                       ///< B_W⁺ τ_cmd before saturation, N (size n)
  Thrust u;                               ///< clipped to [min_i, max_i], N (size n)
  Eigen::Matrix<S, 6, 1> tau_applied{Eigen::Matrix<S, 6, 1>::Zero()};  ///< B u, the wrench the plant and the observer receive
  std::uint16_t saturated_mask{0};        ///< bit i set when thruster i was clipped: u_command,i ∉ [min_i, max_i]
  [[nodiscard]] bool any_saturated() const noexcept { return saturated_mask != 0; }
};
using Allocation = AllocationOf<double>;

/// u = sat(B_W⁺ τ) per thruster [docs/equations.md §4.4]. noexcept, allocation-free.
[[nodiscard]] Allocation Allocate(const ThrusterLayout& layout, const Vector6& tau_command) noexcept;
/// A direct thruster command (an open-loop schedule, control/open_loop.hpp): u = sat(u_command) per thruster,
/// τ_applied = B u, u_command as given (its size must be the layout's). noexcept, allocation-free.
[[nodiscard]] Allocation Saturate(const ThrusterLayout& layout, const ThrusterVector& u_command) noexcept;
/// B u (u of the layout's size), the wrench of a thruster command. noexcept, allocation-free.
[[nodiscard]] Vector6 Wrench(const ThrusterLayout& layout, const ThrusterVector& u) noexcept;

/// Σ u_i², summed in the order Eigen sums a fixed-size n-vector (so the paper's 8 thrusters give the bits of the
/// former fixed-size Vector8). noexcept, allocation-free.
[[nodiscard]] double ThrustSquaredNorm(const ThrusterVector& u) noexcept;
/// Σ v_i, summed in the order Eigen sums a fixed-size n-vector (as ThrustSquaredNorm). noexcept, allocation-free.
[[nodiscard]] double ThrustSum(const ThrusterVector& v) noexcept;

namespace detail {

/// Calls f(std::integral_constant<int, N>{}) for N = n (1 ≤ n ≤ kMaxThrusters; nothing otherwise), so a kernel is
/// written once over fixed-size Eigen types and evaluated exactly as a fixed-size expression would be.
template <int N = 1, class F>
void WithThrusterCount(int n, F&& f) noexcept {
  if constexpr (N <= kMaxThrusters) {
    if (n == N) {
      f(std::integral_constant<int, N>{});
    } else {
      WithThrusterCount<N + 1>(n, f);
    }
  }
}

/// u = sat(u_command) per thruster and τ_applied = B u, into *out (u_command already there). A command exactly at
/// a limit is inside (not clipped), so its derivative passes (docs/tuning.md "Non-smooth points"); a clipped one
/// is the constant limit (derivative 0).
template <class S>
void SaturateInto(const ThrusterLayout& layout, AllocationOf<S>* out) noexcept {
  const int n = layout.size();
  out->u.resize(n);
  const ThrusterVector& lo = layout.min_thrust();
  const ThrusterVector& hi = layout.max_thrust();
  for (int i = 0; i < n; ++i) {
    const S ui = out->u_command[i];
    // sat_[min_i, max_i](u_i)   [Paper, Sec. 5.1]; a NaN command passes through as NaN for the caller to detect.
    if (ui > hi[i]) {
      out->u[i] = ScalarOps<S>::Constant(hi[i]);
      out->saturated_mask = static_cast<std::uint16_t>(out->saturated_mask | (1U << i));
    } else if (ui < lo[i]) {
      out->u[i] = ScalarOps<S>::Constant(lo[i]);
      out->saturated_mask = static_cast<std::uint16_t>(out->saturated_mask | (1U << i));
    } else {
      out->u[i] = ui;
    }
  }
  WithThrusterCount(n, [&](auto count) {
    constexpr int kN = decltype(count)::value;
    const Eigen::Matrix<double, 6, kN> b = layout.configuration();
    const Eigen::Matrix<S, kN, 1> u = out->u;
    out->tau_applied.noalias() = b * u;  // τ = B u   [Paper, Eq. (10)]
  });
}

/// model::Allocate for a scalar type S.
template <class S>
[[nodiscard]] AllocationOf<S> AllocateOf(const ThrusterLayout& layout, const Eigen::Matrix<S, 6, 1>& tau_command) noexcept {
  AllocationOf<S> out;
  const int n = layout.size();
  out.u_command.resize(n);
  // The two products on fixed-size n-row copies: for the paper's 8 thrusters, the bits of the former Matrix8x6 code.
  WithThrusterCount(n, [&](auto count) {
    constexpr int kN = decltype(count)::value;
    const Eigen::Matrix<double, kN, 6> pinv = layout.pseudo_inverse();
    Eigen::Matrix<S, kN, 1> u_command;
    u_command.noalias() = pinv * tau_command;  // u = B_W⁺ τ   docs/equations.md §4.4
    out.u_command = u_command;
  });
  SaturateInto(layout, &out);
  return out;
}

}  // namespace detail

}  // namespace uuvsmc::model
