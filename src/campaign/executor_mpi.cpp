// RunOnMpi, MpiActive, MpiRank and MpiSession (campaign/executor.hpp). Built with MPI (UUVSMC_HAVE_MPI, CMake
// option UUVSMC_WITH_MPI) the protocol below; without it MPI is never active and RunOnMpi is RunOnThreads.
//
// The protocol (point to point on MPI_COMM_WORLD; only the main thread of each rank calls MPI). Each call is one
// distribution with tags of its own (a call counter, the same on every rank because the calls are collective), so a
// rank that has already entered the next call cannot be answered from the last one. Every message from rank r > 0 to
// rank 0 has the one tag `up` and starts with a kind byte, so they arrive in the order they were sent (MPI's
// non-overtaking rule for one source, one tag); rank 0's answers have the tag `down`:
//  - rank r keeps up to `threads` indices queued for its worker threads: whenever fewer are queued it sends a request
//    ('?' and how many it wants, int64) and waits for the answer with a posted MPI_Irecv;
//  - rank 0 answers each request with that many indices of its list or fewer (int64), taken from the same atomic
//    counter its own worker threads draw from; an empty answer means no more work (the list is done, the stop flag
//    is raised, or a sample failed somewhere);
//  - rank r sends its finished rows as they come ('r' and packed [index int64][length uint64][bytes]);
//  - after an empty answer and once its workers are done and every row is sent, rank r sends 'd' (and the text of
//    the exception of one of its samples, empty when none) and leaves the call;
//  - rank 0 leaves when its workers are done and every other rank sent 'd'.
// Waiting is MPI_Iprobe / MPI_Test between waits of 1 ms on a condition variable (which a worker finishing a sample
// cuts short): no busy loop, and the dispatching thread costs next to nothing beside the workers.
#include "uuvsmc/campaign/executor.hpp"

#if defined(UUVSMC_HAVE_MPI)
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>
#endif

namespace uuvsmc::campaign {

#if defined(UUVSMC_HAVE_MPI)
namespace {

constexpr char kRequest = '?';
constexpr char kRows = 'r';
constexpr char kDone = 'd';
constexpr int kFirstTag = 1000;
constexpr int kTagCycle = 8192;  // tags kFirstTag … kFirstTag + 2·kTagCycle − 1 ≤ 32767, the least MPI_TAG_UB

/// The tags of the n-th call: rank r → 0 (`up`) and 0 → r (`down`).
struct Tags {
  int up;
  int down;
};

Tags TagsOfCall(std::int64_t call) {
  const int up = kFirstTag + 2 * static_cast<int>(call % kTagCycle);
  return {up, up + 1};
}
constexpr auto kPollPeriod = std::chrono::milliseconds(1);

/// A positive integer from the environment, or 0.
long EnvCount(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return 0;
  char* end = nullptr;
  const long parsed = std::strtol(value, &end, 10);
  return (*end == '\0' && parsed > 0) ? parsed : 0;
}

/// The launcher's world size: OpenMPI's mpirun (OMPI_COMM_WORLD_SIZE), MPICH's and Slurm's PMI (PMI_SIZE).
long LauncherSize() { return std::max(EnvCount("OMPI_COMM_WORLD_SIZE"), EnvCount("PMI_SIZE")); }

bool Initialised() {
  int initialised = 0;
  int finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  return initialised != 0 && finalised == 0;
}

int WorldSize() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

int WorldRank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

void InitThreadFunneled() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    throw std::runtime_error("the MPI library does not provide MPI_THREAD_FUNNELED");
  }
  // A world smaller than the launcher's means the MPI calls reached another library's stub (the sequential MUMPS
  // below Ipopt defines MPI_Init_thread and MPI_Comm_rank too): libmpi must come first on the link line.
  const long launched = LauncherSize();
  if (launched > 1 && WorldSize() != launched) {
    throw std::runtime_error("mpirun started " + std::to_string(launched) + " ranks but MPI_COMM_WORLD has " +
                             std::to_string(WorldSize()) +
                             ": the MPI functions are bound to a stub library, not libmpi (link libmpi first)");
  }
}

/// MPI initialised by RunOnMpi itself (no MpiSession in main), finalised at exit.
struct LazySession {
  LazySession() { InitThreadFunneled(); }
  ~LazySession() {
    if (Initialised()) MPI_Finalize();
  }
  LazySession(const LazySession&) = delete;
  LazySession& operator=(const LazySession&) = delete;
};

bool Stopped(const ExecutorOptions& options) noexcept {
  return options.stop != nullptr && options.stop->load(std::memory_order_relaxed);
}

std::string Message(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what()[0] == '\0' ? std::string("an exception with an empty message") : std::string(e.what());
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

/// A message to rank 0: its kind byte, then the payload.
void SendUp(char kind, const void* data, std::size_t bytes, int tag, std::string& scratch) {
  scratch.assign(1, kind);
  scratch.append(static_cast<const char*>(data), bytes);
  MPI_Send(scratch.data(), static_cast<int>(scratch.size()), MPI_BYTE, 0, tag, MPI_COMM_WORLD);
}

void AppendRow(std::string& packed, const SampleOutcome& outcome) {
  const std::int64_t index = outcome.index;
  const std::uint64_t length = outcome.row.size();
  packed.append(reinterpret_cast<const char*>(&index), sizeof index);
  packed.append(reinterpret_cast<const char*>(&length), sizeof length);
  packed.append(outcome.row);
}

/// The outcomes of a rows message (after its kind byte).
std::vector<SampleOutcome> UnpackRows(const std::string& packed) {
  std::vector<SampleOutcome> outcomes;
  std::size_t at = 1;
  while (at < packed.size()) {
    std::int64_t index = 0;
    std::uint64_t length = 0;
    if (packed.size() - at < sizeof index + sizeof length) throw std::runtime_error("a truncated MPI rows message");
    std::memcpy(&index, packed.data() + at, sizeof index);
    std::memcpy(&length, packed.data() + at + sizeof index, sizeof length);
    at += sizeof index + sizeof length;
    if (packed.size() - at < length) throw std::runtime_error("a truncated MPI rows message");
    outcomes.push_back(SampleOutcome{index, packed.substr(at, length)});
    at += length;
  }
  return outcomes;
}

/// The worker threads of one rank and what they share with its main thread.
class Workers {
 public:
  /// Gives a worker its next index, or false when the worker should leave. Called with `mutex` held (through
  /// `lock`); it may wait on `changed`, which the main thread notifies when new work arrives.
  using Take = std::function<bool(Workers& workers, std::unique_lock<std::mutex>& lock, std::int64_t& index)>;

  Workers(int threads, const SampleFunction& sample, Take take)
      : running(static_cast<std::size_t>(threads)), sample_(sample), take_(std::move(take)) {
    threads_.reserve(running);
    for (int t = 0; t < threads; ++t) threads_.emplace_back([this] { Work(); });
  }

  /// Whatever happened, the workers leave (abort) and are joined.
  ~Workers() {
    {
      const std::lock_guard lock(mutex);
      abort = true;
    }
    changed.notify_all();
    Join();
  }

  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;

  /// Waits for every worker to leave its loop and joins it.
  void Join() { threads_.clear(); }

  std::mutex mutex;
  std::condition_variable changed;  // an outcome, a worker leaving, new work, abort

  // Guarded by mutex.
  std::vector<SampleOutcome> outcomes;  // finished, not yet handed on
  std::size_t running;                  // workers still in their loop
  std::exception_ptr error;             // the first exception of a sample
  bool abort{false};                    // a sample threw (here), or the caller gave up

 private:
  void Work() noexcept {
    std::unique_lock lock(mutex);
    for (;;) {
      std::int64_t index = 0;
      if (abort || !take_(*this, lock, index)) break;
      lock.unlock();
      try {
        SampleOutcome outcome{index, sample_(index)};
        lock.lock();
        outcomes.push_back(std::move(outcome));
      } catch (...) {
        if (!lock.owns_lock()) lock.lock();
        if (!error) error = std::current_exception();
        abort = true;
      }
      changed.notify_all();
    }
    --running;
    changed.notify_all();
  }

  const SampleFunction& sample_;
  Take take_;
  std::vector<std::jthread> threads_;
};

bool RunRank0(std::span<const std::int64_t> indices, const SampleFunction& sample, const OutcomeSink& sink,
              const ExecutorOptions& options, int threads, int ranks, Tags tags) {
  const std::size_t n = indices.size();
  std::atomic<std::size_t> next{0};
  std::atomic<bool> closed{false};  // no more work is handed out (stop, or an exception anywhere)
  auto take_range = [&](std::size_t want) -> std::pair<std::size_t, std::size_t> {
    if (closed.load(std::memory_order_relaxed) || Stopped(options)) return {n, n};
    const std::size_t begin = std::min(n, next.fetch_add(want, std::memory_order_relaxed));
    return {begin, std::min(n, begin + want)};
  };

  const auto total = static_cast<std::int64_t>(n);
  std::int64_t done = 0;
  std::exception_ptr sink_error;
  std::string remote_error;
  auto deliver = [&](const SampleOutcome& outcome) {
    if (sink_error) return;
    try {
      sink(outcome);
      ++done;
      if (options.progress) options.progress(done, total);
    } catch (...) {
      sink_error = std::current_exception();
      closed = true;
    }
  };

  std::exception_ptr local_error;
  {
    Workers workers(threads, sample, [&](Workers&, std::unique_lock<std::mutex>&, std::int64_t& index) {
      const auto [begin, end] = take_range(1);
      if (begin == end) return false;
      index = indices[begin];
      return true;
    });

    int remote_running = ranks - 1;
    std::vector<SampleOutcome> batch;
    std::string buffer;
    for (;;) {
      bool busy = false;
      // Messages of the other ranks.
      for (;;) {
        int flag = 0;
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, tags.up, MPI_COMM_WORLD, &flag, &status);
        if (flag == 0) break;
        busy = true;
        int bytes = 0;
        MPI_Get_count(&status, MPI_BYTE, &bytes);
        buffer.resize(static_cast<std::size_t>(bytes));
        MPI_Recv(buffer.data(), bytes, MPI_BYTE, status.MPI_SOURCE, tags.up, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        const char kind = buffer.empty() ? '\0' : buffer[0];
        if (kind == kRequest) {
          std::int64_t want = 0;
          if (buffer.size() == 1 + sizeof want) std::memcpy(&want, buffer.data() + 1, sizeof want);
          const auto [begin, end] = take_range(static_cast<std::size_t>(std::max<std::int64_t>(want, 0)));
          MPI_Send(indices.data() + begin, static_cast<int>(end - begin), MPI_INT64_T, status.MPI_SOURCE, tags.down,
                   MPI_COMM_WORLD);
        } else if (kind == kRows) {
          for (const SampleOutcome& outcome : UnpackRows(buffer)) deliver(outcome);
        } else if (kind == kDone) {
          --remote_running;
          if (buffer.size() > 1 && remote_error.empty()) {
            remote_error = "rank " + std::to_string(status.MPI_SOURCE) + ": " + buffer.substr(1);
            closed = true;
          }
        }
      }
      // Outcomes of this rank's workers.
      bool local_finished = false;
      {
        std::unique_lock lock(workers.mutex);
        if (!busy && workers.outcomes.empty() && workers.running > 0) {
          workers.changed.wait_for(lock, kPollPeriod);
        }
        batch.swap(workers.outcomes);
        local_finished = workers.running == 0;
        if (workers.abort) closed = true;
        if (sink_error) workers.abort = true;
      }
      for (const SampleOutcome& outcome : batch) deliver(outcome);
      batch.clear();
      if (local_finished && remote_running == 0) break;
      if (local_finished && !busy) std::this_thread::sleep_for(kPollPeriod);
    }
    workers.Join();
    local_error = workers.error;
  }
  if (local_error) std::rethrow_exception(local_error);
  if (!remote_error.empty()) throw std::runtime_error(remote_error);
  if (sink_error) std::rethrow_exception(sink_error);
  return true;
}

bool RunOtherRank(const SampleFunction& sample, const ExecutorOptions& options, int threads, Tags tags) {
  std::deque<std::int64_t> queued;  // guarded by workers.mutex
  bool no_more_work = false;        // guarded by workers.mutex
  std::exception_ptr local_error;
  {
    Workers workers(threads, sample, [&](Workers& self, std::unique_lock<std::mutex>& lock, std::int64_t& index) {
      self.changed.wait(lock, [&] { return !queued.empty() || no_more_work || self.abort || Stopped(options); });
      if (queued.empty() || self.abort || Stopped(options)) return false;
      index = queued.front();
      queued.pop_front();
      self.changed.notify_all();  // the main thread may ask for more
      return true;
    });

    std::vector<std::int64_t> answer(static_cast<std::size_t>(threads));
    MPI_Request pending = MPI_REQUEST_NULL;
    bool asking = false;
    std::vector<SampleOutcome> batch;
    std::string packed;
    std::string scratch;
    for (;;) {
      bool want_more = false;
      bool finished = false;
      std::int64_t want = 0;
      {
        std::unique_lock lock(workers.mutex);
        if (!asking && workers.outcomes.empty() && workers.running > 0) {
          const bool ask = !no_more_work && !workers.abort && !Stopped(options) &&
                           queued.size() < static_cast<std::size_t>(threads);
          if (!ask) workers.changed.wait_for(lock, kPollPeriod);
        } else if (asking && workers.outcomes.empty()) {
          workers.changed.wait_for(lock, kPollPeriod);
        }
        batch.swap(workers.outcomes);
        const bool giving_up = workers.abort || Stopped(options);
        if (giving_up && !asking && !no_more_work) {
          no_more_work = true;  // the queued indices are dropped: a stop starts no new sample
          workers.changed.notify_all();
        }
        want = static_cast<std::int64_t>(threads) - static_cast<std::int64_t>(queued.size());
        want_more = !asking && !no_more_work && want > 0;
        finished = workers.running == 0 && !asking && workers.outcomes.empty();
      }
      if (!batch.empty()) {
        packed.clear();
        for (const SampleOutcome& outcome : batch) AppendRow(packed, outcome);
        SendUp(kRows, packed.data(), packed.size(), tags.up, scratch);
        batch.clear();
      }
      if (finished) break;
      if (want_more) {
        SendUp(kRequest, &want, sizeof want, tags.up, scratch);
        MPI_Irecv(answer.data(), static_cast<int>(want), MPI_INT64_T, 0, tags.down, MPI_COMM_WORLD, &pending);
        asking = true;
      }
      if (asking) {
        int flag = 0;
        MPI_Status status;
        MPI_Test(&pending, &flag, &status);
        if (flag != 0) {
          asking = false;
          int count = 0;
          MPI_Get_count(&status, MPI_INT64_T, &count);
          const std::lock_guard lock(workers.mutex);
          if (count == 0) no_more_work = true;
          queued.insert(queued.end(), answer.begin(), answer.begin() + count);
          workers.changed.notify_all();
        }
      }
    }
    workers.Join();
    local_error = workers.error;
  }
  const std::string text = local_error ? Message(local_error) : std::string();
  std::string scratch;
  SendUp(kDone, text.data(), text.size(), tags.up, scratch);
  if (local_error) std::rethrow_exception(local_error);
  return false;
}

}  // namespace

bool MpiActive() {
  if (Initialised()) return WorldSize() > 1;
  int finalised = 0;
  MPI_Finalized(&finalised);
  return finalised == 0 && LauncherSize() > 1;
}

int MpiRank() {
  if (Initialised()) return WorldRank();
  return static_cast<int>(std::max(EnvCount("OMPI_COMM_WORLD_RANK"), EnvCount("PMI_RANK")));
}

bool RunOnMpi(std::span<const std::int64_t> indices, const SampleFunction& sample, const OutcomeSink& sink,
              const ExecutorOptions& options) {
  if (!MpiActive()) {
    RunOnThreads(indices, sample, sink, options);
    return true;
  }
  if (!Initialised()) {
    static LazySession session;
  }
  static std::int64_t calls = 0;  // RunOnMpi is called collectively: the same count on every rank
  const Tags tags = TagsOfCall(calls++);
  const int threads = std::max(1, options.threads);
  if (WorldRank() == 0) return RunRank0(indices, sample, sink, options, threads, WorldSize(), tags);
  return RunOtherRank(sample, options, threads, tags);
}

MpiSession::MpiSession() {
  if (LauncherSize() > 1 && !Initialised()) {
    InitThreadFunneled();
    initialised_ = true;
  }
}

MpiSession::~MpiSession() {
  if (initialised_ && Initialised()) MPI_Finalize();
}

#else  // a build without MPI

bool MpiActive() { return false; }

int MpiRank() { return 0; }

bool RunOnMpi(std::span<const std::int64_t> indices, const SampleFunction& sample, const OutcomeSink& sink,
              const ExecutorOptions& options) {
  RunOnThreads(indices, sample, sink, options);
  return true;
}

MpiSession::MpiSession() = default;

MpiSession::~MpiSession() = default;

#endif

}  // namespace uuvsmc::campaign
