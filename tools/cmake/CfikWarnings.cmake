# Strict warnings for code that must stay clean (firmware, hal, generated headers' users).
function(cfik_strict_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE
      -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
      -Wcast-align -Wnull-dereference -Werror)
  endif()
endfunction()

# Relaxed but still useful warnings for tests, benchmarks and tools.
function(cfik_default_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow)
  endif()
endfunction()
