#!/usr/bin/env bash
# Load limits end to end (data/tasks/hebi-load-limits.yaml: an X5-4 carries at most
# 0.32 kg): synth solves it; read back without modsynth, each X5-4's load (the URDF's
# masses of every link after its joint) is within the limit and is what result.json's
# `loads` says; the same task without the limit is solved with an X5-4 carrying more (so
# the limit shaped the answer); verify refuses the folder under a limit a gram lower; a
# search whose every sequence is too heavy ends with a proved reason per target; and a
# fixed arm that no link length makes light enough is refused at the key.
set -u
bin=$1; tasks=$2
. "$(dirname "$0")/lib.sh"
task="$tasks/hebi-load-limits.yaml"
flags=(--quiet --time-limit 1200 --plan-time 1200)

"$bin" synth "$task" -o "$tmp/lim" "${flags[@]}" >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 0 ] && ok || bad "synth exited $rc: $(cat "$tmp/err")"
grep -v 'max_carried_mass' "$task" > "$tmp/free.yaml"
"$bin" synth "$tmp/free.yaml" -o "$tmp/free" "${flags[@]}" >/dev/null 2>&1; rc=$?
[ "$rc" = 0 ] && ok || bad "synth without the limit exited $rc"

python3 - "$tmp/lim" "$tmp/free" <<'PY' && ok || bad "the loads do not hold (above)"
import json, sys
import xml.etree.ElementTree as ET

def x54_loads(folder):
    """kg each X5-4 carries: the URDF's masses after its joint (the task has no payload)."""
    d = json.load(open(f"{folder}/result.json"))["designs"][0]
    root = ET.parse(f"{folder}/{d['urdf']}").getroot()
    mass = {l.get("name"): float(l.find("inertial/mass").get("value")) if l.find("inertial") is not None else 0.0
            for l in root.iter("link")}
    child = {j.find("parent").get("link"): (j.find("child").get("link"), j.get("type")) for j in root.iter("joint")}
    # the chain's links in order, and the index of each revolute joint's child
    order, link, after_joint = ["base_link"], "base_link", []
    while link in child:
        link, kind = child[link]
        if kind in ("revolute", "continuous"):
            after_joint.append(len(order))
        order.append(link)
    actuators = [m for m in d["modules"] if m.startswith("X")]
    loads = {}
    for k, m in enumerate(actuators):
        if m == "X5-4":
            module = [i for i, n in enumerate(d["modules"]) if n.startswith("X")][k] + 1
            loads[module] = sum(mass[l] for l in order[after_joint[k]:])
    return d, loads

problems = []
d, loads = x54_loads(sys.argv[1])
written = {l["module"]: l for l in d.get("loads", [])}
if not loads:
    problems.append("the design has no X5-4")
for module, kg in loads.items():
    if kg > 0.32:
        problems.append(f"module {module} carries {kg} kg > 0.32")
    if module not in written or abs(written[module]["carried_kg"] - kg) > 1e-5:
        problems.append(f"module {module}: result.json says {written.get(module)}, the URDF {kg}")
_, free = x54_loads(sys.argv[2])
if not any(kg > 0.32 for kg in free.values()):
    problems.append(f"without the limit no X5-4 carries more than 0.32 kg: {free}")
if problems:
    print("\n".join(problems))
sys.exit(1 if problems else 0)
PY

"$bin" verify "$task" "$tmp/lim" >/dev/null 2>&1 && ok || bad "verify rejected the result"
carried=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['designs'][0]['loads'][0]['carried_kg'])" "$tmp/lim/result.json")
lower=$(python3 -c "print(round($carried - 0.001, 6))")
sed "s/X5-4: 0.32}/X5-4: $lower}/" "$task" > "$tmp/lower.yaml"
"$bin" verify "$tmp/lower.yaml" "$tmp/lim" >"$tmp/out" 2>&1; rc=$?
[ "$rc" = 3 ] && grep -q "OVER ITS LIMIT" "$tmp/out" && grep -q "FAILED: a module carries more than its limit" "$tmp/out" \
  && ok || bad "verify under a lower limit: rc $rc, $(cat "$tmp/out")"

sed "s/max_carried_mass: {X5-4: 0.32}/max_carried_mass: {X5-4: 0.1, X5-9: 0.1, X8-9: 0.1}/" "$task" > "$tmp/heavy.yaml"
"$bin" synth "$tmp/heavy.yaml" -o "$tmp/heavy" "${flags[@]}" >/dev/null 2>&1; rc=$?
[ "$rc" = 3 ] && ok || bad "a task without a light enough sequence exited $rc"
python3 - "$tmp/heavy/result.json" <<'PY' && ok || bad "no proved reason for every target"
import json, sys
r = json.load(open(sys.argv[1]))
u = r["unreached"]
sys.exit(0 if len(u) == 3 and all(x["reason"] == "no-candidate" and x["proved"] for x in u) else 1)
PY

printf 'format: 1\ncatalog: hebi-x\nlink_length: {min: 0.1, max: 0.3}\nrobot:\n  modules: [X5-9, link, X5-4, link, end-effector]\n  max_carried_mass: {X5-9: 0.6}\ntargets:\n  - position: [0.3, 0, 0.2]\n' > "$tmp/fixed.yaml"
"$bin" synth "$tmp/fixed.yaml" -o "$tmp/fixed" --quiet >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 1 ] && [ ! -e "$tmp/fixed" ] && grep -q "fixed.yaml:6:21: robot.max_carried_mass: module 1 (X5-9) carries at least 0.863 kg" "$tmp/err" \
  && ok || bad "a fixed arm too heavy for its limit: rc $rc, $(cat "$tmp/err")"
finish load_limits
