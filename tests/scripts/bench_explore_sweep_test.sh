#!/usr/bin/env bash
# scripts/bench-explore-sweep on the two-room plan: two seeds give a row
# each and a summary over both; a bad argument is refused (exit 2); runs
# that write no report (an option the benchmark refuses) fail the sweep
# (exit 1) and say so, rather than summarise what is left.
set -euo pipefail
src=${1:?usage: bench_explore_sweep_test.sh SOURCE_DIR BUILD_DIR}
build=${2:?usage: bench_explore_sweep_test.sh SOURCE_DIR BUILD_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
fail() { echo "FAIL: $1"; fails=$((fails + 1)); }
sweep="$src/scripts/bench-explore-sweep"
map="$src/sim/world/maps/two_rooms.yaml"

status=0
out=$("$sweep" --build "$build" --map "$map" --seeds 2 --jobs 2 --out "$work/ok" 2>&1) || status=$?
echo "$out"
[ "$status" -eq 0 ] || fail "two seeds: exit $status"
rows=$(grep -c '^suggested ' <<<"$out" || true)
[ "$rows" -eq 2 ] || fail "two seeds: $rows run rows, expected 2"
grep -q '^runs 2: complete [0-2], collisions 0$' <<<"$out" || fail "two seeds: no summary over 2 runs with 0 collisions"
grep -q '^walls (largest deviation per run, cm): median ' <<<"$out" || fail "two seeds: no wall summary"
[ -s "$work/ok/suggested.1.json" ] && [ -s "$work/ok/suggested.2.json" ] || fail "two seeds: reports missing"

status=0
"$sweep" --build "$build" --map "$map" --seeds 0 --out "$work/bad" >/dev/null 2>&1 || status=$?
[ "$status" -eq 2 ] || fail "--seeds 0: exit $status, expected 2"

status=0
out=$("$sweep" --build "$build" --map "$map" --seeds 1 --out "$work/refused" -- --no-such-option 2>&1) || status=$?
[ "$status" -eq 1 ] || fail "refused runs: exit $status, expected 1"
grep -q 'no report' <<<"$out" || fail "refused runs: no 'no report' line"

if [ "$fails" -ne 0 ]; then echo "$fails failures"; exit 1; fi
echo "all passed"
