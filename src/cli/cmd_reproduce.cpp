#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <ostream>

#include "cli/app.hpp"
#include "uuvsmc/app/reproduce.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/report/report.hpp"

namespace uuvsmc::cli {

int RunReproduceCommand(const std::string& out_dir_text, bool quick, bool no_report, std::ostream& out,
                        std::ostream& err) {
  const std::filesystem::path out_dir = std::filesystem::path(out_dir_text.empty() ? "out/reproduce" : out_dir_text);
  // Checked (created, probed, removed again) before any scenario runs.
  std::vector<std::string> files{"tables.txt", "tables.csv", "tables.json"};
  if (!no_report) files.emplace_back("report.html");
  io::CheckOutputTarget(out_dir, io::OutputKind::kDirectory, "--out", files);
  app::ReproduceOptions options;
  options.quick = quick;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  // Progress on stderr: which run, i/N, elapsed.
  options.progress = [&](std::size_t i, std::size_t n, const app::ReproductionRun& run) {
    err << fmt::format("uuvsmc: reproduce: run {}/{} {} ({}, {} + {}, {} s horizon), elapsed {:.1f} s\n", i + 1, n,
                       run.id, run.experiment.scenario.name, run.experiment.controller, run.experiment.observer,
                       run.experiment.scenario.t_end, elapsed());
    err.flush();
  };
  const app::Reproduction r = app::RunReproduction(options);
  err << fmt::format("uuvsmc: reproduce: {} runs done, elapsed {:.1f} s\n", r.runs.size(), elapsed());
  // One transaction: every run folder, the tables and the report are staged, then moved into place together.
  io::OutputSet outputs(out_dir, io::OutputKind::kDirectory);
  std::map<std::string, std::string> staged;  // what the report is drawn from: the staged files, as written
  bool all_ok = true;
  for (const app::ReproductionRun& run : r.runs) {
    if (!run.result.run.status.ok()) {
      all_ok = false;
      err << fmt::format("uuvsmc: run {} failed ({}) at t = {:.6g} s: {}\n", run.id,
                         sim::ToString(run.result.run.status.code), run.result.run.status.t,
                         run.result.run.status.message);
      continue;
    }
    app::RunFiles run_files = app::MakeRunFiles(run.experiment, run.result, 10);
    outputs.Add(std::filesystem::path(run.id) / "trajectory.csv", run_files.trajectory_csv);
    outputs.Add(std::filesystem::path(run.id) / "metrics.json", run_files.metrics_json);
    if (!no_report) {
      staged[run.id + "/trajectory.csv"] = std::move(run_files.trajectory_csv);
      staged[run.id + "/metrics.json"] = std::move(run_files.metrics_json);
    }
  }
  const std::string tables = app::FormatTables(r);
  outputs.Add("tables.txt", tables);
  outputs.Add("tables.csv", app::TablesCsv(r));
  const std::string tables_json = app::TablesJson(r);
  outputs.Add("tables.json", tables_json);
  if (!no_report) {
    staged["tables.json"] = tables_json;
    staged["tables.txt"] = tables;
    const report::FileSource source{out_dir, &staged};
    outputs.Add("report.html", report::BuildReport(report::SourceKind::kReproduce, source));
  }
  outputs.Commit();
  out << tables;
  out << fmt::format("\nwrote {}/tables.{{txt,csv,json}}{} and one folder per run{}\n", out_dir.string(),
                     no_report ? "" : ", report.html",
                     quick ? " (quick mode: 20 s horizons, not comparable to the paper)" : "");
  return all_ok ? 0 : 1;
}

}  // namespace uuvsmc::cli
