#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <set>

#include "uuvsmc/build_info.hpp"
#include "uuvsmc/campaign/campaign.hpp"
#include "uuvsmc/campaign/envelope.hpp"
#include "uuvsmc/campaign/sample.hpp"
#include "uuvsmc/campaign/sampling.hpp"
#include "uuvsmc/campaign/store.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"
#include "uuvsmc/sim/run_types.hpp"

namespace uuvsmc::campaign {

namespace {

constexpr int kWorstSamples = 5;

std::string BuildString() { return std::string(build_info::kVersion) + " " + build_info::kGitDescribe; }

/// The meta of results.sqlite: only what identifies the campaign and the build (no times, no paths).
std::map<std::string, std::string> ResultMeta(const CampaignSpec& spec, const std::vector<std::string>& columns) {
  std::map<std::string, std::string> meta{{"format", "1"},
                                          {"campaign", spec.name},
                                          {"hash", spec.hash},
                                          {"canonical", spec.canonical},
                                          {"columns", nlohmann::json(columns).dump()},
                                          {"build", BuildString()}};
  if (spec.records("envelope")) {
    meta["series"] = "table series(idx, data): per ok sample the largest |e_i| in each of M equal time buckets over "
                     "[0, t_end], float32 little-endian, DOF-major (x, y, z in m; phi, theta, psi in deg), "
                     "M = min(200, t_end/dt) (docs/campaigns.md \"Envelope\")";
  }
  return meta;
}

/// The files a campaign directory receives (checked before any work).
const std::vector<std::string> kOutputFiles{"results.sqlite", "results.csv", "summary.json", "run.json", "envelope.csv"};

/// The envelope of a campaign (docs/campaigns.md "Envelope"): envelope.csv (none without an ok sample) and
/// summary.json's "envelope".
struct EnvelopeOutput {
  std::optional<std::string> csv;
  nlohmann::json summary;
  std::string line;  ///< for the printed table
};

/// The envelope of the series of the ok rows (rows and series in index order). @throws InputError naming `where`
/// when an ok row has no series, a series no ok row, or a series has another length than the campaign's grid.
EnvelopeOutput BuildEnvelope(const CampaignSpec& spec, const std::vector<nlohmann::json>& rows,
                             const SeriesRows& series, const std::string& where) {
  const app::Experiment base = BuildBaseExperiment(spec.base, spec.base_dir);
  const long n = sim::CheckRunLength(base.scenario.t_end, base.scenario.dt, base.scenario.observer_substeps,
                                     "campaign.base.t_end", "scenario.observer_substeps");
  const long buckets = EnvelopeBucketCount(n);
  const double t_end = static_cast<double>(n) * base.scenario.dt;
  const std::size_t status_col = FirstMetricColumn(spec) - 4;
  const std::string allowed = "a campaign store holding the envelope series of every ok sample, and only theirs";
  std::vector<std::vector<float>> ok;
  auto s = series.begin();
  for (const nlohmann::json& r : rows) {
    const std::int64_t idx = r[0].get<std::int64_t>();
    const bool is_ok = r[status_col] == "ok";
    const bool has = s != series.end() && s->first == idx;
    if (s != series.end() && s->first < idx) throw InputError(where, fmt::format("series {}", s->first), allowed);
    if (is_ok != has) throw InputError(where, fmt::format("sample {}", idx), allowed);
    if (!has) continue;
    if (s->second.size() != 4 * 6 * static_cast<std::size_t>(buckets)) {  // checked before DecodeSeries
      throw InputError(where, fmt::format("series {}", idx),
                       fmt::format("{} float32 values (6 DOF x {} buckets)", 6 * buckets, buckets));
    }
    ok.push_back(DecodeSeries(s->second));
    ++s;
  }
  if (s != series.end()) throw InputError(where, fmt::format("series {}", s->first), allowed);
  EnvelopeOutput e;
  e.summary = {{"file", ok.empty() ? nlohmann::json(nullptr) : nlohmann::json("envelope.csv")},
               {"samples", ok.size()},
               {"buckets", buckets},
               {"bucket_s", t_end / static_cast<double>(buckets)},
               {"t_end", t_end},
               {"value", "per ok sample and DOF the largest |e_i| = |eta_i - eta_d,i| (angles wrapped) over the "
                         "control samples of each bucket; m for x, y, z, deg for phi, theta, psi"},
               {"grid", "M = min(200, N) equal buckets of [0, t_end], t_end = N dt the campaign's horizon; bucket j "
                        "holds the samples k dt in [j t_end/M, (j + 1) t_end/M), the last also t_end"},
               {"quantiles", "type 7 over the ok samples, per bucket and DOF: min, P5, P50, P95, max"}};
  if (ok.empty()) {
    e.line = "envelope: no ok sample, none written\n";
    return e;
  }
  Envelope envelope = ComputeEnvelope(ok, buckets, t_end);
  // The nominal run: the base experiment itself, recorded by the same sink (a pure function of the campaign file).
  EnvelopeSink nominal;
  const app::ExperimentResult run = app::RunExperimentOnline(base, sim::SinkRef(nominal));
  if (run.run.status.ok()) envelope.nominal = nominal.Series();
  e.summary["nominal"] = "the base experiment (every varied and swept field at its base value), the same value per "
                         "bucket; empty when it does not end ok";
  e.summary["nominal_status"] = sim::ToString(run.run.status.code);
  e.csv = EnvelopeCsv(envelope);
  e.line = fmt::format("envelope: envelope.csv, P5/P50/P95 of max |e| over {} buckets of {:g} s, {} ok samples\n",
                       buckets, t_end / static_cast<double>(buckets), ok.size());
  return e;
}

std::string VehicleFlag(const io::ResolvedVehicle& v) {
  if (v.source == "built-in") return v.vehicle.name;
  return std::filesystem::absolute(v.source).string();
}

/// The replay command of an experiment whose files are in `folder`.
std::string ReplayCommand(const CampaignSpec& spec, const app::Experiment& ex, const std::string& folder) {
  std::string cmd = fmt::format("uuvsmc simulate {0}/scenario.yaml --gains {0}/gains.yaml --controller {1} "
                                "--observer {2} --integrator {3} --attitude {4} --seed {5} --vehicle {6}",
                                folder, ex.controller, ex.observer, spec.base.integrator, spec.base.attitude,
                                ex.options.seed, VehicleFlag(ex.vehicle));
  if (ex.plant_vehicle) cmd += " --plant-vehicle " + VehicleFlag(*ex.plant_vehicle);
  return cmd;
}

struct Summary {
  nlohmann::json json;
  std::string table;
  std::vector<std::pair<std::string, std::string>> files;  ///< replay files: relative path, content
};

double ToDouble(const nlohmann::json& v) { return v.get<double>(); }

Summary BuildSummary(const CampaignSpec& spec, const std::vector<std::string>& columns,
                     const std::vector<nlohmann::json>& rows, const std::string& prefix) {
  Summary s;
  const std::size_t first_metric = FirstMetricColumn(spec);
  const std::size_t status_col = first_metric - 4;
  std::map<std::string, std::int64_t> status_counts;
  std::int64_t failures = 0;
  for (const nlohmann::json& r : rows) {
    const std::string st = r[status_col].get<std::string>();
    ++status_counts[st];
    if (st != "ok") ++failures;
  }
  const auto n = static_cast<std::int64_t>(rows.size());
  nlohmann::json& j = s.json;
  j["campaign"] = spec.name;
  j["hash"] = spec.hash;
  j["samples"] = n;
  j["failures"] = failures;
  j["failure_rate"] = n > 0 ? static_cast<double>(failures) / static_cast<double>(n) : 0.0;
  j["status_counts"] = status_counts;
  j["quantiles"] = "type 7: sorted values x_0..x_{n-1} of the samples with status ok and a defined value; "
                   "P_p = x_f + (h - f)(x_{f+1} - x_f), h = (n - 1)p, f = floor(h)";
  j["metrics"] = nlohmann::json::array();
  s.table += fmt::format("campaign {}: {} samples, {} failed ({:.2f} %)\n", spec.name, n, failures,
                         n > 0 ? 100.0 * static_cast<double>(failures) / static_cast<double>(n) : 0.0);
  s.table += fmt::format("{:<24} {:>8} {:>12} {:>12} {:>12} {:>12}\n", "metric", "n", "P5", "P50", "P95", "max");
  std::ptrdiff_t bound_col = -1;
  for (std::size_t c = first_metric; c < columns.size(); ++c) {
    if (columns[c] == "bound_ok") {
      bound_col = static_cast<std::ptrdiff_t>(c);
      continue;
    }
    std::vector<double> v;
    for (const nlohmann::json& r : rows) {
      if (r[status_col] == "ok" && r[c].is_number()) v.push_back(ToDouble(r[c]));
    }
    std::sort(v.begin(), v.end());
    nlohmann::json m = {{"column", columns[c]}, {"count", v.size()}};
    if (v.empty()) {
      m["p5"] = m["p50"] = m["p95"] = m["max"] = nullptr;
      s.table += fmt::format("{:<24} {:>8} {:>12} {:>12} {:>12} {:>12}\n", columns[c], 0, "-", "-", "-", "-");
    } else {
      m["p5"] = Quantile(v, 0.05);
      m["p50"] = Quantile(v, 0.5);
      m["p95"] = Quantile(v, 0.95);
      m["max"] = v.back();
      s.table += fmt::format("{:<24} {:>8} {:>12.5g} {:>12.5g} {:>12.5g} {:>12.5g}\n", columns[c], v.size(),
                             Quantile(v, 0.05), Quantile(v, 0.5), Quantile(v, 0.95), v.back());
    }
    j["metrics"].push_back(m);
  }
  if (bound_col >= 0) {
    std::int64_t defined = 0, ok = 0;
    for (const nlohmann::json& r : rows) {
      if (r[static_cast<std::size_t>(bound_col)].is_number()) {
        ++defined;
        ok += r[static_cast<std::size_t>(bound_col)].get<std::int64_t>();
      }
    }
    j["bound_ok"] = {{"defined", defined},
                     {"ok", ok},
                     {"fraction", defined > 0 ? nlohmann::json(static_cast<double>(ok) / static_cast<double>(defined))
                                              : nlohmann::json(nullptr)}};
    s.table += defined > 0 ? fmt::format("bound_ok: {} of {} samples with a certified bound ({:.2f} %)\n", ok, defined,
                                         100.0 * static_cast<double>(ok) / static_cast<double>(defined))
                           : std::string("bound_ok: no sample has a certified bound\n");
  }

  // Worst samples: failed ones first (by index), then by the largest position RMSE max(rmse_x, rmse_y, rmse_z).
  std::ptrdiff_t rmse_col = -1;
  for (std::size_t c = first_metric; c < columns.size(); ++c) {
    if (columns[c] == "rmse_x") rmse_col = static_cast<std::ptrdiff_t>(c);
  }
  const auto key = [&](const nlohmann::json& r) {
    if (rmse_col < 0) return -HUGE_VAL;
    double k = -HUGE_VAL;
    for (std::size_t c = static_cast<std::size_t>(rmse_col); c < static_cast<std::size_t>(rmse_col) + 3; ++c) {
      if (r[c].is_number()) k = std::max(k, ToDouble(r[c]));
    }
    return k;
  };
  std::vector<std::size_t> order(rows.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const bool fa = rows[a][status_col] != "ok", fb = rows[b][status_col] != "ok";
    if (fa != fb) return fa;
    if (fa) return false;
    return key(rows[a]) > key(rows[b]);
  });
  j["worst_key"] = "failed samples first (by index), then the largest max(rmse_x, rmse_y, rmse_z)";
  j["worst"] = nlohmann::json::array();
  s.table += "worst samples:\n";
  const app::Experiment base = BuildBaseExperiment(spec.base, spec.base_dir);
  const std::vector<std::vector<double>> points = SweepPoints(spec);
  for (std::size_t w = 0; w < std::min<std::size_t>(kWorstSamples, order.size()); ++w) {
    const nlohmann::json& r = rows[order[w]];
    const std::int64_t idx = r[0].get<std::int64_t>();
    nlohmann::json e = {{"idx", idx}, {"status", r[status_col]}};
    const double k = key(r);
    e["key"] = std::isfinite(k) ? nlohmann::json(k) : nlohmann::json(nullptr);
    nlohmann::json metrics = nlohmann::json::object();
    for (std::size_t c = 3; c < columns.size(); ++c) metrics[columns[c]] = r[c];
    e["row"] = metrics;
    std::string line = fmt::format("  idx {} ({}", idx, r[status_col].get<std::string>());
    if (std::isfinite(k)) line += fmt::format(", max position RMSE {:.6g} m", k);
    line += ")";
    if (r[status_col] != "invalid") {
      const app::Experiment ex = SampleExperiment(spec, base, SampleValues(spec, base, points, idx));
      const std::string rel = "replay/sample-" + std::to_string(idx);
      s.files.emplace_back(rel + "/scenario.yaml", io::ScenarioToYaml(ex.scenario));
      s.files.emplace_back(rel + "/gains.yaml", io::GainsToYaml(ex.gains));
      const std::string command = ReplayCommand(spec, ex, (prefix.empty() ? std::string(".") : prefix) + "/" + rel);
      e["command"] = command;
      line += ": " + command;
    } else {
      e["command"] = nullptr;
      line += ": " + r[status_col + 2].get<std::string>();
    }
    s.table += line + "\n";
    j["worst"].push_back(e);
  }
  // Samples whose measured |s| after T₃ exceeded Theorem 2's certified bound (bound_ok = 0): counterexamples to
  // the certificate's assumptions, the first kWorstSamples by index with their replay command.
  if (bound_col >= 0) {
    j["bound_exceeded"] = nlohmann::json::array();
    for (const nlohmann::json& r : rows) {
      if (j["bound_exceeded"].size() >= static_cast<std::size_t>(kWorstSamples)) break;
      const nlohmann::json& b = r[static_cast<std::size_t>(bound_col)];
      if (!b.is_number() || b.get<std::int64_t>() != 0) continue;
      const std::int64_t idx = r[0].get<std::int64_t>();
      const app::Experiment ex = SampleExperiment(spec, base, SampleValues(spec, base, points, idx));
      const std::string rel = "replay/sample-" + std::to_string(idx);
      bool written = false;
      for (const auto& f : s.files) written = written || f.first == rel + "/scenario.yaml";
      if (!written) {
        s.files.emplace_back(rel + "/scenario.yaml", io::ScenarioToYaml(ex.scenario));
        s.files.emplace_back(rel + "/gains.yaml", io::GainsToYaml(ex.gains));
      }
      const std::string command = ReplayCommand(spec, ex, (prefix.empty() ? std::string(".") : prefix) + "/" + rel);
      if (j["bound_exceeded"].empty()) s.table += "bound exceeded (bound_ok = 0):\n";
      s.table += fmt::format("  idx {} ({}): {}\n", idx, r[status_col].get<std::string>(), command);
      j["bound_exceeded"].push_back({{"idx", idx}, {"status", r[status_col]}, {"command", command}});
    }
  }
  return s;
}

/// Writes results.sqlite, results.csv, summary.json, replay/, envelope.csv (when recorded) and run.json into `out`
/// as one transaction. `where` names the store(s) in an error about the series.
Summary WriteOutputs(const std::filesystem::path& out, const CampaignSpec& spec,
                     const std::vector<nlohmann::json>& rows, const SeriesRows& series, const std::string& where,
                     const std::string& prefix, nlohmann::json run) {
  const std::vector<std::string> columns = Columns(spec);
  Summary summary = BuildSummary(spec, columns, rows, prefix);
  std::optional<EnvelopeOutput> envelope;
  if (spec.records("envelope")) {
    envelope = BuildEnvelope(spec, rows, series, where);
    summary.json["envelope"] = envelope->summary;
    summary.table += envelope->line;
  }
  io::OutputSet outputs(out, io::OutputKind::kDirectory);
  const std::filesystem::path staged = outputs.BeginStaged("results.sqlite");
  WriteResultDatabase(staged, columns, ResultMeta(spec, columns), rows, envelope ? &series : nullptr);
  outputs.FinishStaged("results.sqlite");
  outputs.Add("results.csv", ResultsCsv(columns, rows));
  if (envelope && envelope->csv) outputs.Add("envelope.csv", *envelope->csv);
  outputs.Add("summary.json", summary.json.dump(2) + "\n");
  for (const auto& [path, content] : summary.files) outputs.Add(path, content);
  outputs.Add("run.json", run.dump(2) + "\n");
  outputs.Commit();
  return summary;
}

std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

double Quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::nan("");
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto f = static_cast<std::size_t>(std::floor(h));
  if (f + 1 >= sorted.size()) return sorted.back();
  return sorted[f] + (h - static_cast<double>(f)) * (sorted[f + 1] - sorted[f]);
}

bool RunSamples(std::span<const std::int64_t> indices, const SampleFunction& sample, const OutcomeSink& sink,
                const ExecutorOptions& options) {
  if (MpiActive()) return RunOnMpi(indices, sample, sink, options);
  RunOnThreads(indices, sample, sink, options);
  return true;
}

CampaignOutcome RunCampaign(const CampaignSpec& spec, const CampaignOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.shard_count < 1 || options.shard_index < 0 || options.shard_index >= options.shard_count) {
    throw InputError("--shard", fmt::format("{}/{}", options.shard_index, options.shard_count),
                     "I/N with N >= 1 and 0 <= I < N");
  }
  const app::Experiment base = BuildBaseExperiment(spec.base, spec.base_dir);
  const std::vector<std::vector<double>> points = SweepPoints(spec);
  // The row's JSON text, then for an ok sample recording the envelope a NUL (never in JSON text) and the series
  // BLOB: one string through either executor (MPI sends it length-prefixed).
  const SampleFunction sample = [&](std::int64_t index) {
    std::vector<float> series;
    std::string out = RunSample(spec, base, points, index, &series).dump();
    if (!series.empty()) {
      out.push_back('\0');
      out += EncodeSeries(series);
    }
    return out;
  };
  ExecutorOptions exec;
  exec.threads = options.threads;
  exec.stop = options.stop;
  CampaignOutcome outcome;
  if (MpiActive() && MpiRank() != 0) {  // a worker rank: computes what rank 0 sends, writes nothing
    outcome.rank0 = RunSamples({}, sample, [](const SampleOutcome&) {}, exec);
    return outcome;
  }

  const std::filesystem::path& out = options.out;
  const std::filesystem::path store_path = out / "store.sqlite";
  const std::string shard = fmt::format("{}/{}", options.shard_index, options.shard_count);
  std::error_code ec;
  if (std::filesystem::exists(store_path, ec)) {
    if (!options.resume) {
      throw InputError(options.out_field, out.string(),
                       "a directory without a campaign store (it holds store.sqlite: pass --resume to continue it, "
                       "or choose another directory)");
    }
  } else if (std::filesystem::exists(out, ec) && !std::filesystem::is_directory(out, ec)) {
    throw InputError(options.out_field, out.string(), "a directory (it is not one)");
  }
  io::CheckOutputTarget(out, io::OutputKind::kDirectory, options.out_field, kOutputFiles);
  const std::vector<std::string> columns = Columns(spec);
  std::map<std::string, std::string> meta = ResultMeta(spec, columns);
  meta["shard"] = shard;
  meta["campaign_yaml"] = options.campaign_text;
  meta["base_dir"] = (spec.base_dir.empty() ? std::filesystem::current_path() : std::filesystem::absolute(spec.base_dir))
                         .lexically_normal()
                         .string();
  std::filesystem::create_directories(out, ec);
  if (ec) throw IoError(out.string(), "create directory", ec.message());
  Store store(store_path, columns, meta, spec.records("envelope"));
  const std::map<std::string, std::string> found = store.ReadMeta();
  const auto get = [&](const char* k) { return found.contains(k) ? found.at(k) : std::string("(none)"); };
  if (get("hash") != spec.hash) {
    throw InputError("--resume", out.string(),
                     "a directory of this campaign file (its store is of campaign " + get("campaign") + ", hash " +
                         get("hash").substr(0, 12) + "; this file's hash is " + spec.hash.substr(0, 12) + ")");
  }
  if (get("shard") != shard) {
    throw InputError("--shard", shard, "the shard of the store being resumed (" + get("shard") + ")");
  }

  const std::vector<std::int64_t> stored = store.Indices();
  const std::set<std::int64_t> have(stored.begin(), stored.end());
  std::vector<std::int64_t> todo;
  std::int64_t slice = 0;
  for (std::int64_t i = options.shard_index; i < spec.total(); i += options.shard_count) {
    ++slice;
    if (!have.contains(i)) todo.push_back(i);
  }
  outcome.total = slice;
  outcome.resumed = slice - static_cast<std::int64_t>(todo.size());
  const std::int64_t resumed = outcome.resumed;
  exec.progress = [&](std::int64_t done, std::int64_t) {
    if (options.progress) options.progress(resumed + done, slice);
  };
  std::int64_t ran = 0;
  const OutcomeSink sink = [&](const SampleOutcome& o) {
    const std::size_t cut = o.row.find('\0');
    const std::string_view text = std::string_view(o.row).substr(0, cut);
    store.Insert(nlohmann::json::parse(text),
                 cut == std::string::npos ? std::string_view() : std::string_view(o.row).substr(cut + 1));
    ++ran;
  };
  try {
    RunSamples(todo, sample, sink, exec);
  } catch (...) {
    store.Flush();
    throw;
  }
  store.Flush();
  outcome.ran = ran;
  const std::vector<nlohmann::json> rows = store.ReadRows();
  outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (static_cast<std::int64_t>(rows.size()) < slice) {
    outcome.interrupted = true;
    return outcome;
  }
  nlohmann::json run = {{"campaign", spec.name},
                        {"hash", spec.hash},
                        {"shard", shard},
                        {"threads", options.threads},
                        {"samples", slice},
                        {"ran", ran},
                        {"resumed", outcome.resumed},
                        {"wall_s", outcome.wall_s},
                        {"samples_per_s", outcome.wall_s > 0 ? static_cast<double>(ran) / outcome.wall_s : 0.0},
                        {"finished", UtcNow()},
                        {"build", BuildString()}};
  const Summary summary = WriteOutputs(out, spec, rows, store.ReadSeries(), store_path.string(),
                                      options.replay_prefix.empty() ? out.string() : options.replay_prefix, run);
  outcome.summary = summary.json;
  outcome.table = summary.table;
  return outcome;
}

CampaignOutcome MergeCampaigns(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out,
                               const std::string& replay_prefix) {
  if (dirs.empty()) throw InputError("DIR", "(none)", "one or more shard directories");
  std::optional<CampaignSpec> spec;
  std::map<std::int64_t, nlohmann::json> rows;
  std::map<std::int64_t, std::string> series;
  std::string hash;
  for (const std::filesystem::path& dir : dirs) {
    const std::filesystem::path store_path = dir / "store.sqlite";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(store_path, ec)) {
      throw InputError("DIR", dir.string(), "a campaign directory (it has no store.sqlite)");
    }
    Database db(store_path, false);
    const std::map<std::string, std::string> meta = db.ReadMeta();
    if (!meta.contains("hash") || !meta.contains("campaign_yaml") || !meta.contains("base_dir")) {
      throw InputError("DIR", dir.string(), "a campaign directory (its store has no campaign meta)");
    }
    if (!spec) {
      spec = ParseCampaignYaml(meta.at("campaign_yaml"), "campaign of " + dir.string(), meta.at("base_dir"));
      hash = meta.at("hash");
      if (spec->hash != hash) {
        throw InputError("DIR", dir.string(),
                         "a store whose campaign files are unchanged (a file it names changed since the run)");
      }
    } else if (meta.at("hash") != hash) {
      throw InputError("DIR", dir.string(), "a shard of the same campaign as " + dirs.front().string());
    }
    for (nlohmann::json& r : db.ReadRows(Columns(*spec).size())) {
      const std::int64_t idx = r[0].get<std::int64_t>();
      const auto [it, inserted] = rows.emplace(idx, r);
      if (!inserted && it->second != r) {
        throw InputError("DIR", dir.string(), fmt::format("shards that agree (sample {} differs)", idx));
      }
    }
    for (auto& [idx, blob] : db.ReadSeries()) {
      const auto [it, inserted] = series.emplace(idx, blob);
      if (!inserted && it->second != blob) {
        throw InputError("DIR", dir.string(), fmt::format("shards that agree (the series of sample {} differs)", idx));
      }
    }
  }
  const std::int64_t total = spec->total();
  if (static_cast<std::int64_t>(rows.size()) != total) {
    std::int64_t first_missing = 0;
    while (rows.contains(first_missing)) ++first_missing;
    throw InputError("DIR", dirs.back().string(),
                     fmt::format("shards that together hold all {} samples ({} missing, the first is {})", total,
                                 total - static_cast<std::int64_t>(rows.size()), first_missing));
  }
  std::vector<nlohmann::json> ordered;
  ordered.reserve(rows.size());
  for (auto& [idx, r] : rows) ordered.push_back(std::move(r));
  io::CheckOutputTarget(out, io::OutputKind::kDirectory, "--out", kOutputFiles);
  SeriesRows ordered_series(std::make_move_iterator(series.begin()), std::make_move_iterator(series.end()));
  std::string where;
  for (const std::filesystem::path& dir : dirs) where += (where.empty() ? "" : " ") + (dir / "store.sqlite").string();
  nlohmann::json run = {{"campaign", spec->name}, {"hash", hash},        {"merged", dirs.size()},
                        {"samples", total},       {"finished", UtcNow()}, {"build", BuildString()}};
  const Summary summary = WriteOutputs(out, *spec, ordered, ordered_series, where,
                                      replay_prefix.empty() ? out.string() : replay_prefix, run);
  CampaignOutcome outcome;
  outcome.total = total;
  outcome.summary = summary.json;
  outcome.table = summary.table;
  return outcome;
}

}  // namespace uuvsmc::campaign
