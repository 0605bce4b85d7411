// A counting replacement of the global allocation functions [new.delete], for the tests that prove a hot path does
// not allocate. Exactly one translation unit per test executable defines UUVSMC_DEFINE_COUNTING_NEW before
// including this header; that executable's every operator new (all forms) then goes through the counter.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace uuvsmc::test {

/// Number of global operator new calls so far in this executable.
long AllocationCount() noexcept;
/// Bytes requested by those calls so far (the sizes asked for, before alignment rounding).
long AllocatedBytes() noexcept;

}  // namespace uuvsmc::test

#ifdef UUVSMC_DEFINE_COUNTING_NEW

namespace uuvsmc::test {
namespace {
std::atomic<long> g_allocation_count{0};
std::atomic<long> g_allocated_bytes{0};

void* CountedAllocate(std::size_t size) {
  g_allocation_count.fetch_add(1, std::memory_order_relaxed);
  g_allocated_bytes.fetch_add(static_cast<long>(size), std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

void* CountedAllocateAligned(std::size_t size, std::align_val_t alignment) {
  g_allocation_count.fetch_add(1, std::memory_order_relaxed);
  g_allocated_bytes.fetch_add(static_cast<long>(size), std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(alignment);
  const std::size_t rounded = ((size == 0 ? 1 : size) + a - 1) / a * a;  // aligned_alloc needs a multiple
  if (void* p = std::aligned_alloc(a, rounded)) return p;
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

#endif  // UUVSMC_DEFINE_COUNTING_NEW
