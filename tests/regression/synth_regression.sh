#!/usr/bin/env bash
# End to end through the CLI: synth solves the fast shipped tasks, verify accepts what
# it wrote, the same task + rng_seed + threads give byte-identical result.json (time
# aside) and URDF, 1 and 2 threads agree, and bad input writes nothing.
set -u
bin=$1; tasks=$2
. "$(dirname "$0")/lib.sh"
strip_time() { grep -v 'time_s"' "$1"; }  # time_s, seeding_time_s, nlp_time_s

for t in campos-dh-3pt hebi-wearable; do
  "$bin" synth "$tasks/$t.yaml" -o "$tmp/$t.a" --quiet --time-limit 1200 --plan-time 1200 --threads 2 >/dev/null 2>"$tmp/err"; rc=$?
  [ "$rc" = 0 ] && ok || bad "$t: synth exited $rc: $(cat "$tmp/err")"
  for f in result.json design_1.urdf design_1_trajectory.csv design_1.svg; do
    [ -s "$tmp/$t.a/$f" ] && ok || bad "$t: $f missing"
  done
  "$bin" verify "$tasks/$t.yaml" "$tmp/$t.a" >/dev/null 2>&1 && ok || bad "$t: verify rejected the result"
  "$bin" synth "$tasks/$t.yaml" -o "$tmp/$t.b" --quiet --time-limit 1200 --plan-time 1200 --threads 2 >/dev/null 2>&1
  "$bin" synth "$tasks/$t.yaml" -o "$tmp/$t.c" --quiet --time-limit 1200 --plan-time 1200 --threads 1 >/dev/null 2>&1
  diff <(strip_time "$tmp/$t.a/result.json") <(strip_time "$tmp/$t.b/result.json") >/dev/null && ok \
    || bad "$t: result.json differs between two identical runs"
  cmp -s "$tmp/$t.a/design_1.urdf" "$tmp/$t.b/design_1.urdf" && ok || bad "$t: URDF differs between runs"
  diff <(strip_time "$tmp/$t.a/result.json" | grep -v '"threads"') \
       <(strip_time "$tmp/$t.c/result.json" | grep -v '"threads"') >/dev/null && ok \
    || bad "$t: 1 thread and 2 threads disagree"
done

# A 2-DoF task must be solved with 2 joints (bounded synthesis from dof.min).
grep -q '"dof": 2' "$tmp/campos-dh-3pt.a/result.json" && ok || bad "campos-dh-3pt not solved with 2 joints"

# A smaller clearance is never harder: at 0.01 m an actuator's housing and the link tube
# bolted to it (2 cm apart along the centre line) are not a self-collision row that no
# pose can satisfy (every start failed there before).
sed 's/^clearance: .*/clearance: 0.01/' "$tasks/hebi-wearable.yaml" > "$tmp/tight.yaml"
"$bin" synth "$tmp/tight.yaml" -o "$tmp/tight" --quiet --time-limit 1200 --plan-time 1200 >/dev/null 2>&1; rc=$?
[ "$rc" = 0 ] && ok || bad "hebi-wearable at clearance 0.01 exited $rc"

# Bad input: exit 1, one line, nothing written.
printf 'format: 1\ncatalog: dh\nrobot: {dof: {min: 2, max: 3}}\ntargets: []\n' > "$tmp/bad.yaml"
"$bin" synth "$tmp/bad.yaml" -o "$tmp/bad_out" --quiet >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 1 ] && ok || bad "bad task exited $rc"
[ ! -e "$tmp/bad_out" ] && ok || bad "bad task created the output directory"
grep -q "bad.yaml:4:10: targets: expected at least one target" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"

# A target out of reach: exit 3 with a result that says which targets are unreached.
printf 'format: 1\ncatalog: dh\nrobot: {modules: [dh-module, dh-module]}\nlink_length: {min: 0, max: 0.3}\ntargets:\n  - position: [0.2, 0.1, 0.1]\n  - position: [3.0, 0.0, 0.0]\nsolver: {seeds: 4, time_limit: 3}\n' > "$tmp/far.yaml"
"$bin" synth "$tmp/far.yaml" -o "$tmp/far" --quiet >/dev/null 2>&1; rc=$?
[ "$rc" = 3 ] && ok || bad "unreachable task exited $rc, expected 3"
grep -q '"unreached_targets": \[' "$tmp/far/result.json" && grep -A2 '"unreached_targets"' "$tmp/far/result.json" | grep -q 1 \
  && ok || bad "unreached target 1 not reported"
"$bin" verify "$tmp/far.yaml" "$tmp/far" >/dev/null 2>&1; rc=$?
[ "$rc" = 3 ] && ok || bad "verify of a partial result exited $rc, expected 3"

# --planner none: solved only when the NLP's waypoint path verifies. On each refine task
# synth and verify must agree; which design's waypoints pass between the spheres depends
# on the search, but at least one of the two must collide there (not solved, exit 3).
unsolved=0
for t in campos-fig8-refine campos-fig9-refine; do
  "$bin" synth "$tasks/$t.yaml" -o "$tmp/none_$t" --quiet --planner none >"$tmp/none_$t.out" 2>&1; rc=$?
  "$bin" verify "$tasks/$t.yaml" "$tmp/none_$t" >/dev/null 2>&1; vrc=$?
  [ "$rc" = "$vrc" ] && { [ "$rc" = 0 ] || [ "$rc" = 3 ]; } && ok || bad "--planner none on $t: synth exited $rc, verify $vrc"
  # The summary says the path was not planned (no segments in result.json).
  grep -q "rows, through the design's waypoints, not planned" "$tmp/none_$t.out" && ok \
    || bad "--planner none on $t: the summary does not say the path was not planned: $(grep trajectory "$tmp/none_$t.out")"
  [ "$rc" = 3 ] && unsolved=$((unsolved + 1))
done
[ "$unsolved" -ge 1 ] && ok || bad "--planner none: both refine tasks solved from the NLP's waypoints alone"

# An output folder holding someone else's files is refused before any work (exit 1).
mkdir -p "$tmp/mine" && echo keep > "$tmp/mine/notes.txt"
"$bin" synth "$tasks/campos-dh-3pt.yaml" -o "$tmp/mine" --quiet >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 1 ] && [ -f "$tmp/mine/notes.txt" ] && [ ! -e "$tmp/mine/result.json" ] && grep -q "notes.txt" "$tmp/err" \
  && ok || bad "foreign output folder: exit $rc: $(cat "$tmp/err")"

# verify on a malformed result.json is bad input (exit 1), naming the file.
mkdir -p "$tmp/broken" && echo '{"format": 1' > "$tmp/broken/result.json"
"$bin" verify "$tasks/campos-dh-3pt.yaml" "$tmp/broken" >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 1 ] && grep -q "broken/result.json" "$tmp/err" && ok || bad "malformed result.json: exit $rc: $(cat "$tmp/err")"

finish synth_regression
