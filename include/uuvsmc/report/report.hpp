/// @file
/// `uuvsmc report`: one self-contained HTML page (plotly.js, the renderer, the style and the data inline; no
/// network, no file at run time) for what the other commands write (docs/report.md): a `simulate` folder, a
/// `reproduce` folder, a `campaign` folder, a `verify --json` file, a `tune --history` file or benchmark results. The figures' data is decimated by
/// MinMaxDecimate (report/decimate.hpp) and every trace carries the CSV or JSON name it came from.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace uuvsmc::report {

/// What a PATH holds.
enum class SourceKind { kSimulate, kReproduce, kCampaign, kVerify, kTune, kBenchmark };

[[nodiscard]] const char* ToString(SourceKind kind) noexcept;

struct ReportOptions {
  std::size_t buckets{500};          ///< min/max buckets of a time series (≤ 2·buckets + 2 points per trace)
  std::size_t max_points_3d{4000};   ///< points of a 3D path (every k-th sample)
  std::string field{"PATH"};         ///< what the user wrote, for InputError
};

/// The files of an output by relative path ("s1-fstsmc/trajectory.csv"); std::nullopt when absent. Read is
/// given the path as the user would see it for messages.
struct FileSource {
  std::filesystem::path root;  ///< the folder (or the file, for verify) as the user named it
  /// In-memory files (reproduce writes its report from what it stages); empty: read root/relative from disk.
  const std::map<std::string, std::string>* memory{nullptr};
  [[nodiscard]] std::optional<std::string> Read(const std::string& relative) const;
  [[nodiscard]] bool Has(const std::string& relative) const;
  [[nodiscard]] std::string Display(const std::string& relative) const;  ///< root/relative, for messages
};

/// The kind of output at `path`: a directory with tables.json (reproduce), with summary.json and results.csv
/// (campaign), with metrics.json and trajectory.csv (simulate), with report.json (benchmark results); a file holding
/// `verify --json` (certify or audit), a `tune --history` document (or a gains file with FILE.history.json beside
/// it), benchmarks/report.py's report.json or a Google Benchmark --benchmark_out JSON.
/// @throws InputError(field, path, what is allowed) for anything else.
[[nodiscard]] SourceKind DetectKind(const std::filesystem::path& path, const std::string& field);

/// The HTML report of the output at `path` (DetectKind). @throws InputError for an unknown output, a file that
/// is not what its name says (a truncated CSV names the file and the line, a JSON parse error the file), IoError
/// when a file cannot be read.
[[nodiscard]] std::string BuildReport(const std::filesystem::path& path, const ReportOptions& options = {});

/// The report of one kind from `files` (reproduce passes what it stages).
[[nodiscard]] std::string BuildReport(SourceKind kind, const FileSource& files, const ReportOptions& options = {});

/// The plotly.js bundles embedded in the library, smallest first (docs/report.md "The plotting library"): plotly's
/// partial bundles `basic` (scatter, bar, pie), `cartesian` (those and histogram, box, heatmap, …) and `gl3d`
/// (scatter and scatter3d, surface, mesh3d, …).
enum class PlotlyBundle { kBasic, kCartesian, kGl3d };

[[nodiscard]] const char* ToString(PlotlyBundle bundle) noexcept;

/// The trace types the bundle registers (its `Plotly.PlotSchema.get().traces`).
[[nodiscard]] const std::set<std::string>& PlotlyTraceTypes(PlotlyBundle bundle);

/// The smallest bundle whose trace types hold every one of `trace_types` (none: the smallest).
/// @throws std::logic_error when no embedded bundle holds them all (every trace is written by this library, so a
/// type outside them is a defect of the report, not of its input).
[[nodiscard]] PlotlyBundle ChoosePlotlyBundle(const std::set<std::string>& trace_types);

/// The embedded plotly.js bundle (its version is in docs/report.md and tools/report/package.json).
[[nodiscard]] std::string_view PlotlyJs(PlotlyBundle bundle) noexcept;

/// The page's HTML around a data document (JSON text of {"title", "kind", "sections": […]}, docs/report.md):
/// the plotly.js bundle, the renderer and the style inline; the bundle's <script> element is
/// `<script id="uuvsmc-plotly" data-bundle="gl3d">`. Opened with the address ending in #export, the page also
/// renders every figure as SVG and PNG into a <pre id="uuvsmc-export"> element (WriteFigures).
[[nodiscard]] std::string WrapHtml(const std::string& title, const std::string& data_json, PlotlyBundle bundle);

/// The headless Chromium executable: UUVSMC_CHROMIUM when set, else `chromium` (or `chromium-browser`) on PATH.
/// @throws InputError(field, value, …) naming what is missing.
[[nodiscard]] std::string FindChromium(const std::string& field, const std::string& value);

/// Writes each figure of the report `html_path` as DIR/<figure id>.svg, .png and .pdf through headless Chromium
/// (`chromium` on PATH, or UUVSMC_CHROMIUM): the page's export mode renders every figure with Plotly.toImage and
/// Chromium's --dump-dom hands the images back; each SVG is then printed alone (--print-to-pdf) to a one-page PDF
/// of the figure's size. Written as one transaction (io::OutputSet).
/// @returns the number of figures written. @throws InputError("--figures", …) when Chromium is not found or
/// hands back no figure.
std::size_t WriteFigures(const std::filesystem::path& html_path, const std::filesystem::path& dir,
                         const std::string& field);

}  // namespace uuvsmc::report
