#include "uuvsmc/campaign/sample.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <utility>

#include "uuvsmc/campaign/envelope.hpp"
#include "uuvsmc/campaign/sampling.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/registry/registry.hpp"
#include "uuvsmc/scenario/limits.hpp"
#include "uuvsmc/sim/run_types.hpp"
#include "uuvsmc/app/certify_defaults.hpp"
#include "uuvsmc/verify/certify_controller.hpp"
#include "uuvsmc/verify/certify_run.hpp"
#include "uuvsmc/verify/observer_bounds.hpp"

namespace uuvsmc::campaign {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// The field's relative path under `base_dir` (a relative file name in the campaign file is the campaign folder's).
std::string InBaseDir(const std::string& name_or_file, const std::filesystem::path& base_dir) {
  const std::filesystem::path p(name_or_file);
  if (name_or_file.empty() || registry::FindVehicle(name_or_file) != nullptr || !p.is_relative()) return name_or_file;
  if (p.extension() != ".yaml" && p.extension() != ".yml") return name_or_file;
  return (base_dir / p).string();
}

/// Re-throws an InputError of a resolution step under the campaign key that caused it.
template <class F>
auto UnderKey(const std::string& key, F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    if (e.field().rfind("campaign.", 0) == 0) throw;
    throw InputError(key, e.value(), e.allowed() + " (" + e.field() + ")");
  }
}

Vector6* SignalMember(scenario::Signal6& s, const std::string& key) {
  if (key == "offset") return &s.offset;
  if (key == "amplitude") return &s.amplitude;
  if (key == "frequency") return &s.frequency;
  if (key == "phase") return &s.phase;
  if (key == "phase2") return &s.phase2;
  return nullptr;
}

double* PlantMember(model::VehiclePerturbation& p, const std::string& key) {
  if (key == "mass") return &p.mass;
  if (key == "inertia") return &p.inertia;
  if (key == "added_mass") return &p.added_mass;
  if (key == "linear_damping") return &p.linear_damping;
  if (key == "quadratic_damping") return &p.quadratic_damping;
  return nullptr;
}

const registry::GainField* FindGainField(const FieldPath& f, const app::Experiment& ex) {
  const registry::GainsKind* kind = f.kind == FieldKind::kControllerGain ? registry::FindController(ex.controller)
                                                                         : registry::FindObserver(ex.observer);
  if (kind == nullptr) return nullptr;
  for (const registry::GainField& g : kind->fields) {
    if (g.key == f.key) return &g;
  }
  return nullptr;
}

double AngleScale(const FieldPath& f) { return f.index >= 3 ? kDeg : 1.0; }

nlohmann::json Number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
nlohmann::json Number(const std::optional<double>& x) { return x ? Number(*x) : nlohmann::json(nullptr); }

/// max |sᵢ(t)| over the samples t = kΔt ≥ fromᵢ of the controller's sliding variable (NaN once a NaN is seen): O(1) memory, noexcept and allocation-free per sample.
class SlidingMaxAfter {
 public:
  explicit SlidingMaxAfter(const Vector6& from) : from_(from) {}
  void Begin(const sim::RunInfo& info) {
    dt_ = info.dt;
    max_.setConstant(-1.0);
  }
  void OnSample(const sim::SampleView& view) noexcept {
    if (view.sliding_variable == nullptr) return;
    const double t = static_cast<double>(view.k) * dt_;
    for (int i = 0; i < 6; ++i) {
      if (t < from_[i] || std::isnan(max_[i])) continue;
      const double a = std::abs((*view.sliding_variable)[i]);
      if (std::isnan(a) || a > max_[i]) max_[i] = a;
    }
  }
  void End(const sim::RunStatus& /*status*/) noexcept {}
  /// The maxima; nullopt for a DOF no sample reached (T₃ beyond the horizon).
  [[nodiscard]] std::array<std::optional<double>, 6> max() const noexcept {
    std::array<std::optional<double>, 6> m;
    for (int i = 0; i < 6; ++i) {
      if (!(max_[i] < 0.0)) m[static_cast<std::size_t>(i)] = max_[i];
    }
    return m;
  }

 private:
  Vector6 from_;
  double dt_{0.0};
  Vector6 max_{Vector6::Constant(-1.0)};
};

}  // namespace

app::Experiment BuildBaseExperiment(const BaseSpec& base, const std::filesystem::path& base_dir) {
  app::Experiment ex;
  ex.scenario = UnderKey("campaign.base.scenario", [&] {
    const std::filesystem::path path(base.scenario);
    if (path.extension() == ".yaml" || path.extension() == ".yml") {
      return io::LoadScenarioYaml(path.is_relative() ? base_dir / path : path, "campaign.base.scenario");
    }
    return scenario::FindBuiltinScenario(base.scenario);
  });
  if (!base.controller.empty() && registry::FindController(base.controller) == nullptr) {
    throw InputError("campaign.base.controller", base.controller,
                     "one of " + registry::Names(registry::Controllers(), ", "));
  }
  if (!base.observer.empty() && registry::FindObserver(base.observer) == nullptr) {
    throw InputError("campaign.base.observer", base.observer, "one of " + registry::Names(registry::Observers(), ", "));
  }
  ex.controller = base.controller.empty() ? ex.scenario.default_controller : base.controller;
  ex.observer = base.observer.empty() ? ex.scenario.default_observer : base.observer;
  if (!base.gains.empty() && base.gains != "paper") {
    const std::filesystem::path path(base.gains);
    ex.gains = io::LoadGainsYaml((path.is_relative() ? base_dir / path : path).string(), "campaign.base.gains");
    if (base.controller.empty() && ex.gains.controller_given) ex.controller = ex.gains.controller_type;
    if (base.observer.empty() && ex.gains.observer_given) ex.observer = ex.gains.observer_type;
  }
  const registry::IntegratorEntry* integrator = registry::FindIntegrator(base.integrator);
  if (integrator == nullptr) {
    throw InputError("campaign.base.integrator", base.integrator,
                     "one of " + registry::Names(registry::Integrators(), ", "));
  }
  ex.options.integrator = integrator->kind;
  if (base.attitude == "quaternion") {
    ex.options.attitude = sim::AttitudeKind::kQuaternion;
  } else if (base.attitude != "euler") {
    throw InputError("campaign.base.attitude", base.attitude, "one of euler, quaternion");
  }
  namespace limits = scenario::limits;
  if (base.dt) {
    if (!(*base.dt >= limits::kDtMin && *base.dt <= limits::kDtMax)) {
      throw InputError("campaign.base.dt", FormatValue(*base.dt), limits::kDtAllowed);
    }
    ex.scenario.dt = *base.dt;
  }
  if (base.t_end) {
    if (!(*base.t_end > 0.0 && *base.t_end <= limits::kTEndMax)) {
      throw InputError("campaign.base.t_end", FormatValue(*base.t_end), limits::kTEndAllowed);
    }
    ex.scenario.t_end = *base.t_end;
  }
  if (ex.scenario.t_end < ex.scenario.dt) {
    throw InputError("campaign.base.t_end", FormatValue(ex.scenario.t_end),
                     "a horizon of at least one control period (dt = " + FormatValue(ex.scenario.dt) + " s)");
  }
  ex.options.seed = base.noise_seed;
  UnderKey("campaign.base.vehicle", [&] {
    app::ResolveVehicles(ex, InBaseDir(base.vehicle, base_dir), InBaseDir(base.plant_vehicle, base_dir));
    return 0;
  });
  UnderKey("campaign.base", [&] {
    ex.Validate();
    return 0;
  });
  UnderKey("campaign.base.t_end", [&] {
    return sim::CheckRunLength(ex.scenario.t_end, ex.scenario.dt, ex.scenario.observer_substeps,
                               "campaign.base.t_end", "scenario.observer_substeps");
  });
  ex.gains.controller_type = ex.controller;
  ex.gains.observer_type = ex.observer;
  ex.gains.controller_given = true;
  ex.gains.observer_given = true;
  return ex;
}

double GetFieldValue(const app::Experiment& ex, const FieldPath& f) {
  switch (f.kind) {
    case FieldKind::kPlant: {
      model::VehiclePerturbation p = ex.plant_perturbation;
      return 1.0 + *PlantMember(p, f.key);
    }
    case FieldKind::kCurrent: {
      scenario::Signal6 s = ex.scenario.current;
      return (*SignalMember(s, f.key))[f.index];
    }
    case FieldKind::kDisturbance: {
      scenario::Signal6 s = ex.scenario.disturbance;
      return (*SignalMember(s, f.key))[f.index];
    }
    case FieldKind::kEta0: return ex.scenario.eta0[f.index] / AngleScale(f);
    case FieldKind::kVr0: return ex.scenario.v_r0[f.index] / AngleScale(f);
    case FieldKind::kControllerGain:
    case FieldKind::kObserverGain: {
      if (f.factor) return 1.0;
      const registry::GainField* g = FindGainField(f, ex);
      return g->shape == registry::FieldShape::kPerDof ? g->get_per_dof(ex.gains)[f.index] : g->get_scalar(ex.gains);
    }
    case FieldKind::kNoiseSeed: return static_cast<double>(ex.options.seed);
  }
  return 0.0;
}

void SetFieldValue(app::Experiment& ex, const FieldPath& f, double value, const app::Experiment& base) {
  switch (f.kind) {
    case FieldKind::kPlant:
      *PlantMember(ex.plant_perturbation, f.key) = value - 1.0;
      *PlantMember(ex.scenario.plant_perturbation, f.key) = value - 1.0;
      return;
    case FieldKind::kCurrent: (*SignalMember(ex.scenario.current, f.key))[f.index] = value; return;
    case FieldKind::kDisturbance: (*SignalMember(ex.scenario.disturbance, f.key))[f.index] = value; return;
    case FieldKind::kEta0: ex.scenario.eta0[f.index] = value * AngleScale(f); return;
    case FieldKind::kVr0: ex.scenario.v_r0[f.index] = value * AngleScale(f); return;
    case FieldKind::kControllerGain:
    case FieldKind::kObserverGain: {
      const registry::GainField* g = FindGainField(f, ex);
      if (f.factor) {
        g->set_per_dof(ex.gains, g->get_per_dof(base.gains) * value);
      } else if (g->shape == registry::FieldShape::kPerDof) {
        Vector6 v = g->get_per_dof(ex.gains);
        v[f.index] = value;
        g->set_per_dof(ex.gains, v);
      } else {
        g->set_scalar(ex.gains, value);
      }
      return;
    }
    case FieldKind::kNoiseSeed: ex.options.seed = static_cast<std::uint64_t>(value); return;
  }
}

std::vector<double> SampleValues(const CampaignSpec& spec, const app::Experiment& base,
                                 const std::vector<std::vector<double>>& points, std::int64_t index) {
  const std::int64_t point = index / spec.samples;
  const auto k = static_cast<std::uint64_t>(index % spec.samples);
  std::vector<double> values;
  values.reserve(spec.vary.size() + spec.sweep.size());
  for (const VaryEntry& e : spec.vary) {
    values.push_back(Draw(e.distribution, GetFieldValue(base, e.field), spec.seed, k, FieldStream(e.field.path)));
  }
  for (std::size_t j = 0; j < spec.sweep.size(); ++j) values.push_back(points[static_cast<std::size_t>(point)][j]);
  return values;
}

app::Experiment SampleExperiment(const CampaignSpec& spec, const app::Experiment& base,
                                 const std::vector<double>& values) {
  app::Experiment ex = base;
  // A field is in vary or in sweep, never both (the parser refuses it), so the order does not matter.
  std::size_t j = 0;
  for (const VaryEntry& e : spec.vary) SetFieldValue(ex, e.field, values[j++], base);
  for (const SweepEntry& e : spec.sweep) SetFieldValue(ex, e.field, values[j++], base);
  ex.Validate();
  return ex;
}

std::vector<std::string> Columns(const CampaignSpec& spec) {
  std::vector<std::string> c{"idx", "point", "k"};
  for (const VaryEntry& e : spec.vary) c.push_back(e.field.path);
  for (const SweepEntry& e : spec.sweep) c.push_back(e.field.path);
  for (const char* s : {"status", "fail_time", "message", "fail_state"}) c.emplace_back(s);
  const auto per_dof = [&](const std::string& prefix) {
    for (const char* d : kDofNames) c.push_back(prefix + "_" + d);
  };
  for (const std::string& r : RecordNames()) {
    if (!spec.records(r) || r == "status" || r == "envelope") continue;
    if (r == "rmse" || r == "convergence_time" || r == "steady_state_error" || r == "final_error" ||
        r == "current_rmse" || r == "disturbance_rmse") {
      per_dof(r);
    } else if (r == "sliding_bound") {
      per_dof("t3");
      per_dof("ultimate_s");
      per_dof("max_s_after_t3");
    } else {
      c.push_back(r);
    }
  }
  return c;
}

std::size_t FirstMetricColumn(const CampaignSpec& spec) { return 3 + spec.vary.size() + spec.sweep.size() + 4; }

SlidingCertificate CertifySliding(const app::Experiment& ex) {
  SlidingCertificate out;
  const bool eshsmo = ex.observer == "eshsmo";
  if (ex.controller != "fstsmc" || !(eshsmo || ex.observer == "none")) return out;
  verify::CertifyAssumptions a;
  verify::Theorem2Options options;
  options.simulate = false;
  options.sample_dt = ex.scenario.dt;
  try {
    std::array<std::string, 10> provenance;
    a = app::DeriveCertifyDefaults(model::Vehicle(ex.vehicle.vehicle.params), ex.vehicle.vehicle.name, ex.scenario,
                                   ex.gains.fstsmc, &provenance);
    if (eshsmo) {
      const Vector6 y =
          verify::GammaDotBound(ex.gains.eshsmo, a, ex.gains.fstsmc.C.asDiagonal().toDenseMatrix());
      if (!y.allFinite()) return out;  // Theorem 1's sliding condition fails: no Y, Theorem 2 not evaluated
      a.gamma_dot_bound = y;
    } else {
      a.gamma_dot_bound = Vector6::Constant(verify::kDefaultGammaDotBoundWithoutObserver);
    }
  } catch (const InputError&) {
    return out;
  }
  // The inputs CertifyTheorem2 reads, as their bytes: the cache key.
  const control::FstsmcGains& g = ex.gains.fstsmc;
  std::vector<double> key;
  key.reserve(64);
  const Vector6& y = *a.gamma_dot_bound;
  for (const Vector6* v : {&g.K1, &g.K2, &g.K3, &g.K4, &g.C, &y, &std::as_const(a.s0_bound), &std::as_const(a.z0_bound)}) {
    key.insert(key.end(), v->data(), v->data() + 6);
  }
  key.push_back(g.m);
  key.push_back(a.kappa_fraction);
  key.push_back(options.sample_dt);
  thread_local std::vector<double> cached_key;
  thread_local SlidingCertificate cached;
  const auto same = [&] {
    if (cached_key.size() != key.size()) return false;
    for (std::size_t i = 0; i < key.size(); ++i) {
      if (std::bit_cast<std::uint64_t>(key[i]) != std::bit_cast<std::uint64_t>(cached_key[i])) return false;
    }
    return true;
  };
  if (same()) return cached;
  try {
    const verify::TheoremReport report = verify::CertifyTheorem2(g, a, options);
    std::array<int, 6> found{};
    if (report.verdict == verify::Verdict::kProven) {
      for (const verify::CertifiedBound& b : report.bounds) {
        if (!b.dof || !b.value || *b.dof < 0 || *b.dof >= 6) continue;
        if (b.id == "T3") out.t3[*b.dof] = *b.value, found[static_cast<std::size_t>(*b.dof)] |= 1;
        if (b.id == "ultimate_s") out.ultimate_s[*b.dof] = *b.value, found[static_cast<std::size_t>(*b.dof)] |= 2;
      }
      out.proven = true;
      for (const int f : found) out.proven = out.proven && f == 3;
    }
  } catch (const InputError&) {
    out = SlidingCertificate{};
  }
  cached_key = key;
  cached = out;
  return out;
}

nlohmann::json RunSample(const CampaignSpec& spec, const app::Experiment& base,
                         const std::vector<std::vector<double>>& points, std::int64_t index) {
  return RunSample(spec, base, points, index, nullptr);
}

nlohmann::json RunSample(const CampaignSpec& spec, const app::Experiment& base,
                         const std::vector<std::vector<double>>& points, std::int64_t index,
                         std::vector<float>* series) {
  if (series != nullptr) series->clear();
  nlohmann::json row = nlohmann::json::array();
  row.push_back(index);
  row.push_back(index / spec.samples);
  row.push_back(index % spec.samples);
  const std::vector<double> values = SampleValues(spec, base, points, index);
  for (const double v : values) row.push_back(Number(v));
  const std::size_t metric_count = Columns(spec).size() - FirstMetricColumn(spec);
  app::Experiment ex;
  try {
    ex = SampleExperiment(spec, base, values);
  } catch (const InputError& e) {
    row.push_back("invalid");
    row.push_back(nullptr);
    row.push_back(e.what());
    row.push_back(nullptr);
    for (std::size_t i = 0; i < metric_count; ++i) row.push_back(nullptr);
    return row;
  }
  const bool sliding = spec.records("bound_ok") || spec.records("sliding_bound");
  const SlidingCertificate certificate = sliding ? CertifySliding(ex) : SlidingCertificate{};
  SlidingMaxAfter tracker(certificate.t3);
  EnvelopeSink envelope;
  const bool record_envelope = series != nullptr && spec.records("envelope");
  sim::TeeSink<SlidingMaxAfter, EnvelopeSink> both(tracker, envelope);
  const app::ExperimentResult result =
      certificate.proven ? (record_envelope ? app::RunExperimentOnline(ex, sim::SinkRef(both))
                                            : app::RunExperimentOnline(ex, sim::SinkRef(tracker)))
                         : (record_envelope ? app::RunExperimentOnline(ex, sim::SinkRef(envelope))
                                            : app::RunExperimentOnline(ex));
  if (record_envelope && result.run.status.ok()) *series = envelope.Series();
  const std::array<std::optional<double>, 6> measured = tracker.max();
  const sim::RunStatus& status = result.run.status;
  row.push_back(sim::ToString(status.code));
  if (status.ok()) {
    row.push_back(nullptr);
    row.push_back("");
    row.push_back(nullptr);
  } else {
    row.push_back(Number(status.t));
    row.push_back(status.message);
    nlohmann::json state = nlohmann::json::array();
    for (int i = 0; i < 12; ++i) state.push_back(Number(status.state[i]));
    row.push_back(state.dump());
  }
  const metrics::RunMetrics& m = result.metrics;
  const auto per_dof = [&](const Vector6& v) {
    for (int i = 0; i < 6; ++i) row.push_back(Number(v[i]));
  };
  const auto per_dof_opt = [&](const metrics::Array6& v) {
    for (const auto& x : v) row.push_back(Number(x));
  };
  for (const std::string& r : RecordNames()) {
    if (!spec.records(r) || r == "status" || r == "envelope") continue;
    if (r == "rmse") {
      per_dof(m.tracking.rmse);
    } else if (r == "convergence_time") {
      per_dof_opt(m.tracking.convergence_time);
    } else if (r == "steady_state_error") {
      per_dof(m.tracking.steady_state_error);
    } else if (r == "final_error") {
      per_dof(m.tracking.final_error);
    } else if (r == "current_rmse" || r == "disturbance_rmse") {
      if (m.observer) {
        per_dof(r == "current_rmse" ? m.observer->current_rmse : m.observer->disturbance_rmse);
      } else {
        for (int i = 0; i < 6; ++i) row.push_back(nullptr);
      }
    } else if (r == "saturation_fraction") {
      row.push_back(Number(m.thrust.saturation_fraction));
    } else if (r == "chattering") {
      double c = m.thrust.total_variation_per_s.size() > 0 ? m.thrust.total_variation_per_s.maxCoeff() : 0.0;
      row.push_back(Number(c));
    } else if (r == "energy") {
      row.push_back(Number(m.thrust.energy));
    } else if (r == "bound_ok") {
      if (!certificate.proven) {
        row.push_back(nullptr);
      } else {
        // measured ≤ certified in every DOF the run reached after T₃ (a NaN or a failed run count as exceeded); a DOF
        // whose T₃ lies beyond the horizon holds vacuously; no DOF reached: nothing compared, null.
        bool within = status.ok();
        bool compared = false;
        for (std::size_t i = 0; i < 6; ++i) {
          if (!measured[i]) continue;
          compared = true;
          within = within && *measured[i] <= certificate.ultimate_s[static_cast<int>(i)];
        }
        row.push_back(compared || !status.ok() ? nlohmann::json(within ? 1 : 0) : nlohmann::json(nullptr));
      }
    } else if (r == "sliding_bound") {
      for (int i = 0; i < 6; ++i) row.push_back(certificate.proven ? Number(certificate.t3[i]) : nlohmann::json(nullptr));
      for (int i = 0; i < 6; ++i) {
        row.push_back(certificate.proven ? Number(certificate.ultimate_s[i]) : nlohmann::json(nullptr));
      }
      for (int i = 0; i < 6; ++i) row.push_back(certificate.proven ? Number(measured[static_cast<std::size_t>(i)]) : nlohmann::json(nullptr));
    }
  }
  return row;
}

}  // namespace uuvsmc::campaign
