// A path defined here, outside the library (a figure-eight with a yaw wave), tracked by the closed loop without
// touching it: the logged η_d and errors are those of this path's own formula, written out again below, and the
// loop asks it once per control sample.
#include <boost/test/unit_test.hpp>

#include <atomic>
#include <cmath>
#include <memory>
#include <string>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/registry/registry.hpp"
#include "uuvsmc/scenario/path.hpp"
#include "uuvsmc/scenario/scenario.hpp"

namespace {

using uuvsmc::Vector6;

/// x = A sin(ωt), y = (A/2) sin(2ωt), z = 1 + 0.1 t, ψ = 0.3 sin(ωt).
class FigureEight final : public uuvsmc::scenario::ReferencePath {
 public:
  static constexpr double kA = 4.0;
  static constexpr double kW = 0.1;
  [[nodiscard]] uuvsmc::signals::Reference Evaluate(double t) const noexcept override {
    calls_.fetch_add(1, std::memory_order_relaxed);
    uuvsmc::signals::Reference r;
    const double s1 = std::sin(kW * t), c1 = std::cos(kW * t);
    const double s2 = std::sin(2 * kW * t), c2 = std::cos(2 * kW * t);
    r.eta_d << kA * s1, 0.5 * kA * s2, 1.0 + 0.1 * t, 0.0, 0.0, 0.3 * s1;
    r.eta_d_dot << kA * kW * c1, kA * kW * c2, 0.1, 0.0, 0.0, 0.3 * kW * c1;
    r.eta_d_ddot << -kA * kW * kW * s1, -2 * kA * kW * kW * s2, 0.0, 0.0, 0.0, -0.3 * kW * kW * s1;
    return r;
  }
  [[nodiscard]] std::string_view kind() const noexcept override { return "figure-eight"; }
  [[nodiscard]] std::string ToYaml() const override { return "{kind: figure-eight}"; }
  [[nodiscard]] long calls() const noexcept { return calls_.load(); }

 private:
  mutable std::atomic<long> calls_{0};
};

}  // namespace

BOOST_AUTO_TEST_SUITE(custom_path)

BOOST_AUTO_TEST_CASE(the_loop_tracks_a_user_path_and_logs_its_errors) {
  const uuvsmc::model::Vehicle vehicle(uuvsmc::model::VehicleParams::Paper());
  const uuvsmc::model::ThrusterLayout layout = uuvsmc::model::ThrusterLayout::Paper();
  auto path = std::make_shared<const FigureEight>();
  uuvsmc::scenario::Scenario s;
  s.name = "figure-eight";
  s.reference = path;
  s.eta0 << 0.5, -0.5, 0.8, 0.0, 0.0, 0.1;
  s.t_end = 20.0;
  s.Validate();
  const auto result =
      uuvsmc::registry::RunClosedLoop("fstsmc", "none", {}, s, vehicle, layout, uuvsmc::sim::SimOptions{});
  BOOST_TEST_REQUIRE(result.status.ok(), result.status.message);
  BOOST_TEST_REQUIRE(result.log.size() == 20001U);
  BOOST_TEST(path->calls() == static_cast<long>(result.log.size()));  // one Evaluate per control sample
  double worst = 0.0;
  for (const auto& row : result.log) {
    const double t = row.t;
    Vector6 expected;
    const double w = FigureEight::kW;
    expected << FigureEight::kA * std::sin(w * t), 0.5 * FigureEight::kA * std::sin(2 * w * t), 1.0 + 0.1 * t, 0.0,
        0.0, 0.3 * std::sin(w * t);
    BOOST_TEST((row.eta_d - expected).cwiseAbs().maxCoeff() <= 1e-14);
    Vector6 error = row.eta - expected;
    for (int i = 3; i < 6; ++i) error[i] = uuvsmc::WrapAngle(error[i]);
    BOOST_TEST((row.error - error).cwiseAbs().maxCoeff() <= 1e-14);
    if (t > 10.0) worst = std::max(worst, row.error.head<3>().cwiseAbs().maxCoeff());
  }
  // And it is tracked: after 10 s the position error is small against the 4 m figure.
  BOOST_TEST(worst < 0.1);
}

BOOST_AUTO_TEST_SUITE_END()
