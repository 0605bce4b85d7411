// campaign::RunOnMpi under mpirun (ctest starts it as `mpirun … -np 2 mpi_executor`, label mpi): on every rank
// the same calls, checked on rank 0 against rows computed here from the index alone.
//  - 1000 indices (neither contiguous nor sorted), 1 and 2 threads per rank: every index reaches rank 0's sink
//    exactly once with its row, the sink and the progress callback run on the main thread and never concurrently
//    (an atomic counter inside the sink), progress counts 1…n of n; RunOnMpi returns true on rank 0 only, and the
//    other ranks' sinks are never called; the sorted outcomes equal RunOnThreads' on rank 0 alone;
//  - every rank computes: each row carries the rank that computed it, and each rank has rows (samples of 2 ms);
//  - an empty list; the stop flag raised by rank 0's sink; a sample that throws on whichever rank computes it
//    (rank 0 throws, naming the sample; the job does not hang) — each followed by a normal call, so no message
//    of one distribution leaks into the next.
// Exit status 0 when every check passed on every rank; each failure is printed with its rank.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "uuvsmc/campaign/executor.hpp"

namespace uc = uuvsmc::campaign;

namespace {

int failures = 0;
int rank = 0;

void Check(bool ok, const std::string& what) {
  if (!ok) {
    ++failures;
    std::fprintf(stderr, "rank %d: FAILED: %s\n", rank, what.c_str());
  }
}

std::vector<std::int64_t> Indices(std::int64_t n) {
  std::vector<std::int64_t> indices;
  for (std::int64_t i = 0; i < n; ++i) indices.push_back(5 * ((i * 37) % n) + 2);
  return indices;
}

std::string Row(std::int64_t index) { return std::to_string(index) + ":" + std::to_string(3 * index * index + 1); }

/// The row with the rank that computed it, after '@'.
std::string RowAt(std::int64_t index) { return Row(index) + "@" + std::to_string(rank); }

std::string WithoutRank(const std::string& row) { return row.substr(0, row.find('@')); }

struct Collected {
  bool rank0{false};
  std::vector<uc::SampleOutcome> outcomes;
  std::vector<std::int64_t> progress;
  int overlaps{0};
  int wrong_total{0};
  bool threw{false};
  std::string what;
};

Collected Run(const std::vector<std::int64_t>& indices, const uc::SampleFunction& sample, int threads,
              const std::atomic<bool>* stop = nullptr, std::size_t stop_after = 0, std::atomic<bool>* raise = nullptr) {
  Collected c;
  const std::thread::id main_thread = std::this_thread::get_id();
  std::atomic<int> in_sink{0};
  uc::ExecutorOptions options;
  options.threads = threads;
  options.stop = stop;
  options.progress = [&](std::int64_t done, std::int64_t total) {
    if (in_sink.load() != 0 || std::this_thread::get_id() != main_thread) ++c.overlaps;
    if (total != static_cast<std::int64_t>(indices.size())) ++c.wrong_total;
    c.progress.push_back(done);
  };
  uc::OutcomeSink sink = [&](const uc::SampleOutcome& o) {
    if (in_sink.fetch_add(1) != 0 || std::this_thread::get_id() != main_thread) ++c.overlaps;
    c.outcomes.push_back(o);
    if (raise != nullptr && c.outcomes.size() == stop_after) raise->store(true);
    std::this_thread::yield();
    in_sink.fetch_sub(1);
  };
  try {
    c.rank0 = uc::RunOnMpi(indices, sample, sink, options);
  } catch (const std::exception& e) {
    c.threw = true;
    c.what = e.what();
  }
  return c;
}

// Every index of `indices` exactly once with its row (rank suffix removed), and nothing else.
void CheckExactlyOnce(const Collected& c, const std::vector<std::int64_t>& indices, const std::string& label) {
  std::map<std::int64_t, int> seen;
  int wrong_rows = 0;
  for (const auto& o : c.outcomes) {
    ++seen[o.index];
    if (WithoutRank(o.row) != Row(o.index)) ++wrong_rows;
  }
  int wrong_counts = 0;
  std::string wrong_list;
  for (const std::int64_t index : indices) {
    if (seen[index] != 1) {
      ++wrong_counts;
      if (wrong_counts <= 5) {
        wrong_list += ' ';
        wrong_list += std::to_string(index);
        wrong_list += " (";
        wrong_list += std::to_string(seen[index]);
        wrong_list += " times)";
      }
    }
  }
  Check(seen.size() == indices.size(), label + ": " + std::to_string(seen.size()) + " distinct indices came back of " +
                                           std::to_string(indices.size()));
  Check(wrong_counts == 0, label + ": " + std::to_string(wrong_counts) + " indices not exactly once:" + wrong_list);
  Check(wrong_rows == 0, label + ": " + std::to_string(wrong_rows) + " wrong rows");
  Check(c.overlaps == 0, label + ": the sink or progress ran concurrently or off the main thread");
  Check(c.wrong_total == 0, label + ": progress with a wrong total");
  std::vector<std::int64_t> expected(c.outcomes.size());
  for (std::size_t i = 0; i < expected.size(); ++i) expected[i] = static_cast<std::int64_t>(i) + 1;
  Check(c.progress == expected, label + ": progress is not 1…n");
}

std::vector<std::pair<std::int64_t, std::string>> Sorted(const std::vector<uc::SampleOutcome>& outcomes) {
  std::vector<std::pair<std::int64_t, std::string>> sorted;
  for (const auto& o : outcomes) sorted.emplace_back(o.index, WithoutRank(o.row));
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

}  // namespace

int main() {
  const uc::MpiSession session;
  rank = uc::MpiRank();
  Check(uc::MpiActive(), "MPI is not active under mpirun");
  const bool root = rank == 0;

  const std::vector<std::int64_t> indices = Indices(1000);
  const uc::SampleFunction at = [](std::int64_t index) { return RowAt(index); };

  for (int threads = 1; threads <= 2; ++threads) {
    const std::string label = "1000 indices, " + std::to_string(threads) + " threads per rank";
    const Collected c = Run(indices, at, threads);
    Check(!c.threw, label + ": threw " + c.what);
    Check(c.rank0 == root, label + ": RunOnMpi returned " + std::to_string(c.rank0));
    if (root) {
      CheckExactlyOnce(c, indices, label);
      std::vector<uc::SampleOutcome> local;
      uc::ExecutorOptions options;
      options.threads = threads;
      uc::RunOnThreads(indices, at, [&](const uc::SampleOutcome& o) { local.push_back(o); }, options);
      Check(Sorted(c.outcomes) == Sorted(local), label + ": outcomes differ from RunOnThreads'");
    } else {
      Check(c.outcomes.empty() && c.progress.empty(), label + ": a sink or progress call on a rank > 0");
    }
  }

  {  // Every rank computes.
    const std::vector<std::int64_t> slow_indices = Indices(200);
    const uc::SampleFunction slow = [](std::int64_t index) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      return RowAt(index);
    };
    const Collected c = Run(slow_indices, slow, 1);
    if (root) {
      CheckExactlyOnce(c, slow_indices, "200 slow samples");
      std::map<std::string, int> by_rank;
      for (const auto& o : c.outcomes) ++by_rank[o.row.substr(o.row.find('@') + 1)];
      Check(by_rank.size() >= 2, "200 slow samples: computed by " + std::to_string(by_rank.size()) + " rank(s)");
      std::printf("200 slow samples by rank:");
      for (const auto& [r, count] : by_rank) std::printf(" %s: %d", r.c_str(), count);
      std::printf("\n");
    }
  }

  {  // An empty list.
    const Collected c = Run({}, at, 2);
    Check(!c.threw && c.rank0 == root && c.outcomes.empty(),
          "an empty list: " + std::to_string(c.outcomes.size()) + " outcomes" +
              (c.outcomes.empty() ? std::string() : ", the first " + c.outcomes.front().row));
  }

  {  // The stop flag, raised by rank 0's sink after 10 outcomes (rank 0 then hands out no more work).
    std::atomic<bool> stop{false};
    const uc::SampleFunction slow = [](std::int64_t index) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return RowAt(index);
    };
    const Collected c = Run(indices, slow, 2, &stop, 10, root ? &stop : nullptr);
    Check(!c.threw && c.rank0 == root, "stop: threw or wrong return");
    if (root) {
      std::map<std::int64_t, int> seen;
      int wrong = 0;
      for (const auto& o : c.outcomes) {
        ++seen[o.index];
        if (WithoutRank(o.row) != Row(o.index)) ++wrong;
      }
      Check(seen.size() == c.outcomes.size() && wrong == 0, "stop: an index twice or a wrong row");
      Check(c.outcomes.size() >= 10 && c.outcomes.size() <= 30,
            "stop: " + std::to_string(c.outcomes.size()) + " outcomes after a stop at 10");
    }
  }

  {  // A sample that throws, on whichever rank computes it.
    const std::int64_t bad = indices[421];
    const uc::SampleFunction throwing = [bad](std::int64_t index) {
      if (index == bad) throw std::invalid_argument("sample " + std::to_string(index) + " is bad");
      return RowAt(index);
    };
    const Collected c = Run(indices, throwing, 2);
    if (root) {
      Check(c.threw && c.what.find("sample " + std::to_string(bad) + " is bad") != std::string::npos,
            "exception: rank 0 did not throw the sample's message (got '" + c.what + "')");
      Check(c.outcomes.size() < indices.size(), "exception: the distribution did not stop");
    }
  }

  {  // A normal call after all that: no message of an earlier distribution is left over.
    const Collected c = Run(indices, at, 2);
    Check(!c.threw && c.rank0 == root, "the last call: threw or wrong return");
    if (root) CheckExactlyOnce(c, indices, "the last call");
  }

  if (root) std::printf("rank 0: %s (%d failed checks)\n", failures == 0 ? "passed" : "FAILED", failures);
  return failures == 0 ? 0 : 1;
}
