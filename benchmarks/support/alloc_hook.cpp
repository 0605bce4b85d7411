// Interposition of the C allocation functions (see alloc_hook.hpp). Only glibc is supported: the forwarding
// targets __libc_malloc, __libc_calloc, __libc_realloc, __libc_free and __libc_memalign are glibc's exported
// implementation entry points. The file must be linked into the executable itself (not a static library that the
// linker may drop), which benchmarks/CMakeLists.txt does.
#include "alloc_hook.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdlib>  // the declarations our definitions must match (glibc declares them noexcept in C++)

extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t count, std::size_t size) noexcept;
void* __libc_realloc(void* ptr, std::size_t size) noexcept;
void __libc_free(void* ptr) noexcept;
void* __libc_memalign(std::size_t alignment, std::size_t size) noexcept;
}

namespace {

std::atomic<std::int64_t> g_allocations{0};

inline void* Counted(void* p) noexcept {
  if (p != nullptr) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return p;
}

constexpr std::size_t kPageSize = 4096;

}  // namespace

namespace uuvsmc::bench {

std::int64_t HeapAllocationCount() noexcept { return g_allocations.load(std::memory_order_relaxed); }

}  // namespace uuvsmc::bench

// NOLINTBEGIN: these are the C library's names and signatures.
extern "C" {

void* malloc(std::size_t size) noexcept { return Counted(__libc_malloc(size)); }

void* calloc(std::size_t count, std::size_t size) noexcept { return Counted(__libc_calloc(count, size)); }

void* realloc(void* ptr, std::size_t size) noexcept {
  void* p = __libc_realloc(ptr, size);
  // realloc(p, 0) frees; only a returned block counts as an allocation.
  return size == 0 ? p : Counted(p);
}

void free(void* ptr) noexcept { __libc_free(ptr); }

void* memalign(std::size_t alignment, std::size_t size) noexcept { return Counted(__libc_memalign(alignment, size)); }

void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept { return Counted(__libc_memalign(alignment, size)); }

int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  // POSIX: alignment must be a power of two multiple of sizeof(void*).
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = Counted(__libc_memalign(alignment, size));
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}

void* valloc(std::size_t size) noexcept { return Counted(__libc_memalign(kPageSize, size)); }

void* pvalloc(std::size_t size) noexcept {
  const std::size_t rounded = (size + kPageSize - 1) / kPageSize * kPageSize;
  return Counted(__libc_memalign(kPageSize, rounded == 0 ? kPageSize : rounded));
}

}  // extern "C"
// NOLINTEND
