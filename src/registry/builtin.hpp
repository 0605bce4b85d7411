// Internal: the registration of every built-in controller and observer kind. Each kind is declared once, as one
// Registration<Type> block: its name, a one-line description, the field table of its gains (in file order) and
// its factory (how to build it from its gains and the vehicle). The kind lists at the end say which types are
// registered; registry.cpp builds the public tables (registry::Controllers(), Observers()), the lookups and the
// closed-loop dispatch from them.
#pragma once

#include <array>
#include <string_view>

#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/control/open_loop.hpp"
#include "uuvsmc/control/pid.hpp"
#include "uuvsmc/control/stismc.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/observer/eshsmo.hpp"
#include "uuvsmc/observer/ffteso.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/registry/fields.hpp"
#include "uuvsmc/registry/gain_set.hpp"

namespace uuvsmc::registry::builtin {

/// The registration of a controller or observer type: kName, kDescription, kFields, Validate(const GainSet&) and
/// Emplace(variant, vehicle, gains).
template <class Kind>
struct Registration;

template <class... Kinds>
struct KindList {};

inline constexpr std::array<std::string_view, 3> kVfDotModeWords{"literal", "filtered", "omit"};
inline constexpr std::array kVfDotModeValues{control::VfDotMode::kLiteral, control::VfDotMode::kFiltered,
                                             control::VfDotMode::kOmit};
inline constexpr std::array<std::string_view, 3> kStismcVariantWords{"ism", "reaching", "paper_like"};
inline constexpr std::array kStismcVariantValues{control::StismcGains::Variant::kIsm,
                                                 control::StismcGains::Variant::kReaching,
                                                 control::StismcGains::Variant::kPaperLike};

// ------------------------------------------------------------------------------------------------- controllers

template <>
struct Registration<control::Fstsmc> {
  using G = control::FstsmcGains;
  static constexpr std::string_view kName = "fstsmc";
  static constexpr std::string_view kDescription =
      "FSTSMC, the paper's fast finite-time super-twisting sliding-mode controller [Paper, Eq. (41)]";
  static constexpr std::array kFields{
      ScalarField<&GainSet::fstsmc, &G::m>("m", "-"),
      PerDofField<&GainSet::fstsmc, &G::C>("C", "1/s"),
      PerDofField<&GainSet::fstsmc, &G::K1>("K1", "U^(1/m)/s, U the unit of s"),
      PerDofField<&GainSet::fstsmc, &G::K2>("K2", "1/s"),
      PerDofField<&GainSet::fstsmc, &G::K3>("K3", "U^(2/m)/s^2, U the unit of s"),
      PerDofField<&GainSet::fstsmc, &G::K4>("K4", "1/s^2"),
      EnumField<&GainSet::fstsmc, &G::vf_dot_mode, kVfDotModeWords, kVfDotModeValues>("vf_dot_mode"),
      ScalarField<&GainSet::fstsmc, &G::vf_dot_filter_time_constant>("vf_dot_filter_time_constant", "s"),
  };
  static void Validate(const GainSet& g) { g.fstsmc.Validate(); }
  template <class Variant>
  static void Emplace(Variant& v, const model::Vehicle& vehicle, const GainSet& g) {
    v.template emplace<control::Fstsmc>(vehicle, g.fstsmc);
  }
};

template <>
struct Registration<control::Stismc> {
  using G = control::StismcGains;
  static constexpr std::string_view kName = "stismc";
  static constexpr std::string_view kDescription =
      "STISMC baseline, super-twisting integral sliding mode (reconstruction, docs/baselines.md §3)";
  static constexpr std::array kFields{
      EnumField<&GainSet::stismc, &G::variant, kStismcVariantWords, kStismcVariantValues>("variant"),
      PerDofField<&GainSet::stismc, &G::lambda>("lambda", "1/s"),
      PerDofField<&GainSet::stismc, &G::C>("C", "1/s"),
      PerDofField<&GainSet::stismc, &G::k1>("k1", "U^(1/2)/s, U the unit of sigma"),
      PerDofField<&GainSet::stismc, &G::k2>("k2", "U/s, U the unit of sigma"),
      EnumField<&GainSet::stismc, &G::vf_dot_mode, kVfDotModeWords, kVfDotModeValues>("vf_dot_mode"),
      ScalarField<&GainSet::stismc, &G::vf_dot_filter_time_constant>("vf_dot_filter_time_constant", "s"),
  };
  static void Validate(const GainSet& g) { g.stismc.Validate(); }
  template <class Variant>
  static void Emplace(Variant& v, const model::Vehicle& vehicle, const GainSet& g) {
    v.template emplace<control::Stismc>(vehicle, g.stismc);
  }
};

template <>
struct Registration<control::Pid> {
  using G = control::PidGains;
  static constexpr std::string_view kName = "pid";
  static constexpr std::string_view kDescription = "PID baseline, task-space computed torque (control/pid.hpp)";
  static constexpr std::array kFields{
      PerDofField<&GainSet::pid, &G::kp>("kp", "1/s^2"),
      PerDofField<&GainSet::pid, &G::ki>("ki", "1/s^3"),
      PerDofField<&GainSet::pid, &G::kd>("kd", "1/s"),
  };
  static void Validate(const GainSet& g) { g.pid.Validate(); }
  template <class Variant>
  static void Emplace(Variant& v, const model::Vehicle& vehicle, const GainSet& g) {
    v.template emplace<control::Pid>(vehicle, g.pid);
  }
};

template <>
struct Registration<control::OpenLoop> {
  static constexpr std::string_view kName = "open_loop";
  static constexpr std::string_view kDescription =
      "open loop: plays back the scenario's open_loop schedule of wrenches or thruster commands (docs/scenarios.md)";
  static constexpr std::array<GainField, 0> kFields{};
  static void Validate(const GainSet& /*g*/) {}  // the schedule is checked when the controller is built
  template <class Variant>
  static void Emplace(Variant& v, const model::Vehicle& /*vehicle*/, const GainSet& g) {
    v.template emplace<control::OpenLoop>(g.open_loop);
  }
};

// ------------------------------------------------------------------------------------------------- observers

template <>
struct Registration<observer::Eshsmo> {
  using G = observer::EshsmoGains;
  static constexpr std::string_view kName = "eshsmo";
  static constexpr std::string_view kDescription =
      "ESHSMO, the paper's extended-state higher-order sliding-mode observer [Paper, Eq. (12)]";
  static constexpr std::array kFields{
      ScalarField<&GainSet::eshsmo, &G::l1>("l1", "-"),       ScalarField<&GainSet::eshsmo, &G::l2>("l2", "-"),
      ScalarField<&GainSet::eshsmo, &G::beta1>("beta1", "-"), ScalarField<&GainSet::eshsmo, &G::beta2>("beta2", "-"),
      ScalarField<&GainSet::eshsmo, &G::beta3>("beta3", "-"),
  };
  static void Validate(const GainSet& g) { g.eshsmo.Validate(); }
  template <class Variant>
  static void Emplace(Variant& v, const model::Vehicle& vehicle, const GainSet& g) {
    v.template emplace<observer::Eshsmo>(vehicle, g.eshsmo);
  }
};

template <>
struct Registration<observer::Ffteso> {
  using G = observer::FftesoGains;
  static constexpr std::string_view kName = "ffteso";
  static constexpr std::string_view kDescription =
      "FFTESO baseline, fast finite-time extended state observer (reconstruction, docs/baselines.md §4)";
  static constexpr std::array kFields{
      ScalarField<&GainSet::ffteso, &G::lambda1>("lambda1", "-"),
      ScalarField<&GainSet::ffteso, &G::lambda2>("lambda2", "-"),
      ScalarField<&GainSet::ffteso, &G::k1>("k1", "-"),
      ScalarField<&GainSet::ffteso, &G::k2>("k2", "-"),
      ScalarField<&GainSet::ffteso, &G::alpha>("alpha", "-"),
  };
  static void Validate(const GainSet& g) { g.ffteso.Validate(); }
  template <class Variant>
  static void Emplace(Variant& v, const model::Vehicle& vehicle, const GainSet& g) {
    v.template emplace<observer::Ffteso>(vehicle, g.ffteso);
  }
};

template <>
struct Registration<observer::NoObserver> {
  static constexpr std::string_view kName = "none";
  static constexpr std::string_view kDescription = "no observer: every estimate is zero";
  static constexpr std::array<GainField, 0> kFields{};
  static void Validate(const GainSet& /*g*/) {}
  template <class Variant>
  static void Emplace(Variant& v, const model::Vehicle& /*vehicle*/, const GainSet& /*g*/) {
    v.template emplace<observer::NoObserver>();
  }
};

// ------------------------------------------------------------------------------------------------- the kind lists

/// The registered controllers and observers, in the order the CLI lists them.
using Controllers = KindList<control::Fstsmc, control::Stismc, control::Pid, control::OpenLoop>;
using Observers = KindList<observer::Eshsmo, observer::Ffteso, observer::NoObserver>;

}  // namespace uuvsmc::registry::builtin
