#!/usr/bin/env bash
# Campos et al.'s Fig. 8 and 9 situations: the first design's trajectory cannot be
# planned; synth refines the task with via points and ends solved, with a trajectory
# that `modsynth verify` accepts along its whole length.
set -u
bin=$1; tasks=$2
fail=0; passed=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for t in campos-fig8-refine campos-fig9-refine; do
  "$bin" synth "$tasks/$t.yaml" -o "$tmp/$t" --quiet --time-limit 1200 --plan-time 1200 >/dev/null 2>&1; rc=$?
  [ "$rc" = 0 ] && passed=$((passed + 1)) || { echo "FAIL: $t exited $rc"; fail=$((fail + 1)); }
  if grep -A1 '"via_points"' "$tmp/$t/result.json" | grep -q '\['; then
    python3 - "$tmp/$t/result.json" <<'PY' && passed=$((passed + 1)) || { echo "FAIL: $t added no via point"; fail=$((fail + 1)); }
import json, sys
r = json.load(open(sys.argv[1]))
sys.exit(0 if r["via_points"] and len(r["refinement"]) >= 2 and r["designs"][0]["trajectory_ok"] else 1)
PY
  else
    echo "FAIL: $t has no via_points"; fail=$((fail + 1))
  fi
  "$bin" verify "$tasks/$t.yaml" "$tmp/$t" >/dev/null 2>&1 && passed=$((passed + 1)) || { echo "FAIL: verify $t"; fail=$((fail + 1)); }
done
echo "refine_tasks: $passed passed, $fail failed"
[ "$fail" = 0 ]
