/// @file
/// Field tables of the gains kinds: each field of a kind's gains type as its YAML key, unit, shape and an
/// accessor into registry::GainSet. The tables describe fields only (no YAML library here); io/gains_yaml.cpp
/// walks them to parse and emit.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

#include "uuvsmc/core/types.hpp"
#include "uuvsmc/registry/gain_set.hpp"

namespace uuvsmc::registry {

/// The value shape of a field in a gains file.
enum class FieldShape {
  kScalar,  ///< one number
  kPerDof,  ///< a list of exactly six numbers, x, y, z, φ, θ, ψ
  kEnum,    ///< one word among `choices`
};

/// One field of a kind's gains: the accessors read and write it inside a GainSet (only the one matching
/// `shape` is set).
struct GainField {
  std::string_view key;   ///< YAML key, e.g. "K2"
  std::string_view unit;  ///< for help text; "-" when dimensionless or mixed
  FieldShape shape{FieldShape::kScalar};
  double (*get_scalar)(const GainSet&) = nullptr;
  void (*set_scalar)(GainSet&, double) = nullptr;
  Vector6 (*get_per_dof)(const GainSet&) = nullptr;
  void (*set_per_dof)(GainSet&, const Vector6&) = nullptr;
  std::span<const std::string_view> choices{};  ///< kEnum: the allowed words, in the order of the enum values
  std::size_t (*get_choice)(const GainSet&) = nullptr;  ///< kEnum: index into choices
  void (*set_choice)(GainSet&, std::size_t) = nullptr;
};

/// A scalar field `(set.*kSection).*kMember`.
template <auto kSection, auto kMember>
constexpr GainField ScalarField(std::string_view key, std::string_view unit) {
  GainField f;
  f.key = key;
  f.unit = unit;
  f.shape = FieldShape::kScalar;
  f.get_scalar = [](const GainSet& g) { return (g.*kSection).*kMember; };
  f.set_scalar = [](GainSet& g, double v) { (g.*kSection).*kMember = v; };
  return f;
}

/// A per-DOF field `(set.*kSection).*kMember` (a Vector6).
template <auto kSection, auto kMember>
constexpr GainField PerDofField(std::string_view key, std::string_view unit) {
  GainField f;
  f.key = key;
  f.unit = unit;
  f.shape = FieldShape::kPerDof;
  f.get_per_dof = [](const GainSet& g) -> Vector6 { return (g.*kSection).*kMember; };
  f.set_per_dof = [](GainSet& g, const Vector6& v) { (g.*kSection).*kMember = v; };
  return f;
}

/// An enum field `(set.*kSection).*kMember` whose words are `kWords` and values `kValues` (same order).
template <auto kSection, auto kMember, const auto& kWords, const auto& kValues>
constexpr GainField EnumField(std::string_view key) {
  static_assert(std::size(kWords) == std::size(kValues));
  GainField f;
  f.key = key;
  f.unit = "-";
  f.shape = FieldShape::kEnum;
  f.choices = kWords;
  f.get_choice = [](const GainSet& g) -> std::size_t {
    for (std::size_t i = 0; i < std::size(kValues); ++i) {
      if (kValues[i] == (g.*kSection).*kMember) return i;
    }
    return 0;
  };
  f.set_choice = [](GainSet& g, std::size_t i) { (g.*kSection).*kMember = kValues[i]; };
  return f;
}

}  // namespace uuvsmc::registry
