/// @file
/// Running a campaign (docs/campaigns.md): the samples of a campaign file on threads (or MPI ranks), streamed into
/// DIR/store.sqlite, and the outputs of a complete campaign (or shard): DIR/results.sqlite and DIR/results.csv (the
/// canonical result, byte-identical whatever the thread count, the ranks or the sharding), DIR/summary.json and
/// DIR/replay/sample-I/ for the worst samples, DIR/run.json (timings; not part of the result).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "uuvsmc/campaign/executor.hpp"
#include "uuvsmc/campaign/spec.hpp"

namespace uuvsmc::campaign {

struct CampaignOptions {
  std::filesystem::path out;   ///< the campaign directory
  std::string out_field{"--out"};  ///< what the user wrote for it (messages)
  int threads{1};
  std::int64_t shard_index{0};  ///< --shard I/N: the indices ≡ I (mod N)
  std::int64_t shard_count{1};
  bool resume{false};           ///< continue the store in `out` (it must be this campaign's)
  const std::atomic<bool>* stop{nullptr};
  std::function<void(std::int64_t done, std::int64_t total)> progress;
  std::string campaign_text;    ///< the campaign file as read (kept in the store's meta for merge)
  std::string replay_prefix;    ///< how the printed replay commands name `out` (default: out as given)
};

/// Per metric column: the order statistics of its values over the samples whose status is ok.
struct MetricSummary {
  std::string column;
  std::int64_t count{0};
  double p5{0.0}, p50{0.0}, p95{0.0}, max{0.0};
};

struct CampaignOutcome {
  bool interrupted{false};   ///< the stop flag was raised: the store holds what finished; no result written
  bool rank0{true};          ///< false on MPI ranks other than 0 (which write nothing)
  std::int64_t total{0};     ///< samples of the campaign (or shard)
  std::int64_t ran{0};       ///< samples run by this call
  std::int64_t resumed{0};   ///< samples found in the store
  nlohmann::json summary;    ///< summary.json (when complete)
  std::string table;         ///< the printed summary table (when complete)
  double wall_s{0.0};
};

/// Type-7 quantile (linear interpolation between order statistics, h = (n − 1)p) of sorted values.
[[nodiscard]] double Quantile(const std::vector<double>& sorted, double p);

/// The samples `indices` on the executor chosen for this process: RunOnMpi when MpiActive(), else RunOnThreads.
/// @returns false on MPI ranks other than 0.
bool RunSamples(std::span<const std::int64_t> indices, const SampleFunction& sample, const OutcomeSink& sink,
                const ExecutorOptions& options);

/// Runs the campaign (or one shard) into options.out. @throws InputError for a bad option (a shard I ≥ N, an out
/// directory holding another campaign's store, a store without --resume) and IoError when the store or an output
/// cannot be written.
CampaignOutcome RunCampaign(const CampaignSpec& spec, const CampaignOptions& options);

/// Joins the stores of shard directories (each made by `campaign --shard`) into `out`, which then holds exactly
/// what one run writes (results.sqlite, results.csv, summary.json, replay/). @throws InputError when the
/// directories are of different campaigns, overlap with different rows, or miss samples.
CampaignOutcome MergeCampaigns(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out,
                               const std::string& replay_prefix = "");

}  // namespace uuvsmc::campaign
