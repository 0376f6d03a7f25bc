#!/usr/bin/env bash
# Joint elimination and warm starts through the CLI: the shipped Fig. 9 task goes from
# 4 HEBI joints to 2, every accepted stage verified and the result verified from its
# files; a warm start from a hebi-wearable result solves the task with its base moved.
set -u
bin=$1; tasks=$2
. "$(dirname "$0")/lib.sh"

# move_first_target SRC DST: SRC with the x of its first `position:` moved by 5 mm (a
# target in generated tasks; the base in hebi-wearable, which gives one).
move_first_target() {
  python3 - "$1" "$2" <<'PY'
import re, sys
s = open(sys.argv[1]).read()
s = re.sub(r"position: \[([-0-9.e]+)", lambda m: "position: [%.9g" % (float(m.group(1)) + 0.005), s, count=1)
open(sys.argv[2], "w").write(s)
PY
}

"$bin" synth "$tasks/whitman-fig9-eliminate.yaml" -o "$tmp/fig9" --quiet --time-limit 1200 --plan-time 1200 >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 0 ] && ok || bad "fig9: synth exited $rc: $(head -c 300 "$tmp/err")"
python3 - "$tmp/fig9/result.json" <<'PY' && ok || bad "fig9: the elimination stages"
import json, sys
r = json.load(open(sys.argv[1]))
stages = r["elimination"]
accepted = [s for s in stages if s["verified"]]
assert r["designs"][0]["dof"] == 2, (r["designs"][0]["dof"], stages)
# Depth first: a verified 4 -> 3 stage, then a verified 3 -> 2 stage from its arm.
two = [s for s in accepted if s["joints_after"] == 2]
assert two and two[0]["modules_after"] == r["designs"][0]["modules"], stages
assert any(s["joints_after"] == 3 and s["modules_after"] == two[0]["modules_before"] for s in accepted), stages
assert all(len(s["merged"]) == 2 and s["joints_after"] == s["joints_before"] - 1 for s in stages)
PY
"$bin" verify "$tasks/whitman-fig9-eliminate.yaml" "$tmp/fig9" >/dev/null 2>&1 && ok || bad "fig9: verify rejected it"

"$bin" synth "$tasks/hebi-wearable.yaml" -o "$tmp/wear" --quiet --time-limit 1200 --plan-time 1200 >/dev/null 2>&1
move_first_target "$tasks/hebi-wearable.yaml" "$tmp/moved.yaml"
"$bin" synth "$tmp/moved.yaml" -o "$tmp/warm" --quiet --time-limit 1200 --plan-time 1200 --warm-start "$tmp/wear" >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 0 ] && ok || bad "warm: synth exited $rc: $(head -c 300 "$tmp/err")"
python3 -c "
import json, sys
r = json.load(open('$tmp/warm/result.json'))
assert r['warm_start']['used'] and r['designs'][0]['dof'] == 3, r.get('warm_start')
" && ok || bad "warm: the warm start was not used"
"$bin" verify "$tmp/moved.yaml" "$tmp/warm" >/dev/null 2>&1 && ok || bad "warm: verify rejected it"

# Generated pairs as in bench/ELIMINATION.md (one target moved 5 mm). s702: the earlier
# design has a twist on its bound, and the seeding stage must move the other variables
# along it, so the seed itself solves. s700: the earlier result is a 3-joint arm (its
# task forced to 3) for targets 2 joints reach, and the quick elimination after the
# warm start must find the 2 joints a cold search finds.
for case in "4 5 702 seed" "2 3 700 joints"; do
  set -- $case
  task=$("$bin" gen-tasks --dof "$1" --points "$2" --count 1 --seed "$3" -o "$tmp")
  moved=${task%.yaml}-moved.yaml
  move_first_target "$task" "$moved"
  [ "$4" = joints ] && sed -i -E '0,/dof: \{min: [0-9]+/s//dof: {min: 3/' "$task"
  "$bin" synth "$task" -o "$tmp/orig_$3" --quiet --time-limit 1200 --plan-time 1200 >/dev/null 2>&1
  "$bin" synth "$moved" -o "$tmp/cold_$3" --quiet --time-limit 1200 --plan-time 1200 >/dev/null 2>&1
  "$bin" synth "$moved" -o "$tmp/warm_$3" --quiet --time-limit 1200 --plan-time 1200 --warm-start "$tmp/orig_$3" >/dev/null 2>&1
  python3 - "$tmp/cold_$3/result.json" "$tmp/warm_$3/result.json" "$4" <<'PY' && ok || bad "warm start s$3 ($4)"
import json, sys
cold, warm = (json.load(open(f)) for f in sys.argv[1:3])
assert warm["status"] == "solved" and warm["designs"][0]["dof"] == cold["designs"][0]["dof"], (cold["designs"][0]["dof"], warm["designs"][0]["dof"])
if sys.argv[3] == "seed":
    assert warm["warm_start"]["detail"].endswith("solved from the seed"), warm["warm_start"]
else:
    assert warm["designs"][0]["dof"] == 2 and any(s["verified"] for s in warm["elimination"]), warm["elimination"]
PY
  "$bin" verify "$moved" "$tmp/warm_$3" >/dev/null 2>&1 && ok || bad "warm start s$3: verify rejected it"
done

# A warm start from a design on a base grid: it keeps its placement, and says so.
"$bin" gen-tasks --catalog hebi-x --alphabet --base-grid --dof 3 --points 3 --count 1 --seed 4 -o "$tmp/grid" >/dev/null
grid=$(ls "$tmp"/grid/*.yaml)
"$bin" synth "$grid" -o "$tmp/grid_a" --quiet --time-limit 1200 --plan-time 1200 >/dev/null 2>&1
"$bin" synth "$grid" -o "$tmp/grid_b" --quiet --time-limit 1200 --plan-time 1200 --warm-start "$tmp/grid_a" >/dev/null 2>&1
python3 - "$tmp/grid_a/result.json" "$tmp/grid_b/result.json" <<'PY' && ok || bad "warm start on a base grid (above)"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
pa, pb = a["designs"][0].get("base_placement", ""), b["designs"][0].get("base_placement", "")
problems = []
if not pa.startswith("grid "): problems.append(f"the first run's placement {pa!r}")
if pb != pa: problems.append(f"the warm start's placement {pb!r}, the earlier {pa!r}")
if not (b.get("warm_start") or {}).get("used"): problems.append(f"the seed was not used: {b.get('warm_start')}")
if problems: print("\n".join(problems))
sys.exit(1 if problems else 0)
PY

finish elimination_tasks
