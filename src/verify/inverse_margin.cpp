// Inverse margins by bisection (include/uuvsmc/verify/inverse_margin.hpp).
#include "uuvsmc/verify/inverse_margin.hpp"

#include <cmath>

namespace uuvsmc::verify {

std::optional<double> BisectLimit(const std::function<bool(double)>& proven, bool largest,
                                  const BisectOptions& options, bool* limit_reached) {
  if (limit_reached != nullptr) *limit_reached = false;
  if (!proven(1.0)) return std::nullopt;
  const double step = largest ? 2.0 : 0.5;
  const double end = largest ? options.max_factor : 1.0 / options.max_factor;
  double good = 1.0;  // proven
  double bad = 0.0;   // not proven (0: none found yet)
  for (;;) {
    double next = good * step;
    if (largest ? next > end : next < end) next = end;
    if (proven(next)) {
      good = next;
      if (good == end) {
        if (limit_reached != nullptr) *limit_reached = true;
        return std::nullopt;
      }
    } else {
      bad = next;
      break;
    }
  }
  // Bisection in log scale between good (proven) and bad (not proven).
  while (std::abs(bad / good - 1.0) > options.rel_tol) {
    const double mid = std::sqrt(good * bad);
    if (proven(mid)) good = mid; else bad = mid;
  }
  return good;
}

}  // namespace uuvsmc::verify
