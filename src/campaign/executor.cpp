#include "uuvsmc/campaign/executor.hpp"

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace uuvsmc::campaign {
namespace {

bool Stopped(const ExecutorOptions& options) noexcept {
  return options.stop != nullptr && options.stop->load(std::memory_order_relaxed);
}

/// Hands one outcome to the sink and then reports progress.
void Deliver(const SampleOutcome& outcome, const OutcomeSink& sink, const ExecutorOptions& options,
             std::int64_t& done, std::int64_t total) {
  sink(outcome);
  ++done;
  if (options.progress) options.progress(done, total);
}

/// One thread: the samples in the order of the list, on the calling thread.
void RunInline(std::span<const std::int64_t> indices, const SampleFunction& sample, const OutcomeSink& sink,
               const ExecutorOptions& options) {
  const auto total = static_cast<std::int64_t>(indices.size());
  std::int64_t done = 0;
  for (const std::int64_t index : indices) {
    if (Stopped(options)) return;
    Deliver(SampleOutcome{index, sample(index)}, sink, options, done, total);
  }
}

}  // namespace

void RunOnThreads(std::span<const std::int64_t> indices, const SampleFunction& sample, const OutcomeSink& sink,
                  const ExecutorOptions& options) {
  const std::size_t n = indices.size();
  const auto threads = static_cast<std::size_t>(std::clamp<std::int64_t>(
      options.threads, 1, std::max<std::int64_t>(1, static_cast<std::int64_t>(n))));
  if (threads == 1) {
    RunInline(indices, sample, sink, options);
    return;
  }

  // Shared by the workers and the calling thread.
  std::atomic<std::size_t> next{0};  // position in `indices` of the next sample to start
  std::atomic<bool> abort{false};    // a sample, the sink or the progress callback threw
  std::mutex mutex;                  // guards everything below
  std::condition_variable ready;
  std::vector<SampleOutcome> queue;  // finished, not yet handed to the sink
  std::size_t running = threads;     // workers not yet finished
  std::exception_ptr error;          // the first exception of a sample function

  auto work = [&]() noexcept {
    for (;;) {
      if (abort.load(std::memory_order_relaxed) || Stopped(options)) break;
      const std::size_t position = next.fetch_add(1, std::memory_order_relaxed);
      if (position >= n) break;
      const std::int64_t index = indices[position];
      try {
        SampleOutcome outcome{index, sample(index)};
        const std::lock_guard lock(mutex);
        queue.push_back(std::move(outcome));
      } catch (...) {
        abort.store(true, std::memory_order_relaxed);
        const std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        break;
      }
      ready.notify_one();
    }
    {
      const std::lock_guard lock(mutex);
      --running;
    }
    ready.notify_one();
  };

  std::exception_ptr sink_error;  // the first exception of the sink or the progress callback
  {
    std::vector<std::jthread> workers;
    workers.reserve(threads);
    for (std::size_t t = 0; t < threads; ++t) workers.emplace_back(work);

    const auto total = static_cast<std::int64_t>(n);
    std::int64_t done = 0;
    std::vector<SampleOutcome> batch;
    for (;;) {
      bool finished = false;
      {
        std::unique_lock lock(mutex);
        ready.wait(lock, [&] { return !queue.empty() || running == 0; });
        batch.swap(queue);
        finished = running == 0;
      }
      if (!sink_error) {
        try {
          for (const SampleOutcome& outcome : batch) Deliver(outcome, sink, options, done, total);
        } catch (...) {
          sink_error = std::current_exception();
          abort.store(true, std::memory_order_relaxed);
        }
      }
      batch.clear();
      if (finished) break;
    }
    // The workers are joined here (std::jthread); all have already left their loop.
  }
  if (sink_error) std::rethrow_exception(sink_error);
  if (error) std::rethrow_exception(error);
}

}  // namespace uuvsmc::campaign
