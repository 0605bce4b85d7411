/// @file
/// Inverse margins of certify mode (docs/certify.md "Inverse margins"): the largest (or smallest) value of one
/// assumption or gain for which a theorem's verdict stays proven, found by bisection over the theorem itself.
#pragma once

#include <functional>
#include <optional>

namespace uuvsmc::verify {

/// The search of BisectLimit: a factor f applied to the current value, searched over [1, max_factor] ("largest")
/// or [1/max_factor, 1] ("smallest") by doubling (halving) from 1 and then bisection in log scale, to a relative
/// width rel_tol.
struct BisectOptions {
  double max_factor{1e6};
  double rel_tol{1e-3};
};

/// The limit factor f* of `proven(f)` (the verdict with the assumption scaled by f): for "largest", proven(f) for
/// every f in [1, f*] tried, and proven(f*·(1 + rel_tol)) false; for "smallest" the mirror image. `proven` must be
/// monotone (true up to a threshold, then false), as each theorem is in the assumption it is searched for.
/// @returns nullopt when proven(1) is false (no margin) or when proven holds over the whole range (no limit found);
///          `limit_reached` (if given) says which of the two it was.
[[nodiscard]] std::optional<double> BisectLimit(const std::function<bool(double)>& proven, bool largest,
                                                const BisectOptions& options = {}, bool* limit_reached = nullptr);

}  // namespace uuvsmc::verify
