// A consumer of the installed package: builds the paper's vehicle and thruster layout and checks one allocation
// against the hand-computed vector of docs/equations.md §4.4 (τ = 1000 N surge → u₁ = 305.19 N).
#include <cmath>
#include <cstdio>

#include <uuvsmc/model/thrusters.hpp>
#include <uuvsmc/model/vehicle.hpp>

int main() {
  const uuvsmc::model::Vehicle vehicle(uuvsmc::model::VehicleParams::Paper());
  const uuvsmc::model::ThrusterLayout layout = uuvsmc::model::ThrusterLayout::Paper();
  uuvsmc::Vector6 tau = uuvsmc::Vector6::Zero();
  tau[0] = 1000.0;
  const uuvsmc::model::Allocation a = uuvsmc::model::Allocate(layout, tau);
  std::printf("M11 = %.2f, u1 = %.2f\n", vehicle.mass_matrix()(0, 0), a.u[0]);
  const bool ok = std::fabs(vehicle.mass_matrix()(0, 0) - 7448.85) < 1e-9 && std::fabs(a.u[0] - 305.19) < 0.01;
  return ok ? 0 : 1;
}
