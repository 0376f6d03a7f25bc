#!/usr/bin/env bash
# Joint position limits end to end (data/tasks/dh-joint-limits.yaml, every joint in
# [-1.5, 1.5]): synth solves it; read back without modsynth, the URDF gives each joint
# those limits and every target's angles and every row of both CSVs lie inside them;
# the same task without limits is solved with angles outside them (so the limits are
# what shaped the answer); and verify refuses a result moved a whole turn outside the
# limits (the same poses, so only the limit check can see it).
set -u
bin=$1; tasks=$2
. "$(dirname "$0")/lib.sh"
task="$tasks/dh-joint-limits.yaml"
flags=(--quiet --time-limit 1200 --plan-time 1200)

"$bin" synth "$task" -o "$tmp/lim" "${flags[@]}" >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 0 ] && ok || bad "synth exited $rc: $(cat "$tmp/err")"
grep -v 'joint_limits' "$task" > "$tmp/free.yaml"
"$bin" synth "$tmp/free.yaml" -o "$tmp/free" "${flags[@]}" >/dev/null 2>&1; rc=$?
[ "$rc" = 0 ] && ok || bad "synth without limits exited $rc"

python3 - "$tmp/lim" "$tmp/free" <<'PY' && ok || bad "the files do not keep the limits (above)"
import csv, json, math, sys
import xml.etree.ElementTree as ET
lim, free = sys.argv[1], sys.argv[2]
problems = []
r = json.load(open(f"{lim}/result.json"))
d = r["designs"][0]
for j in ET.parse(f"{lim}/{d['urdf']}").getroot().iter("joint"):
    if j.get("type") == "revolute":
        l = j.find("limit")
        if (float(l.get("lower")), float(l.get("upper"))) != (-1.5, 1.5):
            problems.append(f"{j.get('name')}: URDF limits {l.get('lower')} {l.get('upper')}")
angles = [q for t in d["targets"] for q in t["q"]]
for name in (d["trajectory"], d["motion"]["file"]):
    rows = list(csv.DictReader(open(f"{lim}/{name}")))
    angles += [float(v) for row in rows for k, v in row.items() if k.startswith("joint_") and k[6:].isdigit()]
    if not rows: problems.append(f"{name}: no rows")
outside = [a for a in angles if not -1.5 <= a <= 1.5]
if outside: problems.append(f"{len(outside)} angles outside [-1.5, 1.5], e.g. {outside[0]}")
f = json.load(open(f"{free}/result.json"))["designs"][0]
widest = max(abs(math.remainder(q, 2 * math.pi)) for t in f["targets"] for q in t["q"])
if not widest > 1.5: problems.append(f"without limits every angle is within 1.5 rad ({widest}): the limits bind nothing")
if not d["dof"] > f["dof"]: problems.append(f"{d['dof']} joints with limits, {f['dof']} without")
if problems: print("\n".join(problems))
sys.exit(1 if problems else 0)
PY
"$bin" verify "$task" "$tmp/lim" >/dev/null 2>&1 && ok || bad "verify rejected the result"

# A whole turn added to joint 1: at a target (result.json), then along the trajectory.
cp -r "$tmp/lim" "$tmp/turned"
python3 - "$tmp/turned/result.json" <<'PY'
import json, math, sys
r = json.load(open(sys.argv[1]))
r["designs"][0]["targets"][0]["q"][0] += 2 * math.pi
json.dump(r, open(sys.argv[1], "w"), indent=2)
PY
"$bin" verify "$task" "$tmp/turned" > "$tmp/out" 2>&1; rc=$?
[ "$rc" = 3 ] && grep -q "FAILED: a joint [0-9.]* rad outside its limits" "$tmp/out" && ok \
  || bad "verify of a target a turn outside the limits exited $rc: $(cat "$tmp/out")"
rm -rf "$tmp/turned"; cp -r "$tmp/lim" "$tmp/turned"
python3 - "$tmp/turned/design_1_trajectory.csv" <<'PY'
import math, sys
lines = open(sys.argv[1]).read().splitlines()
cells = lines[len(lines) // 2].split(",")
cells[1] = repr(float(cells[1]) + 2 * math.pi)
lines[len(lines) // 2] = ",".join(cells)
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
PY
"$bin" verify "$task" "$tmp/turned" > "$tmp/out" 2>&1; rc=$?
[ "$rc" = 3 ] && grep -q "A JOINT LEAVES ITS LIMITS" "$tmp/out" && ok \
  || bad "verify of a trajectory row a turn outside the limits exited $rc: $(cat "$tmp/out")"

finish joint_limits
