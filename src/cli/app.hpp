// The uuvsmc subcommands other than verify (which is declared in commands.hpp).
#pragma once

#include <optional>
#include <ostream>
#include <string>

namespace uuvsmc::cli {

/// Raw option text of `uuvsmc simulate`; every value is validated in RunSimulateCommand.
struct SimulateArgs {
  std::string scenario;
  std::string controller;  // empty: the scenario's default
  std::string observer;
  std::string gains;
  std::string integrator{"cvode"};
  std::string attitude;  // empty: euler (the default)
  std::string rtol;
  std::string atol;
  std::string dt;
  std::string t_end;
  std::string seed;
  std::string observer_substeps;
  std::string csv_every;
  std::string out;
  bool log_sliding{false};  // --log-sliding: trajectory.csv gets the controller's sliding variable s_1…s_6
  std::string vehicle;        // empty: the scenario's, else paper
  std::string plant_vehicle;  // empty: the scenario's, else the nominal vehicle
};

[[nodiscard]] const char* VersionString();
int RunSimulateCommand(const SimulateArgs& args, std::ostream& out, std::ostream& err);
int RunScenariosCommand(std::ostream& out);
/// `uuvsmc vehicles`: the built-in vehicles, one line each (name, thrusters, mass, description).
int RunVehiclesCommand(std::ostream& out);
int RunReproduceCommand(const std::string& out_dir, bool quick, std::ostream& out, std::ostream& err);

}  // namespace uuvsmc::cli
