#!/usr/bin/env bash
# Campos et al.'s Fig. 8 and 9 situations: the first design's trajectory cannot be
# planned; synth refines the task with via points and ends solved, with a trajectory
# that `modsynth verify` accepts along its whole length; the refined rounds do not
# search the failed 2-joint level again, and it is still reported.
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
  # The refined rounds start at the first design's joints; the 2-joint level the first
  # round gave up is still reported, once, before the 3-joint level that solved.
  python3 - "$tmp/$t/result.json" <<'PY' && passed=$((passed + 1)) || { echo "FAIL: $t levels (above)"; fail=$((fail + 1)); }
import json, sys
r = json.load(open(sys.argv[1]))
levels = [(l["dof"], l["outcome"]) for s in r["searches"] for l in s["levels"]]
ok = [d for d, _ in levels] == [2, 3] and levels[0][1] == "given up on evidence" and levels[1][1] == "solved"
starts = sum(l["starts"] for s in r["searches"] for l in s["levels"])
ok = ok and r["seeds"]["started"] == starts and r["candidates_tried"] == 2
if not ok:
    print(levels, r["seeds"], starts)
sys.exit(0 if ok else 1)
PY
done
echo "refine_tasks: $passed passed, $fail failed"
[ "$fail" = 0 ]
