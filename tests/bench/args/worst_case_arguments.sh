#!/bin/sh
# cfik_worst_case exits 2, naming the argument, for each kind of bad argument (atoi read "abc"
# as 0 and "3x" as 3, and --track-iterations 2147483647 overflowed the contract's budget sum
# into a false "over budget"); a --filter that selects no call exits 2 instead of reporting
# "0 calls"; good arguments at the bounds still run (a narrow corpus, well under a second).
# usage: worst_case_arguments.sh CFIK_WORST_CASE
. "$(dirname "$0")/expect.sh"
narrow="--solves 0 --filter /track/nan_dt"
expect 2 "bad value 'abc' for --track-steps" "$@" $narrow --track-steps abc
expect 2 "bad value '3x' for --track-steps" "$@" $narrow --track-steps 3x
expect 2 "bad value '-1' for --track-steps" "$@" $narrow --track-steps -1
expect 2 "bad value '010' for --track-steps" "$@" $narrow --track-steps 010
expect 2 "bad value '1e3' for --solves" "$@" --track-steps 0 --filter /track/nan_dt --solves 1e3
expect 2 "bad value '10001' for --solves" "$@" --track-steps 0 --filter /track/nan_dt --solves 10001
expect 2 "bad value '2147483647' for --track-iterations" "$@" --track-steps 0 $narrow --track-iterations 2147483647
expect 2 "bad value '1001' for --track-iterations" "$@" --track-steps 0 $narrow --track-iterations 1001
expect 2 "bad value '0' for --track-iterations" "$@" --track-steps 0 $narrow --track-iterations 0
expect 2 "bad value '8x' for --fallback-iterations" "$@" --track-steps 0 $narrow --fallback-iterations 8x
expect 2 "bad value '1001' for --fallback-iterations" "$@" --track-steps 0 $narrow --fallback-iterations 1001
expect 2 "bad value '-1' for --fallback-iterations" "$@" --track-steps 0 $narrow --fallback-iterations -1
expect 2 "bad value 'ur5' for --arm" "$@" --track-steps 0 $narrow --arm ur5
expect 2 "bad value '' for --csv" "$@" --track-steps 0 $narrow --csv ""
expect 2 "--filter needs a value" "$@" --track-steps 0 --solves 0 --filter
expect 2 "unknown argument '--bogus'" "$@" --track-steps 0 $narrow --bogus
expect 2 "--filter 'no_such_case' selects no call" "$@" --track-steps 0 --solves 0 --filter no_such_case
expect 0 "" "$@" --track-steps 2 --solves 2 --filter /normal_ --track-iterations 1000 --fallback-iterations 0
expect 0 "" "$@" --arm baxter_right --track-steps 0 $narrow --track-iterations 1 --fallback-iterations 1000 --csv -
done_expecting
