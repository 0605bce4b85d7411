// `uuvsmc report PATH [--out FILE.html] [--figures DIR]` (docs/report.md).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <ostream>

#include "cli/app.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/report/report.hpp"

namespace uuvsmc::cli {

namespace {

std::filesystem::path DefaultReportPath(const std::filesystem::path& source, report::SourceKind kind) {
  // A file (verify --json, a tune history or gains file, a benchmark JSON): beside it, with the extension .html.
  if (kind == report::SourceKind::kVerify || kind == report::SourceKind::kTune ||
      (kind == report::SourceKind::kBenchmark && !std::filesystem::is_directory(source))) {
    std::filesystem::path p = source;
    p.replace_extension(".html");
    return p;
  }
  return source / "report.html";
}

}  // namespace

int RunReportCommand(const ReportArgs& args, std::ostream& out, std::ostream& err) {
  const auto start = std::chrono::steady_clock::now();
  const std::filesystem::path source(args.path);
  const report::SourceKind kind = report::DetectKind(source, "PATH");
  const std::filesystem::path target = args.out.empty() ? DefaultReportPath(source, kind) : std::filesystem::path(args.out);
  // Checked before any work: the report's file, and the figures' folder.
  io::CheckOutputTarget(target, io::OutputKind::kFile, "--out");
  if (!args.figures.empty()) {
    (void)report::FindChromium("--figures", args.figures);
    io::CheckOutputTarget(args.figures, io::OutputKind::kDirectory, "--figures");
  }
  const std::string html = report::BuildReport(kind, report::FileSource{source, nullptr});
  io::OutputSet outputs(target, io::OutputKind::kFile);
  outputs.Add({}, html);
  outputs.Commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out << fmt::format("wrote {} ({} report, {:.1f} MB, {:.2f} s)\n", target.string(), report::ToString(kind),
                     static_cast<double>(html.size()) / 1e6, seconds);
  if (!args.figures.empty()) {
    err << "uuvsmc: report: drawing the figures in headless Chromium\n";
    const std::size_t n = report::WriteFigures(target, args.figures, "--figures");
    out << fmt::format("wrote {} figures to {} (SVG, PNG and PDF each)\n", n, args.figures);
  }
  return 0;
}

}  // namespace uuvsmc::cli
