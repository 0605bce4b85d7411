// Tests of general thruster layouts (docs/equations.md §4.4–4.5): the weighted minimum-norm allocation against an
// independent KKT solve over random full-rank layouts of 6…16 thrusters with asymmetric limits and random weights,
// saturation against the limits, and the under-actuated layouts named by the DOFs they cannot move.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>

#include "random_layouts.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/thrusters.hpp"

namespace {

using uuvsmc::Vector3;
using uuvsmc::Vector6;
using uuvsmc::model::Allocate;
using uuvsmc::model::Allocation;
using uuvsmc::model::Thruster;
using uuvsmc::model::ThrusterLayout;

// The test's own B (columns [d_i; r_i × d_i], docs/equations.md §4.1), from the thrusters.
Eigen::MatrixXd OwnB(const std::vector<Thruster>& t) {
  Eigen::MatrixXd b(6, static_cast<Eigen::Index>(t.size()));
  for (std::size_t i = 0; i < t.size(); ++i) {
    b.col(static_cast<Eigen::Index>(i)) << t[i].direction, t[i].position.cross(t[i].direction);
  }
  return b;
}

// argmin Σ w_i u_i² subject to B u = τ, from the KKT system [2W Bᵀ; B 0] [u; λ] = [0; τ] by full-pivot LU.
Eigen::VectorXd KktMinimiser(const Eigen::MatrixXd& b, const Eigen::VectorXd& w, const Vector6& tau) {
  const Eigen::Index n = b.cols();
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + 6, n + 6);
  kkt.topLeftCorner(n, n) = 2.0 * w.asDiagonal().toDenseMatrix();
  kkt.topRightCorner(n, 6) = b.transpose();
  kkt.bottomLeftCorner(6, n) = b;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 6);
  rhs.tail<6>() = tau;
  return Eigen::FullPivLU<Eigen::MatrixXd>(kkt).solve(rhs).head(n);
}

// The message of the InputError a layout throws, or "" when it is accepted.
std::string Rejection(const std::vector<Thruster>& t, std::string* field = nullptr) {
  try {
    const ThrusterLayout layout(t);
  } catch (const uuvsmc::InputError& e) {
    if (field != nullptr) *field = e.field();
    return e.allowed();
  }
  return "";
}

Thruster Make(const Vector3& position, const Vector3& direction, double min = -40.0, double max = 50.0) {
  Thruster t;
  t.position = position;
  t.direction = direction.normalized();
  t.min_thrust = min;
  t.max_thrust = max;
  return t;
}

// The BlueROV2's four vectored horizontal thrusters (±45°, at the corners of a 0.31 m × 0.22 m rectangle) in the
// plane z = z_h.
std::vector<Thruster> VectoredHorizontal(double z_h) {
  return {Make({0.156, -0.111, z_h}, {1, 1, 0}), Make({0.156, 0.111, z_h}, {1, -1, 0}),
          Make({-0.156, -0.111, z_h}, {1, -1, 0}), Make({-0.156, 0.111, z_h}, {1, 1, 0})};
}

}  // namespace

BOOST_AUTO_TEST_SUITE(thruster_layouts)

BOOST_AUTO_TEST_CASE(weighted_minimum_norm_over_random_layouts) {
  std::mt19937_64 rng(20240241);
  std::uniform_int_distribution<int> count(6, uuvsmc::kMaxThrusters);
  std::normal_distribution<double> normal(0.0, 1.0);
  int inside = 0, saturating = 0;
  for (int layout_index = 0; layout_index < 240; ++layout_index) {
    const int n = count(rng);
    const std::vector<Thruster> thrusters = uuvsmc::test::RandomThrusters(n, rng);
    const ThrusterLayout layout(thrusters);
    const Eigen::MatrixXd b = OwnB(thrusters);
    Eigen::VectorXd w(n), lo(n), hi(n);
    for (int i = 0; i < n; ++i) {
      w[i] = thrusters[static_cast<std::size_t>(i)].weight;
      lo[i] = thrusters[static_cast<std::size_t>(i)].min_thrust;
      hi[i] = thrusters[static_cast<std::size_t>(i)].max_thrust;
    }
    BOOST_TEST_CONTEXT("layout " << layout_index << ", n = " << n) {
      BOOST_TEST(layout.size() == n);
      BOOST_TEST((Eigen::MatrixXd(layout.configuration()) - b).cwiseAbs().maxCoeff() <= 1e-15);
      BOOST_TEST(!layout.symmetric_limits());
      // Wrenches of growing size: from well inside the thrust range to far beyond it.
      for (const double scale : {1.0, 10.0, 100.0, 1000.0}) {
        Vector6 direction;
        for (int k = 0; k < 6; ++k) direction[k] = normal(rng);
        const Vector6 tau = scale * direction;
        const Allocation a = Allocate(layout, tau);
        BOOST_TEST(a.u_command.size() == n);
        BOOST_TEST(a.u.size() == n);
        // u_command is the weighted minimum-norm solution, whatever the limits.
        const Eigen::VectorXd kkt = KktMinimiser(b, w, tau);
        const double u_scale = std::max(1.0, kkt.cwiseAbs().maxCoeff());
        BOOST_TEST((Eigen::VectorXd(a.u_command) - kkt).cwiseAbs().maxCoeff() <= 1e-10 * u_scale);
        std::uint16_t mask = 0;
        for (int i = 0; i < n; ++i) {
          if (a.u_command[i] > hi[i] || a.u_command[i] < lo[i]) mask = static_cast<std::uint16_t>(mask | (1U << i));
          BOOST_TEST(a.u[i] >= lo[i]);
          BOOST_TEST(a.u[i] <= hi[i]);
          BOOST_TEST(a.u[i] == std::clamp(a.u_command[i], lo[i], hi[i]));
        }
        BOOST_TEST(a.saturated_mask == mask);
        BOOST_TEST(a.any_saturated() == (mask != 0));
        // τ_applied = B u with the test's own B.
        BOOST_TEST((a.tau_applied - b * Eigen::VectorXd(a.u)).norm() <= 1e-12 * std::max(1.0, tau.norm()));
        if (mask == 0) {
          ++inside;
          BOOST_TEST((a.tau_applied - tau).norm() <= 1e-10 * tau.norm());
        } else {
          ++saturating;
        }
      }
    }
  }
  // Both regimes were exercised, many times.
  BOOST_TEST(inside >= 200);
  BOOST_TEST(saturating >= 200);
}

BOOST_AUTO_TEST_CASE(unit_weights_give_the_moore_penrose_inverse) {
  // With w_i = 1 the allocation matrix is Bᵀ(B Bᵀ)⁻¹; the test's reference is Eigen's complete orthogonal
  // decomposition (another algorithm), on random 6…16-thruster layouts.
  std::mt19937_64 rng(7);
  for (int n = 6; n <= uuvsmc::kMaxThrusters; ++n) {
    std::vector<Thruster> thrusters = uuvsmc::test::RandomThrusters(n, rng);
    for (auto& t : thrusters) t.weight = 1.0;
    const ThrusterLayout layout(thrusters);
    const Eigen::MatrixXd reference = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(OwnB(thrusters))
                                          .pseudoInverse();
    BOOST_TEST_CONTEXT("n = " << n) {
      BOOST_TEST((Eigen::MatrixXd(layout.pseudo_inverse()) - reference).cwiseAbs().maxCoeff() <= 1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(weights_split_thrust_between_twin_thrusters) {
  // The paper's layout plus a twin of thruster 1 (same position and direction) with weight 4. B has two equal
  // columns, so any allocation may trade thrust between the twins at fixed sum s; min u₁² + 4u₉² at u₁ + u₉ = s gives
  // u₁ = 4s/5, u₉ = s/5 (hand derivation): u₁ = 4 u₉ for every wrench.
  const ThrusterLayout paper = ThrusterLayout::Paper();  // alive while its thrusters() span is read
  std::vector<Thruster> t(paper.thrusters().begin(), paper.thrusters().end());
  t.push_back(t[0]);
  t[8].weight = 4.0;
  const ThrusterLayout layout(t);
  Eigen::VectorXd w = Eigen::VectorXd::Ones(9);
  w[8] = 4.0;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 1000.0);
  for (int k = 0; k < 20; ++k) {
    Vector6 tau;
    for (int i = 0; i < 6; ++i) tau[i] = normal(rng);
    const Allocation a = Allocate(layout, tau);
    BOOST_TEST(a.u_command[0] == 4.0 * a.u_command[8], boost::test_tools::tolerance(1e-9));
    const Eigen::VectorXd kkt = KktMinimiser(OwnB(t), w, tau);
    BOOST_TEST((Eigen::VectorXd(a.u_command) - kkt).cwiseAbs().maxCoeff() <= 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(asymmetric_limits_clip_each_side) {
  // One thruster pair in the paper layout with a weak reverse: a command beyond min is clipped to min, not −max.
  const ThrusterLayout paper = ThrusterLayout::Paper();  // alive while its thrusters() span is read
  std::vector<Thruster> t(paper.thrusters().begin(), paper.thrusters().end());
  for (auto& th : t) th.min_thrust = -1000.0;  // forward 3600 N, reverse 1000 N
  const ThrusterLayout layout(t);
  BOOST_TEST(!layout.symmetric_limits());
  // Surge −5000 N: the horizontal thrusters get ∓5000 · 0.30519 = ∓1526 N (docs/equations.md §4.4), so thrusters 1
  // and 2 (−1526 N) are clipped to −1000 N and 3 and 4 (+1526 N) are not.
  const Allocation a = Allocate(layout, -5000.0 * Vector6::Unit(0));
  BOOST_TEST(a.saturated_mask == 0x03);
  BOOST_TEST(a.u[0] == -1000.0);
  BOOST_TEST(a.u[1] == -1000.0);
  BOOST_TEST(a.u[2] == a.u_command[2]);
  BOOST_TEST(a.u[2] == 1525.97, boost::test_tools::tolerance(1e-4));
  // The same command with the paper's symmetric limits clips nothing.
  BOOST_TEST(Allocate(ThrusterLayout::Paper(), -5000.0 * Vector6::Unit(0)).saturated_mask == 0);
}

BOOST_AUTO_TEST_CASE(under_actuated_layouts_name_their_dofs) {
  std::string field;
  // BlueROV2 (6 thrusters): four vectored horizontal thrusters in the CG's plane and two vertical ones at ±y. Pitch
  // needs vertical thrust fore and aft, which it has not.
  std::vector<Thruster> rov = VectoredHorizontal(0.0);
  rov.push_back(Make({0.0, 0.218, 0.0}, {0, 0, 1}));
  rov.push_back(Make({0.0, -0.218, 0.0}, {0, 0, 1}));
  BOOST_TEST(Rejection(rov, &field) == "cannot actuate pitch");
  BOOST_TEST(field == "thrusters");
  // With the horizontal thrusters 8.5 cm below the CG (as on the vehicle) surge always comes with a pitch moment
  // z·X, so neither surge nor pitch can be commanded alone; sway's roll moment the vertical pair can cancel.
  std::vector<Thruster> rov_low = VectoredHorizontal(0.085);
  rov_low.push_back(Make({0.0, 0.218, 0.0}, {0, 0, 1}));
  rov_low.push_back(Make({0.0, -0.218, 0.0}, {0, 0, 1}));
  BOOST_TEST(Rejection(rov_low) == "cannot actuate surge, pitch");
  // The BlueROV2 Heavy's four vertical thrusters (fore and aft) make it fully actuated.
  std::vector<Thruster> heavy = VectoredHorizontal(0.085);
  for (const double x : {0.12, -0.12}) {
    for (const double y : {0.218, -0.218}) heavy.push_back(Make({x, y, 0.0}, {0, 0, 1}));
  }
  BOOST_TEST(Rejection(heavy).empty());
  // Horizontal thrusters only: heave, roll and pitch are out of reach.
  BOOST_TEST(Rejection(VectoredHorizontal(0.0), &field) == "cannot actuate heave, roll, pitch");
  BOOST_TEST(field == "thrusters");
  // Fewer than six thrusters can never actuate six DOFs.
  const std::vector<Thruster> five(heavy.begin(), heavy.begin() + 5);
  BOOST_TEST(Rejection(five).rfind("cannot actuate ", 0) == 0u);
}

BOOST_AUTO_TEST_SUITE_END()
