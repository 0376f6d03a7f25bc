#!/usr/bin/env bash
# CoBRA tasks (docs/COBRA.md): the shipped samples PTP_1 and PTP_3, PTP_1 with pauses,
# PTP_1 with returns (returnTo), and a task of every obstacle and tolerance kind are
# solved, verified from their files, and their CoBRA solutions sample the motion at the
# task's time step with a time for every goal (a return: its goal's whole state); Empty
# (no goal) is refused with one line. With Timor's python and checker (the external
# test), Timor itself finds every solution valid. (Timor's module sets: cobra_module_sets.sh.)
#   cobra_tasks.sh BIN COBRA_DIR [TIMOR_PYTHON COBRA_CHECK]
set -u
bin=$1; cobra=$2; py=${3:-}; checker=${4:-}
. "$(dirname "$0")/lib.sh"
if [ -n "$py" ] && [ ! -x "$py" ]; then echo "FAIL: Timor is not installed ($py): run scripts/setup --tests"; exit 1; fi

# PTP_1 with pauses before, between and after its goals, all in order.
mkdir -p "$tmp/pkg/pause"
python3 - "$cobra/simple/PTP_1.json" "$tmp/pkg/pause/PTP_1_pauses.json" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))
t["header"]["ID"] = "pause/PTP_1_pauses"
g = t["goals"]
t["goals"] = [{"ID": "p0", "type": "pause", "duration": 0.05}, g[0], {"ID": "p1", "type": "pause", "duration": 0.123},
              g[1], {"ID": "p2", "type": "pause", "duration": 0.02}]
t["constraints"].append({"type": "allGoalsFulfilledInOrder", "order": ["p0", "1", "p1", "2", "p2"]})
json.dump(t, open(sys.argv[2], "w"), indent=1)
PY

# PTP_1 and back to its first goal (returnTo), then back to the start.
mkdir -p "$tmp/pkg/ret"
python3 - "$cobra/simple/PTP_1.json" "$tmp/pkg/ret/PTP_1_return.json" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))
t["header"]["ID"] = "ret/PTP_1_return"
t["goals"] += [{"ID": "r", "type": "returnTo", "returnToGoal": "2"}, {"ID": "s", "type": "returnTo"}]
json.dump(t, open(sys.argv[2], "w"), indent=1)
PY

# Obstacles of every kind, every kind of tolerance, a pause, an order and a base region. The
# synths get a generous time limit: it only stops a run, and a loaded or instrumented
# machine (PTP_3 takes 36 s under the sanitizers) must give the same answer.
flags=(--quiet --time-limit 1200 --plan-time 1200)
every="$(dirname "$0")/../fuzz/corpus/cobra-every-kind.json"

for task in "$cobra/simple/PTP_1.json" "$cobra/simple/PTP_3.json" "$tmp/pkg/pause/PTP_1_pauses.json" \
            "$tmp/pkg/ret/PTP_1_return.json" "$every"; do
  t=$(basename "$task" .json) out="$tmp/$(basename "$task" .json)"
  id=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["header"]["ID"])' "$task")
  "$bin" check "$task" > "$tmp/$t.check" 2>&1 && grep -q "^cobra       task $id," "$tmp/$t.check" && ok \
    || bad "check $t: $(tail -2 "$tmp/$t.check")"
  "$bin" synth "$task" -o "$out" "${flags[@]}" > "$tmp/$t.log" 2>&1; rc=$?
  [ $rc = 0 ] && ok || bad "synth $t: exit $rc: $(grep -E 'status|NOT' "$tmp/$t.log")"
  "$bin" verify "$task" "$out" > /dev/null 2>&1 && ok || bad "verify $t"
  sol="$out/design_1.cobra.json"
  if python3 - "$task" "$sol" "$out/result.json" <<'PY'
import json, sys
task, sol, result = (json.load(open(p)) for p in sys.argv[1:])
traj = sol["trajectory"]
dt = task["header"]["timeStepSize"]
assert sol["taskID"] == task["header"]["ID"], sol["taskID"]
assert json.load(open(sys.argv[3]))["designs"][0]["cobra_solution"] == "design_1.cobra.json"
assert all(abs(t - i * dt) < 1e-9 for i, t in enumerate(traj["t"])), "samples not every timeStepSize"
assert len(traj["q"]) == len(traj["dq"]) == len(traj["ddq"]) == len(traj["t"])
assert sorted(traj["goal2time"]) == sorted(g["ID"] for g in task["goals"]), traj["goal2time"]
order = [c["order"] for c in task.get("constraints", []) if c["type"] == "allGoalsFulfilledInOrder"]
times = [traj["goal2time"][g] for g in (order[0] if order else [g["ID"] for g in task["goals"]])]
assert times == sorted(times), "goals out of order"
for g in task["goals"]:  # reach: at rest at the goal's sample; pause: still all along
    i = traj["t"].index(traj["goal2time"][g["ID"]])
    assert max(abs(v) for v in traj["dq"][i]) == 0.0, (g["ID"], traj["dq"][i])
    if g["type"] == "returnTo":  # the whole state of its goal (the start: sample 0)
        k = traj["t"].index(traj["goal2time"][g["returnToGoal"]]) if "returnToGoal" in g else 0
        assert all(traj[x][i] == traj[x][k] for x in ("q", "dq", "ddq")), (g["ID"], i, k)
    if g["type"] == "pause":
        held = [k for k, t in enumerate(traj["t"]) if traj["t"][i] - g["duration"] - dt < t <= traj["t"][i]]
        assert all(traj["q"][k] == traj["q"][i] and not any(traj["dq"][k]) and not any(traj["ddq"][k]) for k in held), g
PY
  then ok; else bad "$sol does not hold the motion as CoBRA asks"; fi
  if [ -n "$py" ]; then
    "$py" "$checker" "$task" "$sol" --urdf "$out/design_1.urdf" --quiet > "$tmp/$t.timor" 2>&1; rc=$?
    [ $rc = 0 ] && grep -q '"valid": true' "$tmp/$t.timor" && ok || bad "Timor on $t (exit $rc): $(cat "$tmp/$t.timor")"
  fi
done

# No goal: nothing to design for; one line naming the file and key, exit 1, no folder.
"$bin" synth "$cobra/simple/Empty.json" -o "$tmp/empty" > "$tmp/empty.out" 2> "$tmp/empty.err"; rc=$?
if [ $rc = 1 ] && [ "$(grep -c . "$tmp/empty.err")" = 1 ] && grep -q "Empty.json:[0-9]*:[0-9]*: goals: expected at least one goal" "$tmp/empty.err" \
   && [ ! -e "$tmp/empty" ]; then ok; else bad "Empty: exit $rc: $(cat "$tmp/empty.err")"; fi
# A CoBRA task's catalog by flag, and verify told which; a modsynth task refuses one.
"$bin" check "$cobra/simple/PTP_1.json" --catalog dh | grep -q "^catalog     dh " && ok || bad "check --catalog dh"
"$bin" synth "$cobra/simple/PTP_1.json" --catalog dh -o "$tmp/dh" "${flags[@]}" > /dev/null 2>&1 && ok || bad "synth --catalog dh"
"$bin" verify "$cobra/simple/PTP_1.json" "$tmp/dh" --catalog dh > /dev/null 2>&1 && ok || bad "verify --catalog dh"
"$bin" verify "$cobra/simple/PTP_1.json" "$tmp/dh" > /dev/null 2> "$tmp/dh.err"; rc=$?
[ $rc = 1 ] && grep -q "module 'dh-module' is not in catalog 'hebi-x': give verify the --catalog" "$tmp/dh.err" && ok \
  || bad "verify without synth's --catalog: exit $rc: $(cat "$tmp/dh.err")"
"$bin" check "$(dirname "$0")/../../data/tasks/campos-dh-3pt.yaml" --catalog dh > /dev/null 2> "$tmp/flag.err"; rc=$?
[ $rc = 1 ] && grep -q "names its own catalog" "$tmp/flag.err" && ok || bad "--catalog on a modsynth task: exit $rc"
finish cobra_tasks
