/// @file
/// Heap-allocation counter of the benchmark executables. alloc_hook.cpp interposes the C allocation functions
/// (malloc, calloc, realloc, aligned_alloc, posix_memalign, memalign, valloc, pvalloc) in the executable, so every
/// heap allocation of the process is counted: operator new (libstdc++ calls malloc), Eigen's dynamic matrices
/// (Eigen calls std::malloc directly), SUNDIALS' N_Vector and CVODE memory, and anything in libuuvsmc.so. The
/// calls forward to glibc's own implementation (__libc_malloc & co.), so behaviour is unchanged.
#pragma once

#include <cstdint>

namespace uuvsmc::bench {

/// Number of successful allocation calls made by the process so far (realloc counts as one). Relaxed atomic:
/// exact for the single-threaded benchmarks.
[[nodiscard]] std::int64_t HeapAllocationCount() noexcept;

}  // namespace uuvsmc::bench
