// campaign::RunOnThreads (campaign/executor.hpp) against its guarantees: every index of the list reaches the sample
// function and the sink exactly once with the row computed for it (1…4 threads, 0…1000 indices, indices that are
// neither contiguous nor sorted); the sink and the progress callback run on the calling thread and never
// concurrently (an atomic counter inside the sink); the stop flag; exceptions of a sample and of the sink reach
// the caller after the workers are joined; the outcomes do not depend on the thread count; the distribution is
// dynamic (one sample that waits for all the others to finish does not deadlock). RunOnMpi in a plain run is
// RunOnThreads and returns true.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "uuvsmc/campaign/executor.hpp"

namespace uc = uuvsmc::campaign;

namespace {

// Indices 7·i + 3 for i < n, in an order that is not sorted (a fixed permutation: i·37 mod n when n is prime to 37).
std::vector<std::int64_t> Indices(std::int64_t n) {
  std::vector<std::int64_t> indices;
  indices.reserve(static_cast<std::size_t>(n));
  const std::int64_t stride = (n % 37 == 0) ? 1 : 37;
  for (std::int64_t i = 0; i < n; ++i) indices.push_back(7 * ((i * stride) % n) + 3);
  return indices;
}

// The row of a sample: a function of the index alone, computed independently in the checks.
std::string Row(std::int64_t index) { return std::to_string(index) + ":" + std::to_string(index * index - 11); }

std::vector<std::pair<std::int64_t, std::string>> Sorted(std::vector<uc::SampleOutcome> outcomes) {
  std::vector<std::pair<std::int64_t, std::string>> sorted;
  for (auto& o : outcomes) sorted.emplace_back(o.index, std::move(o.row));
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(executor)

BOOST_AUTO_TEST_CASE(every_index_exactly_once_with_its_row_and_the_sink_never_concurrent) {
  for (const std::int64_t n : {0, 1, 2, 3, 5, 64, 1000}) {
    const std::vector<std::int64_t> indices = Indices(n);
    for (int threads = 1; threads <= 4; ++threads) {
      BOOST_TEST_CONTEXT("n = " << n << ", threads = " << threads) {
        std::mutex calls_mutex;
        std::map<std::int64_t, int> calls;  // sample-function calls per index
        uc::SampleFunction sample = [&](std::int64_t index) {
          {
            const std::lock_guard lock(calls_mutex);
            ++calls[index];
          }
          return Row(index);
        };
        const std::thread::id caller = std::this_thread::get_id();
        std::atomic<int> in_sink{0};
        int overlaps = 0;
        int foreign_thread = 0;
        std::vector<uc::SampleOutcome> outcomes;
        uc::OutcomeSink sink = [&](const uc::SampleOutcome& o) {
          if (in_sink.fetch_add(1) != 0) ++overlaps;
          if (std::this_thread::get_id() != caller) ++foreign_thread;
          outcomes.push_back(o);
          std::this_thread::yield();  // widen the window in which a concurrent call would be seen
          in_sink.fetch_sub(1);
        };
        std::vector<std::int64_t> progress_done;
        int progress_wrong_total = 0;
        uc::ExecutorOptions options;
        options.threads = threads;
        options.progress = [&](std::int64_t done, std::int64_t total) {
          if (in_sink.load() != 0 || std::this_thread::get_id() != caller) ++overlaps;
          if (total != n) ++progress_wrong_total;
          progress_done.push_back(done);
        };
        uc::RunOnThreads(indices, sample, sink, options);

        BOOST_TEST(overlaps == 0);
        BOOST_TEST(foreign_thread == 0);
        BOOST_TEST(progress_wrong_total == 0);
        BOOST_TEST(outcomes.size() == indices.size());
        BOOST_TEST(calls.size() == indices.size());
        for (const std::int64_t index : indices) BOOST_TEST(calls[index] == 1);
        std::map<std::int64_t, int> delivered;
        for (const auto& o : outcomes) {
          ++delivered[o.index];
          BOOST_TEST(o.row == Row(o.index));
        }
        for (const std::int64_t index : indices) BOOST_TEST(delivered[index] == 1);
        std::vector<std::int64_t> expected_progress(static_cast<std::size_t>(n));
        for (std::int64_t i = 0; i < n; ++i) expected_progress[static_cast<std::size_t>(i)] = i + 1;
        BOOST_TEST(progress_done == expected_progress, boost::test_tools::per_element());
        // One thread runs the list in its order, on the calling thread.
        if (threads == 1) {
          for (std::size_t i = 0; i < outcomes.size(); ++i) BOOST_TEST(outcomes[i].index == indices[i]);
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(outcomes_do_not_depend_on_the_thread_count) {
  const std::vector<std::int64_t> indices = Indices(300);
  // A row that costs a varying amount of work, so the completion order differs between thread counts.
  uc::SampleFunction sample = [](std::int64_t index) {
    double x = 0.0;
    for (std::int64_t k = 0; k < (index % 13) * 2000; ++k) x += 1.0 / static_cast<double>(k + index);
    return Row(index) + ":" + std::to_string(x);
  };
  std::vector<std::vector<std::pair<std::int64_t, std::string>>> results;
  for (int threads = 1; threads <= 4; ++threads) {
    std::vector<uc::SampleOutcome> outcomes;
    uc::ExecutorOptions options;
    options.threads = threads;
    uc::RunOnThreads(indices, sample, [&](const uc::SampleOutcome& o) { outcomes.push_back(o); }, options);
    results.push_back(Sorted(std::move(outcomes)));
  }
  for (std::size_t t = 1; t < results.size(); ++t) BOOST_TEST((results[t] == results[0]));
  BOOST_TEST(results[0].size() == 300U);
}

BOOST_AUTO_TEST_CASE(the_stop_flag_is_honoured_between_samples) {
  const std::vector<std::int64_t> indices = Indices(200);
  for (int threads = 1; threads <= 4; ++threads) {
    BOOST_TEST_CONTEXT("threads = " << threads) {
      // Raised before the call: no sample runs.
      std::atomic<bool> stop{true};
      std::atomic<int> calls{0};
      uc::SampleFunction sample = [&](std::int64_t index) {
        ++calls;
        return Row(index);
      };
      uc::ExecutorOptions options;
      options.threads = threads;
      options.stop = &stop;
      int delivered = 0;
      uc::RunOnThreads(indices, sample, [&](const uc::SampleOutcome&) { ++delivered; }, options);
      BOOST_TEST(calls.load() == 0);
      BOOST_TEST(delivered == 0);

      // Raised by the sink after the 10th outcome, while the samples after the 10th wait for it (at most 60 s):
      // each worker finishes at most the sample it is computing, and every computed sample still reaches the
      // sink, once.
      stop = false;
      calls = 0;
      uc::SampleFunction held = [&](std::int64_t index) {
        if (++calls > 10) {
          for (int ms = 0; ms < 60000 && !stop.load(); ++ms) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        return Row(index);
      };
      std::map<std::int64_t, int> seen;
      uc::RunOnThreads(indices, held,
                       [&](const uc::SampleOutcome& o) {
                         ++seen[o.index];
                         BOOST_TEST(o.row == Row(o.index));
                         if (seen.size() == 10) stop = true;
                       },
                       options);
      int total = 0;
      for (const auto& [index, count] : seen) {
        BOOST_TEST(count == 1);
        total += count;
      }
      BOOST_TEST(total == calls.load());  // nothing computed was lost
      BOOST_TEST(total >= 10);
      BOOST_TEST(total <= 10 + threads);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_sample_exception_reaches_the_caller_after_the_workers_are_joined) {
  const std::vector<std::int64_t> indices = Indices(400);
  const std::int64_t bad = indices[57];
  for (int threads = 1; threads <= 4; ++threads) {
    BOOST_TEST_CONTEXT("threads = " << threads) {
      std::atomic<int> active{0};
      std::atomic<int> calls{0};
      uc::SampleFunction sample = [&](std::int64_t index) {
        ++active;
        ++calls;
        std::this_thread::sleep_for(std::chrono::microseconds(50));
        --active;
        if (index == bad) throw std::invalid_argument("sample " + std::to_string(index));
        return Row(index);
      };
      uc::ExecutorOptions options;
      options.threads = threads;
      int delivered = 0;
      bool thrown = false;
      try {
        uc::RunOnThreads(indices, sample, [&](const uc::SampleOutcome&) { ++delivered; }, options);
      } catch (const std::invalid_argument& e) {
        thrown = std::string(e.what()) == "sample " + std::to_string(bad);
        // Every worker has been joined: none is in a sample, and none starts one later.
        BOOST_TEST(active.load() == 0);
        const int calls_at_catch = calls.load();
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        BOOST_TEST(calls.load() == calls_at_catch);
        // The distribution stopped: at most one more sample per other worker after the failing one.
        BOOST_TEST(calls_at_catch <= 58 + 4 * threads);
        BOOST_TEST(delivered == calls_at_catch - 1);  // everything computed but the failing sample was delivered
      }
      BOOST_TEST(thrown);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_sink_exception_reaches_the_caller_after_the_workers_are_joined) {
  const std::vector<std::int64_t> indices = Indices(400);
  for (int threads = 1; threads <= 4; ++threads) {
    BOOST_TEST_CONTEXT("threads = " << threads) {
      std::atomic<int> active{0};
      std::atomic<int> calls{0};
      uc::SampleFunction sample = [&](std::int64_t index) {
        ++active;
        ++calls;
        std::this_thread::sleep_for(std::chrono::microseconds(50));
        --active;
        return Row(index);
      };
      uc::ExecutorOptions options;
      options.threads = threads;
      int delivered = 0;
      bool thrown = false;
      try {
        uc::RunOnThreads(indices, sample,
                         [&](const uc::SampleOutcome&) {
                           if (++delivered == 20) throw std::runtime_error("disk full");
                         },
                         options);
      } catch (const std::runtime_error& e) {
        thrown = std::string(e.what()) == "disk full";
        BOOST_TEST(active.load() == 0);
        const int calls_at_catch = calls.load();
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        BOOST_TEST(calls.load() == calls_at_catch);
        BOOST_TEST(calls_at_catch < 400);
      }
      BOOST_TEST(thrown);
      BOOST_TEST(delivered == 20);  // the sink is not called again after it threw
    }
  }
}

// With dynamic distribution the other workers take every remaining sample while one is held: the first sample of
// the list waits until all the others have finished. A static split (each worker a fixed share) would leave the
// held worker's share undone and never release it; the wait gives up after 60 s so a failure cannot hang the test.
BOOST_AUTO_TEST_CASE(a_slow_sample_does_not_idle_the_other_workers) {
  const std::vector<std::int64_t> indices = Indices(60);
  for (int threads = 2; threads <= 4; ++threads) {
    BOOST_TEST_CONTEXT("threads = " << threads) {
      std::mutex mutex;
      std::condition_variable others_done;
      int finished_others = 0;
      bool released_by_others = false;
      uc::SampleFunction sample = [&](std::int64_t index) {
        std::unique_lock lock(mutex);
        if (index == indices.front()) {
          released_by_others = others_done.wait_for(lock, std::chrono::seconds(60),
                                                    [&] { return finished_others == 59; });
        } else {
          ++finished_others;
          others_done.notify_all();
        }
        return Row(index);
      };
      uc::ExecutorOptions options;
      options.threads = threads;
      int delivered = 0;
      uc::RunOnThreads(indices, sample, [&](const uc::SampleOutcome&) { ++delivered; }, options);
      BOOST_TEST(released_by_others);
      BOOST_TEST(delivered == 60);
    }
  }
}

BOOST_AUTO_TEST_CASE(run_on_mpi_in_a_plain_run_is_run_on_threads) {
  BOOST_TEST(!uc::MpiActive());
  BOOST_TEST(uc::MpiRank() == 0);
  const std::vector<std::int64_t> indices = Indices(100);
  std::map<std::int64_t, std::string> rows;
  uc::ExecutorOptions options;
  options.threads = 2;
  const bool rank0 = uc::RunOnMpi(
      indices, [](std::int64_t index) { return Row(index); },
      [&](const uc::SampleOutcome& o) { BOOST_TEST(rows.emplace(o.index, o.row).second); }, options);
  BOOST_TEST(rank0);
  BOOST_TEST(rows.size() == 100U);
  for (const std::int64_t index : indices) BOOST_TEST(rows[index] == Row(index));
}

BOOST_AUTO_TEST_SUITE_END()
