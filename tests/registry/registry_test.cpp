// The registries (registry/registry.hpp): the name lists the CLI prints, the field tables against the gains
// structs they describe, and the closed-loop dispatch against a direct sim::RunClosedLoop with the same types.
#include <boost/test/unit_test.hpp>

#include <string>

#include "uuvsmc/control/pid.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/ffteso.hpp"
#include "uuvsmc/registry/registry.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

namespace {

namespace reg = uuvsmc::registry;
using uuvsmc::Vector6;

const reg::GainField& FieldOf(const reg::GainsKind& kind, std::string_view key) {
  for (const reg::GainField& f : kind.fields) {
    if (f.key == key) return f;
  }
  BOOST_FAIL("no field " << key << " in " << kind.name);
  return kind.fields.front();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(registry)

BOOST_AUTO_TEST_CASE(name_lists_are_the_cli_lists) {
  BOOST_TEST(reg::Names(reg::Controllers(), ", ") == "fstsmc, stismc, pid, open_loop");
  BOOST_TEST(reg::Names(reg::Observers(), ", ") == "eshsmo, ffteso, none");
  BOOST_TEST(reg::Names(reg::Integrators(), " | ") == "cvode | arkode | rk4");
  BOOST_TEST(reg::Names(reg::Vehicles(), ", ") == "paper, bluerov2-heavy");
  BOOST_TEST(reg::Names(reg::Paths(), " or ") == "helix or setpoint or line or waypoints or lawnmower or table");
  BOOST_TEST(reg::FindController("pid") == &reg::Controllers()[2]);
  BOOST_TEST(reg::FindController("PID") == nullptr);
  BOOST_TEST(reg::FindObserver("none")->fields.empty());
  BOOST_TEST((reg::FindIntegrator("arkode")->kind == uuvsmc::sim::IntegratorKind::kArkode));
  BOOST_TEST(reg::FindIntegrator(uuvsmc::sim::IntegratorKind::kRk4)->name == "rk4");
  BOOST_TEST(reg::FindPath("helix") == &reg::Paths()[0]);
  BOOST_TEST(reg::FindPath("table")->keys == "file, angle_unit");
  BOOST_TEST(reg::FindPath("circle") == nullptr);
  for (const auto& k : reg::Paths()) BOOST_TEST(!k.description.empty());
  for (const auto& k : reg::Controllers()) BOOST_TEST(!k.description.empty());
  for (const auto& k : reg::Observers()) BOOST_TEST(!k.description.empty());
}

BOOST_AUTO_TEST_CASE(field_tables_read_and_write_the_gains_structs) {
  reg::GainSet g;
  const reg::GainsKind& fstsmc = *reg::FindController("fstsmc");
  BOOST_TEST(fstsmc.fields.size() == 8u);  // m, C, K1..K4, vf_dot_mode, its filter time constant
  BOOST_TEST(FieldOf(fstsmc, "m").get_scalar(g) == 3.0);  // the paper's m [Paper, Sec. 5.2]
  BOOST_TEST(FieldOf(fstsmc, "K2").get_per_dof(g)[3] == 100.0);
  Vector6 k4;
  k4 << 1, 2, 3, 4, 5, 6;
  FieldOf(fstsmc, "K4").set_per_dof(g, k4);
  BOOST_TEST((g.fstsmc.K4 == k4));
  BOOST_TEST((g.stismc.C == Vector6::Ones()));  // another kind's field of the same key is untouched
  const reg::GainField& mode = FieldOf(fstsmc, "vf_dot_mode");
  BOOST_TEST((mode.shape == reg::FieldShape::kEnum));
  BOOST_TEST(mode.choices[mode.get_choice(g)] == "filtered");  // the default, control/gains.hpp
  mode.set_choice(g, 2);
  BOOST_TEST((g.fstsmc.vf_dot_mode == uuvsmc::control::VfDotMode::kOmit));
  const reg::GainField& variant = FieldOf(*reg::FindController("stismc"), "variant");
  variant.set_choice(g, 1);
  BOOST_TEST((g.stismc.variant == uuvsmc::control::StismcGains::Variant::kReaching));
  BOOST_TEST(variant.choices[variant.get_choice(g)] == "reaching");
  FieldOf(*reg::FindObserver("ffteso"), "alpha").set_scalar(g, 0.6);
  BOOST_TEST(g.ffteso.alpha == 0.6);
  // Validate checks the kind's own gains only.
  g.pid.kp[0] = -1.0;
  BOOST_CHECK_THROW(reg::FindController("pid")->validate(g), uuvsmc::InputError);
  BOOST_CHECK_NO_THROW(reg::FindController("fstsmc")->validate(g));
}

BOOST_AUTO_TEST_CASE(the_paper_vehicle_is_the_models_paper_platform) {
  const reg::VehicleEntry& v = *reg::FindVehicle(reg::kDefaultVehicle);
  const uuvsmc::model::VehicleParams p = v.params();
  const uuvsmc::model::VehicleParams q = uuvsmc::model::VehicleParams::Paper();
  BOOST_TEST(p.mass == q.mass);
  BOOST_TEST(p.mass > 0.0);
  BOOST_TEST((p.added_mass == q.added_mass));
  BOOST_TEST(v.layout().size() == 8);
  BOOST_TEST((v.layout().max_thrust() == uuvsmc::model::ThrusterLayout::Paper().max_thrust()));
  BOOST_TEST((v.layout().min_thrust() == uuvsmc::model::ThrusterLayout::Paper().min_thrust()));
  BOOST_TEST((v.layout().configuration() == uuvsmc::model::ThrusterLayout::Paper().configuration()));
}

BOOST_AUTO_TEST_CASE(dispatch_equals_a_direct_run_of_the_same_types) {
  uuvsmc::scenario::Scenario s = uuvsmc::scenario::FindBuiltinScenario("paper-s2");
  s.t_end = 0.2;
  uuvsmc::sim::SimOptions o;
  o.integrator = uuvsmc::sim::IntegratorKind::kRk4;
  const uuvsmc::model::Vehicle vehicle(uuvsmc::model::VehicleParams::Paper());
  const uuvsmc::model::ThrusterLayout layout = uuvsmc::model::ThrusterLayout::Paper();
  reg::GainSet g;
  g.pid.kp *= 1.5;
  g.ffteso.alpha = 0.7;
  const uuvsmc::sim::RunResult a = reg::RunClosedLoop("pid", "ffteso", g, s, vehicle, layout, o);
  uuvsmc::control::Pid c(vehicle, g.pid);
  uuvsmc::observer::Ffteso obs(vehicle, g.ffteso);
  const uuvsmc::sim::RunResult b = uuvsmc::sim::RunClosedLoop(s, vehicle, layout, c, obs, o);
  BOOST_TEST_REQUIRE(a.status.ok());
  BOOST_TEST_REQUIRE(a.log.size() == b.log.size());
  BOOST_TEST(a.log.size() > 100u);
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    BOOST_TEST_REQUIRE((a.log[i].tau_command == b.log[i].tau_command));
    BOOST_TEST_REQUIRE((a.log[i].error == b.log[i].error));
  }
  try {
    (void)reg::RunClosedLoop("lqr", "none", g, s, vehicle, layout, o);
    BOOST_FAIL("no InputError for an unknown controller");
  } catch (const uuvsmc::InputError& e) {
    BOOST_TEST(std::string(e.what()).find("--controller") != std::string::npos);
    BOOST_TEST(std::string(e.what()).find("one of fstsmc, stismc, pid, open_loop") != std::string::npos);
  }
  BOOST_CHECK_THROW((void)reg::RunClosedLoop("fstsmc", "kalman", g, s, vehicle, layout, o), uuvsmc::InputError);
}

BOOST_AUTO_TEST_CASE(mismatch_dispatch_builds_the_controller_from_the_nominal_vehicle) {
  // Nominal = plant: the two-vehicle run is the one-vehicle run bit for bit. Nominal ≠ plant: it is the direct run
  // of a PID and an FFTESO built from the nominal vehicle on a plant of the other, bit for bit again.
  uuvsmc::scenario::Scenario s = uuvsmc::scenario::FindBuiltinScenario("paper-s2");
  s.t_end = 0.2;
  uuvsmc::sim::SimOptions o;
  o.integrator = uuvsmc::sim::IntegratorKind::kRk4;
  const uuvsmc::model::Vehicle nominal(uuvsmc::model::VehicleParams::Paper());
  uuvsmc::model::VehiclePerturbation r;
  r.added_mass = 0.2;
  r.linear_damping = -0.1;
  const uuvsmc::model::Vehicle plant(r.Apply(uuvsmc::model::VehicleParams::Paper()));
  const uuvsmc::model::ThrusterLayout layout = uuvsmc::model::ThrusterLayout::Paper();
  const reg::GainSet g;
  const uuvsmc::sim::RunResult same = reg::RunClosedLoop("pid", "ffteso", g, s, nominal, nominal, layout, o);
  const uuvsmc::sim::RunResult one = reg::RunClosedLoop("pid", "ffteso", g, s, nominal, layout, o);
  const uuvsmc::sim::RunResult mismatch = reg::RunClosedLoop("pid", "ffteso", g, s, nominal, plant, layout, o);
  uuvsmc::control::Pid c(nominal, g.pid);
  uuvsmc::observer::Ffteso obs(nominal, g.ffteso);
  const uuvsmc::sim::RunResult direct = uuvsmc::sim::RunClosedLoop(s, plant, layout, c, obs, o);
  BOOST_TEST_REQUIRE(mismatch.status.ok());
  BOOST_TEST_REQUIRE(same.log.size() == one.log.size());
  BOOST_TEST_REQUIRE(mismatch.log.size() == direct.log.size());
  bool differs = false;
  for (std::size_t i = 0; i < one.log.size(); ++i) {
    BOOST_TEST_REQUIRE((same.log[i].eta == one.log[i].eta));
    BOOST_TEST_REQUIRE((mismatch.log[i].eta == direct.log[i].eta));
    BOOST_TEST_REQUIRE((mismatch.log[i].tau_md == direct.log[i].tau_md));
    differs = differs || mismatch.log[i].eta != one.log[i].eta;
  }
  BOOST_TEST(differs);
  // The logged τ_MD = M⁻¹τ_E is the plant's.
  const std::size_t last = mismatch.log.size() - 1;
  BOOST_TEST(((plant.mass_matrix() * mismatch.log[last].tau_md -
               uuvsmc::Vector6(s.disturbance.Evaluate(mismatch.log[last].t)))
                  .cwiseAbs()
                  .maxCoeff() <= 1e-9 * (1.0 + s.disturbance.Evaluate(mismatch.log[last].t).cwiseAbs().maxCoeff())));
}

BOOST_AUTO_TEST_SUITE_END()
