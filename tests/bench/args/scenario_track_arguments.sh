#!/bin/sh
# cfik_scenario_track exits 2, naming the argument, for bad --rate / --track-iterations /
# --fallback-iterations values: the scenario loader's ranges (rate 1..10000 Hz, 1..1000 and
# 0..1000 iterations); --rate 5e6 aborted on an uncaught std::runtime_error (exit 134), atof /
# atoi read "2x" as 2. Good arguments still run (the scenario at 1 Hz: 28 calls).
# usage: scenario_track_arguments.sh SCENARIO.yaml CFIK_SCENARIO_TRACK
. "$(dirname "$0")/expect.sh"
sc=$1
shift
expect 2 "bad value '5e6' for --rate" "$@" "$sc" --rate 5e6
expect 2 "bad value '10001' for --rate" "$@" "$sc" --rate 10001
expect 2 "bad value '0.5' for --rate" "$@" "$sc" --rate 0.5
expect 2 "bad value '2x' for --rate" "$@" "$sc" --rate 2x
expect 2 "bad value 'nan' for --rate" "$@" "$sc" --rate nan
expect 2 "bad value '1001' for --track-iterations" "$@" "$sc" --rate 1 --track-iterations 1001
expect 2 "bad value '3x' for --track-iterations" "$@" "$sc" --rate 1 --track-iterations 3x
expect 2 "bad value '0' for --track-iterations" "$@" "$sc" --rate 1 --track-iterations 0
expect 2 "bad value '1001' for --fallback-iterations" "$@" "$sc" --rate 1 --fallback-iterations 1001
expect 2 "bad value '-1' for --fallback-iterations" "$@" "$sc" --rate 1 --fallback-iterations -1
expect 2 "--csv needs a value" "$@" "$sc" --rate 1 --csv
expect 2 "unknown argument '--bogus'" "$@" "$sc" --rate 1 --bogus
expect 2 "SCENARIO is required" "$@" --rate 1
expect 2 "a second SCENARIO" "$@" "$sc" "$sc" --rate 1
expect 0 "" "$@" "$sc" --rate 1 --track-iterations 1000 --fallback-iterations 0
expect 0 "" "$@" "$sc" --rate 1 --track-iterations 1 --fallback-iterations 1000 --csv -
done_expecting
