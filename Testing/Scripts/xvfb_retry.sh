#!/bin/sh
# xvfb_retry.sh XVFB_RUN FIRST_DISPLAY COMMAND [ARG ...]
# Runs COMMAND under xvfb-run (-a from display FIRST_DISPLAY) and, when the X connection
# itself failed (the command's log says so, or xvfb-run could not start its server), runs
# it again up to twice, each time from another display and after a pause (5 s, then 15 s):
# in CI a state-file test's pvpython twice aborted with "bad X server connection.
# DISPLAY=:80" (then :85, 3 s later) while the next X test, 1 s after, ran normally. Any
# other failure is final. The output of every attempt is printed.
xvfb=$1
first=$2
shift 2
log=$(mktemp)
trap 'rm -f "$log"' EXIT
attempt=0
for pause in 0 5 15; do
  sleep "$pause"
  n=$((first + 5 * attempt))
  attempt=$((attempt + 1))
  "$xvfb" -a -n "$n" -s "-screen 0 1280x1024x24" "$@" > "$log" 2>&1
  rc=$?
  cat "$log"
  if [ "$rc" -eq 0 ] || ! grep -q -e "bad X server connection" -e "annot open display" \
      -e "Xvfb failed to start" "$log"; then
    exit "$rc"
  fi
  echo "xvfb_retry.sh: the X connection failed on display :$n (attempt $attempt of 3)" >&2
done
exit "$rc"
