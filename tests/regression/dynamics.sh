#!/usr/bin/env bash
# Motions that hold their torque limits under inverse dynamics, end to end: the shipped
# hebi-weak-base (a 4 N m base turning two X8-16 and 2 kg about a vertical axis: gravity
# asks nothing of it, inertia does) is solved with a motion whose torque binds at its
# limit and stays within it, read back without modsynth from the motion file's rows
# (a finite-difference check that the rows move at their stated accelerations); with
# planning.torque_limit: peak the motion is faster and the URDF's effort is the peak
# torque. A loaded X5-9 whose straight path swings its payload through the horizontal
# (over its continuous torque there, though not at the targets) is partial both with
# `--planner none` (the motion's reason names the joint and the torque) and with the
# planner (the segment's reason says torque), and `verify` agrees with synth each time.
set -u
bin=$1; tasks=$2
. "$(dirname "$0")/lib.sh"
flags=(--quiet --time-limit 600)
status() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['status'])" "$1/result.json"; }

"$bin" synth "$tasks/hebi-weak-base.yaml" -o "$tmp/weak" "${flags[@]}" >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 0 ] && ok || bad "hebi-weak-base: synth exited $rc: $(cat "$tmp/err")"
"$bin" verify "$tasks/hebi-weak-base.yaml" "$tmp/weak" >/dev/null; rc=$?
[ "$rc" = 0 ] && ok || bad "hebi-weak-base: verify exited $rc"
{ cat "$tasks/hebi-weak-base.yaml"; echo "planning: {torque_limit: peak}"; } > "$tmp/peak.yaml"
"$bin" synth "$tmp/peak.yaml" -o "$tmp/peak" "${flags[@]}" >/dev/null 2>&1; rc=$?
[ "$rc" = 0 ] && ok || bad "with peak torque: synth exited $rc"
python3 - "$tmp/weak" "$tmp/peak" <<'PY' && ok || bad "the weak base's motions (above)"
import csv, json, sys
problems = []
def motion(folder):
    d = json.load(open(f"{folder}/result.json"))["designs"][0]
    rows = list(csv.DictReader(open(f"{folder}/{d['motion']['file']}")))
    return d, rows
d, rows = motion(sys.argv[1])
m = d["motion"]
if not (0.95 < m["max_torque_ratio"] <= 1.0):
    problems.append(f"worst torque ratio {m['max_torque_ratio']}, expected binding and within its limit")
if m["max_torque_joint"] != 1:
    problems.append(f"the worst torque is at joint {m['max_torque_joint']}, expected the base")
if d["trajectory_reason"] is not None:
    problems.append(f"a reason on a verified trajectory: {d['trajectory_reason']}")
# Each row's acceleration holds to the next row: positions and velocities follow.
names = d["joint_names"]
for a, b in zip(rows, rows[1:]):
    h = float(b["t"]) - float(a["t"])
    for j in names:
        q0, v0, acc = float(a[j]), float(a[j + "_vel"]), float(a[j + "_acc"])
        if abs(q0 + v0 * h + 0.5 * acc * h * h - float(b[j])) > 1e-6 or abs(v0 + acc * h - float(b[j + "_vel"])) > 1e-4:
            problems.append(f"row at t = {a['t']}: {j} does not move at its acceleration")
            break
    if len(problems) > 3:
        break
p, _ = motion(sys.argv[2])
if not p["motion"]["duration_s"] < m["duration_s"]:
    problems.append(f"peak torque: {p['motion']['duration_s']} s, not faster than {m['duration_s']} s")
if 'effort="7"' not in open(f"{sys.argv[2]}/{p['urdf']}").read():
    problems.append("peak torque: the URDF's effort of the X5-4 is not its peak torque (7 N m)")
if problems: print("\n".join(problems))
sys.exit(1 if problems else 0)
PY

cat > "$tmp/swing.yaml" <<'YAML'
format: 1
name: loaded-swing
catalog: hebi-x
robot: {modules: [X5-9, link, end-effector]}
link_length: {min: 0.4, max: 0.4}
base: {position: [0, 0, 1], rpy_deg: [90, 0, 0]}
targets:
  - {position: [0, -0.10105, 1.4]}
  - {position: [0, -0.10105, 0.6]}
payload: 2.3
YAML
for planner in none rrtconnect; do
  "$bin" synth "$tmp/swing.yaml" -o "$tmp/swing-$planner" --planner "$planner" "${flags[@]}" >"$tmp/out" 2>&1; rc=$?
  [ "$rc" = 3 ] && ok || bad "loaded swing, planner $planner: synth exited $rc, expected 3"
  [ "$(status "$tmp/swing-$planner")" = partial ] && ok || bad "loaded swing, planner $planner: not partial"
  "$bin" verify "$tmp/swing.yaml" "$tmp/swing-$planner" >"$tmp/verify" 2>&1; rc=$?
  [ "$rc" = 3 ] && ok || bad "loaded swing, planner $planner: verify exited $rc, synth 3"
  grep -q "torque" "$tmp/verify" && ok || bad "loaded swing, planner $planner: verify names no torque: $(tail -2 "$tmp/verify")"
done
python3 - "$tmp/swing-none" "$tmp/swing-rrtconnect" <<'PY' && ok || bad "the loaded swing's reasons (above)"
import json, sys
problems = []
none = json.load(open(f"{sys.argv[1]}/result.json"))["designs"][0]
if "joint_1 needs" not in (none["trajectory_reason"] or "") or none["motion"]["max_torque_ratio"] <= 1.0:
    problems.append(f"--planner none: reason {none['trajectory_reason']!r}, torque {none['motion']['max_torque_ratio']}")
if len(none["targets"]) != 2:
    problems.append("--planner none: the targets themselves are within torque and should be reached")
planned = json.load(open(f"{sys.argv[2]}/result.json"))["designs"][0]
seg = planned["segments"][0]
if seg["status"] != "failed" or not seg.get("reason", "").startswith("torque"):
    problems.append(f"planner: segment {seg}")
if problems: print("\n".join(problems))
sys.exit(1 if problems else 0)
PY
finish dynamics
