# expect WANT NEEDLE ARGS...: runs ARGS, passes when its exit status is WANT and (NEEDLE not
# empty) its stderr contains NEEDLE; counts failures in $fails. Sourced by the *_arguments.sh.
fails=0
expect() {
  want=$1 needle=$2
  shift 2
  err=$("$@" 2>&1 >/dev/null)
  rc=$?
  if [ "$rc" -eq "$want" ] && { [ -z "$needle" ] || printf '%s' "$err" | grep -qF -- "$needle"; }; then
    echo "ok   rc $rc: $*"
  else
    echo "FAIL rc $rc (want $want, stderr with '$needle'): $*"
    printf '%s\n' "$err" | tail -3 | sed 's/^/     /'
    fails=$((fails + 1))
  fi
}
done_expecting() {
  echo "$fails failure(s)"
  test "$fails" -eq 0
}
