// Throughput of campaign samples on the executors of campaign/executor.hpp (a timing program, not Google
// Benchmark: it runs whole samples on several threads or MPI ranks; benchmarks/README.md "Campaign executors").
// A sample is what a campaign sample of paper-s1 costs: the scenario's 200 s at 1 kHz with RK4, FSTSMC with the
// paper's gains, the metrics online (app::RunExperimentOnline), the noise seed set from the sample index; its row
// is its status, the position and angle RMSE norms and the surge convergence time, formatted.
//
//   uuvsmc_bench_campaign efficiency SAMPLES     # T1 (1 thread) and T2 (2 threads) on the same samples, T1/(2·T2)
//   uuvsmc_bench_campaign threads SAMPLES T      # SAMPLES on T threads: wall time, samples/s
//   mpirun -np 2 uuvsmc_bench_campaign mpi SAMPLES T   # the same through RunOnMpi (T threads per rank)
//   uuvsmc_bench_campaign parts                  # one sample's time split: the closed loop alone, with metrics
//
// Every line printed starts with the mode; the load average (1 min) is printed beside each time. The rows are
// checked: the same sample gives the same row on every thread count (a difference exits with status 1).
#include <fmt/format.h>

#include <sys/resource.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/campaign/executor.hpp"
#include "uuvsmc/scenario/scenario.hpp"

namespace {

using uuvsmc::campaign::ExecutorOptions;
using uuvsmc::campaign::SampleOutcome;

/// CPU time of the whole process (every thread), user + system, s.
double ProcessCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double LoadAverage() {
  double load[1] = {0.0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

uuvsmc::app::Experiment PaperS1Experiment() {
  uuvsmc::app::Experiment ex;
  ex.scenario = uuvsmc::scenario::FindBuiltinScenario("paper-s1");
  ex.controller = "fstsmc";
  ex.observer = "none";
  ex.options.integrator = uuvsmc::sim::IntegratorKind::kRk4;
  uuvsmc::app::ResolveVehicles(ex, "", "");
  return ex;
}

std::string Sample(const uuvsmc::app::Experiment& base, std::int64_t index) {
  uuvsmc::app::Experiment ex = base;
  ex.options.seed = static_cast<std::uint64_t>(index) + 1;
  const uuvsmc::app::ExperimentResult result = uuvsmc::app::RunExperimentOnline(ex);
  const auto& tracking = result.metrics.tracking;
  return fmt::format("{},{},{:.17g},{:.17g},{:.17g}", index, result.run.status.ok() ? "ok" : "failed",
                     tracking.rmse.head<3>().norm(), tracking.rmse.tail<3>().norm(),
                     tracking.convergence_time[0].value_or(-1.0));
}

struct Timed {
  double seconds{0.0};
  double cpu_seconds{0.0};  // of this process (under MPI: this rank's)
  std::map<std::int64_t, std::string> rows;
  bool rank0{true};
};

Timed Run(const std::vector<std::int64_t>& indices, int threads, bool mpi) {
  const uuvsmc::app::Experiment base = PaperS1Experiment();
  ExecutorOptions options;
  options.threads = threads;
  Timed timed;
  const double cpu_start = ProcessCpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  auto sample = [&base](std::int64_t index) { return Sample(base, index); };
  auto sink = [&timed](const SampleOutcome& o) { timed.rows.emplace(o.index, o.row); };
  if (mpi) {
    timed.rank0 = uuvsmc::campaign::RunOnMpi(indices, sample, sink, options);
  } else {
    uuvsmc::campaign::RunOnThreads(indices, sample, sink, options);
  }
  timed.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  timed.cpu_seconds = ProcessCpuSeconds() - cpu_start;
  return timed;
}

std::vector<std::int64_t> Indices(std::int64_t n) {
  std::vector<std::int64_t> indices(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) indices[static_cast<std::size_t>(i)] = i;
  return indices;
}

long Positive(const char* text, const char* what) {
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 1) throw std::invalid_argument(std::string(what) + " must be a positive integer");
  return value;
}

int Usage() {
  std::fprintf(stderr,
               "usage: uuvsmc_bench_campaign efficiency SAMPLES | threads SAMPLES T | mpi SAMPLES T | parts\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const uuvsmc::campaign::MpiSession session;
  try {
    if (argc < 2) return Usage();
    const std::string mode = argv[1];
    if (mode == "efficiency" && argc == 3) {
      const std::vector<std::int64_t> indices = Indices(Positive(argv[2], "SAMPLES"));
      const double load_before = LoadAverage();
      const Timed one = Run(indices, 1, false);
      const Timed two = Run(indices, 2, false);
      if (one.rows != two.rows) {
        std::fprintf(stderr, "efficiency: the rows of 1 and 2 threads differ\n");
        return 1;
      }
      const double n = static_cast<double>(indices.size());
      std::printf("efficiency: %zu samples: T1 = %.3f s, T2 = %.3f s, T1/(2*T2) = %.3f; CPU per sample %.1f ms "
                  "(1 thread), %.1f ms (2 threads), ratio %.3f (load %.2f before, %.2f after)\n",
                  indices.size(), one.seconds, two.seconds, one.seconds / (2.0 * two.seconds),
                  1e3 * one.cpu_seconds / n, 1e3 * two.cpu_seconds / n, one.cpu_seconds / two.cpu_seconds,
                  load_before, LoadAverage());
      return 0;
    }
    if ((mode == "threads" || mode == "mpi") && argc == 4) {
      const std::vector<std::int64_t> indices = Indices(Positive(argv[2], "SAMPLES"));
      const int threads = static_cast<int>(Positive(argv[3], "T"));
      const double load_before = LoadAverage();
      const Timed timed = Run(indices, threads, mode == "mpi");
      if (!timed.rank0) return 0;
      if (timed.rows.size() != indices.size()) {
        std::fprintf(stderr, "%s: %zu rows of %zu samples\n", mode.c_str(), timed.rows.size(), indices.size());
        return 1;
      }
      const std::string where =
          mode == "mpi" ? fmt::format(" per rank, MPI active: {}", uuvsmc::campaign::MpiActive()) : std::string();
      std::printf("%s: %zu samples, %d thread(s)%s: %.3f s, %.2f samples/s, rank 0's CPU %.3f s (load %.2f before, "
                  "%.2f after)\n",
                  mode.c_str(), indices.size(), threads, where.c_str(), timed.seconds,
                  static_cast<double>(indices.size()) / timed.seconds, timed.cpu_seconds, load_before, LoadAverage());
      return 0;
    }
    if (mode == "parts" && argc == 2) {
      const uuvsmc::app::Experiment base = PaperS1Experiment();
      constexpr int kRepetitions = 5;
      double closed_loop = 0.0;
      double online = 0.0;
      for (int r = 0; r < kRepetitions; ++r) {
        auto start = std::chrono::steady_clock::now();
        uuvsmc::sim::SimOptions options = base.options;
        options.log_every = 1000000;  // the loop with (almost) no log: what the simulation costs alone
        uuvsmc::app::Experiment ex = base;
        ex.options = options;
        const uuvsmc::app::ExperimentResult run = uuvsmc::app::RunExperiment(ex);
        closed_loop += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!run.run.status.ok()) throw std::runtime_error("the paper-s1 run failed");
        start = std::chrono::steady_clock::now();
        const std::string row = Sample(base, r);
        online += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      }
      std::printf("parts: one paper-s1 sample (200 s at 1 kHz, RK4, FSTSMC): closed loop with a sparse log %.1f ms, "
                  "online metrics (a campaign sample) %.1f ms (load %.2f)\n",
                  1e3 * closed_loop / kRepetitions, 1e3 * online / kRepetitions, LoadAverage());
      return 0;
    }
    return Usage();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uuvsmc_bench_campaign: %s\n", e.what());
    return 1;
  }
}
