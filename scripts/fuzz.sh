#!/usr/bin/env bash
# The long fuzz run (docs/testing.md "Fuzzing"): every libFuzzer target of Testing/Fuzz.
#   scripts/fuzz.sh                 # 600 s per target
#   scripts/fuzz.sh 3600            # an hour per target
#   scripts/fuzz.sh 300 fuzz_core   # chosen targets only
# Configures and builds the `fuzz` preset (clang, ASan + UBSan) into build/fuzz, writes the
# seed corpus (Testing/Fuzz/make_corpus.py), then runs the targets one after the other,
# each for SECONDS, on build/fuzz/Testing/Fuzz/long/<target>: that corpus is kept from run
# to run, so a later run starts where the last one stopped. Findings (crash-*, leak-*,
# timeout-*, oom-*) land in build/fuzz/Testing/Fuzz/findings/; reproduce one with
#   build/fuzz/Testing/Fuzz/<target> <file>
# Exits non-zero when a target found something. SOLT_FUZZ_SEED fixes libFuzzer's seed
# (default: a new one per run).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_read_ply fuzz_read_pcd fuzz_read_xyz fuzz_read_pts
                                     fuzz_read_obj fuzz_read_stl fuzz_filters fuzz_core fuzz_read_las)
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
dir=build/fuzz/Testing/Fuzz
python3 Testing/Fuzz/make_corpus.py --seeds "$dir/seeds" --work "$dir/long" --keep-work \
  --findings "$dir/findings"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export ASAN_SYMBOLIZER_PATH=${ASAN_SYMBOLIZER_PATH:-/usr/bin/llvm-symbolizer-14}
stamp="$dir/long/.run-start"
touch "$stamp"
failed=()
summary=()
for target in "${targets[@]}"; do
  log="$dir/long/$target.log"
  args=(-max_total_time="$seconds" -max_len=8192 -timeout=25 -rss_limit_mb=2560
        -print_final_stats=1 "-artifact_prefix=$dir/findings/$target-")
  [ -f "$dir/seeds/$target.dict" ] && args+=("-dict=$dir/seeds/$target.dict")
  [ -n "${SOLT_FUZZ_SEED:-}" ] && args+=("-seed=$SOLT_FUZZ_SEED")
  echo "=== $target (${seconds} s, log $log)"
  status=0
  "$dir/$target" "${args[@]}" "$dir/long/$target" "$dir/seeds/$target" >"$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  summary+=("$(printf '%-16s %10s runs %6s exec/s  %s' "$target" "${runs:-?}" "${speed:-?}" \
    "$([ $status -eq 0 ] && echo ok || echo "FOUND (exit $status): see $log")")")
  [ $status -eq 0 ] || failed+=("$target")
done
printf '%s\n' "${summary[@]}"
find "$dir/findings" -type f -newer "$stamp" 2>/dev/null | sed 's/^/finding of this run: /' || true
[ ${#failed[@]} -eq 0 ]
