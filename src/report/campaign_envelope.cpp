#include "campaign_envelope.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "csv.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"

namespace uuvsmc::report {
namespace {

using nlohmann::json;

constexpr std::array<const char*, 6> kSymbol{"x", "y", "z", "φ", "θ", "ψ"};
constexpr std::array<const char*, 6> kUnit{"m", "m", "m", "deg", "deg", "deg"};
constexpr const char* kBand = "#1f77b4";

json Values(const std::vector<double>& v) {
  json a = json::array();
  for (const double x : v) a.push_back(std::isfinite(x) ? json(x) : json(nullptr));
  return a;
}

std::string AxisName(char a, int k) { return k == 1 ? std::string(1, a) + "axis" : fmt::format("{}axis{}", a, k); }
std::string AxisRef(char a, int k) { return k == 1 ? std::string(1, a) : fmt::format("{}{}", a, k); }

json Missing(const std::string& text) {
  return {{"missing", {{"title", "Tracking-error envelope over time"}, {"text", text}}}};
}

}  // namespace

json CampaignEnvelopeItems(const FileSource& files, const json& summary) {
  const json::const_iterator it = summary.is_object() ? summary.find("envelope") : summary.end();
  if (!summary.is_object() || it == summary.end() || !it->is_object()) {
    return json::array({Missing("This campaign did not record the tracking-error series (the record name "
                                "envelope, docs/campaigns.md), so no envelope over time is drawn; replay a "
                                "sample for its trajectory.")});
  }
  const json& e = *it;
  if (!e.contains("file") || !e["file"].is_string()) {
    return json::array({Missing("No sample of this campaign ended ok, so there is no envelope over time.")});
  }
  const std::string name = e["file"].get<std::string>();
  const std::string display = files.Display(name);
  const std::optional<std::string> text = files.Read(name);
  if (!text) throw InputError(display, "(missing)", "the envelope.csv that summary.json names (docs/campaigns.md)");
  const NumericTable t = ParseNumericCsv(*text, display);
  const auto column = [&](const std::string& c) -> const std::vector<double>& {
    if (const std::vector<double>* v = t.Find(c)) return *v;
    throw InputError(display, "(header)", "envelope.csv of uuvsmc campaign (columns t, t_from, t_to, then "
                                          "D_min, D_p5, D_p50, D_p95, D_max per DOF; no column " + c + ")");
  };
  const std::vector<double>& time = column("t");
  const std::int64_t samples = e.value("samples", std::int64_t{0});
  const double bucket_s = e.value("bucket_s", 0.0);
  const double t_end = e.value("t_end", 0.0);

  json traces = json::array();
  json layout = {{"grid", {{"rows", 3}, {"columns", 2}, {"pattern", "independent"}}},
                 {"height", 60 + 190 * 3},
                 {"margin", {{"l", 60}, {"r", 20}, {"t", 30}, {"b", 40}}},
                 {"hovermode", "closest"},
                 {"legend", {{"orientation", "h"}}}};
  for (int k = 1; k <= 6; ++k) {
    const auto d = static_cast<std::size_t>(k - 1);
    const std::string dof = kDofNames[d];
    const auto add = [&](const std::string& q, const std::string& label, json line, const char* fill) {
      const std::string c = dof + "_" + q;
      json tr = {{"type", "scatter"}, {"mode", "lines"}, {"name", label}, {"x", Values(time)},
                 {"y", Values(column(c))}, {"xaxis", AxisRef('x', k)}, {"yaxis", AxisRef('y', k)},
                 {"line", std::move(line)}, {"legendgroup", q}, {"showlegend", k == 1},
                 {"hovertemplate", fmt::format("{} |e_{}| = %{{y:.4g}} {} at t = %{{x:.4g}} s<extra></extra>", label,
                                               kSymbol[d], kUnit[d])},
                 {"meta", {{"source", display}, {"column", c}, {"rows", t.rows}}}};
      if (fill != nullptr) {
        tr["fill"] = fill;
        tr["fillcolor"] = "rgba(31, 119, 180, 0.25)";
      }
      traces.push_back(std::move(tr));
    };
    add("min", "min", {{"color", "#7f7f7f"}, {"width", 1}, {"dash", "dot"}}, nullptr);
    add("p5", "P5", {{"color", kBand}, {"width", 0.5}}, nullptr);
    add("p95", "P95", {{"color", kBand}, {"width", 0.5}}, "tonexty");  // the band down to the P5 trace before it
    add("p50", "P50 (median)", {{"color", kBand}, {"width", 2}}, nullptr);
    add("max", "max", {{"color", "#7f7f7f"}, {"width", 1}, {"dash", "dot"}}, nullptr);
    const std::vector<double>* nominal = t.Find(dof + "_nominal");
    if (nominal != nullptr && std::any_of(nominal->begin(), nominal->end(), [](double v) { return std::isfinite(v); })) {
      add("nominal", "nominal run", {{"color", "#000000"}, {"width", 1.2}, {"dash", "dash"}}, nullptr);
    }
    layout[AxisName('y', k)] = {{"title", {{"text", fmt::format("|e_{}| ({})", kSymbol[d], kUnit[d])}}},
                                {"rangemode", "tozero"}};
    json xa = {{"title", {{"text", "t (s)"}}}};
    if (k > 1) xa["matches"] = "x";
    layout[AxisName('x', k)] = xa;
  }
  const std::string caption = fmt::format(
      "Per DOF, over the {} ok samples: the largest tracking error |e| = |η − η_d| (angles wrapped; m, and deg for "
      "φ, θ, ψ) in each of {} equal time buckets of {:g} s over [0, {:g}] s, drawn at the middle of its bucket: the "
      "band from P5 to P95 (filled), the median P50, the minimum and maximum (dotted), and the nominal run (the base "
      "experiment, dashed, when it ended ok). Percentiles of type 7 "
      "(Hyndman and Fan: linear interpolation between order statistics, h = (n − 1)p, "
      "P = x_⌊h⌋ + (h − ⌊h⌋)(x_⌊h⌋+1 − x_⌊h⌋) of the n sorted values).",
      samples, t.rows, bucket_s, t_end);
  json figure = {{"id", "fig-envelope"},
                 {"title", "Tracking-error envelope over time (P5–P95)"},
                 {"caption", caption},
                 {"note", fmt::format("All {} buckets of {} shown.", t.rows, name)},
                 {"traces", std::move(traces)},
                 {"layout", std::move(layout)}};
  return json::array({{{"figure", std::move(figure)}}});
}

}  // namespace uuvsmc::report
