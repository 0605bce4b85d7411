// Internal: the tuner's one way of spreading independent runs over threads.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace uuvsmc::tune {

/// Runs fn(i) for i = 0 … count − 1 on `threads` threads (at most 64; strided, thread t takes i ≡ t). Each fn(i)
/// writes only its own slot, so results do not depend on the thread count.
template <typename Fn>
void ParallelFor(std::size_t count, int threads, const Fn& fn) {
  const std::size_t t = static_cast<std::size_t>(std::max(1, std::min(threads, 64)));
  const auto work = [&](std::size_t first) {
    for (std::size_t i = first; i < count; i += t) fn(i);
  };
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < t && k < count; ++k) pool.emplace_back(work, k);
  work(0);
  for (std::thread& th : pool) th.join();
}

}  // namespace uuvsmc::tune
