#!/usr/bin/env bash
# Runs the reader fuzz harnesses: run.sh BUILD_DIR SECONDS [HARNESS...] (default: all of them).
# Each runs SECONDS on a fresh copy of its seed corpus (tests/fuzz/corpus/<harness>; the committed
# corpus never grows); an input taking more than 1 s of CPU time (the harnesses' own limit,
# fuzz_support.h) or 2 GiB is a finding like a crash. libFuzzer's -timeout counts wall-clock time,
# which a loaded machine or `nice -n 19` stretches: it is a backstop at FUZZ_WALL_TIMEOUT s (20). Prints one
# row per harness (seconds, runs, coverage edges, findings) and exits 1 when anything was found;
# the findings are kept in BUILD_DIR/fuzz/findings/<harness>/ and the logs in BUILD_DIR/fuzz/logs/.
set -uo pipefail
build=$1 seconds=$2
shift 2
src=$(cd "$(dirname "$0")" && pwd)
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  for c in "$src"/fuzz_*.cc; do harnesses+=("$(basename "$c" .cc | sed 's/^fuzz_//')"); done
fi
out=$build/fuzz
mkdir -p "$out/logs"
found=0
printf '%-16s %8s %10s %6s %9s\n' harness seconds runs cov findings
for h in "${harnesses[@]}"; do
  bin=$build/tests/fuzz/fuzz_$h
  [ -x "$bin" ] || { echo "$h: no harness $bin (build it first)" >&2; exit 2; }
  rm -rf "$out/corpus/$h" "$out/findings/$h"
  mkdir -p "$out/corpus/$h" "$out/findings/$h"
  cp "$src/corpus/$h"/* "$out/corpus/$h"/
  log=$out/logs/$h.log
  start=$(date +%s)
  "$bin" -max_total_time="$seconds" -timeout="${FUZZ_WALL_TIMEOUT:-20}" -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$out/findings/$h/" "$out/corpus/$h" > "$log" 2>&1
  rc=$?
  took=$(($(date +%s) - start))
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  n=$(find "$out/findings/$h" -type f | wc -l)
  if [ "$rc" -ne 0 ] && [ "$n" -eq 0 ]; then n=1; fi  # died without writing its input
  printf '%-16s %8s %10s %6s %9s\n' "$h" "$took" "${runs:-?}" "${cov:-?}" "$n"
  if [ "$n" -ne 0 ]; then
    found=1
    grep -m1 -E 'ERROR: |ERROR:|runtime error|terminate called|deadly signal|timeout after' "$log" | sed 's/^/  /'
    find "$out/findings/$h" -type f | sed 's/^/  input: /'
  fi
done
exit $found
