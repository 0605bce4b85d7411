// The tune and benchmark reports (docs/report.md "What the page shows"): the data documents of a `tune --history`
// file and of a benchmark results folder (benchmarks/report.py's report.json, or a raw Google Benchmark JSON).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "docs.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace uuvsmc::report {
namespace {

using nlohmann::json;

constexpr const char* kTuneKind = "uuvsmc tune history";  // io::kTuneHistoryKind (io/tune_history.hpp)
constexpr std::array<const char*, 6> kDofName{"x", "y", "z", "φ", "θ", "ψ"};
constexpr std::array<const char*, 5> kEshsmoGains{"beta1", "beta2", "beta3", "l1", "l2"};
/// start, returned, paper: grey, the run's blue, the paper's red.
constexpr std::array<const char*, 3> kWhich{"start", "returned", "paper"};
constexpr std::array<const char*, 3> kWhichColour{"#7f7f7f", "#1f77b4", "#d62728"};

json Figure(const std::string& id, const std::string& title, const std::string& caption, json traces, json layout,
            const std::string& note) {
  return {{"figure", {{"id", id}, {"title", title}, {"caption", caption}, {"note", note},
                      {"traces", std::move(traces)}, {"layout", std::move(layout)}}}};
}

json Table(const std::string& id, const std::string& title, json columns, json rows) {
  return {{"table", {{"id", id}, {"title", title}, {"columns", std::move(columns)}, {"rows", std::move(rows)}}}};
}

json Section(const std::string& title, const std::string& text, json items) {
  return {{"title", title}, {"text", text}, {"items", std::move(items)}};
}

std::string Num(const json& v, const char* format = "{:.6g}") {
  if (!v.is_number()) return v.is_null() ? "—" : v.dump();
  return fmt::format(fmt::runtime(format), v.get<double>());
}

json Cell(const std::string& v, const std::string& cls = "", json data = nullptr) {
  json c = {{"v", v}};
  if (!cls.empty()) c["cls"] = cls;
  if (!data.is_null()) c["data"] = std::move(data);
  return c;
}

/// A JSON document read against what uuvsmc writes: every member looked up names the file and its path
/// ("controller.history[3].objective") when it is missing or of another type.
class Reader {
 public:
  Reader(std::string display, std::string what) : display_(std::move(display)), what_(std::move(what)) {}

  enum class Type { kObject, kArray, kNumber, kNumberOrNull, kString, kBool, kAny };

  const json& Get(const json& parent, const std::string& key, const std::string& path, Type type) const {
    const std::string name = path.empty() ? key : path + "." + key;
    if (!parent.is_object() || !parent.contains(key)) Fail(name, "(missing)", TypeName(type));
    const json& v = parent.at(key);
    if (!Is(v, type)) Fail(name, v.is_null() ? "null" : Short(v), TypeName(type));
    return v;
  }
  const json* Find(const json& parent, const std::string& key, const std::string& path, Type type) const {
    if (!parent.is_object() || !parent.contains(key)) return nullptr;
    return &Get(parent, key, path, type);
  }
  /// An array of n numbers (or nulls).
  const json& Numbers(const json& parent, const std::string& key, const std::string& path, std::size_t n) const {
    const json& a = Get(parent, key, path, Type::kArray);
    const std::string name = path.empty() ? key : path + "." + key;
    if (a.size() != n) Fail(name, fmt::format("(an array of {})", a.size()), fmt::format("an array of {} numbers", n));
    for (std::size_t i = 0; i < n; ++i) {
      if (!Is(a[i], Type::kNumberOrNull)) Fail(fmt::format("{}[{}]", name, i), Short(a[i]), "a number");
    }
    return a;
  }
  [[noreturn]] void Fail(const std::string& name, const std::string& value, const std::string& allowed) const {
    throw InputError(display_ + ": " + name, value, allowed + " (" + what_ + ")");
  }
  [[nodiscard]] const std::string& display() const { return display_; }

 private:
  static bool Is(const json& v, Type t) {
    switch (t) {
      case Type::kObject: return v.is_object();
      case Type::kArray: return v.is_array();
      case Type::kNumber: return v.is_number();
      case Type::kNumberOrNull: return v.is_number() || v.is_null();
      case Type::kString: return v.is_string();
      case Type::kBool: return v.is_boolean();
      case Type::kAny: return true;
    }
    return false;
  }
  static std::string TypeName(Type t) {
    switch (t) {
      case Type::kObject: return "an object";
      case Type::kArray: return "an array";
      case Type::kNumber: return "a number";
      case Type::kNumberOrNull: return "a number (or null)";
      case Type::kString: return "a string";
      case Type::kBool: return "true or false";
      case Type::kAny: return "a value";
    }
    return "a value";
  }
  static std::string Short(const json& v) {
    std::string s = v.dump();
    return s.size() > 40 ? s.substr(0, 37) + "..." : s;
  }
  std::string display_;
  std::string what_;
};

using T = Reader::Type;

// ------------------------------------------------------------------------------------------------------------------
// tune

/// One solve's history figures and table (objective, constraint violation vs iteration, per phase).
void HistoryItems(const Reader& rd, const json& solve, const std::string& path, const std::string& prefix,
                  const std::string& table_prefix, json& items, json& tail) {
  const json& history = rd.Get(solve, "history", path, T::kArray);
  if (history.empty()) {
    items.push_back({{"missing", {{"title", "Iteration history"},
                                  {"text", "This solve records no Ipopt iteration (a PSO run has none, and a solve "
                                           "stopped before its first iteration has none)."}}}});
    return;
  }
  struct Phase {
    std::string name;
    json x = json::array(), objective = json::array(), violation = json::array();
  };
  std::vector<Phase> phases;
  json rows = json::array();
  bool positive_violation = false;
  for (std::size_t i = 0; i < history.size(); ++i) {
    const std::string p = fmt::format("{}.history[{}]", path, i);
    const json& rec = history[i];
    const std::string phase = rd.Get(rec, "phase", p, T::kString).get<std::string>();
    const json& iteration = rd.Get(rec, "iteration", p, T::kNumber);
    const json& objective = rd.Get(rec, "objective", p, T::kNumberOrNull);
    const json& violation = rd.Get(rec, "constraint_violation", p, T::kNumberOrNull);
    const json& step = rd.Get(rec, "step", p, T::kNumberOrNull);
    const json& elapsed = rd.Get(rec, "elapsed_s", p, T::kNumberOrNull);
    const json& evaluations = rd.Get(rec, "evaluations", p, T::kNumber);
    auto it = std::find_if(phases.begin(), phases.end(), [&](const Phase& ph) { return ph.name == phase; });
    if (it == phases.end()) {
      phases.push_back(Phase{phase});
      it = phases.end() - 1;
    }
    it->x.push_back(iteration);
    it->objective.push_back(objective);
    it->violation.push_back(violation);
    if (violation.is_number() && violation.get<double>() > 0.0) positive_violation = true;
    rows.push_back(json::array({Cell(phase), Cell(Num(iteration)), Cell(Num(objective, "{:.10g}")),
                                Cell(Num(violation, "{:.3g}")), Cell(Num(step, "{:.3g}")),
                                Cell(Num(elapsed, "{:.2f}")), Cell(Num(evaluations))}));
  }
  const std::array<const char*, 2> colours{"#ff7f0e", "#1f77b4"};
  auto traces = [&](const char* field, bool objective) {
    json out = json::array();
    for (std::size_t k = 0; k < phases.size(); ++k) {
      const Phase& ph = phases[k];
      out.push_back({{"type", "scatter"}, {"mode", "lines+markers"}, {"name", ph.name}, {"x", ph.x},
                     {"y", objective ? ph.objective : ph.violation},
                     {"line", {{"color", colours[k % 2]}, {"width", 1.5}}}, {"marker", {{"size", 5}}},
                     {"meta", {{"source", rd.display()}, {"solve", path}, {"phase", ph.name}, {"field", field}}}});
    }
    return out;
  };
  auto layout = [](const std::string& ytitle, bool log) {
    json l = {{"height", 340}, {"margin", {{"l", 70}, {"r", 20}, {"t", 20}, {"b", 45}}},
              {"hovermode", "closest"}, {"legend", {{"orientation", "h"}}},
              {"xaxis", {{"title", {{"text", "Ipopt iteration"}}}}},
              {"yaxis", {{"title", {{"text", ytitle}}}, {"exponentformat", "e"}}}};
    if (log) l["yaxis"]["type"] = "log";
    return l;
  };
  const std::string note = fmt::format("All {} iterations of {} shown (phases: {}).", history.size(), rd.display(),
                                       [&] {
                                         std::string s;
                                         for (const Phase& ph : phases) s += (s.empty() ? "" : ", ") + ph.name;
                                         return s;
                                       }());
  items.push_back(Figure(prefix + "objective", "Objective against the iteration",
                         "Ipopt's objective at each iteration (its intermediate callback); the projection phase "
                         "first where it runs (audit constraints), then the solve.",
                         traces("objective", true), layout("objective", false), note));
  items.push_back(Figure(prefix + "constraint", "Constraint violation against the iteration",
                         positive_violation
                             ? "Ipopt's inf_pr, the largest constraint violation, on a log axis (an iteration at 0, "
                               "feasible, is not drawn on it; the table below lists every value)."
                             : "Ipopt's inf_pr is 0 at every iteration (no constraint violated; certify mode has no "
                               "constraint rows beyond the bounds), drawn on a linear axis.",
                         traces("constraint_violation", false),
                         layout("constraint violation (inf_pr)", positive_violation), note));
  tail.push_back(Table(table_prefix + "history", "Every iteration (the progress line's fields)",
                        {"phase", "iteration", "objective", "constraint violation", "step", "elapsed (s)",
                         "evaluations"},
                        rows));
}

json ChecksTable(const Reader& rd, const json& solve, const std::string& path, const std::string& id) {
  const json& checks = rd.Get(solve, "checks", path, T::kArray);
  json rows = json::array();
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const std::string p = fmt::format("{}.checks[{}]", path, i);
    const bool holds = rd.Get(checks[i], "holds", p, T::kBool).get<bool>();
    rows.push_back(json::array({Cell(holds ? "holds" : "FAILS", holds ? "dev-low" : "dev-high"),
                                Cell(rd.Get(checks[i], "text", p, T::kString).get<std::string>(), "reason")}));
  }
  return Table(id, "Checks of the returned point, failing first", {"verdict", "check (with its values)"}, rows);
}

json OutcomeRow(const Reader& rd, const json& solve, const std::string& path, const std::string& label) {
  const bool accepted = rd.Get(solve, "accepted", path, T::kBool).get<bool>();
  return json::array({Cell(label), Cell(rd.Get(solve, "outcome", path, T::kString).get<std::string>(),
                                        accepted ? "dev-low" : "dev-high"),
                      Cell(rd.Get(solve, "outcome_reason", path, T::kString).get<std::string>()),
                      Cell(rd.Get(solve, "ipopt_status", path, T::kString).get<std::string>()),
                      Cell(accepted ? "yes" : "no", accepted ? "dev-low" : "dev-high"),
                      Cell(Num(rd.Get(solve, "iterations", path, T::kNumber))),
                      Cell(Num(rd.Get(solve, "evaluations", path, T::kNumber))),
                      Cell(Num(rd.Get(solve, "wall_time_s", path, T::kNumberOrNull), "{:.2f}"))});
}

/// Gains tables and grouped bars: FSTSMC (per DOF) or ESHSMO (scalars).
void GainItems(const Reader& rd, const json& solve, const std::string& path, bool fstsmc, const std::string& prefix,
               const std::string& table_prefix, json& items) {
  const std::string gp = path + ".gains";
  const json& gains = rd.Get(solve, "gains", path, T::kObject);
  std::array<const json*, 3> sets{};
  for (std::size_t w = 0; w < 3; ++w) sets[w] = &rd.Get(gains, kWhich[w], gp, T::kObject);
  json rows = json::array();
  json traces = json::array();
  auto ratio = [](const json& a, const json& b) {
    return a.is_number() && b.is_number() && b.get<double>() != 0.0 ? json(a.get<double>() / b.get<double>())
                                                                     : json(nullptr);
  };
  if (fstsmc) {
    std::array<const json*, 3> m{};
    for (std::size_t w = 0; w < 3; ++w) m[w] = &rd.Get(*sets[w], "m", gp + "." + kWhich[w], T::kNumberOrNull);
    rows.push_back(json::array({Cell("m"), Cell("—"), Cell(Num(*m[0]), "", {{"start", *m[0]}}),
                                Cell(Num(*m[1]), "", {{"returned", *m[1]}}), Cell(Num(*m[2]), "", {{"paper", *m[2]}}),
                                Cell(Num(ratio(*m[1], *m[2]), "{:.4g}"))}));
    for (std::size_t g = 0; g < tune::kGainKindNames.size(); ++g) {
      std::array<const json*, 3> v{};
      for (std::size_t w = 0; w < 3; ++w) {
        v[w] = &rd.Numbers(*sets[w], tune::kGainKindNames[g], gp + "." + kWhich[w], 6);
      }
      for (std::size_t k = 0; k < 6; ++k) {
        rows.push_back(json::array({Cell(tune::kGainKindNames[g]), Cell(kDofName[k]),
                                    Cell(Num((*v[0])[k]), "", {{"start", (*v[0])[k]}}),
                                    Cell(Num((*v[1])[k]), "", {{"returned", (*v[1])[k]}}),
                                    Cell(Num((*v[2])[k]), "", {{"paper", (*v[2])[k]}}),
                                    Cell(Num(ratio((*v[1])[k], (*v[2])[k]), "{:.4g}"))}));
      }
      const std::string axis = g == 0 ? "" : std::to_string(g + 1);
      for (std::size_t w = 0; w < 3; ++w) {
        traces.push_back({{"type", "bar"}, {"name", kWhich[w]}, {"legendgroup", kWhich[w]}, {"showlegend", g == 0},
                          {"x", json(std::vector<std::string>(kDofName.begin(), kDofName.end()))}, {"y", *v[w]},
                          {"marker", {{"color", kWhichColour[w]}}}, {"xaxis", "x" + axis}, {"yaxis", "y" + axis},
                          {"meta", {{"source", rd.display()}, {"gain", tune::kGainKindNames[g]}, {"which", kWhich[w]}}}});
      }
    }
  } else {
    std::array<json, 3> ys{json::array(), json::array(), json::array()};
    for (const char* g : kEshsmoGains) {
      std::array<const json*, 3> v{};
      for (std::size_t w = 0; w < 3; ++w) {
        v[w] = &rd.Get(*sets[w], g, gp + "." + kWhich[w], T::kNumberOrNull);
        ys[w].push_back(*v[w]);
      }
      rows.push_back(json::array({Cell(g), Cell("all"), Cell(Num(*v[0]), "", {{"start", *v[0]}}),
                                  Cell(Num(*v[1]), "", {{"returned", *v[1]}}),
                                  Cell(Num(*v[2]), "", {{"paper", *v[2]}}), Cell(Num(ratio(*v[1], *v[2]), "{:.4g}"))}));
    }
    for (std::size_t w = 0; w < 3; ++w) {
      traces.push_back({{"type", "bar"}, {"name", kWhich[w]}, {"x", json(std::vector<std::string>(
                                                                      kEshsmoGains.begin(), kEshsmoGains.end()))},
                        {"y", ys[w]}, {"marker", {{"color", kWhichColour[w]}}},
                        {"meta", {{"source", rd.display()}, {"gain", "eshsmo"}, {"which", kWhich[w]}}}});
    }
  }
  json layout = {{"barmode", "group"}, {"hovermode", "closest"}, {"legend", {{"orientation", "h"}}},
                 {"margin", {{"l", 60}, {"r", 20}, {"t", 30}, {"b", 40}}}};
  if (fstsmc) {
    layout["height"] = 560;
    layout["grid"] = {{"rows", 2}, {"columns", 3}, {"pattern", "independent"}};
    for (std::size_t g = 0; g < tune::kGainKindNames.size(); ++g) {
      const std::string axis = g == 0 ? "" : std::to_string(g + 1);
      layout["yaxis" + axis] = {{"type", "log"}, {"title", {{"text", tune::kGainKindNames[g]}}}, {"exponentformat", "e"}};
      layout["xaxis" + axis] = {{"title", {{"text", "DOF"}}}};
    }
  } else {
    layout["height"] = 340;
    layout["yaxis"] = {{"type", "log"}, {"title", {{"text", "gain"}}}, {"exponentformat", "e"}};
  }
  items.push_back(Figure(prefix + "gains", fstsmc ? "Gains per DOF: start, returned, the paper's" : "ESHSMO gains",
                         "Grouped bars on a log axis: the start of the solve (grey), the returned point (blue), the "
                         "paper's gains (red). The table below lists every value.",
                         traces, layout, "Every gain shown."));
  items.push_back(Table(table_prefix + "gains", "Gains: start, returned, paper",
                        {"gain", "DOF", "start", "returned", "paper", "returned / paper"}, rows));
}

json TrackingTable(const Reader& rd, const json& tracking, const std::string& path) {
  json rows = json::array();
  constexpr double kDeg = 180.0 / 3.141592653589793;
  for (const char* which : {"paper", "start", "returned"}) {
    const json* t = rd.Find(tracking, which, path, T::kObject);
    if (t == nullptr) continue;
    const std::string p = path + "." + which;
    const json& rmse = rd.Numbers(*t, "rmse", p, 6);
    json row = json::array({Cell(which)});
    for (std::size_t k = 0; k < 6; ++k) {
      const json v = rmse[k].is_number() && k >= 3 ? json(rmse[k].get<double>() * kDeg) : rmse[k];
      row.push_back(Cell(Num(v, "{:.4g}"), "", {{"rmse", rmse[k]}}));
    }
    row.push_back(Cell(Num(rd.Get(*t, "saturation_fraction", p, T::kNumberOrNull), "{:.4g}")));
    row.push_back(Cell(Num(rd.Get(*t, "smooth_saturation", p, T::kNumberOrNull), "{:.4g}")));
    row.push_back(Cell(Num(rd.Get(*t, "total_variation", p, T::kNumberOrNull), "{:.4g}")));
    rows.push_back(row);
  }
  return Table("table-tracking", "Tracking terms of the objective (one simulation each)",
               {"gains", "RMSE x (m)", "RMSE y (m)", "RMSE z (m)", "RMSE φ (deg)", "RMSE θ (deg)", "RMSE ψ (deg)",
                "saturated fraction", "smooth saturation", "chattering TV (N/s)"},
               rows);
}

// ------------------------------------------------------------------------------------------------------------------
// benchmarks

/// One benchmark's median record (report.json's "medians" entries).
struct Bench {
  std::string name;
  json record;
};

std::string Integrator(const std::string& run) {
  for (const char* i : {"rk4", "cvode", "arkode"}) {
    if (run.find(std::string("_") + i) != std::string::npos) return i;
  }
  return "";
}

std::string Seconds(double s) {
  if (s < 1e-6) return fmt::format("{:.1f} ns", s * 1e9);
  if (s < 1e-3) return fmt::format("{:.2f} µs", s * 1e6);
  if (s < 1.0) return fmt::format("{:.1f} ms", s * 1e3);
  return fmt::format("{:.3f} s", s);
}

/// report.json's medians from a raw Google Benchmark JSON (benchmarks/report.py's rule: the median aggregate, or the
/// single run; the cv aggregate's CPU time as the CV).
json MediansOfRaw(const Reader& rd, const json& raw) {
  static const std::array<std::pair<const char*, double>, 4> kScale{
      {{"ns", 1e-9}, {"us", 1e-6}, {"ms", 1e-3}, {"s", 1.0}}};
  const json& list = rd.Get(raw, "benchmarks", "", T::kArray);
  if (list.empty()) rd.Fail("benchmarks", "[]", "at least one benchmark");
  json medians = json::object();
  json cvs = json::object();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string p = fmt::format("benchmarks[{}]", i);
    const json& b = list[i];
    const std::string name = rd.Get(b, "name", p, T::kString).get<std::string>();
    const json* run_name = rd.Find(b, "run_name", p, T::kString);
    const std::string key = run_name != nullptr ? run_name->get<std::string>() : name;
    if (b.contains("error_occurred") && b["error_occurred"].is_boolean() && b["error_occurred"].get<bool>()) {
      medians[key] = {{"error", b.value("error_message", "error")}};
      continue;
    }
    const json* type = rd.Find(b, "run_type", p, T::kString);
    const json* aggregate = rd.Find(b, "aggregate_name", p, T::kString);
    const bool is_aggregate = type != nullptr && type->get<std::string>() == "aggregate";
    if (is_aggregate && aggregate != nullptr && aggregate->get<std::string>() == "cv") {
      cvs[key] = rd.Get(b, "cpu_time", p, T::kNumber);
      continue;
    }
    if (is_aggregate && (aggregate == nullptr || aggregate->get<std::string>() != "median")) continue;
    if (!is_aggregate && medians.contains(key)) continue;  // the first single run, unless a median comes
    const std::string unit = b.contains("time_unit") ? rd.Get(b, "time_unit", p, T::kString).get<std::string>()
                                                     : std::string("ns");
    const auto scale = std::find_if(kScale.begin(), kScale.end(), [&](const auto& s) { return unit == s.first; });
    if (scale == kScale.end()) rd.Fail(p + ".time_unit", unit, "ns, us, ms or s");
    json counters = json::object();
    for (const auto& [k, v] : b.items()) {
      static const std::array<const char*, 14> kSkip{"name", "run_name", "run_type", "repetitions",
                                                     "repetition_index", "threads", "iterations", "real_time",
                                                     "cpu_time", "time_unit", "aggregate_name", "family_index",
                                                     "per_family_instance_index", "aggregate_unit"};
      if (v.is_number() && std::none_of(kSkip.begin(), kSkip.end(), [&](const char* s) { return k == s; })) {
        counters[k] = v;
      }
    }
    medians[key] = {{"cpu_time_s", rd.Get(b, "cpu_time", p, T::kNumber).get<double>() * scale->second},
                    {"real_time_s", rd.Get(b, "real_time", p, T::kNumber).get<double>() * scale->second},
                    {"time_unit", unit},
                    {"repetitions", b.value("repetitions", 1)},
                    {"counters", counters}};
  }
  for (const auto& [k, v] : cvs.items()) {
    if (medians.contains(k) && !medians[k].contains("error")) medians[k]["cpu_time_cv"] = v;
  }
  return medians;
}

json KeyValueTable(const std::string& id, const std::string& title, const json& object) {
  json rows = json::array();
  for (const auto& [k, v] : object.items()) {
    rows.push_back(json::array({Cell(k), Cell(v.is_string() ? v.get<std::string>() : v.dump())}));
  }
  return Table(id, title, {"key", "value"}, rows);
}

/// A bar trace of median CPU times with ± CV·median error bars; meta names report.json's entries.
json BarTrace(const std::string& name, const std::vector<const Bench*>& benches, const std::vector<std::string>& x,
              const std::string& source, const std::string& colour, bool horizontal = false) {
  json values = json::array();
  json errors = json::array();
  json names = json::array();
  json reps = json::array();
  for (const Bench* b : benches) {
    const double t = b->record.at("cpu_time_s").get<double>();
    values.push_back(t);
    const json& cv = b->record.contains("cpu_time_cv") ? b->record.at("cpu_time_cv") : json(nullptr);
    errors.push_back(cv.is_number() ? json(cv.get<double>() * t) : json(0.0));
    names.push_back(b->name);
    reps.push_back(b->record.value("repetitions", 1));
  }
  json tr = {{"type", "bar"}, {"name", name}, {"marker", {{"color", colour}}},
             {"error_y", {{"type", "data"}, {"array", errors}, {"visible", true}}},
             {"customdata", reps},
             {"hovertemplate", "%{x}: %{y:.4s}s (median CPU time of %{customdata} repetitions)<extra></extra>"},
             {"meta", {{"source", source}, {"benchmarks", names}}}};
  tr["x"] = x;
  tr["y"] = values;
  if (horizontal) {
    tr["orientation"] = "h";
    tr["x"] = values;
    tr["y"] = x;
    tr["error_x"] = tr["error_y"];
    tr.erase("error_y");
    tr["hovertemplate"] = "%{y}: %{x:.4s}s (median CPU time of %{customdata} repetitions)<extra></extra>";
  }
  return tr;
}

}  // namespace

std::optional<SourceKind> DetectTuneOrBenchmark(const json& j) {
  if (!j.is_object()) return std::nullopt;
  if (j.contains("kind") && j["kind"] == kTuneKind) return SourceKind::kTune;
  if (j.contains("medians") && j.contains("machine")) return SourceKind::kBenchmark;  // benchmarks/report.py
  if (j.contains("context") && j.contains("benchmarks")) return SourceKind::kBenchmark;  // Google Benchmark
  return std::nullopt;
}

json TuneDoc(const FileSource& files) {
  // The history file itself, or a gains file with FILE.history.json beside it.
  FileSource source = files;
  const std::string ext = files.root.extension().string();
  if (files.memory == nullptr && (ext == ".yaml" || ext == ".yml")) {
    source = FileSource{files.root.string() + ".history.json", nullptr};
  }
  const Reader rd(source.Display(""), "a history as `uuvsmc tune --history` writes it");
  json j;
  try {
    j = json::parse(source.Read("").value_or(""));
  } catch (const json::exception& e) {
    rd.Fail("(document)", "(not JSON)", std::string("a JSON document: ") + e.what());
  }
  if (!j.is_object() || j.value("kind", "") != kTuneKind) rd.Fail("kind", "(missing)", std::string("\"") + kTuneKind + "\"");
  const std::string method = rd.Get(j, "method", "", T::kString).get<std::string>();
  const bool accepted = rd.Get(j, "accepted", "", T::kBool).get<bool>();
  const json* controller = rd.Find(j, "controller", "", T::kObject);
  const json* observer = rd.Find(j, "observer", "", T::kObject);
  if (controller == nullptr && observer == nullptr) rd.Fail("controller", "(missing)", "a controller or observer solve");
  json sections = json::array();
  // The outcome of each solve.
  json outcome_rows = json::array();
  if (controller != nullptr) outcome_rows.push_back(OutcomeRow(rd, *controller, "controller", "controller (FSTSMC)"));
  if (observer != nullptr) outcome_rows.push_back(OutcomeRow(rd, *observer, "observer", "observer (ESHSMO)"));
  const std::string objective = j.contains("objective") ? rd.Get(j, "objective", "", T::kString).get<std::string>() : "";
  const std::string constraints =
      j.contains("constraints") ? rd.Get(j, "constraints", "", T::kString).get<std::string>() : "";
  const std::string scenario = rd.Get(j, "scenario", "", T::kString).get<std::string>();
  const std::string gains_file = rd.Get(j, "gains_file", "", T::kString).get<std::string>();
  sections.push_back(Section(
      "Outcome",
      fmt::format("method {}{}, scenario {}: {}; gains file {}.", method,
                  objective.empty() ? "" : fmt::format(", objective {}, constraints {}", objective, constraints),
                  scenario, accepted ? "accepted (exit 0)" : "NOT accepted (exit 1)",
                  gains_file.empty() ? "not written" : gains_file),
      json::array({Table("table-outcome", "Each solve's outcome (docs/tuning.md \"Outcomes\")",
                         {"solve", "outcome", "reason", "Ipopt status", "accepted", "iterations", "evaluations",
                          "wall (s)"},
                         outcome_rows)})));
  if (controller != nullptr) {
    json items = json::array();
    json tail = json::array();
    HistoryItems(rd, *controller, "controller", "fig-", "table-", items, tail);
    items.push_back(ChecksTable(rd, *controller, "controller", "table-checks"));
    GainItems(rd, *controller, "controller", true, "fig-", "table-", items);
    if (const json* tracking = rd.Find(*controller, "tracking", "controller", T::kObject)) {
      items.push_back(TrackingTable(rd, *tracking, "controller.tracking"));
    }
    for (json& t : tail) items.push_back(std::move(t));
    sections.push_back(Section(
        "Controller solve (FSTSMC)",
        fmt::format("objective: start {}, final {}; {} projection iterations.",
                    Num(rd.Get(*controller, "objective_start", "controller", T::kNumberOrNull)),
                    Num(rd.Get(*controller, "objective_final", "controller", T::kNumberOrNull)),
                    Num(rd.Get(*controller, "projection_iterations", "controller", T::kNumber))),
        items));
  }
  if (observer != nullptr) {
    json items = json::array();
    json tail = json::array();
    HistoryItems(rd, *observer, "observer", "fig-observer-", "table-observer-", items, tail);
    items.push_back(ChecksTable(rd, *observer, "observer", "table-observer-checks"));
    GainItems(rd, *observer, "observer", false, "fig-observer-", "table-observer-", items);
    for (json& t : tail) items.push_back(std::move(t));
    sections.push_back(Section("Observer solve (ESHSMO, Theorem 1)", "", items));
  }
  return {{"kind", "tune"},
          {"title", fmt::format("uuvsmc tune: {}", accepted ? "accepted" : "not accepted")},
          {"subtitle", rd.display()},
          {"sections", sections}};
}

json BenchmarkDoc(const FileSource& files) {
  const bool folder = files.memory == nullptr && files.Has("report.json");
  const std::string display = files.Display(folder ? "report.json" : "");
  const Reader rd(display, "benchmarks/report.py's report.json or a Google Benchmark --benchmark_out JSON");
  json j;
  try {
    j = json::parse(files.Read(folder ? "report.json" : "").value_or(""));
  } catch (const json::exception& e) {
    rd.Fail("(document)", "(not JSON)", std::string("a JSON document: ") + e.what());
  }
  if (!j.is_object()) rd.Fail("(document)", "(not an object)", "a JSON object");
  const bool raw = !j.contains("medians") && j.contains("benchmarks");
  const json medians = raw ? MediansOfRaw(rd, j) : rd.Get(j, "medians", "", T::kObject);
  if (medians.empty()) rd.Fail(raw ? "benchmarks" : "medians", "{}", "at least one benchmark");
  std::vector<Bench> all;
  for (const auto& [name, rec] : medians.items()) {
    const std::string p = "medians." + name;
    if (!rec.is_object()) rd.Fail(p, "(not an object)", "a benchmark's median record");
    if (!rec.contains("error")) {
      (void)rd.Get(rec, "cpu_time_s", p, T::kNumber);
      (void)rd.Get(rec, "real_time_s", p, T::kNumber);
      if (rec.contains("cpu_time_cv")) (void)rd.Get(rec, "cpu_time_cv", p, T::kNumber);
    }
    all.push_back({name, rec});
  }
  auto find = [&](const std::string& name) -> const Bench* {
    for (const Bench& b : all) {
      if (b.name == name && !b.record.contains("error")) return &b;
    }
    return nullptr;
  };
  json items = json::array();
  // The control step against its floor and the naive transcription.
  {
    std::vector<const Bench*> bs;
    std::vector<std::string> x;
    for (const char* n : {"ControlFixture/BM_ControlStepNaive", "ControlFixture/BM_ControlStep",
                          "ControlFixture/BM_LibmCallsOfLibraryPeriod", "ControlFixture/BM_TranscendentalFloor"}) {
      if (const Bench* b = find(n)) {
        bs.push_back(b);
        x.push_back(std::string(n).substr(std::string("ControlFixture/").size()));
      }
    }
    if (bs.empty()) {
      items.push_back({{"missing", {{"title", "Control step"}, {"text", "No ControlFixture benchmark in " + display + "."}}}});
    } else {
      json layout = {{"height", 380}, {"margin", {{"l", 70}, {"r", 20}, {"t", 20}, {"b", 60}}},
                     {"yaxis", {{"type", "log"}, {"title", {{"text", "median CPU time (s)"}}}, {"exponentformat", "SI"}}},
                     {"showlegend", false}};
      items.push_back(Figure("fig-control-step", "One control step against its floor and the naive transcription",
                             "BM_ControlStep (one FSTSMC + allocation period) beside BM_ControlStepNaive (the "
                             "paper's equations transcribed directly), BM_LibmCallsOfLibraryPeriod (the libm calls "
                             "one period of the library makes) and BM_TranscendentalFloor (the transcendental "
                             "functions a period cannot avoid): benchmarks/README.md.",
                             json::array({BarTrace("control step", bs, x, display, "#1f77b4")}), layout,
                             "Medians of the repetitions; error bars ± CV × median (the repetitions' coefficient of "
                             "variation)."));
    }
  }
  // Whole runs per integrator.
  {
    std::vector<std::string> scenarios;
    std::vector<std::string> integrators;
    std::vector<std::pair<std::string, const Bench*>> runs;
    for (const Bench& b : all) {
      if (b.name.rfind("BM_Run/", 0) != 0 || b.record.contains("error")) continue;
      const std::string run = b.name.substr(7);
      const std::string integrator = Integrator(run);
      if (integrator.empty()) continue;
      std::string scenario = run;
      scenario.erase(scenario.find("_" + integrator), integrator.size() + 1);
      if (std::find(scenarios.begin(), scenarios.end(), scenario) == scenarios.end()) scenarios.push_back(scenario);
      if (std::find(integrators.begin(), integrators.end(), integrator) == integrators.end()) {
        integrators.push_back(integrator);
      }
      runs.emplace_back(scenario, &b);
    }
    if (!runs.empty()) {
      static const std::array<std::pair<const char*, const char*>, 3> kColour{
          {{"rk4", "#2ca02c"}, {"cvode", "#d62728"}, {"arkode", "#1f77b4"}}};
      json traces = json::array();
      for (const std::string& integrator : {std::string("rk4"), std::string("cvode"), std::string("arkode")}) {
        std::vector<const Bench*> bs;
        std::vector<std::string> x;
        for (const auto& [scenario, b] : runs) {
          if (Integrator(b->name.substr(7)) != integrator) continue;
          bs.push_back(b);
          x.push_back(scenario);
        }
        if (bs.empty()) continue;
        const auto c = std::find_if(kColour.begin(), kColour.end(), [&](const auto& k) { return integrator == k.first; });
        traces.push_back(BarTrace(integrator, bs, x, display, c->second));
      }
      json layout = {{"height", 400}, {"barmode", "group"}, {"margin", {{"l", 70}, {"r", 20}, {"t", 20}, {"b", 60}}},
                     {"yaxis", {{"title", {{"text", "median CPU time of the run (s)"}}}, {"exponentformat", "SI"}}},
                     {"legend", {{"orientation", "h"}}}};
      items.push_back(Figure("fig-runs", "Whole closed-loop runs per integrator",
                             "BM_Run/*: one whole run per iteration (paper-s1 150 s at 1 kHz; paper-s2 with the "
                             "ESHSMO; sparse_log: the log kept every 10th sample), per plant integrator.",
                             traces, layout,
                             "Medians of the repetitions; error bars ± CV × median."));
    }
  }
  // The pieces: every other benchmark.
  {
    std::vector<const Bench*> bs;
    std::vector<std::string> x;
    for (const Bench& b : all) {
      if (b.record.contains("error") || b.name.rfind("BM_Run/", 0) == 0 || b.name.rfind("ControlFixture/", 0) == 0) {
        continue;
      }
      bs.push_back(&b);
      x.push_back(b.name);
    }
    if (!bs.empty()) {
      json layout = {{"height", std::max<std::size_t>(260, 80 + 26 * bs.size())},
                     {"margin", {{"l", 230}, {"r", 20}, {"t", 20}, {"b", 45}}},
                     {"xaxis", {{"title", {{"text", "median CPU time per call (s)"}}}, {"exponentformat", "SI"}}},
                     {"yaxis", {{"automargin", true}, {"autorange", "reversed"}}},
                     {"showlegend", false}};
      items.push_back(Figure("fig-pieces", "The pieces of a period",
                             "Each kernel on its own (plant derivative, kinematics, the controller and observer "
                             "steps, allocation, the reference).",
                             json::array({BarTrace("pieces", bs, x, display, "#9467bd", true)}), layout,
                             "Medians of the repetitions; error bars ± CV × median."));
    }
  }
  // Every median, the targets, the machine and the build.
  json rows = json::array();
  for (const Bench& b : all) {
    if (b.record.contains("error")) {
      rows.push_back(json::array({Cell(b.name), Cell("error: " + b.record["error"].dump(), "dev-high"), Cell("—"),
                                  Cell("—"), Cell("—"), Cell("—")}));
      continue;
    }
    const json& cv = b.record.contains("cpu_time_cv") ? b.record["cpu_time_cv"] : json(nullptr);
    std::string counters;
    if (b.record.contains("counters") && b.record["counters"].is_object()) {
      for (const auto& [k, v] : b.record["counters"].items()) {
        counters += (counters.empty() ? "" : ", ") + k + " " + (v.is_number() ? Num(v, "{:.4g}") : v.dump());
      }
    }
    rows.push_back(json::array(
        {Cell(b.name), Cell(Seconds(b.record["cpu_time_s"].get<double>()), "", {{"cpu", b.record["cpu_time_s"]}}),
         Cell(Seconds(b.record["real_time_s"].get<double>()), "", {{"real", b.record["real_time_s"]}}),
         Cell(Num(cv, "{:.3f}"), "", {{"cv", cv}}), Cell(Num(b.record.value("repetitions", json(nullptr)))),
         Cell(counters)}));
  }
  items.push_back(Table("table-medians", "Every benchmark: medians of the repetitions",
                        {"benchmark", "CPU time", "real time", "CV (CPU)", "repetitions", "counters"}, rows));
  if (const json* targets = rd.Find(j, "targets", "", T::kArray)) {
    json trows = json::array();
    for (std::size_t i = 0; i < targets->size(); ++i) {
      const json& t = (*targets)[i];
      const std::string p = fmt::format("targets[{}]", i);
      const bool met = rd.Get(t, "met", p, T::kBool).get<bool>();
      trows.push_back(json::array({Cell(rd.Get(t, "target", p, T::kString).get<std::string>()),
                                   Cell(Num(rd.Get(t, "value", p, T::kNumberOrNull), "{:.4g}")),
                                   Cell(fmt::format("{} {} {}", t.value("op", ""),
                                                    Num(rd.Get(t, "bound", p, T::kNumberOrNull), "{:.4g}"),
                                                    t.value("unit", ""))),
                                   Cell(met ? "met" : "NOT met", met ? "dev-low" : "dev-high"),
                                   Cell(t.value("note", ""), "reason")}));
    }
    items.push_back(Table("table-targets", "The targets of benchmarks/README.md",
                          {"target", "value", "bound", "verdict", "note"}, trows));
  }
  json info = json::array();
  if (const json* machine = rd.Find(j, raw ? "context" : "machine", "", T::kObject)) {
    info.push_back(KeyValueTable("table-machine", raw ? "context (Google Benchmark)" : "machine", *machine));
  }
  if (const json* build = rd.Find(j, "build", "", T::kObject)) info.push_back(KeyValueTable("table-build", "build", *build));
  json sections = json::array();
  sections.push_back(Section("Benchmarks",
                             fmt::format("{} benchmarks{}. Times are median CPU times (the machine may be shared; "
                                         "CPU time does not count waiting for a core).",
                                         all.size(),
                                         j.contains("repetitions") && j["repetitions"].is_string()
                                             ? "; repetitions: " + j["repetitions"].get<std::string>()
                                             : std::string()),
                             items));
  if (!info.empty()) sections.push_back(Section("Machine and build", "", info));
  return {{"kind", "benchmark"}, {"title", "uuvsmc benchmarks"}, {"subtitle", display}, {"sections", sections}};
}

}  // namespace uuvsmc::report
