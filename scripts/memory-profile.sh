#!/usr/bin/env bash
# Peak resident memory per stage of one solt-resample run, in MB and in bytes per input
# point (docs/design/grids-and-memory.md).
#   scripts/memory-profile.sh [--samples FILE.tsv] CLI INPUT OUTPUT [options...]
# Samples the process's VmRSS every 0.1 s, then splits the samples into the stages the
# CLI's summary times (read, SOLT, resample, remesh, metrics, picture, write), aligned on
# the end of the run. A stage shorter than the sampling interval may show no sample.
set -euo pipefail
samples=""
if [[ "${1:-}" == "--samples" ]]; then
  samples=$2
  shift 2
fi
if [[ $# -lt 3 ]]; then
  sed -n '2,7p' "$0" >&2
  exit 2
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
tsv=${samples:-$tmp/rss.tsv}
: >"$tsv"
start=$(date +%s.%N)
"$@" >"$tmp/stdout" 2>&1 &
pid=$!
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$pid/status" 2>/dev/null || true)
  if [[ -n "$rss" ]]; then
    echo "$(date +%s.%N) $start $rss" | awk '{ printf "%.2f %d\n", $1 - $2, $3 }' >>"$tsv"
  fi
  sleep 0.1
done
status=0
wait "$pid" || status=$?
cat "$tmp/stdout"
if [[ $status -ne 0 ]]; then
  exit "$status"
fi
python3 - "$tsv" "$tmp/stdout" <<'PY'
import re
import sys

rows = [tuple(map(float, line.split())) for line in open(sys.argv[1]) if line.strip()]
text = open(sys.argv[2]).read()
times = re.search(r"timings \(s\): read ([\d.]+), SOLT ([\d.]+), resample ([\d.]+), "
                  r"remesh ([\d.]+), metrics ([\d.]+), picture ([\d.]+), write ([\d.]+)", text)
count = re.search(r": (\d+) points ->", text)
if not rows or not times or not count:
    sys.exit("memory-profile: no samples, or no timings in the CLI's summary (--quiet?)")
names = ["read", "SOLT", "resample", "remesh", "metrics", "picture", "write"]
durations = [float(x) for x in times.groups()]
n = int(count.group(1))
edge = rows[-1][0] - sum(durations)
for name, d in zip(names, durations):
    window = [kib for t, kib in rows if edge <= t < edge + d]
    edge += d
    if window:
        peak = max(window)
        print(f"  {name:9s} peak RSS {peak / 1024:9.1f} MB {peak * 1024 / n:6.0f} B/pt")
peak = max(kib for _, kib in rows)
print(f"  overall   peak RSS {peak / 1024:9.1f} MB {peak * 1024 / n:6.0f} B/pt")
PY
