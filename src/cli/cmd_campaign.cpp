#include "cli/cmd_campaign.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fmt/format.h>

#include "cli/parse.hpp"
#include "uuvsmc/campaign/campaign.hpp"
#include "uuvsmc/campaign/spec.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/read_file.hpp"

namespace uuvsmc::cli {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void OnStopSignal(int) { g_stop.store(true); }

/// SIGINT and SIGTERM raise g_stop for the lifetime of the object (the previous handlers restored after).
class StopSignals {
 public:
  StopSignals() {
    struct sigaction sa {};
    sa.sa_handler = OnStopSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

std::string Duration(double s) {
  if (!(s >= 0.0) || s > 1e7) return "--:--";
  const auto t = static_cast<long>(s + 0.5);
  return t >= 3600 ? fmt::format("{}:{:02}:{:02}", t / 3600, t / 60 % 60, t % 60) : fmt::format("{:02}:{:02}", t / 60, t % 60);
}

/// The progress report: a bar with rate and ETA redrawn on a terminal, a plain line every 5 s (and at the end)
/// otherwise.
class Progress {
 public:
  Progress(std::ostream& err, bool tty) : err_(err), tty_(tty), start_(std::chrono::steady_clock::now()) {}
  void operator()(std::int64_t done, std::int64_t total) {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (first_done_ < 0) first_done_ = done - 1;
    const double run = static_cast<double>(done - first_done_);
    const double rate = elapsed > 0 ? run / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total - done) / rate : -1.0;
    const bool last = done == total;
    if (tty_) {
      if (!last && now - last_ < std::chrono::milliseconds(100)) return;
      const int width = 30;
      const int filled = total > 0 ? static_cast<int>(width * done / total) : width;
      err_ << fmt::format("\r[{}{}] {}/{} {:.1f} samples/s ETA {}", std::string(static_cast<std::size_t>(filled), '#'),
                          std::string(static_cast<std::size_t>(width - filled), '.'), done, total, rate, Duration(eta))
           << (last ? "\n" : "") << std::flush;
    } else {
      if (!last && now - last_ < std::chrono::seconds(5)) return;
      err_ << fmt::format("campaign: {}/{} samples, {:.1f} samples/s, elapsed {}, ETA {}\n", done, total, rate,
                          Duration(elapsed), Duration(eta))
           << std::flush;
    }
    last_ = now;
  }

 private:
  std::ostream& err_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_{};
  std::int64_t first_done_{-1};
};

void ParseShard(const std::string& text, std::int64_t* index, std::int64_t* count) {
  const std::string allowed = "I/N with N >= 1 and 0 <= I < N (e.g. 0/4)";
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw InputError("--shard", text, allowed);
  *index = static_cast<std::int64_t>(ParseUnsigned("--shard", text.substr(0, slash), 0, 1'000'000, allowed));
  *count = static_cast<std::int64_t>(ParseUnsigned("--shard", text.substr(slash + 1), 1, 1'000'000, allowed));
  if (*index >= *count) throw InputError("--shard", text, allowed);
}

}  // namespace

int RunCampaignCommand(const CampaignArgs& args, std::ostream& out, std::ostream& err) {
  if (args.positional.empty()) {
    throw InputError("CAMPAIGN", "(missing)", "a campaign YAML file, or merge DIR... --out DIR");
  }
  if (args.positional.front() == "merge") {
    if (args.positional.size() < 2) throw InputError("DIR", "(missing)", "one or more shard directories after merge");
    if (args.out.empty()) throw InputError("--out", "(missing)", "the directory the merged campaign is written to");
    if (!args.threads.empty() || !args.shard.empty() || args.resume) {
      throw InputError(!args.threads.empty() ? "--threads" : !args.shard.empty() ? "--shard" : "--resume", "given",
                       "only --out with merge");
    }
    const std::vector<std::filesystem::path> dirs(args.positional.begin() + 1, args.positional.end());
    const campaign::CampaignOutcome o = campaign::MergeCampaigns(dirs, args.out);
    out << o.table << fmt::format("merged {} directories into {}\n", dirs.size(), args.out);
    return 0;
  }
  if (args.positional.size() > 1) {
    throw InputError("CAMPAIGN", args.positional[1], "one campaign file (merge DIR... joins shard directories)");
  }
  const std::filesystem::path file = args.positional.front();
  campaign::CampaignOptions options;
  options.campaign_text = io::ReadInputFile(file, "CAMPAIGN", "YAML campaign file");
  const campaign::CampaignSpec spec = campaign::ParseCampaignYaml(options.campaign_text, "CAMPAIGN", file.parent_path());
  if (!args.threads.empty()) {
    options.threads = static_cast<int>(ParseUnsigned("--threads", args.threads, 1, 1024, "an integer in [1, 1024]"));
  }
  if (!args.shard.empty()) ParseShard(args.shard, &options.shard_index, &options.shard_count);
  options.out = args.out.empty() ? std::filesystem::path("out") / ("campaign-" + spec.name) : std::filesystem::path(args.out);
  options.resume = args.resume;
  g_stop.store(false);
  const StopSignals signals;
  options.stop = &g_stop;
  Progress progress(err, ::isatty(STDERR_FILENO) == 1);
  options.progress = [&](std::int64_t done, std::int64_t total) { progress(done, total); };
  const campaign::CampaignOutcome o = campaign::RunCampaign(spec, options);
  if (!o.rank0) return 0;
  if (o.interrupted) {
    err << fmt::format("uuvsmc: interrupted: {} of {} samples are in {}; continue with --resume\n",
                       o.resumed + o.ran, o.total, (options.out / "store.sqlite").string());
    return 130;
  }
  out << o.table
      << fmt::format("{} samples ({} run now, {} resumed) in {:.2f} s; wrote {}\n", o.total, o.ran, o.resumed,
                     o.wall_s, options.out.string());
  return 0;
}

}  // namespace uuvsmc::cli
