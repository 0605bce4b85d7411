/// @file
/// Where the samples of a campaign run: a pool of threads on one machine (RunOnThreads) and, in a build with MPI,
/// the ranks of an `mpirun` job with their threads (RunOnMpi). Both take a list of sample indices and a sample
/// function (a pure function of the index that returns the sample's serialised row) and hand every finished
/// (index, row) to one sink on one thread. docs/campaigns_cluster.md describes the MPI distribution.
///
/// Guarantees of both executors:
///  - every index of the list is passed to the sample function exactly once (unless the stop flag is raised or a
///    sample throws, below), and each result reaches the sink exactly once, with the index it was computed for;
///  - the sink and the progress callback are called on the calling thread only (rank 0's under MPI), never
///    concurrently with each other or themselves; the order of the outcomes is the order in which samples finish,
///    not the order of the list (the caller sorts, if it needs to);
///  - the sample function is called concurrently from several worker threads: it must be thread-safe;
///  - the work is dynamic: each worker takes the next index when it has finished its last one, so a slow sample
///    does not idle the other workers;
///  - the stop flag (ExecutorOptions::stop) is read between samples: once it is set, no new sample is started, the
///    samples already running finish and their outcomes still reach the sink, then the call returns normally;
///  - an exception thrown by a sample function stops the distribution of new samples; the samples already running
///    finish and the outcomes already computed reach the sink; then, after every worker thread has been joined,
///    the first exception is rethrown to the caller. Under MPI an exception on a rank other than 0 is rethrown on
///    that rank, and rank 0 throws a std::runtime_error "rank R: <message>" (its own samples' exception first, if
///    one of them threw too). An exception thrown by the sink or the progress callback stops the workers the same
///    way (the sink is not called again) and is rethrown after they are joined.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <span>
#include <string>

namespace uuvsmc::campaign {

/// Computes one sample: a pure function of its index, returning the sample's serialised row. Called concurrently
/// from several threads (and processes, under MPI): it must be thread-safe.
using SampleFunction = std::function<std::string(std::int64_t index)>;

/// One finished sample: its index and the row the sample function returned for it.
struct SampleOutcome {
  std::int64_t index;
  std::string row;
};

/// Receives the finished samples, one at a time, on the calling thread only (rank 0 under MPI).
using OutcomeSink = std::function<void(const SampleOutcome&)>;

/// How an executor runs.
struct ExecutorOptions {
  /// Worker threads per process (values below 1 count as 1; never more threads than samples). With 1 thread the
  /// samples run on the calling thread itself, in the order of the list.
  int threads{1};
  /// Raised (by a signal handler, another thread) to stop: read between samples; nullptr: never stops.
  const std::atomic<bool>* stop{nullptr};
  /// Called on the sink's thread after each outcome reached the sink: (outcomes so far, samples in the list).
  /// Empty: none.
  std::function<void(std::int64_t done, std::int64_t total)> progress;
};

/// Runs the sample function on every index of `indices` on `options.threads` std::jthread workers, which take the
/// next index from a shared atomic counter; the outcomes pass through a queue to the calling thread, which calls
/// the sink (and the progress callback) there. Returns when every sample has reached the sink, or after a stop.
/// Guarantees: the file comment.
void RunOnThreads(std::span<const std::int64_t> indices, const SampleFunction& sample, const OutcomeSink& sink,
                  const ExecutorOptions& options);

/// True when the library was built with MPI and this process is one of more than one rank of an MPI job: MPI is
/// initialised with a world of more than one rank, or, before initialisation, the launcher's environment says so
/// (OMPI_COMM_WORLD_SIZE of OpenMPI's mpirun, PMI_SIZE of MPICH and Slurm, greater than 1). False in a build
/// without MPI and in a plain run.
bool MpiActive();

/// This process's rank in the MPI job (0 in a build without MPI, in a plain run and on rank 0).
int MpiRank();

/// Runs the samples on every rank of the MPI job, each with `options.threads` worker threads, and calls the sink on
/// rank 0 only. Rank 0's main thread dispatches: it answers the other ranks' requests for work (small chunks of
/// indices, one chunk per request, requested again before the last one is done) and receives their rows, while
/// its own worker threads compute as well; only the calling (main) thread calls MPI (MPI_THREAD_FUNNELED), and it
/// waits with short sleeps, not a busy loop. Only rank 0's `indices` count: the other ranks compute what rank 0
/// sends them. Must be called by every rank of the job, from the main thread, and collectively: each call is one
/// distribution. Returns true on rank 0 (whose sink has then received every outcome) and false on the other ranks
/// (whose sink is never called and which must write nothing). When MPI is not active (MpiActive() is false: a
/// build without MPI, or a plain run) it runs RunOnThreads and returns true. Initialises MPI itself when the
/// environment says it runs under mpirun and no MpiSession did (finalised at exit).
bool RunOnMpi(std::span<const std::int64_t> indices, const SampleFunction& sample, const OutcomeSink& sink,
              const ExecutorOptions& options);

/// Initialises MPI (MPI_Init_thread with MPI_THREAD_FUNNELED) for the lifetime of the object when the library was
/// built with MPI and the process was launched under mpirun (or srun) with more than one rank, and finalises it in
/// the destructor; otherwise does nothing, so a plain run never needs mpirun. One per process, in main.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  /// Whether this object initialised MPI (and so finalises it).
  [[nodiscard]] bool initialised() const noexcept { return initialised_; }

 private:
  bool initialised_{false};
};

}  // namespace uuvsmc::campaign
