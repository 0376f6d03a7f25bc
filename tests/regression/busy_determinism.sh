#!/usr/bin/env bash
# Budgets count work, not seconds: the same task, rng_seed and threads give
# byte-identical result.json (timing fields aside) and URDF on an idle machine and
# beside three busy loops, and every other file alike (tests/regression/same_result.py).
# campos-fig8-refine plans, refines with a via point and plans again, so every budget of
# the pipeline is on the path; the CoBRA sample PTP_1 writes a CoBRA solution too.
set -u
bin=$1; tasks=$2
fail=0; passed=0
tmp=$(mktemp -d)
loops=()
cleanup() { for p in "${loops[@]}"; do kill "$p" 2>/dev/null; done; rm -rf "$tmp"; }
trap cleanup EXIT
strip_time() { grep -v 'time_s"' "$1"; }  # time_s, seeding_time_s, nlp_time_s, planning_time_s

for file in "$tasks/campos-fig8-refine.yaml" "$tasks/hebi-wearable.yaml" "$tasks/../cobra/simple/PTP_1.json"; do
  t=$(basename "$file"); t=${t%.*}
  "$bin" synth "$file" -o "$tmp/$t.idle" --quiet --time-limit 1200 --plan-time 1200 --threads 2 >/dev/null 2>&1
  for i in 1 2 3; do sh -c 'while :; do :; done' & loops+=($!); done
  "$bin" synth "$file" -o "$tmp/$t.busy" --quiet --time-limit 1200 --plan-time 1200 --threads 2 >/dev/null 2>&1
  for p in "${loops[@]}"; do kill "$p" 2>/dev/null; done; loops=()
  if diff <(strip_time "$tmp/$t.idle/result.json") <(strip_time "$tmp/$t.busy/result.json") >"$tmp/diff"; then
    passed=$((passed + 1))
  else
    echo "FAIL: $t: result.json differs between an idle and a busy machine:"; head -20 "$tmp/diff"; fail=$((fail + 1))
  fi
  if cmp -s "$tmp/$t.idle/design_1.urdf" "$tmp/$t.busy/design_1.urdf"; then passed=$((passed + 1)); else
    echo "FAIL: $t: URDF differs between an idle and a busy machine"; fail=$((fail + 1)); fi
  if python3 "$(dirname "$0")/same_result.py" "$tmp/$t.idle" "$tmp/$t.busy" >"$tmp/same"; then passed=$((passed + 1)); else
    echo "FAIL: $t: the folders differ between an idle and a busy machine:"; cat "$tmp/same"; fail=$((fail + 1)); fi
  grep -q '"time_limited": false' "$tmp/$t.busy/result.json" && passed=$((passed + 1)) \
    || { echo "FAIL: $t: the busy run was time-limited, so it proves nothing"; fail=$((fail + 1)); }
done
echo "busy_determinism: $passed passed, $fail failed"
[ "$fail" = 0 ]
