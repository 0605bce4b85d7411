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
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw IoError(out_dir.string(), "create directory", ec.message());
  if (!std::filesystem::is_directory(out_dir)) throw InputError("--out", out_dir.string(), "a directory");
  app::ReproduceOptions options;
  options.quick = quick;
  const app::Reproduction r = app::RunReproduction(options);
  bool all_ok = true;
  for (const app::ReproductionRun& run : r.runs) {
    if (!run.result.run.status.ok()) {
      all_ok = false;
      err << fmt::format("uuvsmc: run {} failed ({}) at t = {:.6g} s: {}\n", run.id,
                         sim::ToString(run.result.run.status.code), run.result.run.status.t,
                         run.result.run.status.message);
      continue;
    }
    app::WriteRunOutputs(out_dir / run.id, run.experiment, run.result, 10);
  }
  const std::string tables = app::FormatTables(r);
  io::WriteFileAtomically(out_dir / "tables.txt", tables);
  io::WriteFileAtomically(out_dir / "tables.csv", app::TablesCsv(r));
  io::WriteFileAtomically(out_dir / "tables.json", app::TablesJson(r));
  out << tables;
  out << fmt::format("\nwrote {}/tables.{{txt,csv,json}} and one folder per run{}\n", out_dir.string(),
                     quick ? " (quick mode: 20 s horizons, not comparable to the paper)" : "");
  return all_ok ? 0 : 1;
}

}  // namespace uuvsmc::cli
