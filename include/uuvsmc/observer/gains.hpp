/// @file
/// Observer gain sets. Scalars applied identically to all 12 channels, as in the paper [Paper, Sec. 5.3].
#pragma once

namespace uuvsmc::observer {

/// ESHSMO [Paper, Eq. (12)], component form of docs/equations.md §5.2.
struct EshsmoGains {
  double l1{10.0};
  double l2{1.0};
  double beta1{2.0};
  double beta2{20.0};
  double beta3{10.0};
  /// @throws InputError ("observer.beta2", …) unless every gain is finite and positive.
  void Validate() const;
};

/// FFTESO baseline, reconstructed (docs/baselines.md §4.2), ESHSMO-matched defaults (§4.3).
struct FftesoGains {
  double lambda1{10.0};
  double lambda2{1.0};
  double k1{2.0};
  double k2{20.0};
  double alpha{0.75};  ///< 1/2 < α < 1
  void Validate() const;
};

}  // namespace uuvsmc::observer
