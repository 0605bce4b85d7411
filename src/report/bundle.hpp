// Which plotly.js bundle a page embeds (docs/report.md "The plotting library"): the trace types of its data
// document; html.cpp chooses the bundle (ChoosePlotlyBundle, report.hpp).
#pragma once

#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace uuvsmc::report {

/// Every trace type of a data document (docs/report.md): the `type` of each trace of each figure of each section
/// (a trace without one is a scatter, as in plotly).
[[nodiscard]] std::set<std::string> TraceTypes(const nlohmann::json& doc);

}  // namespace uuvsmc::report
