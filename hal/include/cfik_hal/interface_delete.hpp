// Deleting an object through one of the HAL interfaces (JointBus, CanTransport, Clock).
//
// A class with a virtual destructor gets a "deleting destructor" in its vtable, and that calls
// operator delete whether or not anything is ever deleted through the class. On a heap-free
// target, that one reference links the heap (operator delete -> free -> newlib's allocator).
// So the interfaces declare their own operator delete, which derived classes inherit:
//   - hosted builds (CFIK_HAL_NO_HEAP 0, the default): the global sized operator delete, so the
//     tools can own a bus through std::unique_ptr<JointBus> as before;
//   - heap-free builds (CFIK_HAL_NO_HEAP 1, set by tools/cmake/toolchains/cortex-m7.cmake):
//     nothing may be on the heap, so no HAL object can be deleted; reaching it is a bug, and it
//     traps instead of referencing the heap.
#pragma once

#include <cstddef>

#ifndef CFIK_HAL_NO_HEAP
#define CFIK_HAL_NO_HEAP 0
#endif
#if !CFIK_HAL_NO_HEAP
#include <new>
#endif

namespace cfik::hal::detail {

/// The interfaces' operator delete. Real-time safe: no (it frees heap memory; never reached on
/// a CFIK_HAL_NO_HEAP build).
inline void interface_delete(void* p, std::size_t size) noexcept {
#if CFIK_HAL_NO_HEAP
  (void)p;
  (void)size;
  __builtin_trap();
#elif defined(__cpp_sized_deallocation)
  ::operator delete(p, size);
#else
  // Without sized deallocation (clang before 19 unless -fsized-deallocation) <new> declares no
  // sized operator delete.
  (void)size;
  ::operator delete(p);
#endif
}

}  // namespace cfik::hal::detail
