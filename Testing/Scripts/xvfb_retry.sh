#!/bin/sh
# xvfb_retry.sh XVFB_RUN FIRST_DISPLAY COMMAND [ARG ...]
# Runs COMMAND under xvfb-run (-a from display FIRST_DISPLAY) and retries it once, from
# another display, when the X connection itself failed: xvfb-run's server start can race
# on a loaded machine (seen once in CI, 2026-12-15: a state-file test's pvpython aborted
# with "bad X server connection. DISPLAY=:80" right after the previous X test). Any other
# failure is final. The command's output is printed when it ends.
xvfb=$1
first=$2
shift 2
log=$(mktemp)
trap 'rm -f "$log"' EXIT
n=$first
"$xvfb" -a -n "$n" -s "-screen 0 1280x1024x24" "$@" > "$log" 2>&1
rc=$?
cat "$log"
if [ "$rc" -ne 0 ] && grep -q -e "bad X server connection" -e "annot open display" "$log"; then
  echo "xvfb_retry.sh: the X connection failed on display :$n; retrying once" >&2
  "$xvfb" -a -n $((n + 5)) -s "-screen 0 1280x1024x24" "$@" > "$log" 2>&1
  rc=$?
  cat "$log"
fi
exit "$rc"
