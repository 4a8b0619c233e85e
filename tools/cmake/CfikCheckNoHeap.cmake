# cmake -DNM=<nm> -DELF=<image.elf | library.a> -P CfikCheckNoHeap.cmake
# Fails when the linked image, or any member of the static library (nm lists each one), defines
# or references (even as an undefined weak symbol) any symbol of dynamic allocation, C++
# exceptions, exception unwinding or std::terminate:
#   C heap:     malloc free calloc realloc memalign aligned_alloc posix_memalign valloc pvalloc,
#               their newlib reentrant forms _malloc_r _free_r _calloc_r _realloc_r _memalign_r,
#               and sbrk _sbrk _sbrk_r (the heap's end)
#   operator new/delete (any signature, 32- and 64-bit size_t): _Znw* _Zna* _Zdl* _Zda*
#   C++ exceptions (libsupc++):
#               __cxa_allocate_exception __cxa_free_exception __cxa_allocate_dependent_exception
#               __cxa_free_dependent_exception __cxa_init_primary_exception __cxa_throw
#               __cxa_rethrow __cxa_begin_catch __cxa_end_catch __cxa_begin_cleanup
#               __cxa_end_cleanup __cxa_get_exception_ptr __cxa_current_exception_type
#               __cxa_current_primary_exception __cxa_increment_exception_refcount
#               __cxa_decrement_exception_refcount __cxa_get_globals __cxa_get_globals_fast
#               __cxa_call_unexpected __cxa_call_terminate __cxa_type_match __cxa_tm_cleanup,
#               the helpers that throw: __cxa_bad_cast __cxa_bad_typeid
#               __cxa_throw_bad_array_new_length __cxa_throw_bad_array_length, the guarded
#               statics (__cxa_guard_acquire throws on recursive initialisation; the toolchain's
#               -fno-threadsafe-statics keeps them out) __cxa_guard_acquire __cxa_guard_release
#               __cxa_guard_abort, the array helpers __cxa_vec_* (operator new[] and catch),
#               __cxa_demangle (malloc), and the personalities __gxx_personality_*
#               __gcc_personality_*
#   unwinding (libgcc: ARM EHABI and generic): _Unwind_* ___Unwind_* __gnu_Unwind_*
#               __gnu_unwind_* __aeabi_unwind_cpp_pr0..9
#   termination: std::terminate() _ZSt9terminatev, std::unexpected() _ZSt10unexpectedv and
#               libsupc++'s __cxxabiv1::__terminate / __unexpected (_ZN10__cxxabiv111__terminate*
#               _ZN10__cxxabiv112__unexpected*)
# Not forbidden: the other __cxa_* names, which neither allocate nor throw when the program
# defines them (__cxa_pure_virtual, __cxa_deleted_virtual, __cxa_atexit, __cxa_finalize; the
# step image and libcfik_firmware_check.a contain none of them, nor any other __cxa_* name);
# libsupc++'s own __cxa_pure_virtual calls std::terminate, which is caught above.
cmake_minimum_required(VERSION 3.25)
if(NOT NM OR NOT ELF)
  message(FATAL_ERROR "usage: cmake -DNM=<nm> -DELF=<image.elf | library.a> -P CfikCheckNoHeap.cmake")
endif()
execute_process(COMMAND "${NM}" "${ELF}" OUTPUT_VARIABLE _syms RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "${NM} ${ELF} failed (${_rc})")
endif()
# One alternation per entry, each matched on its own: CMake's regular expressions allow at most
# nine groups, fewer than the whole list has.
set(_forbidden
  # C heap
  "malloc|free|calloc|realloc|memalign|aligned_alloc|posix_memalign|valloc|pvalloc"
  "_malloc_r|_free_r|_calloc_r|_realloc_r|_memalign_r|_sbrk|sbrk|_sbrk_r"
  # operator new/delete
  "_Znw[jm].*|_Zna[jm].*|_Zdl.*|_Zda.*"
  # C++ exceptions
  "__cxa_(allocate|free)(_dependent)?_exception|__cxa_init_primary_exception"
  "__cxa_throw|__cxa_rethrow|__cxa_(begin|end)_(catch|cleanup)"
  "__cxa_get_exception_ptr|__cxa_current_exception_type|__cxa_current_primary_exception"
  "__cxa_(increment|decrement)_exception_refcount|__cxa_get_globals(_fast)?"
  "__cxa_call_(unexpected|terminate)|__cxa_type_match|__cxa_tm_cleanup"
  "__cxa_bad_(cast|typeid)|__cxa_throw_bad_array_(new_)?length"
  "__cxa_guard_(acquire|release|abort)|__cxa_vec_.*|__cxa_demangle"
  "__gxx_personality_.*|__gcc_personality_.*"
  # unwinding
  "_Unwind_.*|___Unwind_.*|__gnu_Unwind_.*|__gnu_unwind_.*|__aeabi_unwind_cpp_pr[0-9]"
  # termination
  "_ZSt9terminatev|_ZSt10unexpectedv|_ZN10__cxxabiv111__terminate.*|_ZN10__cxxabiv112__unexpected.*")
string(REPLACE "\n" ";" _lines "${_syms}")
set(_found)
set(_count 0)
foreach(_l IN LISTS _lines)
  # "<address> <type> <name>" for defined symbols, "<spaces> U|w <name>" for undefined ones.
  # An archive's "<member>:" headers and blank lines do not match. A versioned name
  # (malloc@GLIBC_2.2.5) counts as its base name.
  if(_l MATCHES "[ \t]([A-Za-z?])[ \t]+([^ \t@]+)(@[^ \t]*)?$")
    set(_type "${CMAKE_MATCH_1}")
    math(EXPR _count "${_count} + 1")
    set(_name "${CMAKE_MATCH_2}")
    foreach(_pattern IN LISTS _forbidden)
      if(_name MATCHES "^(${_pattern})$")
        list(APPEND _found "${_type} ${_name}")
        break()
      endif()
    endforeach()
  endif()
endforeach()
if(_found)
  list(REMOVE_DUPLICATES _found)
  list(JOIN _found "\n  " _msg)
  message(FATAL_ERROR "${ELF}: forbidden heap/exception symbols:\n  ${_msg}")
endif()
if(_count EQUAL 0)
  message(FATAL_ERROR "${ELF}: no symbol table (stripped?): nothing to check")
endif()
message(STATUS "${ELF}: no heap or exception symbols (${_count} symbols checked)")
