// The model's hot-path functions do not allocate: a replacement global operator new (this executable only)
// counts allocations, and the count must not change across 10 000 calls of each function after construction.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"

#define UUVSMC_DEFINE_COUNTING_NEW
#include "counting_new.hpp"

BOOST_AUTO_TEST_SUITE(model_alloc)

BOOST_AUTO_TEST_CASE(counter_sees_allocations) {
  // The counter must be live, or the zero-allocation test below could not fail.
  const long before = uuvsmc::test::AllocationCount();
  auto* p = new double[16];
  delete[] p;
  BOOST_TEST(uuvsmc::test::AllocationCount() == before + 1);
}

BOOST_AUTO_TEST_CASE(hot_path_does_not_allocate) {
  using uuvsmc::Matrix6;
  using uuvsmc::Vector6;
  namespace model = uuvsmc::model;
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  Vector6 eta;
  eta << 1.0, 2.0, 3.0, 0.1, -0.2, 0.3;
  Vector6 nu;
  nu << 0.5, -0.1, 0.2, 0.01, 0.02, -0.03;
  model::KinematicsTerms terms;
  Matrix6 m;
  Vector6 out;
  double sink = 0.0;

  const long before = uuvsmc::test::AllocationCount();
  for (int k = 0; k < 10000; ++k) {
    eta[5] += 1e-4;
    nu[0] += 1e-5;
    if (model::ComputeKinematics(eta, nu, &terms) == uuvsmc::StepStatus::kOk) sink += terms.j_dot(0, 1);
    if (model::Jacobian(eta, &m) == uuvsmc::StepStatus::kOk) sink += m(0, 0);
    if (model::JacobianDerivative(eta, nu, &m) == uuvsmc::StepStatus::kOk) sink += m(1, 2);
    if (model::EtaDot(eta, nu, nu, &out) == uuvsmc::StepStatus::kOk) sink += out[0];
    sink += model::JacobianInverse(eta)(3, 5) + model::BodyCurrent(eta, nu)[1];
    sink += vehicle.F(nu, eta)[2] + vehicle.Acceleration(nu, eta, 1e3 * nu)[3];
    sink += vehicle.Coriolis(nu)(4, 5) + vehicle.Damping(nu)(0, 0) + vehicle.Restoring(eta)[4];
    sink += vehicle.KineticEnergy(nu) + vehicle.PotentialEnergy(eta);
    const model::Allocation a = model::Allocate(layout, 1e4 * nu);
    sink += a.tau_applied[0] + a.saturated_mask;
  }
  BOOST_TEST(uuvsmc::test::AllocationCount() == before);
  BOOST_TEST(std::isfinite(sink));
}

BOOST_AUTO_TEST_SUITE_END()
