// The callgrind client requests of cfik_worst_case and cfik_scenario_track: valgrind's macros,
// or no-ops without valgrind/callgrind.h (and outside valgrind they do nothing). Each solver call
// to count is written out as
//   CALLGRIND_ZERO_STATS; CALLGRIND_TOGGLE_COLLECT; call; CALLGRIND_TOGGLE_COLLECT;
//   CALLGRIND_DUMP_STATS_AT(label)
// at the call site, not wrapped in a helper taking a lambda: inlined into a lambda, the same
// solver call compiles to up to 0.01% more or fewer instructions, and docs/timing.md's tables
// are counts of the call as written out. callgrind_report.py and scenario_report.py run
// valgrind with --collect-atstart=no and read the dumps by label.
// The toggles are needed because collection is off outside the region: ZERO / DUMP alone would
// dump zero instructions (checked with valgrind 3.19). Not real-time code (a benchmark harness).
#pragma once

#if defined(__has_include)
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define CFIK_HAVE_CALLGRIND 1
#endif
#endif
#ifndef CFIK_HAVE_CALLGRIND
#define CALLGRIND_ZERO_STATS
#define CALLGRIND_TOGGLE_COLLECT
#define CALLGRIND_DUMP_STATS_AT(label) ((void)(label))
#endif

namespace cfik::bench {

/// Whether this build can make dumps (valgrind/callgrind.h was found).
inline constexpr bool kHaveCallgrind =
#ifdef CFIK_HAVE_CALLGRIND
    true;
#else
    false;
#endif

}  // namespace cfik::bench
