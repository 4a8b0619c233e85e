// Test helper: counts calls to the global operator new (replaced in alloc_counter.cpp), so a
// test can assert that a real-time path allocates nothing. Single-threaded use only.
#pragma once

#include <cstddef>

namespace cfik::test {

/// Number of global operator new / new[] calls since program start.
std::size_t allocation_count() noexcept;

/// Allocations made while running f().
template <typename F>
std::size_t allocations_during(F&& f) {
  const std::size_t before = allocation_count();
  f();
  return allocation_count() - before;
}

}  // namespace cfik::test
