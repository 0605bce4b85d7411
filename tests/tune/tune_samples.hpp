// Gain sets the tuner tests share.
#pragma once

#include "uuvsmc/control/gains.hpp"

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

}  // namespace uuvsmc::test
