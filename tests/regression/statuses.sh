#!/usr/bin/env bash
# What a status promises (docs/RESULT_FORMAT.md, "status"), on tasks made here: a base
# inside a box is `infeasible` with a proved `base-in-obstacle` reason for every target;
# a one-joint arm asked for a point off its circle ends by its own budget in well under
# a second: `exhausted` (not `timeout`: no clock was involved), with an unproved reason;
# both exit 3 and `verify` agrees. (A stop by a signal is a `timeout`:
# Pipeline.ASearchStoppedBeforeAnyDesignIsATimeout.) A generated arm one actuator short
# of its task, in the default `report` mode, still gets its best partial design: verified,
# reaching some targets, a reason for every other.
set -u
bin=$1
. "$(dirname "$0")/lib.sh"
cat > "$tmp/base-in-box.yaml" <<'YAML'
format: 1
name: base-in-box
catalog: hebi-x
robot: {dof: {min: 2, max: 3}}
link_length: {min: 0.1, max: 0.4}
targets:
  - {position: [0.4, 0.1, 0.3]}
  - {position: [0.3, -0.2, 0.3]}
obstacles:
  - {type: box, center: [0, 0, 0.05], size: [0.3, 0.3, 0.3]}
YAML
cat > "$tmp/off-circle.yaml" <<'YAML'
format: 1
name: one-joint-off-circle
catalog: hebi-x
robot: {modules: [X5-9, link, end-effector]}
link_length: {min: 0.2, max: 0.3}
targets:
  - {position: [0.15, 0.15, 0.25]}
YAML
check() {  # TASK EXPECTED_STATUS REASON PROVED
  "$bin" synth "$tmp/$1.yaml" -o "$tmp/$1" --quiet >/dev/null 2>"$tmp/$1.err"; rc=$?
  [ "$rc" = 3 ] && ok || bad "$1: synth exited $rc: $(cat "$tmp/$1.err")"
  "$bin" verify "$tmp/$1.yaml" "$tmp/$1" >/dev/null 2>&1; rc=$?
  [ "$rc" = 3 ] && ok || bad "$1: verify exited $rc"
  python3 - "$tmp/$1/result.json" "$2" "$3" "$4" <<'PY' && ok || bad "$1 (above)"
import json, sys
r = json.load(open(sys.argv[1]))
status, reason, proved = sys.argv[2], sys.argv[3], sys.argv[4] == "true"
problems = []
if r["status"] != status: problems.append(f"status {r['status']}, expected {status}")
if r["time_limited"] or r["cancelled"]: problems.append("stopped by a clock or a signal")
for u in r["unreached"]:
    if u["reason"] != reason or u["proved"] != proved: problems.append(f"reason {u}")
if len(r["unreached"]) != len(r["unreached_targets"]) or not r["unreached"]: problems.append("a target without a reason")
if problems: print("\n".join(problems))
sys.exit(1 if problems else 0)
PY
}
check base-in-box infeasible base-in-obstacle true
check off-circle exhausted not-found false

"$bin" gen-tasks --catalog hebi-x --dof 4 --points 6 --count 1 --seed 12 -o "$tmp/gen" >/dev/null
short="$tmp/short.yaml"
python3 - "$tmp"/gen/*.yaml "$short" <<'PY'
import re, sys
s = open(sys.argv[1]).read()
m = re.search(r"modules: \[(.*?)\]", s)
mods = [x.strip() for x in m.group(1).split(",")]
last = max(i for i, x in enumerate(mods) if x.startswith("X"))  # the last actuator and its link go
open(sys.argv[2], "w").write(s.replace(m.group(0), "modules: [" + ", ".join(mods[:last] + [mods[-1]]) + "]"))
PY
"$bin" synth "$short" -o "$tmp/short" --quiet --threads 1 >/dev/null 2>&1; rc=$?
"$bin" verify "$short" "$tmp/short" >/dev/null 2>&1; vrc=$?
python3 - "$tmp/short/result.json" <<'PY' && [ "$rc" = 3 ] && [ "$vrc" = 3 ] && ok || bad "one actuator short: synth $rc, verify $vrc (above)"
import json, sys
r = json.load(open(sys.argv[1]))
problems = []
if r["status"] != "partial": problems.append(f"status {r['status']}")
reached = {t["target"] for d in r["designs"] for t in d["targets"]}
if not reached: problems.append("no design reaches a target")
if sorted(set(range(6)) - reached) != sorted(u["target"] for u in r["unreached"]):
    problems.append(f"reasons for {[u['target'] for u in r['unreached']]}, reached {sorted(reached)}")
if problems: print("\n".join(problems))
sys.exit(1 if problems else 0)
PY
finish statuses
