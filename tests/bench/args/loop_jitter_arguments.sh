#!/bin/sh
# cfik_loop_jitter exits 2, naming the argument, for bad --seconds / --rate / --warm-start values
# and for a run of no cycle or of more than 10^7 (--seconds 1e13 aborted on bad_alloc, inf on
# length_error, 0.0001 printed all-zero statistics, atof read "1e5x" as 1e5). Good arguments
# still run (1 to 10 cycles).
# usage: loop_jitter_arguments.sh CFIK_LOOP_JITTER
. "$(dirname "$0")/expect.sh"
expect 2 "--seconds 1e+13 at 1000 Hz is 1e+16 cycles, not 1..10000000" "$@" --seconds 1e13
expect 2 "is inf cycles" "$@" --seconds 1e308 --rate 100000
expect 2 "bad value 'inf' for --seconds" "$@" --seconds inf
expect 2 "bad value 'nan' for --seconds" "$@" --seconds nan
expect 2 "--seconds 0.0001 at 1000 Hz is 0 cycles" "$@" --seconds 0.0001
expect 2 "bad value '0' for --seconds" "$@" --seconds 0
expect 2 "bad value '-1' for --seconds" "$@" --seconds -1
expect 2 "bad value '0.01s' for --seconds" "$@" --seconds 0.01s
expect 2 "bad value '1e5x' for --rate" "$@" --seconds 0.001 --rate 1e5x
expect 2 "bad value '100001' for --rate" "$@" --seconds 0.001 --rate 100001
expect 2 "bad value '0.5' for --rate" "$@" --seconds 0.001 --rate 0.5
expect 2 "bad value 'sometimes' for --warm-start" "$@" --seconds 0.001 --warm-start sometimes
expect 2 "--seconds needs a value" "$@" --seconds
expect 2 "unknown argument '--bogus'" "$@" --seconds 0.001 --bogus
expect 0 "" "$@" --seconds 0.01
expect 0 "" "$@" --seconds 0.001
expect 0 "" "$@" --seconds 0.0001 --rate 100000 --warm-start off
done_expecting
