#!/usr/bin/env bash
# Tasks that cannot be solved whole, through the CLI: Campos et al.'s Fig. 5-7
# situations (max-subtask, multi-design, the infeasible set on its own), generated tasks
# with known truth, a reason for every unreached target, every claimed target verified
# from the files, the table-top base, and a skipped candidate named on stderr.
set -u
bin=$1; tasks=$2
. "$(dirname "$0")/lib.sh"

# expect TASK_FILE NAME EXIT PYTHON_CHECK: synth, the exit status, then a check of result.json
# (`r`); every target a design lists must verify from the files (verify prints "ok").
# A generous --time-limit: the answers come from counted work; the wall clock only stops a
# run, and a busy CI machine must not turn a found design into "stopped".
expect() {
  local file=$1 name=$2 want=$3 check=$4
  "$bin" synth "$file" -o "$tmp/$name" --quiet --time-limit 1200 --plan-time 1200 >/dev/null 2>"$tmp/$name.err"; local rc=$?
  [ "$rc" = "$want" ] && ok || bad "$name: exit $rc, expected $want: $(head -c 300 "$tmp/$name.err")"
  python3 - "$tmp/$name/result.json" <<PY && ok || bad "$name: $check"
import json, sys
r = json.load(open(sys.argv[1]))
reached = sorted(t["target"] for d in r["designs"] for t in d["targets"])
reasons = {u["target"]: u for u in r["unreached"]}
assert sorted(reasons) == r["unreached_targets"], "a reason for every unreached target"
assert all(u["reason"] and u["detail"] for u in r["unreached"])
assert $check, (reached, [(d["dof"], [t["target"] for t in d["targets"]]) for d in r["designs"]], r["unreached"])
PY
  "$bin" verify "$file" "$tmp/$name" >"$tmp/$name.verify" 2>&1
  grep -q "FAILED\|COLLIDES" "$tmp/$name.verify" && bad "$name: a claimed target or trajectory did not verify" || ok
}

# Campos Fig. 5: n_f = 5 with 3 modules; target 3 conflicts with the others. The best
# partial design of the full search reaches 0, 2 and 3; 1, 4 and 5 conflict with that
# set but with none of its targets alone: exchanging each in turn finds the 5.
expect "$tasks/campos-fig5-subtask.yaml" fig5 3 \
  'r["status"] == "partial" and reached == [0, 1, 2, 4, 5] and r["designs"][0]["dof"] == 3 and reasons[3]["reason"] == "conflict"'
# Fig. 6: two designs cover it (exit 3: no single design reaches every target).
expect "$tasks/campos-fig6-cover.yaml" fig6 3 \
  'len(r["designs"]) == 2 and reached == list(range(6)) and r["cover_complete"] and not r["unreached"]'
# Fig. 7: n_f = 5 with 3 modules; Fig. 7b: its infeasible set takes 4.
expect "$tasks/campos-fig7-subtask.yaml" fig7 3 'reached == [0, 2, 3, 5, 7] and r["designs"][0]["dof"] == 3'
# With rng_seed 3 the best partial design of the full search reaches 0, 1 and 3, and no
# other target joins them; 2 conflicts with 1 alone: only exchanging 1 for 2 (then
# growing again) finds the 5. Growing alone ended with 0, 1, 3.
sed 's/rng_seed: [0-9]*/rng_seed: 3/' "$tasks/campos-fig7-subtask.yaml" >"$tmp/fig7-seed3.yaml"
expect "$tmp/fig7-seed3.yaml" fig7_exchange 3 'reached == [0, 2, 3, 5, 7] and r["designs"][0]["dof"] == 3'
expect "$tasks/campos-fig7b-infeasible-set.yaml" fig7b 0 'r["status"] == "solved" and r["designs"][0]["dof"] == 4'

# Generated tasks with known truth: the feasible set and the proved reasons.
"$bin" gen-tasks --dof 3 --points 5 --spheres 1 --radius 0.2 --infeasible 2 --count 1 --seed 3 -o "$tmp/gen" >/dev/null
g="$tmp/gen/gen-3dof-5pt-1sph-r0.2-2inf-s3"
expect "$g.yaml" generated 3 "reached == json.load(open('$g.truth.json'))['feasible'] and all(reasons[i['target']]['reason'] == i['why'] and reasons[i['target']]['proved'] for i in json.load(open('$g.truth.json'))['infeasible'])"
# Its 3 feasible targets: the first design that reaches them cannot move between two of
# them; the search plans another (the level's `unplannable` counts the first).
"$bin" gen-tasks --dof 3 --points 3 --spheres 2 --radius 0.15 --infeasible 2 --count 1 --seed 1010 -o "$tmp/gen" >/dev/null
g="$tmp/gen/gen-3dof-3pt-2sph-r0.15-2inf-s1010"
expect "$g.yaml" unplannable_first 3 "reached == json.load(open('$g.truth.json'))['feasible'] and any(l['unplannable'] for s in r['searches'] for l in s['levels']) and r['designs'][0]['trajectory_ok']"
"$bin" gen-tasks --dof 2 --points 3 --two-region --count 1 --seed 1 -o "$tmp/gen" >/dev/null
expect "$tmp/gen/gen-2dof-3pt-2region-s1.yaml" two_region 3 'len(r["designs"]) == 2 and r["cover_complete"]'

# The default (report): the rest is still designed, the far target named.
printf 'format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\nlink_length: {min: 0, max: 0.5}\ntargets:\n  - position: [0.3, 0.1, 0.2]\n  - position: [0.2, 0.3, 0.1]\n  - position: [2.1, 0.3, 0.1]\n  - position: [-0.3, -0.3, 0.2]\nobstacles:\n  - {type: sphere, center: [-0.3, -0.3, 0.2], radius: 0.05}\n' > "$tmp/far.yaml"
expect "$tmp/far.yaml" report 3 \
  'reached == [0, 1] and reasons[2]["reason"] == "beyond-reach" and reasons[3]["reason"] == "in-obstacle" and all(u["proved"] for u in r["unreached"]) and r["status"] == "partial"'
# Nothing reachable, and proved: infeasible (not timeout).
printf 'format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 2}}\nlink_length: {min: 0, max: 0.5}\ntargets:\n  - position: [3, 0, 0]\n' > "$tmp/none.yaml"
expect "$tmp/none.yaml" none 3 'r["status"] == "infeasible" and not r["designs"]'

# A HEBI arm on a table: the ground at the base's height does not rule it out.
sed 's/^obstacles:/obstacles:\n  - {type: ground, z: 0.0}/' "$tasks/hebi-wearable.yaml" > "$tmp/table.yaml"
expect "$tmp/table.yaml" table 0 'r["status"] == "solved"'

# A base inside an obstacle: the candidate is given up, and stderr says why.
printf 'format: 1\ncatalog: hebi-x\nrobot: {modules: [X5-9, link, X5-4, link, end-effector]}\ntargets:\n  - position: [0.3, 0.1, 0.1]\nobstacles:\n  - {type: sphere, center: [0, 0, 0.015], radius: 0.03}\n' > "$tmp/buried.yaml"
"$bin" synth "$tmp/buried.yaml" -o "$tmp/buried" >/dev/null 2>"$tmp/buried.err"
grep -q "skipped X5-9 link X5-4 link end-effector: module 1 (X5-9) is .* too close to obstacle 0" "$tmp/buried.err" && ok \
  || bad "skipped candidate not named: $(cat "$tmp/buried.err")"
python3 -c "
import json, sys
r = json.load(open('$tmp/buried/result.json'))
k = r['searches'][0]['skipped'][0]
sys.exit(0 if k['part'] == 'module 1 (X5-9)' and k['obstacle'] == 0 and k['shortfall'] > 0 else 1)" && ok || bad "skipped candidate not in result.json"

finish infeasible_tasks
