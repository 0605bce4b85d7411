// A counting replacement of the global allocation functions [new.delete], for the tests that prove a hot path does
// not allocate. Exactly one translation unit per test executable defines UUVSMC_DEFINE_COUNTING_NEW before
// including this header; that executable's every operator new (all forms) then goes through the counter.
//
// Outside the sanitizer builds the C allocation functions (malloc, calloc, realloc, aligned_alloc, posix_memalign,
// memalign) are replaced too, forwarding to glibc's __libc_* entry points, so the counter also sees what Eigen
// (which allocates with std::malloc), SUNDIALS and every shared library of the process allocate. Under
// AddressSanitizer the sanitizer owns malloc; there only operator new is counted (kCountsCAllocations is false).
#pragma once

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>

namespace uuvsmc::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kCountsCAllocations = false;
#else
inline constexpr bool kCountsCAllocations = true;
#endif

/// Number of global operator new calls (and, where kCountsCAllocations, C heap allocations) so far in this process.
long AllocationCount() noexcept;
/// Bytes requested by those calls so far (the sizes asked for, before alignment rounding).
long AllocatedBytes() noexcept;

}  // namespace uuvsmc::test

#ifdef UUVSMC_DEFINE_COUNTING_NEW

#if !defined(__SANITIZE_ADDRESS__)
// glibc's own allocator entry points, which the replacements below forward to.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);
}
#endif

namespace uuvsmc::test {
namespace {
std::atomic<long> g_allocation_count{0};
std::atomic<long> g_allocated_bytes{0};

void Count(std::size_t size) noexcept {
  g_allocation_count.fetch_add(1, std::memory_order_relaxed);
  g_allocated_bytes.fetch_add(static_cast<long>(size), std::memory_order_relaxed);
}

// The raw allocation behind operator new: not counted a second time where malloc itself counts.
void* RawAllocate(std::size_t size) noexcept {
#if defined(__SANITIZE_ADDRESS__)
  return std::malloc(size);
#else
  return __libc_malloc(size);
#endif
}
void* RawAllocateAligned(std::size_t alignment, std::size_t size) noexcept {
#if defined(__SANITIZE_ADDRESS__)
  return std::aligned_alloc(alignment, size);
#else
  return __libc_memalign(alignment, size);
#endif
}

void* CountedAllocate(std::size_t size) {
  Count(size);
  if (void* p = RawAllocate(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

void* CountedAllocateAligned(std::size_t size, std::align_val_t alignment) {
  Count(size);
  const std::size_t a = static_cast<std::size_t>(alignment);
  const std::size_t rounded = ((size == 0 ? 1 : size) + a - 1) / a * a;  // aligned_alloc needs a multiple
  if (void* p = RawAllocateAligned(a, rounded)) return p;
  throw std::bad_alloc();
}
}  // namespace

long AllocationCount() noexcept { return g_allocation_count.load(std::memory_order_relaxed); }
long AllocatedBytes() noexcept { return g_allocated_bytes.load(std::memory_order_relaxed); }

}  // namespace uuvsmc::test

void* operator new(std::size_t size) { return uuvsmc::test::CountedAllocate(size); }
void* operator new[](std::size_t size) { return uuvsmc::test::CountedAllocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return uuvsmc::test::CountedAllocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return uuvsmc::test::CountedAllocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  return uuvsmc::test::CountedAllocateAligned(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return uuvsmc::test::CountedAllocateAligned(size, alignment);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

#if !defined(__SANITIZE_ADDRESS__)
// The C allocation functions of the whole process (the executable's definitions interpose on glibc's).
extern "C" {
void* malloc(std::size_t size) {
  uuvsmc::test::Count(size);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  uuvsmc::test::Count(count * size);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  uuvsmc::test::Count(size);
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  uuvsmc::test::Count(size);
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  uuvsmc::test::Count(size);
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  uuvsmc::test::Count(size);
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}
#endif

#endif  // UUVSMC_DEFINE_COUNTING_NEW
