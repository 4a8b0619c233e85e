// Counting allocation hooks for the no-heap test (tests/firmware/nomalloc). Single-threaded use
// only: the counters are plain globals and the armed flag is process-wide.
#pragma once

#include <cstddef>

namespace cfik_test {

struct AllocCounts {
  unsigned long news = 0;     ///< global operator new / new[] (every overload)
  unsigned long mallocs = 0;  ///< malloc, calloc, realloc, aligned_alloc, posix_memalign, memalign
  unsigned long frees = 0;    ///< free and every operator delete
};

/// Start counting (counters reset).
void arm_counting() noexcept;
/// Stop counting; returns what happened while armed.
AllocCounts disarm_counting() noexcept;
/// True when C-level allocations are seen: the glibc malloc family is replaced (plain builds)
/// or ASan's allocator hook is installed (sanitizer builds).
bool malloc_hook_active() noexcept;
/// A compiler barrier that makes `p` escape, so allocation pairs cannot be elided.
void escape(const void* p) noexcept;

}  // namespace cfik_test
