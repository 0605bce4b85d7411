#include "uuvsmc/registry/registry.hpp"

#include <array>
#include <string>
#include <type_traits>
#include <variant>

#include "builtin.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/bluerov2_heavy.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

namespace uuvsmc::registry {
namespace {

using builtin::KindList;
using builtin::Registration;

template <class... Kinds>
constexpr std::array<GainsKind, sizeof...(Kinds)> KindTable(KindList<Kinds...> /*list*/) {
  return {GainsKind{Registration<Kinds>::kName, Registration<Kinds>::kDescription, Registration<Kinds>::kFields,
                    &Registration<Kinds>::Validate}...};
}

constexpr auto kControllers = KindTable(builtin::Controllers{});
constexpr auto kObservers = KindTable(builtin::Observers{});

constexpr std::array kIntegrators{
    IntegratorEntry{"cvode", "SUNDIALS CVODE (Adams), re-initialised at every sample; the reproduction's",
                    sim::IntegratorKind::kCvode},
    IntegratorEntry{"arkode", "SUNDIALS ARKODE ERKStep (Zonneveld 5-3-4), reset at every sample",
                    sim::IntegratorKind::kArkode},
    IntegratorEntry{"rk4", "fixed-step classical Runge-Kutta 4", sim::IntegratorKind::kRk4},
};

constexpr std::array kVehicles{
    VehicleEntry{"paper", "the paper's 6-DOF, 8-thruster UUV [Paper, Table 1]", &model::VehicleParams::Paper,
                 &model::ThrusterLayout::Paper},
    VehicleEntry{"bluerov2-heavy",
                 "BlueROV2 Heavy, 8 T200 thrusters at 16 V (von Benzon et al. 2022; Wu 2018; docs/vehicles.md)",
                 &model::VehicleParams::BlueRov2Heavy, &model::BlueRov2HeavyThrusters},
};

constexpr std::array kPaths{
    PathEntry{"helix", "helix about the centre [Paper, Eq. (54)]", "center, radius, omega, descent_rate"},
    PathEntry{"setpoint", "constant pose: the centre", "center"},
    PathEntry{"line", "start pose to end pose, minimum-jerk time law, then holds the end",
              "start, end, speed | duration, t_start"},
    PathEntry{"waypoints", "quintic segments through poses, Catmull-Rom velocities, at rest at both ends",
              "waypoints, speed | times, heading"},
    PathEntry{"lawnmower", "survey rows joined by U-turns of two quarter circles, at rest at every join",
              "origin, heading, row_length, spacing, rows, depth, speed, turn_radius"},
    PathEntry{"table", "CSV rows t,x,y,z,phi,theta,psi, natural cubic spline", "file, angle_unit"},
};

template <class Entry, std::size_t N>
const Entry* FindByName(const std::array<Entry, N>& entries, std::string_view name) noexcept {
  for (const Entry& e : entries) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

template <class Entry, std::size_t N, class Kind>
const Entry* FindByKind(const std::array<Entry, N>& entries, Kind kind) noexcept {
  for (const Entry& e : entries) {
    if (e.kind == kind) return &e;
  }
  return nullptr;
}

// The closed-loop dispatch: a variant over the registered types of each list, filled by the factory of the kind
// whose name matches, then one std::visit over both.
template <class List>
struct VariantOf;
template <class... Kinds>
struct VariantOf<KindList<Kinds...>> {
  using type = std::variant<std::monostate, Kinds...>;
};

template <class... Kinds>
bool EmplaceByName(std::variant<std::monostate, Kinds...>& v, std::string_view name, const model::Vehicle& vehicle,
                   const GainSet& gains) {
  return ((name == Registration<Kinds>::kName ? (Registration<Kinds>::Emplace(v, vehicle, gains), true) : false) ||
          ...);
}

}  // namespace

std::span<const GainsKind> Controllers() noexcept { return kControllers; }
std::span<const GainsKind> Observers() noexcept { return kObservers; }
std::span<const IntegratorEntry> Integrators() noexcept { return kIntegrators; }
std::span<const VehicleEntry> Vehicles() noexcept { return kVehicles; }
std::span<const PathEntry> Paths() noexcept { return kPaths; }

const GainsKind* FindController(std::string_view name) noexcept { return FindByName(kControllers, name); }
const GainsKind* FindObserver(std::string_view name) noexcept { return FindByName(kObservers, name); }
const IntegratorEntry* FindIntegrator(std::string_view name) noexcept { return FindByName(kIntegrators, name); }
const VehicleEntry* FindVehicle(std::string_view name) noexcept { return FindByName(kVehicles, name); }
const PathEntry* FindPath(std::string_view name) noexcept { return FindByName(kPaths, name); }
const IntegratorEntry* FindIntegrator(sim::IntegratorKind kind) noexcept { return FindByKind(kIntegrators, kind); }

namespace {

// Fills one variant per kind list by name, then one std::visit over both runs the loop; `run` receives the
// controller and observer and returns the result.
template <class Run>
sim::RunResult Dispatch(std::string_view controller, std::string_view observer, const GainSet& gains,
                        const scenario::Scenario& scenario, const model::Vehicle& vehicle, const Run& run) {
  // The open_loop controller plays the scenario's schedule unless the gains carry their own.
  GainSet with_schedule;
  const GainSet* g = &gains;
  if (controller == Registration<control::OpenLoop>::kName && !gains.open_loop && scenario.open_loop) {
    with_schedule = gains;
    with_schedule.open_loop = scenario.open_loop;
    g = &with_schedule;
  }
  typename VariantOf<builtin::Controllers>::type c;
  if (!EmplaceByName(c, controller, vehicle, *g)) {
    throw InputError("--controller", std::string(controller), "one of " + Names(Controllers(), ", "));
  }
  typename VariantOf<builtin::Observers>::type o;
  if (!EmplaceByName(o, observer, vehicle, *g)) {
    throw InputError("--observer", std::string(observer), "one of " + Names(Observers(), ", "));
  }
  return std::visit(
      [&](auto& ctrl, auto& obs) -> sim::RunResult {
        using C = std::decay_t<decltype(ctrl)>;
        using O = std::decay_t<decltype(obs)>;
        if constexpr (std::is_same_v<C, std::monostate> || std::is_same_v<O, std::monostate>) {
          return {};  // unreachable: both were emplaced above
        } else {
          return run(ctrl, obs);
        }
      },
      c, o);
}

}  // namespace

sim::RunResult RunClosedLoop(std::string_view controller, std::string_view observer, const GainSet& gains,
                             const scenario::Scenario& scenario, const model::Vehicle& vehicle,
                             const model::ThrusterLayout& layout, const sim::SimOptions& options) {
  return Dispatch(controller, observer, gains, scenario, vehicle, [&](auto& ctrl, auto& obs) {
    return sim::RunClosedLoop(scenario, vehicle, layout, ctrl, obs, options);
  });
}

sim::RunResult RunClosedLoop(std::string_view controller, std::string_view observer, const GainSet& gains,
                             const scenario::Scenario& scenario, const model::Vehicle& vehicle,
                             const model::ThrusterLayout& layout, const sim::SimOptions& options, sim::SinkRef sink) {
  return Dispatch(controller, observer, gains, scenario, vehicle, [&](auto& ctrl, auto& obs) {
    return sim::RunClosedLoop(scenario, vehicle, layout, ctrl, obs, options, sink);
  });
}

sim::RunResult RunClosedLoop(std::string_view controller, std::string_view observer, const GainSet& gains,
                             const scenario::Scenario& scenario, const model::Vehicle& nominal,
                             const model::Vehicle& plant, const model::ThrusterLayout& layout,
                             const sim::SimOptions& options) {
  return Dispatch(controller, observer, gains, scenario, nominal, [&](auto& ctrl, auto& obs) {
    return sim::RunClosedLoop(scenario, plant, layout, ctrl, obs, options);
  });
}

sim::RunResult RunClosedLoop(std::string_view controller, std::string_view observer, const GainSet& gains,
                             const scenario::Scenario& scenario, const model::Vehicle& nominal,
                             const model::Vehicle& plant, const model::ThrusterLayout& layout,
                             const sim::SimOptions& options, sim::SinkRef sink) {
  return Dispatch(controller, observer, gains, scenario, nominal, [&](auto& ctrl, auto& obs) {
    return sim::RunClosedLoop(scenario, plant, layout, ctrl, obs, options, sink);
  });
}

}  // namespace uuvsmc::registry
