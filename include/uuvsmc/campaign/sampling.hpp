/// @file
/// The random numbers of a campaign: counter-based (Random123's Philox4x32-10), so that every value is a pure
/// function of (seed, sample, field) and does not depend on the order samples are drawn in, the thread count, the
/// MPI ranks or the shards (docs/campaigns.md "Random numbers").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "uuvsmc/campaign/spec.hpp"

namespace uuvsmc::campaign {

/// The stream of a field: FNV-1a (32 bit) of its path, so a field keeps its draws when others are added or the
/// entries are reordered.
[[nodiscard]] std::uint32_t FieldStream(const std::string& path) noexcept;

/// The four 32-bit words of Philox4x32-10 with key (seed low, seed high) at counter (k low, k high, stream, block).
struct PhiloxWords {
  std::uint32_t w[4];
};
[[nodiscard]] PhiloxWords Philox(std::uint64_t seed, std::uint64_t k, std::uint32_t stream,
                                 std::uint32_t block = 0) noexcept;

/// A uniform number in (0, 1): r123::u01<double> of the first word (never 0 or 1).
[[nodiscard]] double Uniform01(std::uint64_t seed, std::uint64_t k, std::uint32_t stream) noexcept;

/// The value of `d` for draw k of the stream, `base` the field's value in the base experiment (the relative
/// distributions scale it): uniform a + (b − a)u; normal a + b Φ⁻¹(u) (boost::math::quantile of the standard
/// normal); relative_uniform base(1 + a(2u − 1)); relative_normal base(1 + a Φ⁻¹(u)); log_uniform
/// exp(ln a + (ln b − ln a)u); per_sample the two first words as a 53-bit integer (exact in a double).
[[nodiscard]] double Draw(const Distribution& d, double base, std::uint64_t seed, std::uint64_t k,
                          std::uint32_t stream);

/// The points of the sweep: points()[p][j] is the value of sweep entry j at point p. Grids are crossed in file
/// order, the last one varying fastest; the latin-hypercube axes together form one factor of n points (in the
/// position of the first of them): the point j of axis d lies in stratum π_d(j) of [a, b] (n equal strata), at a
/// uniform position inside it, π_d a permutation (Fisher–Yates driven by Philox on the axis' stream, block 1).
[[nodiscard]] std::vector<std::vector<double>> SweepPoints(const CampaignSpec& spec);

}  // namespace uuvsmc::campaign
