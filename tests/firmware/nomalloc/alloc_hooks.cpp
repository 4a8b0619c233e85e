// Global allocation hooks. This file must not include Eigen (the test TU configures Eigen's
// guard); it replaces every global operator new/delete overload and, in plain glibc builds, the
// malloc family (forwarding to glibc's __libc_* entry points).
//
// AddressSanitizer builds (the debug preset): ASan owns malloc, so the malloc family is NOT
// replaced here. There the test relies on the operator new/delete hooks and Eigen's runtime
// no-malloc guard; in addition, where the runtime offers it, ASan's own allocator hook
// (__sanitizer_install_malloc_and_free_hooks) counts C-level allocations as well.
#include "alloc_hooks.hpp"

#include <cerrno>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define CFIK_NOMALLOC_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CFIK_NOMALLOC_ASAN 1
#endif
#endif

namespace {
bool g_armed = false;
cfik_test::AllocCounts g_counts;

inline void note_new() noexcept {
  if (g_armed) ++g_counts.news;
}
inline void note_malloc() noexcept {
  if (g_armed) ++g_counts.mallocs;
}
inline void note_free() noexcept {
  if (g_armed) ++g_counts.frees;
}

void* aligned_or_null(std::size_t n, std::size_t al) noexcept {
  if (al < sizeof(void*)) al = sizeof(void*);
  void* p = nullptr;
  if (posix_memalign(&p, al, n ? n : 1) != 0) return nullptr;
  return p;
}
}  // namespace

#if defined(CFIK_NOMALLOC_ASAN)
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void asan_malloc_hook(const volatile void*, std::size_t) { note_malloc(); }
void asan_free_hook(const volatile void*) {}
const bool g_asan_hook = __sanitizer_install_malloc_and_free_hooks(asan_malloc_hook, asan_free_hook) != 0;
}  // namespace
#else
// glibc: replacing malloc/free/calloc/realloc (and the aligned variants) is supported; forward
// to the allocator's exported entry points.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t n) noexcept {
  note_malloc();
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) noexcept {
  note_malloc();
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) noexcept {
  note_malloc();
  return __libc_realloc(p, n);
}
void free(void* p) noexcept {
  if (p) note_free();
  __libc_free(p);
}
void* memalign(std::size_t al, std::size_t n) noexcept {
  note_malloc();
  return __libc_memalign(al, n);
}
void* aligned_alloc(std::size_t al, std::size_t n) noexcept {
  note_malloc();
  return __libc_memalign(al, n);
}
int posix_memalign(void** out, std::size_t al, std::size_t n) noexcept {
  note_malloc();
  if (al < sizeof(void*) || (al & (al - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(al, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"
#endif

namespace cfik_test {
void arm_counting() noexcept {
  g_counts = AllocCounts{};
  g_armed = true;
}
AllocCounts disarm_counting() noexcept {
  g_armed = false;
  return g_counts;
}
bool malloc_hook_active() noexcept {
#if defined(CFIK_NOMALLOC_ASAN)
  return g_asan_hook;
#else
  return true;
#endif
}
void escape(const void* p) noexcept { asm volatile("" : : "g"(p) : "memory"); }
}  // namespace cfik_test

// ---- every replaceable global operator new / delete (C++17) ----
void* operator new(std::size_t n) {
  note_new();
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  note_new();
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  note_new();
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  note_new();
  return std::malloc(n ? n : 1);
}
void* operator new(std::size_t n, std::align_val_t al) {
  note_new();
  if (void* p = aligned_or_null(n, static_cast<std::size_t>(al))) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t al) {
  note_new();
  if (void* p = aligned_or_null(n, static_cast<std::size_t>(al))) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  note_new();
  return aligned_or_null(n, static_cast<std::size_t>(al));
}
void* operator new[](std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  note_new();
  return aligned_or_null(n, static_cast<std::size_t>(al));
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
