// Test helper: counts calls to the global operator new (replaced in alloc_counter.cpp), so a
// test can assert that a real-time path allocates nothing. Single-threaded use only. The
// malloc family is not hooked here; the firmware's no-heap test (tests/firmware/nomalloc) hooks
// that as well.
#pragma once

#include <cstddef>

namespace cfik::test {

/// Number of global operator new / new[] calls (every form, the over-aligned ones included)
/// since program start.
std::size_t allocation_count() noexcept;

/// The positive control of a test that expects no allocation: true when one plain and one
/// over-aligned operator new are counted (a counter that does not count makes such a test pass
/// for nothing).
bool counter_sees_allocations();

/// Allocations made while running f().
template <typename F>
std::size_t allocations_during(F&& f) {
  const std::size_t before = allocation_count();
  f();
  return allocation_count() - before;
}

}  // namespace cfik::test
