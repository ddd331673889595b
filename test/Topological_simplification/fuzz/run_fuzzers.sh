#!/usr/bin/env bash
# Runs every fuzz target of fuzz_targets.h for SECONDS each, two at a time,
# from the seeds that toposimp_fuzz_seeds generates (SECONDS = 0: each
# target once over its seeds). A finding (a crash, a sanitizer report, an
# undocumented exception, a timeout, too much memory) fails, with the
# target's log and the reproducer's bytes in base64, to be turned into a
# test:  base64 -d > input && fuzz_<target> input
#   run_fuzzers.sh FUZZ_BUILD_DIR SECONDS
set -euo pipefail
bin=$(cd "$1" && pwd)
seconds=$2
work="$bin/fuzz_run"
rm -rf "$work"
mkdir -p "$work"
"$bin/toposimp_fuzz_seeds" "$work/seeds" > /dev/null
targets=$("$bin/toposimp_fuzz_seeds" --list)
for t in $targets; do
  ln -sf "$bin/toposimp_fuzz" "$work/fuzz_$t"
  mkdir -p "$work/$t/corpus"
done

run_one() {
  local t=$1 work=$2 seconds=$3
  local limits=(-rss_limit_mb=2048 -timeout=20 -artifact_prefix="$work/$t/" -print_final_stats=1)
  if [ "$seconds" = 0 ]; then
    "$work/fuzz_$t" -runs=0 "${limits[@]}" "$work/seeds/$t" > "$work/$t/log" 2>&1
  else
    "$work/fuzz_$t" -max_total_time="$seconds" "${limits[@]}" "$work/$t/corpus" "$work/seeds/$t" > "$work/$t/log" 2>&1
  fi
}
export -f run_one

status=0
printf '%s\n' $targets | xargs -P 2 -I{} bash -c 'run_one {} "$0" "$1" || echo {} >> "$0/failed"' "$work" "$seconds"
for t in $targets; do
  runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$work/$t/log" | awk '{print $2}' | tail -1)
  echo "fuzz_$t: ${runs:-?} executions"
done
if [ -s "$work/failed" ]; then
  status=1
  for t in $(cat "$work/failed"); do
    echo "== FINDING in fuzz_$t"
    tail -n 40 "$work/$t/log"
    for a in "$work/$t"/crash-* "$work/$t"/leak-* "$work/$t"/timeout-* "$work/$t"/oom-*; do
      [ -f "$a" ] || continue
      echo "-- reproducer $(basename "$a") (base64):"
      base64 -w 0 "$a"
      echo
    done
  done
fi
exit $status
