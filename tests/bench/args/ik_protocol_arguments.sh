#!/bin/sh
# cfik_ik_protocol exits 2, naming the argument, for a bad --n (atoi read "5x" as 5 and
# 4294967297 as 1) and for unknown names in --solvers / --robots (they gave an empty CSV and
# exit 0), listing the valid names. Good arguments still run (2 queries).
# usage: ik_protocol_arguments.sh CFIK_IK_PROTOCOL
. "$(dirname "$0")/expect.sh"
one="--solvers cfik --robots iiwa7"
expect 2 "bad value '5x' for --n" "$@" $one --n 5x
expect 2 "bad value '4294967297' for --n" "$@" $one --n 4294967297
expect 2 "bad value '1000001' for --n" "$@" $one --n 1000001
expect 2 "bad value '-3' for --n" "$@" $one --n -3
expect 2 "bad value '0' for --n" "$@" $one --n 0
expect 2 "unknown name 'bogus' in --solvers 'cfik,bogus' (valid: cfik, kdl_nr_jl, kdl_lma)" "$@" --n 2 --robots iiwa7 --solvers cfik,bogus
expect 2 "unknown name 'CFIK' in --solvers" "$@" --n 2 --robots iiwa7 --solvers CFIK
expect 2 "unknown name 'ur5' in --robots 'ur5' (valid: iiwa7, baxter_right)" "$@" --n 2 --solvers cfik --robots ur5
expect 2 "unknown name '' in --robots" "$@" --n 2 --solvers cfik --robots iiwa7,
expect 2 "--n needs a value" "$@" $one --n
expect 2 "unknown argument '--bogus'" "$@" $one --n 2 --bogus
expect 0 "" "$@" --n 2 --solvers cfik --robots iiwa7 --csv
expect 0 "" "$@" --n 2 --solvers cfik,kdl_lma --robots baxter_right,iiwa7
done_expecting
