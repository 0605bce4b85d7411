#include "uuvsmc/observer/gains.hpp"

#include <cmath>
#include <string>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"

namespace uuvsmc::observer {
namespace {

void RequirePositive(const std::string& field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) throw InputError(field, FormatValue(value), "a finite number > 0");
}

}  // namespace

void EshsmoGains::Validate() const {
  RequirePositive("observer.l1", l1);
  RequirePositive("observer.l2", l2);
  RequirePositive("observer.beta1", beta1);
  RequirePositive("observer.beta2", beta2);
  RequirePositive("observer.beta3", beta3);
}

void FftesoGains::Validate() const {
  RequirePositive("observer.lambda1", lambda1);
  RequirePositive("observer.lambda2", lambda2);
  RequirePositive("observer.k1", k1);
  RequirePositive("observer.k2", k2);
  // ½ < α < 1 keeps both exponents α and 2α − 1 in (0, 1) [docs/baselines.md §4.2].
  if (!(std::isfinite(alpha) && alpha > 0.5 && alpha < 1.0)) {
    throw InputError("observer.alpha", FormatValue(alpha), "a number with 0.5 < alpha < 1");
  }
}

}  // namespace uuvsmc::observer
