// Gain sets the tuner tests share.
#pragma once

#include <vector>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace uuvsmc::test {

/// A generic gain set: every DOF different, every Theorem 2 constraint satisfied with its 1e-3 margin, no
/// repeated eigenvalues.
inline control::FstsmcGains GenericTuneGains() {
  control::FstsmcGains g;
  g.m = 3.3;
  g.C << 0.8, 1.1, 0.6, 1.5, 2.0, 0.9;
  g.K1 << 0.7, 1.2, 0.5, 1.9, 0.9, 1.4;
  g.K2 << 0.3, 0.8, 1.3, 0.2, 0.6, 2.1;
  g.K3 << 0.9, 1.7, 1.4, 2.5, 1.1, 2.6;
  g.K4 << 3.0, 9.0, 6.0, 1.5, 4.0, 20.0;
  return g;
}

/// Every variable of x (tune::VariablesOf: the 30 log-gains and m), for SimulateWithGradient.
inline std::vector<int> AllTuneVariables() {
  std::vector<int> v;
  for (int j = 0; j < tune::kVariables; ++j) v.push_back(j);
  return v;
}

/// paper-s1 over its first `t_end` s.
inline scenario::Scenario ShortPaperS1(double t_end) {
  scenario::Scenario s = scenario::FindBuiltinScenario("paper-s1");
  s.t_end = t_end;
  return s;
}

}  // namespace uuvsmc::test
