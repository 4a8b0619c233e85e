# cmake -DNM=<nm> -DELF=<image.elf> -P CfikCheckNoHeap.cmake
# Fails when the linked image defines or references (even as an undefined weak symbol) any
# symbol of dynamic allocation, C++ exceptions or exception unwinding personality:
#   C heap:     malloc free calloc realloc memalign aligned_alloc posix_memalign valloc pvalloc,
#               their newlib reentrant forms _malloc_r ..., and sbrk/_sbrk (the heap's end)
#   operator new/delete (any signature, 32- and 64-bit size_t): _Znw* _Zna* _Zdl* _Zda*
#   exceptions: __cxa_allocate_exception __cxa_throw __cxa_rethrow __cxa_begin_catch
#               __cxa_end_catch __cxa_free_exception, __gxx_personality_* (the C++ personality)
cmake_minimum_required(VERSION 3.25)
if(NOT NM OR NOT ELF)
  message(FATAL_ERROR "usage: cmake -DNM=<nm> -DELF=<image.elf> -P CfikCheckNoHeap.cmake")
endif()
execute_process(COMMAND "${NM}" "${ELF}" OUTPUT_VARIABLE _syms RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "${NM} ${ELF} failed (${_rc})")
endif()
set(_forbidden
  "malloc|free|calloc|realloc|memalign|aligned_alloc|posix_memalign|valloc|pvalloc"
  "_malloc_r|_free_r|_calloc_r|_realloc_r|_memalign_r|_sbrk|sbrk|_sbrk_r"
  "_Znw[jm].*|_Zna[jm].*|_Zdl.*|_Zda.*"
  "__cxa_allocate_exception|__cxa_free_exception|__cxa_throw|__cxa_rethrow"
  "__cxa_begin_catch|__cxa_end_catch|__gxx_personality_.*")
list(JOIN _forbidden "|" _forbidden)
string(REPLACE "\n" ";" _lines "${_syms}")
set(_found)
set(_count 0)
foreach(_l IN LISTS _lines)
  # "<address> <type> <name>" for defined symbols, "<spaces> U|w <name>" for undefined ones.
  # A versioned name (malloc@GLIBC_2.2.5) counts as its base name.
  if(_l MATCHES "[ \t]([A-Za-z?])[ \t]+([^ \t@]+)(@[^ \t]*)?$")
    set(_type "${CMAKE_MATCH_1}")
    math(EXPR _count "${_count} + 1")
    set(_name "${CMAKE_MATCH_2}")
    if(_name MATCHES "^(${_forbidden})$")
      list(APPEND _found "${_type} ${_name}")
    endif()
  endif()
endforeach()
if(_found)
  list(JOIN _found "\n  " _msg)
  message(FATAL_ERROR "${ELF}: forbidden heap/exception symbols:\n  ${_msg}")
endif()
if(_count EQUAL 0)
  message(FATAL_ERROR "${ELF}: no symbol table (stripped?): nothing to check")
endif()
message(STATUS "${ELF}: no heap or exception symbols (${_count} symbols checked)")
