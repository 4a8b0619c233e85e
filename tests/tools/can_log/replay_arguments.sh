#!/bin/sh
# cfik_can_replay exits 2, naming the argument, for bad --sync-tolerance / --max-gap values
# (they were read with atof: "abc" became 0, "5%" became 5); good values are used.
# usage: replay_arguments.sh SCRATCH_LOG [EMULATOR ARGS...] CFIK_CAN_REPLAY
log=$1
shift
# A CSP bring-up of node 1 (NMT start, controlwords 0x06 -> 0x07 -> 0x0F, operation enabled)
# over 30 SYNCs at 10 ms with one interval of 40 ms: 1 of 29 intervals irregular, a 4-period gap.
printf '(1.000000) vcan0 701#00\n(1.000000) vcan0 000#0100\n' > "$log"
t=0
for k in $(seq 0 29); do
  if [ "$k" -eq 15 ]; then t=$((t + 40000)); else t=$((t + 10000)); fi
  case $k in 0) cw=06 sw=21 ;; 1) cw=07 sw=23 ;; *) cw=0F sw=27 ;; esac
  printf '(1.%06d) vcan0 201#%s0000000000\n(1.%06d) vcan0 080#\n(1.%06d) vcan0 181#%s0000000000\n' \
    "$t" "$cw" "$t" "$((t + 300))" "$sw" >> "$log"
done
fails=0
expect() {  # expect WANT NEEDLE ARGS...
  want=$1 needle=$2
  shift 2
  out=$("$@" 2>&1)
  rc=$?
  if [ "$rc" -eq "$want" ] && { [ -z "$needle" ] || printf '%s' "$out" | grep -qF -- "$needle"; }; then
    echo "ok   rc $rc: $*"
  else
    echo "FAIL rc $rc (want $want, output with '$needle'): $*"
    printf '%s\n' "$out" | tail -3
    fails=$((fails + 1))
  fi
}
expect 2 "--sync-tolerance 'abc'" "$@" "$log" --check --sync-tolerance abc
expect 2 "--sync-tolerance '5%'" "$@" "$log" --check --sync-tolerance 5%
expect 2 "--sync-tolerance '5'" "$@" "$log" --check --sync-tolerance 5
expect 2 "--sync-tolerance '-0.1'" "$@" "$log" --check --sync-tolerance -0.1
expect 2 "--sync-tolerance 'nan'" "$@" "$log" --check --sync-tolerance nan
expect 2 "--sync-tolerance ''" "$@" "$log" --check --sync-tolerance ""
expect 2 "not both" "$@" "$log" --check --strict-sync --sync-tolerance 0.5
expect 2 "--max-gap 'abc'" "$@" "$log" --check --max-gap abc
expect 2 "--max-gap '0.5'" "$@" "$log" --check --max-gap 0.5
expect 2 "--max-gap 'inf'" "$@" "$log" --check --max-gap inf
expect 2 "--max-gap" "$@" "$log" --check --max-gap
expect 2 "--bogus" "$@" "$log" --bogus
# Good values: the defaults fail on the 4-period gap and --max-gap 5 passes it; the one
# irregular interval of 29 passes a tolerance of 0.05 (1.45 allowed), fails 0 and --strict-sync.
expect 1 "SYNC gap of 4.0 periods" "$@" "$log" --check --quiet
expect 0 "check: OK" "$@" "$log" --check --quiet --max-gap 5 --sync-tolerance 0.05
expect 1 "outside +-50%" "$@" "$log" --check --quiet --max-gap 5 --sync-tolerance 0
expect 1 "outside +-50%" "$@" "$log" --check --quiet --max-gap 5 --strict-sync
expect 0 "check: OK" "$@" "$log" --check --quiet --max-gap 5 --sync-tolerance 1
echo "$fails failure(s)"
test "$fails" -eq 0
