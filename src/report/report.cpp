#include "uuvsmc/report/report.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bundle.hpp"
#include "campaign_envelope.hpp"
#include "csv.hpp"
#include "docs.hpp"
#include "uuvsmc/build_info.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/report/decimate.hpp"

namespace uuvsmc::report {
namespace {

using nlohmann::json;

constexpr std::array<const char*, 6> kDof{"x", "y", "z", "phi", "theta", "psi"};
constexpr std::array<const char*, 6> kDofLabel{"x (m)", "y (m)", "z (m)", "φ (deg)", "θ (deg)", "ψ (deg)"};
/// trajectory.csv's pose column of each DOF (docs/outputs.md).
constexpr std::array<const char*, 6> kPose{"x", "y", "z", "phi_deg", "theta_deg", "psi_deg"};
constexpr std::array<const char*, 6> kError{"e_x", "e_y", "e_z", "e_phi_deg", "e_theta_deg", "e_psi_deg"};
constexpr std::array<const char*, 6> kVf{"v_f_1", "v_f_2", "v_f_3", "v_f_4_deg_s", "v_f_5_deg_s", "v_f_6_deg_s"};
constexpr std::array<const char*, 6> kVfHat{"v_f_hat_1", "v_f_hat_2", "v_f_hat_3",
                                            "v_f_hat_4_deg_s", "v_f_hat_5_deg_s", "v_f_hat_6_deg_s"};
constexpr std::array<const char*, 6> kTauMd{"tau_md_1", "tau_md_2", "tau_md_3",
                                            "tau_md_4_deg_s2", "tau_md_5_deg_s2", "tau_md_6_deg_s2"};
constexpr std::array<const char*, 6> kTauMdHat{"tau_md_hat_1", "tau_md_hat_2", "tau_md_hat_3",
                                               "tau_md_hat_4_deg_s2", "tau_md_hat_5_deg_s2", "tau_md_hat_6_deg_s2"};
constexpr std::array<const char*, 6> kTauCmd{"tau_cmd_X", "tau_cmd_Y", "tau_cmd_Z",
                                             "tau_cmd_K", "tau_cmd_M", "tau_cmd_N"};
constexpr std::array<const char*, 6> kTau{"tau_X", "tau_Y", "tau_Z", "tau_K", "tau_M", "tau_N"};
constexpr std::array<const char*, 6> kSliding{"s_1", "s_2", "s_3", "s_4_deg_s", "s_5_deg_s", "s_6_deg_s"};
constexpr std::array<const char*, 6> kVelocityLabel{"m/s", "m/s", "m/s", "deg/s", "deg/s", "deg/s"};
constexpr std::array<const char*, 6> kAccelLabel{"m/s²", "m/s²", "m/s²", "deg/s²", "deg/s²", "deg/s²"};
constexpr std::array<const char*, 6> kWrenchLabel{"X (N)", "Y (N)", "Z (N)", "K (N·m)", "M (N·m)", "N (N·m)"};
/// Colours of the runs compared in one figure (the paper's red, blue, black).
constexpr std::array<const char*, 4> kRunColour{"#d62728", "#1f77b4", "#2ca02c", "#9467bd"};

/// j[key], or null when j is not an object or has no such key (a const json's operator[] would be undefined).
const json& At(const json& j, const char* key) {
  static const json kNull;
  if (!j.is_object()) return kNull;
  const auto it = j.find(key);
  return it == j.end() ? kNull : *it;
}

std::string Axis(char a, int k) { return k == 1 ? std::string(1, a) : fmt::format("{}{}", a, k); }

json Vec(const std::vector<double>& v, const std::vector<std::size_t>& idx) {
  json a = json::array();
  for (const std::size_t i : idx) {
    a.push_back(std::isfinite(v[i]) ? json(v[i]) : json(nullptr));
  }
  return a;
}

/// The counts behind a figure's decimation note.
struct Decimation {
  std::size_t samples{0};
  std::size_t max_kept{0};
  bool decimated{false};
  void Add(std::size_t n, std::size_t kept) {
    samples = std::max(samples, n);
    max_kept = std::max(max_kept, kept);
    decimated = decimated || kept < n;
  }
  [[nodiscard]] std::string Note(const std::string& what) const {
    if (!decimated) return fmt::format("All {} samples of {} shown.", samples, what);
    return fmt::format("Decimated for display: {} samples of {} per series, at most {} points per trace (the "
                       "smallest and largest value in each of equal runs of samples, so every extreme, the global "
                       "ones included, is drawn; every point shown is a sample of the file).",
                       samples, what, max_kept);
  }
};

/// A line trace of y(t) on subplot k, min/max-decimated; meta records where it came from.
json Line(const std::string& name, const std::vector<double>& t, const std::vector<double>& y, int k,
          const ReportOptions& o, Decimation& d, json meta, const std::string& colour = "", bool dash = false) {
  const std::vector<std::size_t> idx = MinMaxDecimate(y, o.buckets);
  d.Add(y.size(), idx.size());
  meta["rows"] = y.size();
  meta["kept"] = idx.size();
  json tr = {{"type", "scatter"}, {"mode", "lines"}, {"name", name}, {"x", Vec(t, idx)}, {"y", Vec(y, idx)},
             {"xaxis", Axis('x', k)}, {"yaxis", Axis('y', k)}, {"meta", std::move(meta)}};
  json line = json::object();
  if (!colour.empty()) line["color"] = colour;
  if (dash) line["dash"] = "dash";
  line["width"] = 1.2;
  tr["line"] = line;
  return tr;
}

/// Layout of a grid of `titles.size()` subplots sharing the time axis.
json GridLayout(const std::vector<std::string>& titles, int columns, const std::string& xtitle = "t (s)") {
  const int n = static_cast<int>(titles.size());
  const int rows = (n + columns - 1) / columns;
  json l = {{"grid", {{"rows", rows}, {"columns", columns}, {"pattern", "independent"}}},
            {"height", 60 + 190 * rows},
            {"margin", {{"l", 60}, {"r", 20}, {"t", 30}, {"b", 40}}},
            {"hovermode", "closest"},
            {"legend", {{"orientation", "h"}}}};
  for (int k = 1; k <= n; ++k) {
    l[k == 1 ? std::string("yaxis") : fmt::format("yaxis{}", k)] = {{"title", {{"text", titles[static_cast<std::size_t>(k - 1)]}}}};
    json xa = {{"title", {{"text", xtitle}}}};
    if (k > 1) xa["matches"] = "x";
    l[k == 1 ? std::string("xaxis") : fmt::format("xaxis{}", k)] = xa;
  }
  return l;
}

json Figure(const std::string& id, const std::string& title, const std::string& caption, json traces, json layout,
            const std::string& note) {
  return {{"id", id}, {"title", title}, {"caption", caption}, {"note", note}, {"traces", std::move(traces)},
          {"layout", std::move(layout)}};
}

json HLine(int k, double y, const std::string& colour) {
  return {{"type", "line"}, {"xref", Axis('x', k) + " domain"}, {"yref", Axis('y', k)}, {"x0", 0}, {"x1", 1},
          {"y0", y}, {"y1", y}, {"line", {{"color", colour}, {"dash", "dot"}, {"width", 1}}}};
}

json VLine(int k, double x, const std::string& colour) {
  return {{"type", "line"}, {"xref", Axis('x', k)}, {"yref", Axis('y', k) + " domain"}, {"x0", x}, {"x1", x},
          {"y0", 0}, {"y1", 1}, {"line", {{"color", colour}, {"dash", "dash"}, {"width", 1}}}};
}

json ParseJson(const std::string& text, const std::string& display) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(display, "(not JSON)", std::string("a JSON document as uuvsmc writes it: ") + e.what());
  }
}

/// One run's files: trajectory.csv (parsed) and metrics.json.
struct Run {
  std::string id;  ///< folder name ("" for a simulate folder)
  std::string csv_display;
  NumericTable table;
  json metrics;
  [[nodiscard]] const std::vector<double>& Col(const std::string& name) const {
    return table.Get(name, csv_display);
  }
  [[nodiscard]] const std::vector<double>& T() const { return Col("t"); }
  [[nodiscard]] bool Has(const std::string& name) const { return table.Find(name) != nullptr; }
};

Run LoadRun(const FileSource& files, const std::string& folder) {
  const std::string prefix = folder.empty() ? "" : folder + "/";
  Run r;
  r.id = folder;
  r.csv_display = files.Display(prefix + "trajectory.csv");
  const std::optional<std::string> csv = files.Read(prefix + "trajectory.csv");
  const std::optional<std::string> metrics = files.Read(prefix + "metrics.json");
  if (!csv || !metrics) {
    throw InputError(files.Display(folder.empty() ? "" : folder), "(incomplete)",
                     "a run folder with trajectory.csv and metrics.json");
  }
  r.table = ParseNumericCsv(*csv, r.csv_display);
  r.metrics = ParseJson(*metrics, files.Display(prefix + "metrics.json"));
  return r;
}

json Meta(const Run& r, const std::string& column) {
  json m = {{"source", r.csv_display}, {"column", column}};
  if (!r.id.empty()) m["run"] = r.id;
  return m;
}

std::string S(const json& j, const char* key, const std::string& fallback = "") {
  if (j.is_object() && j.contains(key) && j[key].is_string()) return j[key].get<std::string>();
  return fallback;
}

// ------------------------------------------------------------------------------------------------------------------
// One run.

json Trajectory3d(const std::string& id, const std::string& title, const std::string& caption,
                  const std::vector<const Run*>& runs, const std::vector<std::string>& names,
                  const ReportOptions& o) {
  json traces = json::array();
  Decimation d;
  auto add = [&](const Run& r, const std::array<const char*, 3>& cols, const std::string& name,
                 const std::string& colour, bool dash) {
    const std::vector<double>& x = r.Col(cols[0]);
    const std::vector<std::size_t> idx = StrideDecimate(x.size(), o.max_points_3d);
    d.Add(x.size(), idx.size());
    json meta = Meta(r, fmt::format("{},{},{}", cols[0], cols[1], cols[2]));
    meta["rows"] = x.size();
    meta["kept"] = idx.size();
    json line = {{"color", colour}, {"width", 4}};
    if (dash) line["dash"] = "dash";
    traces.push_back({{"type", "scatter3d"}, {"mode", "lines"}, {"name", name}, {"x", Vec(x, idx)},
                      {"y", Vec(r.Col(cols[1]), idx)}, {"z", Vec(r.Col(cols[2]), idx)}, {"line", line},
                      {"meta", meta}});
  };
  add(*runs.front(), {"x_d", "y_d", "z_d"}, "reference η_d", "#000000", true);
  for (std::size_t i = 0; i < runs.size(); ++i) add(*runs[i], {"x", "y", "z"}, names[i], kRunColour[i % 4], false);
  json layout = {{"height", 560},
                 {"margin", {{"l", 0}, {"r", 0}, {"t", 30}, {"b", 0}}},
                 {"scene", {{"xaxis", {{"title", {{"text", "x north (m)"}}}}},
                            {"yaxis", {{"title", {{"text", "y east (m)"}}}}},
                            {"zaxis", {{"title", {{"text", "z down (m)"}}}, {"autorange", "reversed"}}}}}};
  std::string note = d.decimated ? fmt::format("Every k-th sample of {} shown ({} of {} points per path).",
                                               "trajectory.csv", d.max_kept, d.samples)
                                 : fmt::format("All {} samples of trajectory.csv shown.", d.samples);
  return Figure(id, title, caption, traces, layout, note);
}

/// Per-DOF figure: for each DOF k, the columns cols[k] of each run (and optionally a second, dashed column).
json PerDof(const std::string& id, const std::string& title, const std::string& caption,
            const std::vector<const Run*>& runs, const std::vector<std::string>& names,
            const std::array<const char*, 6>& cols, const std::array<const char*, 6>* dashed,
            const std::vector<std::string>& ytitles, const ReportOptions& o, const std::string& dashed_suffix = "") {
  json traces = json::array();
  Decimation d;
  for (int k = 0; k < 6; ++k) {
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const Run& r = *runs[i];
      const std::string colour = runs.size() == 1 ? kRunColour[1] : kRunColour[i % 4];
      const std::string prefix = runs.size() == 1 ? "" : names[i] + " ";
      traces.push_back(Line(prefix + cols[static_cast<std::size_t>(k)], r.T(), r.Col(cols[static_cast<std::size_t>(k)]),
                            k + 1, o, d, Meta(r, cols[static_cast<std::size_t>(k)]), colour));
      if (dashed != nullptr) {
        const char* c2 = (*dashed)[static_cast<std::size_t>(k)];
        traces.push_back(Line(prefix + c2 + dashed_suffix, r.T(), r.Col(c2), k + 1, o, d, Meta(r, c2),
                              runs.size() == 1 ? "#000000" : colour, true));
      }
    }
  }
  return Figure(id, title, caption, traces, GridLayout(ytitles, 2), d.Note("trajectory.csv"));
}

/// Per-DOF difference a − b (observation errors), for each run.
json PerDofDifference(const std::string& id, const std::string& title, const std::string& caption,
                      const std::vector<const Run*>& runs, const std::vector<std::string>& names,
                      const std::array<const char*, 6>& a, const std::array<const char*, 6>& b,
                      const std::vector<std::string>& ytitles, const ReportOptions& o) {
  json traces = json::array();
  Decimation d;
  for (int k = 0; k < 6; ++k) {
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const Run& r = *runs[i];
      const std::vector<double>& ya = r.Col(a[static_cast<std::size_t>(k)]);
      const std::vector<double>& yb = r.Col(b[static_cast<std::size_t>(k)]);
      std::vector<double> diff(ya.size());
      for (std::size_t j = 0; j < ya.size(); ++j) diff[j] = ya[j] - yb[j];
      const std::string column = std::string(a[static_cast<std::size_t>(k)]) + " - " + b[static_cast<std::size_t>(k)];
      traces.push_back(Line(names[i] + " " + kDof[static_cast<std::size_t>(k)], r.T(), diff, k + 1, o, d,
                            Meta(r, column), kRunColour[i % 4]));
    }
  }
  return Figure(id, title, caption, traces, GridLayout(ytitles, 2), d.Note("trajectory.csv"));
}

std::vector<std::string> Titles(const std::array<const char*, 6>& labels, const std::string& prefix = "",
                                const std::string& suffix = "") {
  std::vector<std::string> t;
  for (const char* l : labels) t.push_back(prefix + l + suffix);
  return t;
}

std::vector<std::string> UnitTitles(const std::string& symbol, const std::array<const char*, 6>& units) {
  std::vector<std::string> t;
  for (std::size_t k = 0; k < 6; ++k) t.push_back(fmt::format("{} {} ({})", symbol, kDof[k], units[k]));
  return t;
}

json ErrorFigure(const std::string& id, const std::string& title, const std::string& caption, const Run& r,
                 const ReportOptions& o) {
  json fig = PerDof(id, title, caption, {&r}, {""}, kError, nullptr, Titles(kDofLabel, "e "), o);
  // The convergence band ±b|e_i(0)| (b = 5 %, docs/metrics.md) and the convergence time of metrics.json.
  json shapes = json::array();
  const json& tc = At(At(r.metrics, "tracking"), "convergence_time");
  for (int k = 0; k < 6; ++k) {
    const std::vector<double>& e = r.Col(kError[static_cast<std::size_t>(k)]);
    const double band = 0.05 * std::fabs(e.front());
    if (band > 0.0) {
      shapes.push_back(HLine(k + 1, band, "#2ca02c"));
      shapes.push_back(HLine(k + 1, -band, "#2ca02c"));
    }
    if (tc.is_array() && tc.size() == 6 && tc[static_cast<std::size_t>(k)].is_number()) {
      shapes.push_back(VLine(k + 1, tc[static_cast<std::size_t>(k)].get<double>(), "#9467bd"));
    }
  }
  fig["layout"]["shapes"] = shapes;
  return fig;
}

std::vector<std::string> ThrusterColumns(const Run& r) {
  std::vector<std::string> cols;
  for (int i = 1; r.Has(fmt::format("u{}", i)); ++i) cols.push_back(fmt::format("u{}", i));
  return cols;
}

json ThrustFigure(const std::string& id, const std::string& title, const std::string& caption,
                  const std::vector<const Run*>& runs, const std::vector<std::string>& names,
                  const ReportOptions& o) {
  const std::vector<std::string> cols = ThrusterColumns(*runs.front());
  json traces = json::array();
  json shapes = json::array();
  Decimation d;
  std::vector<std::string> titles;
  const json& thrusters = At(At(runs.front()->metrics, "vehicle"), "thrusters");
  for (std::size_t k = 0; k < cols.size(); ++k) {
    titles.push_back(cols[k] + " (N)");
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const std::string prefix = runs.size() == 1 ? "" : names[i] + " ";
      traces.push_back(Line(prefix + cols[k], runs[i]->T(), runs[i]->Col(cols[k]), static_cast<int>(k) + 1, o, d,
                            Meta(*runs[i], cols[k]), kRunColour[(runs.size() == 1 ? 1 : i) % 4]));
    }
    if (thrusters.is_array() && k < thrusters.size()) {
      for (const char* key : {"min", "max"}) {
        if (thrusters[k].contains(key) && thrusters[k][key].is_number()) {
          shapes.push_back(HLine(static_cast<int>(k) + 1, thrusters[k][key].get<double>(), "#7f7f7f"));
        }
      }
    }
  }
  json layout = GridLayout(titles, 2);
  layout["shapes"] = shapes;
  return Figure(id, title, caption, traces, layout, d.Note("trajectory.csv") + " Dotted: each thruster's limits.");
}

json Section(const std::string& title, const std::string& text, json items) {
  return {{"title", title}, {"text", text}, {"items", std::move(items)}};
}

json RunSection(const Run& r, const std::string& heading, const ReportOptions& o) {
  json items = json::array();
  const std::string observer = S(r.metrics, "observer", "none");
  items.push_back({{"figure", Trajectory3d("fig-trajectory-3d", "3D trajectory and reference",
                                           "The vehicle's path (x, y, z in the NED frame, z down) and the reference.",
                                           {&r}, {"vehicle η"}, o)}});
  items.push_back({{"figure", PerDof("fig-pose", "Pose η and reference η_d per DOF",
                                     "Solid: the vehicle's pose η; dashed: the reference η_d (angles in degrees).",
                                     {&r}, {""}, kPose, nullptr, Titles(kDofLabel), o)}});
  // η_d as a second series on the same axes.
  {
    json& fig = items.back()["figure"];
    Decimation d;
    constexpr std::array<const char*, 6> kRef{"x_d", "y_d", "z_d", "phi_deg_d", "theta_deg_d", "psi_deg_d"};
    json traces = json::array();
    for (int k = 0; k < 6; ++k) {
      traces.push_back(Line(kPose[static_cast<std::size_t>(k)], r.T(), r.Col(kPose[static_cast<std::size_t>(k)]), k + 1,
                            o, d, Meta(r, kPose[static_cast<std::size_t>(k)]), kRunColour[1]));
      traces.push_back(Line(kRef[static_cast<std::size_t>(k)], r.T(), r.Col(kRef[static_cast<std::size_t>(k)]), k + 1, o,
                            d, Meta(r, kRef[static_cast<std::size_t>(k)]), "#000000", true));
    }
    fig["traces"] = traces;
    fig["note"] = d.Note("trajectory.csv");
  }
  items.push_back({{"figure", ErrorFigure("fig-error", "Tracking error e = η − η_d per DOF",
                                          "Dotted green: the convergence band ±5 % of |e(0)|; dashed purple: the "
                                          "convergence time of metrics.json (the last entry into the band).",
                                          r, o)}});
  items.push_back({{"figure", ThrustFigure("fig-thrust", "Thruster forces",
                                           "Each thruster's force after allocation and saturation.", {&r}, {""}, o)}});
  items.push_back({{"figure", PerDof("fig-tau", "Wrench: commanded τ_cmd and applied τ = B u",
                                     "Solid: the controller's command; dashed: the wrench the saturated thrusters "
                                     "apply.",
                                     {&r}, {""}, kTauCmd, &kTau, Titles(kWrenchLabel, "τ "), o)}});
  if (observer != "none") {
    items.push_back({{"figure", PerDof("fig-observer-current", "Current v_f: estimate and truth",
                                       "Solid: the observer's estimate v̂_f; dashed: the true current v_f (N frame).",
                                       {&r}, {""}, kVfHat, &kVf, UnitTitles("v_f", kVelocityLabel), o)}});
    items.push_back({{"figure", PerDof("fig-observer-disturbance", "Lumped disturbance τ_MD: estimate and truth",
                                       "Solid: the estimate τ̂_MD; dashed: the true τ_MD = M⁻¹τ_E (B frame, as an "
                                       "acceleration).",
                                       {&r}, {""}, kTauMdHat, &kTauMd, UnitTitles("τ_MD", kAccelLabel), o)}});
  }
  if (r.Has("s_1")) {
    items.push_back({{"figure", PerDof("fig-sliding", "Sliding variable s",
                                       "The controller's sliding variable after each step (FSTSMC: s = ė̂ + C e).",
                                       {&r}, {""}, kSliding, nullptr, UnitTitles("s", kVelocityLabel), o)}});
  }
  std::string text = fmt::format("Scenario {}, controller {}, observer {}, integrator {}, dt {} s, t_end {} s; "
                                 "status {}.",
                                 S(r.metrics, "scenario"), S(r.metrics, "controller"), observer,
                                 S(r.metrics, "integrator"), r.metrics.value("dt", 0.0), r.metrics.value("t_end", 0.0),
                                 S(r.metrics.value("status", json::object()), "code", "ok"));
  return Section(heading, text, items);
}

json MetricsTable(const Run& r) {
  json rows = json::array();
  const json& tr = At(r.metrics, "tracking");
  auto row = [&](const std::string& label, const json& values) {
    json cells = json::array({{{"v", label}}});
    for (std::size_t k = 0; k < 6; ++k) {
      cells.push_back({{"v", values.is_array() && k < values.size() && values[k].is_number()
                                  ? fmt::format("{:.4g}", values[k].get<double>())
                                  : std::string("n/a")}});
    }
    rows.push_back(cells);
  };
  row("RMSE", At(tr, "rmse"));
  row("convergence time (s)", At(tr, "convergence_time"));
  row("steady-state error", At(tr, "steady_state_error"));
  if (r.metrics.contains("observer_error")) {
    row("current RMSE", At(At(r.metrics, "observer_error"), "current_rmse"));
    row("disturbance RMSE", At(At(r.metrics, "observer_error"), "disturbance_rmse"));
  }
  return {{"id", "table-metrics"}, {"title", "metrics.json (m for x, y, z; deg for angles)"},
          {"columns", {"metric", "x", "y", "z", "φ", "θ", "ψ"}}, {"rows", rows}};
}

json SimulateDoc(const FileSource& files, const ReportOptions& o) {
  const Run r = LoadRun(files, "");
  json sec = RunSection(r, "Run", o);
  sec["items"].insert(sec["items"].begin(), json{{"table", MetricsTable(r)}});
  return {{"kind", "simulate"},
          {"title", fmt::format("uuvsmc simulate: {} ({} + {})", S(r.metrics, "scenario"), S(r.metrics, "controller"),
                                S(r.metrics, "observer"))},
          {"subtitle", files.root.string()},
          {"sections", json::array({sec})}};
}

// ------------------------------------------------------------------------------------------------------------------
// reproduce

/// The colour of a cell by its relative deviation from the paper.
std::string DeviationClass(const json& rel) {
  if (!rel.is_number()) return "na";
  const double a = std::fabs(rel.get<double>());
  return a <= 0.1 ? "dev-low" : a <= 0.5 ? "dev-mid" : "dev-high";
}

json PaperTable(const json& tables, const std::string& table) {
  json rows = json::array();
  const json& cells = At(tables, "cells");
  for (std::size_t i = 0; i + 6 <= cells.size(); i += 6) {
    if (cells[i].value("table", "") != table) continue;
    json row = json::array({{{"v", cells[i].value("metric", "")}}, {{"v", cells[i].value("method", "")}}});
    for (std::size_t k = 0; k < 6; ++k) {
      const json& c = cells[i + k];
      const std::string ours = At(c, "ours").is_number() ? fmt::format("{:.4g}", At(c, "ours").get<double>()) : "n/a";
      const std::string rel = At(c, "relative_difference").is_number()
                                  ? fmt::format("{:+.0f} %", 100.0 * At(c, "relative_difference").get<double>())
                                  : "";
      row.push_back({{"v", fmt::format("{:.4g} | {} | {}", At(c, "paper").get<double>(), ours, rel)},
                     {"cls", DeviationClass(At(c, "relative_difference"))},
                     {"data", {{"paper", At(c, "paper")}, {"ours", At(c, "ours")}, {"rel", At(c, "relative_difference")},
                               {"dof", c.value("dof", "")}}}});
    }
    rows.push_back(row);
  }
  return {{"id", "table-" + table},
          {"title", table == "2" ? "Table 2 (scenario 1, paper-s1): paper | ours | (ours − paper)/|paper|"
                                 : "Table 3 (scenario 2, paper-s2): paper | ours | (ours − paper)/|paper|"},
          {"legend", "Cell colour: |deviation| ≤ 10 % green, ≤ 50 % yellow, larger red, grey undefined. m for x, y, "
                     "z; deg for angles" +
                         std::string(table == "3" ? "; observation RMSE in m/s, m/s², rad/s, rad/s²." : ".")},
          {"columns", {"metric", "method", "x", "y", "z", "φ", "θ", "ψ"}},
          {"rows", rows}};
}

json ReproduceDoc(const FileSource& files, const ReportOptions& o) {
  const std::optional<std::string> text = files.Read("tables.json");
  if (!text) throw InputError(files.Display("tables.json"), "(missing)", "a reproduce folder with tables.json");
  const json tables = ParseJson(*text, files.Display("tables.json"));
  if (!tables.contains("cells") || !tables["cells"].is_array() || !tables.contains("runs")) {
    throw InputError(files.Display("tables.json"), "(no cells)", "tables.json of uuvsmc reproduce (cells, runs)");
  }
  std::map<std::string, Run> runs;
  json run_rows = json::array();
  double t_end = 0.0;
  for (const json& run : At(tables, "runs")) {
    const std::string id = run.value("id", "");
    const std::string status = run.value("status", "");
    run_rows.push_back(json::array({{{"v", id}}, {{"v", run.value("scenario", "")}}, {{"v", run.value("controller", "")}},
                                    {{"v", run.value("observer", "")}},
                                    {{"v", status}, {"cls", status == "ok" ? "dev-low" : "dev-high"}},
                                    {{"v", fmt::format("{}", run.value("t_end", 0.0))}}}));
    if (status == "ok" && files.Has(id + "/trajectory.csv")) {
      runs.emplace(id, LoadRun(files, id));
      t_end = std::max(t_end, run.value("t_end", 0.0));
    }
  }
  const bool quick = t_end > 0.0 && t_end <= 20.0;
  const std::string horizon = quick ? " Ours ran in quick mode (20 s horizons): not comparable to the paper's "
                                      "numbers, only to its shapes over the first 20 s."
                                    : "";
  json tables_items = json::array({{{"table", PaperTable(tables, "2")}}, {{"table", PaperTable(tables, "3")}},
                                   {{"table", {{"id", "table-runs"}, {"title", "Runs"},
                                               {"columns", {"run", "scenario", "controller", "observer", "status",
                                                            "t_end (s)"}},
                                               {"rows", run_rows}}}}});
  if (const std::optional<std::string> txt = files.Read("tables.txt")) {
    tables_items.push_back({{"pre", *txt}});
  }
  json sections = json::array({Section("Tables 2 and 3", "The published values beside ours." + horizon,
                                       tables_items)});
  auto get = [&](const char* id) -> const Run* {
    const auto it = runs.find(id);
    return it == runs.end() ? nullptr : &it->second;
  };
  json figs = json::array();
  auto missing = [&](const std::string& fig, const std::string& why) {
    figs.push_back({{"missing", {{"title", fig}, {"text", why}}}});
  };
  const Run* s1f = get("s1-fstsmc");
  const Run* s1s = get("s1-stismc");
  const Run* s1n = get("s1-noise-fstsmc");
  const Run* s2e = get("s2-eshsmo");
  const Run* s2f = get("s2-ffteso");
  const Run* pool1 = get("pool-heading-depth");
  const Run* pool2 = get("pool-station-keeping");
  const std::string s1_model = " Ours: the same helix and gains on our rebuild of the vehicle from Table 1 "
                               "(docs/reproduction.md)." + horizon;
  if (s1f && s1s) {
    figs.push_back({{"figure", Trajectory3d("fig-3", "Fig. 3 — 3D tracking, FSTSMC and STISMC (paper-s1)",
                                            "The paper shows the helical reference and the paths of FSTSMC and "
                                            "STISMC converging onto it from the offset start." + s1_model,
                                            {s1f, s1s}, {"FSTSMC (s1-fstsmc)", "STISMC (s1-stismc)"}, o)}});
    figs.push_back({{"figure", PerDof("fig-4", "Fig. 4 — tracking error per DOF, FSTSMC and STISMC",
                                      "The paper shows FSTSMC's position errors converging faster and its angle "
                                      "errors without overshoot." + s1_model,
                                      {s1f, s1s}, {"FSTSMC", "STISMC"}, kError, nullptr, Titles(kDofLabel, "e "), o)}});
    figs.push_back({{"figure", ThrustFigure("fig-5", "Fig. 5 — thruster forces, FSTSMC and STISMC",
                                            "The paper shows less chattering of the thrust under FSTSMC than "
                                            "under STISMC." + s1_model,
                                            {s1f, s1s}, {"FSTSMC", "STISMC"}, o)}});
  } else {
    missing("Figs. 3–5", "runs s1-fstsmc and s1-stismc are not in this folder (or failed).");
  }
  if (s1f && s1n) {
    figs.push_back({{"figure", PerDof("fig-6", "Fig. 6 — tracking error without and with measurement noise",
                                      "The paper shows FSTSMC's errors with measurement noise (its black "
                                      "line) staying close to those without (red). Ours: red without noise, blue "
                                      "with." + s1_model +
                                          " Our noise is the scenario paper-s1-noise (docs/scenarios.md).",
                                      {s1f, s1n}, {"without noise", "with noise"}, kError, nullptr,
                                      Titles(kDofLabel, "e "), o)}});
  } else {
    missing("Fig. 6", "runs s1-fstsmc and s1-noise-fstsmc are not in this folder (or failed).");
  }
  const std::string s2_model = " Ours: paper-s2's current and disturbance on our vehicle rebuild; FFTESO is our "
                               "reconstruction of the baseline (docs/baselines.md)." + horizon;
  if (s2e && s2f) {
    const std::vector<const Run*> s2{s2e, s2f};
    const std::vector<std::string> names{"ESHSMO-FSTSMC", "FFTESO-FSTSMC"};
    figs.push_back({{"figure", Trajectory3d("fig-7", "Fig. 7 — 3D tracking with observers (paper-s2)",
                                            "The paper shows both observer-based loops following the reference "
                                            "under the current and disturbance." + s2_model,
                                            s2, names, o)}});
    figs.push_back({{"figure", PerDofDifference("fig-8", "Fig. 8 — current observation error v̂_f − v_f",
                                                "The paper shows ESHSMO's current estimation error settling faster "
                                                "and smaller than FFTESO's (X, Y, Z, K, M, N)." + s2_model,
                                                s2, names, kVfHat, kVf, UnitTitles("v̂_f − v_f", kVelocityLabel),
                                                o)}});
    figs.push_back({{"figure", PerDofDifference("fig-9", "Fig. 9 — lumped disturbance observation error "
                                                "τ̂_MD − τ_MD",
                                                "The paper shows the lumped-disturbance estimation error of both "
                                                "observers, ESHSMO's smaller." + s2_model,
                                                s2, names, kTauMdHat, kTauMd,
                                                UnitTitles("τ̂_MD − τ_MD", kAccelLabel), o)}});
    figs.push_back({{"figure", PerDof("fig-10", "Fig. 10 — tracking error per DOF with observers",
                                      "The paper shows nearly equal position errors and smaller angle errors "
                                      "with ESHSMO." + s2_model,
                                      s2, names, kError, nullptr, Titles(kDofLabel, "e "), o)}});
    figs.push_back({{"figure", ThrustFigure("fig-11", "Fig. 11 — thruster forces with observers",
                                            "The paper shows the thrust of both loops within the limits." + s2_model,
                                            s2, names, o)}});
  } else {
    missing("Figs. 7–11", "runs s2-eshsmo and s2-ffteso are not in this folder (or failed).");
  }
  missing("Fig. 12", "a photograph of the vehicle, the pool and the current generator: no counterpart.");
  if (pool1) {
    json traces = json::array();
    Decimation d;
    traces.push_back(Line("psi_deg", pool1->T(), pool1->Col("psi_deg"), 1, o, d, Meta(*pool1, "psi_deg"),
                          kRunColour[0]));
    traces.push_back(Line("psi_deg_d", pool1->T(), pool1->Col("psi_deg_d"), 1, o, d, Meta(*pool1, "psi_deg_d"),
                          "#000000", true));
    traces.push_back(Line("z", pool1->T(), pool1->Col("z"), 2, o, d, Meta(*pool1, "z"), kRunColour[0]));
    traces.push_back(Line("z_d", pool1->T(), pool1->Col("z_d"), 2, o, d, Meta(*pool1, "z_d"), "#000000", true));
    json layout = GridLayout({"ψ (deg)", "z (m)"}, 1);
    figs.push_back({{"figure", Figure("fig-13", "Fig. 13 — heading and depth control (pool-heading-depth)",
                                      "The paper's pool experiment turns the heading from 316° to 300° and dives "
                                      "from 1.86 m to 2.86 m, with steady-state errors below 0.02° and 0.025 m. "
                                      "Ours is a simulated analogue (step references on our model), not the "
                                      "hardware." + horizon,
                                      traces, layout, d.Note("trajectory.csv"))}});
  } else {
    missing("Fig. 13", "run pool-heading-depth is not in this folder (or failed).");
  }
  missing("Fig. 14", "a photograph of the positioning set-up: no counterpart.");
  if (pool2) {
    for (int axis = 0; axis < 2; ++axis) {
      const char* p = axis == 0 ? "x" : "y";
      const std::string pd = std::string(p) + "_d";
      const char* vel = axis == 0 ? "u" : "v";
      const std::size_t a = static_cast<std::size_t>(axis);
      json traces = json::array();
      Decimation d;
      traces.push_back(Line(p, pool2->T(), pool2->Col(p), 1, o, d, Meta(*pool2, p), kRunColour[0]));
      traces.push_back(Line(pd, pool2->T(), pool2->Col(pd), 1, o, d, Meta(*pool2, pd), "#000000", true));
      traces.push_back(Line(vel, pool2->T(), pool2->Col(vel), 2, o, d, Meta(*pool2, vel), kRunColour[0]));
      traces.push_back(Line(kVfHat[a], pool2->T(), pool2->Col(kVfHat[a]), 3, o, d, Meta(*pool2, kVfHat[a]),
                            kRunColour[0]));
      traces.push_back(Line(kVf[a], pool2->T(), pool2->Col(kVf[a]), 3, o, d, Meta(*pool2, kVf[a]), "#000000", true));
      traces.push_back(Line(kTauMdHat[a], pool2->T(), pool2->Col(kTauMdHat[a]), 4, o, d, Meta(*pool2, kTauMdHat[a]),
                            kRunColour[0]));
      traces.push_back(Line(kTauMd[a], pool2->T(), pool2->Col(kTauMd[a]), 4, o, d, Meta(*pool2, kTauMd[a]),
                            "#000000", true));
      json layout = GridLayout({std::string(p) + " (m)", std::string(vel) + " (m/s)",
                                std::string("v_f ") + p + " (m/s)", std::string("τ_MD ") + p + " (m/s²)"},
                               1);
      figs.push_back({{"figure", Figure(axis == 0 ? "fig-15" : "fig-16",
                                        fmt::format("Fig. {} — station keeping in {} (pool-station-keeping)",
                                                    axis == 0 ? 15 : 16, p),
                                        fmt::format("The paper shows, for its pool test in a 0.35 m/s current, the "
                                                    "{} position, the velocity and the observed current and lumped "
                                                    "disturbance. Ours simulates the analogue: the position with its "
                                                    "set point, the body velocity, the current and τ_MD estimates "
                                                    "(solid) against the truth our simulation knows (dashed), which "
                                                    "the hardware could not show; the paper's position and velocity "
                                                    "observations have no counterpart in our log.{}",
                                                    p, horizon),
                                        traces, layout, d.Note("trajectory.csv"))}});
    }
  } else {
    missing("Figs. 15–16", "run pool-station-keeping is not in this folder (or failed).");
  }
  sections.push_back(Section("The paper's figures and ours",
                             "Each of the paper's Figs. 3–16, redrawn from our runs, with what the paper shows and "
                             "where ours differs. One run's full dashboard: uuvsmc report DIR/RUN.",
                             figs));
  return {{"kind", "reproduce"},
          {"title", "uuvsmc reproduce: the paper's Tables 2, 3 and Figs. 3–16 beside ours"},
          {"subtitle", files.root.string()},
          {"sections", sections}};
}

// ------------------------------------------------------------------------------------------------------------------
// verify --json

std::string Num(const json& v, const char* format = "{:.4g}") {
  if (!v.is_number()) return v.is_null() ? "—" : v.dump();
  return fmt::format(fmt::runtime(format), v.get<double>());
}

json VerifyDoc(const FileSource& files, const json& j) {
  json sections = json::array();
  json margin_traces = json::array();
  std::string title;
  std::string verdict;
  if (j.value("mode", "") == "certify") {
    verdict = j.value("verdict", "");
    title = fmt::format("uuvsmc verify (certify): {}", verdict);
    for (const json& th : At(j, "theorems")) {
      std::vector<json> conds(At(th, "conditions").begin(), At(th, "conditions").end());
      std::stable_sort(conds.begin(), conds.end(), [](const json& a, const json& b) {
        return (a.value("verdict", "") != "proven") > (b.value("verdict", "") != "proven");
      });
      json rows = json::array();
      json ids = json::array();
      json margins = json::array();
      for (const json& c : conds) {
        const std::string v = c.value("verdict", "");
        rows.push_back(json::array(
            {{{"v", c.value("id", "")}},
             {{"v", At(c, "dof").is_number() ? kDof[At(c, "dof").get<std::size_t>() % 6] : "—"}},
             {{"v", At(c, "channel").is_number() ? std::to_string(At(c, "channel").get<int>()) : "—"}},
             {{"v", v}, {"cls", v == "proven" ? "dev-low" : v == "refuted" ? "dev-high" : "dev-mid"}},
             {{"v", Num(At(c, "margin"))}, {"data", {{"margin", At(c, "margin")}}}},
             {{"v", At(c, "certificate").is_string() ? At(c, "certificate").get<std::string>() : "—"}},
             {{"v", c.value("reference", "")}},
             {{"v", c.value("reason", "")}, {"cls", "reason"}}}));
        ids.push_back(c.value("id", "") + (At(c, "dof").is_number() ? "[" + std::to_string(At(c, "dof").get<int>()) + "]" : "") +
                      (At(c, "channel").is_number() ? "{" + std::to_string(At(c, "channel").get<int>()) + "}" : ""));
        margins.push_back(At(c, "margin"));
      }
      const std::string id = th.value("id", "");
      margin_traces.push_back({{"type", "bar"}, {"orientation", "h"}, {"name", id}, {"y", ids}, {"x", margins},
                               {"meta", {{"source", files.root.string()}, {"theorem", id}}}});
      sections.push_back(Section(fmt::format("{}: {}", id, th.value("verdict", "")), th.value("statement", ""),
                                 json::array({{{"table", {{"id", "table-" + id}, {"title", "Conditions, failing first"},
                                                          {"columns", {"condition", "DOF", "channel", "verdict",
                                                                       "margin", "certificate", "equation",
                                                                       "reason"}},
                                                          {"rows", rows}}}}})));
    }
  } else {
    const bool all = j.value("all_hold", false);
    verdict = all ? "all hold" : "some fail";
    title = fmt::format("uuvsmc verify (audit): {}", verdict);
    std::vector<json> checks(At(j, "checks").begin(), At(j, "checks").end());
    std::stable_sort(checks.begin(), checks.end(), [](const json& a, const json& b) {
      return !a.value("holds", false) > !b.value("holds", false);
    });
    json rows = json::array();
    json ids = json::array();
    json margins = json::array();
    for (const json& c : checks) {
      const bool holds = c.value("holds", false);
      rows.push_back(json::array(
          {{{"v", c.value("id", "")}},
           {{"v", At(c, "dof").is_number() ? kDof[At(c, "dof").get<std::size_t>() % 6] : "—"}},
           {{"v", holds ? "holds" : "fails"}, {"cls", holds ? "dev-low" : "dev-high"}},
           {{"v", c.value("required", false) ? "yes" : "no (paper's claim)"}},
           {{"v", Num(At(c, "margin"))}, {"data", {{"margin", At(c, "margin")}}}},
           {{"v", c.value("certified", false) ? "certified" : "floating point"}},
           {{"v", c.value("equation", "")}},
           {{"v", c.value("note", "")}, {"cls", "reason"}}}));
      ids.push_back(c.value("id", "") + (At(c, "dof").is_number() ? "[" + std::to_string(At(c, "dof").get<int>()) + "]" : ""));
      margins.push_back(At(c, "margin"));
    }
    margin_traces.push_back({{"type", "bar"}, {"orientation", "h"}, {"name", "checks"}, {"y", ids}, {"x", margins},
                             {"meta", {{"source", files.root.string()}}}});
    sections.push_back(Section("Checks, failing first", fmt::format("scope {}", j.value("scope", "")),
                               json::array({{{"table", {{"id", "table-checks"}, {"title", "Checks"},
                                                        {"columns", {"check", "DOF", "result", "required", "margin",
                                                                     "certificate", "equation", "note"}},
                                                        {"rows", rows}}}}})));
  }
  std::size_t bars = 0;
  for (const json& t : margin_traces) bars += t["y"].size();
  json layout = {{"height", std::max<std::size_t>(300, 40 + 16 * bars)}, {"barmode", "group"},
                 {"margin", {{"l", 260}, {"r", 20}, {"t", 30}, {"b", 40}}},
                 {"xaxis", {{"title", {{"text", "margin (> 0: holds)"}}}, {"type", "linear"}}},
                 {"yaxis", {{"automargin", true}, {"autorange", "reversed"}}}};
  sections.insert(sections.begin(),
                  Section("Margins", "Each condition's margin (scale-free; positive on the side that holds).",
                          json::array({{{"figure", Figure("fig-margins", "Margins of every condition", "",
                                                          margin_traces, layout, "Every condition shown.")}}})));
  return {{"kind", "verify"}, {"title", title}, {"subtitle", files.root.string()}, {"verdict", verdict},
          {"sections", sections}};
}

// ------------------------------------------------------------------------------------------------------------------
// campaign

json CampaignDoc(const FileSource& files) {
  const std::string csv_display = files.Display("results.csv");
  const TextTable t = ParseTextCsv(files.Read("results.csv").value_or(""), csv_display);
  const json summary = ParseJson(files.Read("summary.json").value_or(""), files.Display("summary.json"));
  const int status_col = t.Index("status");
  const int k_col = t.Index("k");
  const int message_col = t.Index("fail_state");
  if (status_col < 0 || k_col < 0 || message_col < 0) {
    throw InputError(csv_display, "(header)", "results.csv of uuvsmc campaign (columns k, status, fail_state)");
  }
  auto number = [](const std::string& s) {
    if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
    double v = std::numeric_limits<double>::quiet_NaN();
    std::istringstream in(s);
    in >> v;
    return v;
  };
  std::vector<std::size_t> params;
  for (int c = k_col + 1; c < status_col; ++c) params.push_back(static_cast<std::size_t>(c));
  std::vector<std::size_t> metrics;
  for (std::size_t c = static_cast<std::size_t>(message_col) + 1; c < t.names.size(); ++c) metrics.push_back(c);
  auto column = [&](std::size_t c, bool ok_only) {
    std::vector<double> v;
    for (const auto& row : t.rows) {
      if (ok_only && row[static_cast<std::size_t>(status_col)] != "ok") continue;
      v.push_back(number(row[c]));
    }
    return v;
  };
  json items = CampaignEnvelopeItems(files, summary);  // the envelope over time first (campaign_envelope.cpp)
  // Summary table.
  json rows = json::array();
  for (const json& m : summary.value("metrics", json::array())) {
    rows.push_back(json::array({{{"v", m.value("column", "")}}, {{"v", std::to_string(m.value("count", 0))}},
                                {{"v", Num(m["p5"])}}, {{"v", Num(m["p50"])}}, {{"v", Num(m["p95"])}},
                                {{"v", Num(At(m, "max"))}}}));
  }
  items.push_back({{"table", {{"id", "table-summary"}, {"title", "summary.json: per metric over the ok samples"},
                              {"columns", {"metric", "count", "P5", "P50", "P95", "max"}}, {"rows", rows}}}});
  // Failures and worst samples, with their replay commands.
  json worst = json::array();
  for (const json& w : summary.value("worst", json::array())) {
    const std::string status = w.contains("row") ? S(At(w, "row"), "status", "") : "";
    worst.push_back(json::array({{{"v", std::to_string(w.value("idx", -1))}},
                                 {{"v", status}, {"cls", status == "ok" ? "" : "dev-high"}},
                                 {{"v", Num(At(w, "key"))}},
                                 {{"v", w.value("command", "")}, {"cls", "command"}}}));
  }
  for (const json& w : summary.value("bound_exceeded", json::array())) {
    worst.push_back(json::array({{{"v", std::to_string(w.value("idx", -1))}}, {{"v", "bound exceeded"}, {"cls", "dev-high"}},
                                 {{"v", "—"}}, {{"v", w.value("command", "")}, {"cls", "command"}}}));
  }
  items.push_back({{"table", {{"id", "table-worst"},
                              {"title", fmt::format("Failures ({} of {}, rate {}) and the worst samples, with the "
                                                    "commands that replay them",
                                                    summary.value("failures", 0), summary.value("samples", 0),
                                                    Num(At(summary, "failure_rate")))},
                              {"columns", {"sample", "status", "max position RMSE", "replay"}}, {"rows", worst}}}});
  // Histograms of each metric column (ok samples with a value).
  for (const std::size_t c : metrics) {
    std::vector<double> v = column(c, true);
    json x = json::array();
    for (const double d : v) {
      if (std::isfinite(d)) x.push_back(d);
    }
    if (x.empty()) continue;
    items.push_back({{"figure", Figure("fig-hist-" + t.names[c], "Histogram of " + t.names[c], "",
                                       json::array({{{"type", "histogram"}, {"name", t.names[c]}, {"x", x},
                                                     {"meta", {{"source", csv_display}, {"column", t.names[c]}}}}}),
                                       {{"height", 260}, {"margin", {{"l", 50}, {"r", 20}, {"t", 20}, {"b", 40}}},
                                        {"xaxis", {{"title", {{"text", t.names[c]}}}}},
                                        {"yaxis", {{"title", {{"text", "samples"}}}}}},
                                       fmt::format("{} ok samples with a value, of {}.", x.size(), t.rows.size()))}});
  }
  // Each metric against each varied parameter.
  for (const std::size_t p : params) {
    const std::vector<double> xs = column(p, true);
    json traces = json::array();
    std::vector<std::string> titles;
    int k = 0;
    for (const std::size_t c : metrics) {
      const std::vector<double> ys = column(c, true);
      if (std::none_of(ys.begin(), ys.end(), [](double d) { return std::isfinite(d); })) continue;
      ++k;
      titles.push_back(t.names[c]);
      json x = json::array();
      json y = json::array();
      for (std::size_t i = 0; i < xs.size(); ++i) {
        x.push_back(std::isfinite(xs[i]) ? json(xs[i]) : json(nullptr));
        y.push_back(std::isfinite(ys[i]) ? json(ys[i]) : json(nullptr));
      }
      traces.push_back({{"type", "scatter"}, {"mode", "markers"}, {"name", t.names[c]}, {"x", x}, {"y", y},
                        {"xaxis", Axis('x', k)}, {"yaxis", Axis('y', k)}, {"marker", {{"size", 5}}},
                        {"meta", {{"source", csv_display}, {"column", t.names[c]}, {"parameter", t.names[p]}}}});
    }
    if (k == 0) continue;
    json layout = GridLayout(titles, 3, t.names[p]);
    for (int i = 2; i <= k; ++i) layout[fmt::format("xaxis{}", i)].erase("matches");
    items.push_back({{"figure", Figure("fig-vs-" + t.names[p], "Metrics against " + t.names[p],
                                       "One point per ok sample.", traces, layout,
                                       fmt::format("All {} ok samples shown.", xs.size()))}});
  }
  return {{"kind", "campaign"},
          {"title", fmt::format("uuvsmc campaign: {}", summary.value("campaign", ""))},
          {"subtitle", files.root.string()},
          {"sections", json::array({Section("Campaign",
                                            fmt::format("{} samples. A campaign stores each sample's metrics "
                                                        "and, with envelope recorded, its coarse tracking-error "
                                                        "series (the envelope below), not its trajectory: replay "
                                                        "a sample for that.",
                                                        t.rows.size()),
                                            items)})}};
}

bool IsDirectory(const std::filesystem::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool IsRegular(const std::filesystem::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

constexpr const char* kAllowed =
    "a simulate --out folder (metrics.json, trajectory.csv), a reproduce --out folder (tables.json), a campaign "
    "--out folder (summary.json, results.csv), a benchmark results folder (report.json), a verify --json file, a "
    "tune --history file (or a gains file with FILE.history.json beside it) or a benchmark JSON";

}  // namespace

const char* ToString(SourceKind kind) noexcept {
  switch (kind) {
    case SourceKind::kSimulate: return "simulate";
    case SourceKind::kReproduce: return "reproduce";
    case SourceKind::kCampaign: return "campaign";
    case SourceKind::kVerify: return "verify";
    case SourceKind::kTune: return "tune";
    case SourceKind::kBenchmark: return "benchmark";
  }
  return "?";
}

std::string FileSource::Display(const std::string& relative) const {
  if (relative.empty()) return root.string();
  return (root / relative).string();
}

bool FileSource::Has(const std::string& relative) const {
  if (memory != nullptr) return memory->count(relative) > 0;
  return IsRegular(root / relative);
}

std::optional<std::string> FileSource::Read(const std::string& relative) const {
  if (memory != nullptr) {
    const auto it = memory->find(relative);
    if (it == memory->end()) return std::nullopt;
    return it->second;
  }
  const std::filesystem::path p = relative.empty() ? root : root / relative;
  if (!IsRegular(p)) return std::nullopt;
  std::ifstream in(p, std::ios::binary);
  if (!in) throw IoError::FromErrno(p.string(), "read", errno);
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw IoError::FromErrno(p.string(), "read", errno);
  return s.str();
}

SourceKind DetectKind(const std::filesystem::path& path, const std::string& field) {
  if (IsDirectory(path)) {
    if (IsRegular(path / "tables.json")) return SourceKind::kReproduce;
    if (IsRegular(path / "summary.json") && IsRegular(path / "results.csv")) return SourceKind::kCampaign;
    if (IsRegular(path / "metrics.json") && IsRegular(path / "trajectory.csv")) return SourceKind::kSimulate;
    if (IsRegular(path / "report.json")) return SourceKind::kBenchmark;
    throw InputError(field, path.string(), std::string(kAllowed) + "; this folder holds none of them");
  }
  if (IsRegular(path)) {
    const std::string ext = path.extension().string();
    if ((ext == ".yaml" || ext == ".yml") && IsRegular(path.string() + ".history.json")) return SourceKind::kTune;
    const FileSource f{path, nullptr};
    const std::optional<std::string> text = f.Read("");
    json j;
    try {
      j = json::parse(text.value_or(""));
    } catch (const json::exception&) {
      throw InputError(field, path.string(), std::string(kAllowed) + "; this file is not JSON");
    }
    if (j.is_object() && ((j.value("mode", "") == "certify" && j.contains("theorems") && j["theorems"].is_array()) ||
                          (j.contains("checks") && j["checks"].is_array() && j.contains("all_hold")))) {
      return SourceKind::kVerify;
    }
    if (const std::optional<SourceKind> k = DetectTuneOrBenchmark(j)) return *k;
    throw InputError(field, path.string(), std::string(kAllowed) + "; this JSON file is none of them");
  }
  throw InputError(field, path.string(), std::string(kAllowed) + "; nothing is there");
}

std::string BuildReport(SourceKind kind, const FileSource& files, const ReportOptions& options) {
  json doc;
  try {
  switch (kind) {
    case SourceKind::kSimulate: doc = SimulateDoc(files, options); break;
    case SourceKind::kReproduce: doc = ReproduceDoc(files, options); break;
    case SourceKind::kCampaign: doc = CampaignDoc(files); break;
    case SourceKind::kVerify: {
      const std::optional<std::string> text = files.Read("");
      doc = VerifyDoc(files, ParseJson(text.value_or(""), files.Display("")));
      break;
    }
    case SourceKind::kTune: doc = TuneDoc(files); break;
    case SourceKind::kBenchmark: doc = BenchmarkDoc(files); break;
  }
  } catch (const json::exception& e) {
    // A JSON file that parses but is not as uuvsmc writes it (a key of another type).
    throw InputError(files.root.string(), "(unexpected content)",
                     std::string("the files of uuvsmc ") + ToString(kind) + " as it writes them: " + e.what());
  }
  doc["build"] = fmt::format("uuvsmc {} ({})", build_info::kVersion, build_info::kGitDescribe);
  return WrapHtml(doc.value("title", "uuvsmc report"), doc.dump(-1, ' ', false, json::error_handler_t::replace),
                  ChoosePlotlyBundle(TraceTypes(doc)));
}

std::string BuildReport(const std::filesystem::path& path, const ReportOptions& options) {
  const SourceKind kind = DetectKind(path, options.field);
  return BuildReport(kind, FileSource{path, nullptr}, options);
}

}  // namespace uuvsmc::report
