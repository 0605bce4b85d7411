#include <fmt/format.h>

#include <filesystem>
#include <ostream>

#include "cli/app.hpp"
#include "uuvsmc/app/reproduce.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/output.hpp"

namespace uuvsmc::cli {

int RunReproduceCommand(const std::string& out_dir_text, bool quick, std::ostream& out, std::ostream& err) {
  const std::filesystem::path out_dir = std::filesystem::path(out_dir_text.empty() ? "out/reproduce" : out_dir_text);
  // Checked (created, probed, removed again) before any scenario runs.
  io::CheckOutputTarget(out_dir, io::OutputKind::kDirectory, "--out", {"tables.txt", "tables.csv", "tables.json"});
  app::ReproduceOptions options;
  options.quick = quick;
  const app::Reproduction r = app::RunReproduction(options);
  // One transaction: every run folder and the tables are staged, then moved into place together.
  io::OutputSet outputs(out_dir, io::OutputKind::kDirectory);
  bool all_ok = true;
  for (const app::ReproductionRun& run : r.runs) {
    if (!run.result.run.status.ok()) {
      all_ok = false;
      err << fmt::format("uuvsmc: run {} failed ({}) at t = {:.6g} s: {}\n", run.id,
                         sim::ToString(run.result.run.status.code), run.result.run.status.t,
                         run.result.run.status.message);
      continue;
    }
    app::AddRunOutputs(outputs, run.id, run.experiment, run.result, 10);
  }
  const std::string tables = app::FormatTables(r);
  outputs.Add("tables.txt", tables);
  outputs.Add("tables.csv", app::TablesCsv(r));
  outputs.Add("tables.json", app::TablesJson(r));
  outputs.Commit();
  out << tables;
  out << fmt::format("\nwrote {}/tables.{{txt,csv,json}} and one folder per run{}\n", out_dir.string(),
                     quick ? " (quick mode: 20 s horizons, not comparable to the paper)" : "");
  return all_ok ? 0 : 1;
}

}  // namespace uuvsmc::cli
