#include "alloc_counter.hpp"

#include <cstdlib>
#include <new>

namespace {
std::size_t g_allocations = 0;

void* counted_alloc(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}

void* counted_aligned_or_null(std::size_t n, std::align_val_t al) noexcept {
  ++g_allocations;
  std::size_t a = static_cast<std::size_t>(al);
  if (a < sizeof(void*)) a = sizeof(void*);
  void* p = nullptr;
  return posix_memalign(&p, a, n == 0 ? 1 : n) == 0 ? p : nullptr;
}

void* counted_aligned(std::size_t n, std::align_val_t al) {
  if (void* p = counted_aligned_or_null(n, al)) return p;
  throw std::bad_alloc();
}

// Where the positive control's allocation goes, so that it cannot be optimised away.
void* volatile g_sink = nullptr;
}  // namespace

std::size_t cfik::test::allocation_count() noexcept { return g_allocations; }

bool cfik::test::counter_sees_allocations() {
  const std::size_t before = g_allocations;
  int* plain = new int(1);
  g_sink = plain;
  delete plain;
  struct alignas(64) Wide {
    double x[8];
  };
  Wide* wide = new Wide();  // the align_val_t overload (alignment above __STDCPP_DEFAULT_NEW_ALIGNMENT__)
  g_sink = wide;
  delete wide;
  return g_allocations - before == 2;
}

void* operator new(std::size_t n) { return counted_alloc(n); }
void* operator new[](std::size_t n) { return counted_alloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n == 0 ? 1 : n);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
// The over-aligned forms (C++17): without them such an allocation would go uncounted.
void* operator new(std::size_t n, std::align_val_t al) { return counted_aligned(n, al); }
void* operator new[](std::size_t n, std::align_val_t al) { return counted_aligned(n, al); }
void* operator new(std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  return counted_aligned_or_null(n, al);
}
void* operator new[](std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  return counted_aligned_or_null(n, al);
}
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
