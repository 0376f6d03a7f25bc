#!/usr/bin/env bash
# The genetic search over sub-assemblies end to end (data/tasks/peg-in-hole-big-alphabet.yaml:
# HEBI's whole X-series alphabet in any order, brackets, 18 base placements; 62,208
# candidates with 3 joints): synth solves it and verify accepts the files; result.json
# says its levels were searched by genes and how few candidates were built; the design
# keeps to the alphabet; two runs and 1 or 2 threads give the same files; the same task
# with one actuator type, small enough to race, is raced as before; and asking for the
# race on the whole alphabet is bad input naming the key.
set -u
bin=$1; tasks=$2
. "$(dirname "$0")/lib.sh"
strip_time() { grep -v 'time_s"' "$1"; }
task="$tasks/peg-in-hole-big-alphabet.yaml"
flags=(--quiet --time-limit 1200 --plan-time 1200)

"$bin" synth "$task" -o "$tmp/a" "${flags[@]}" --threads 2 >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 0 ] && ok || bad "synth exited $rc: $(cat "$tmp/err")"
"$bin" verify "$task" "$tmp/a" >/dev/null 2>&1 && ok || bad "verify rejected the result"
python3 - "$tmp/a/result.json" <<'PY' && ok || bad "result.json (above)"
import json, sys
r = json.load(open(sys.argv[1]))
levels = r["searches"][0]["levels"]
assert all(l["search"] == "genetic" for l in levels), levels
assert r["candidates_tried"] < 2000, r["candidates_tried"]  # of 62,208 (3 joints) and more
alphabet = {"X5-1", "X5-4", "X5-9", "X8-3", "X8-9", "X8-16", "link", "X5LightLeft", "X5LightRight",
            "X5HeavyLeftInside", "end-effector"}
d = r["designs"][0]
assert set(d["modules"]) <= alphabet, d["modules"]
assert d["modules"].count("link") <= 5, d["modules"]  # the stock
PY
"$bin" synth "$task" -o "$tmp/b" "${flags[@]}" --threads 2 >/dev/null 2>&1
"$bin" synth "$task" -o "$tmp/c" "${flags[@]}" --threads 1 >/dev/null 2>&1
diff <(strip_time "$tmp/a/result.json") <(strip_time "$tmp/b/result.json") >/dev/null && ok \
  || bad "result.json differs between two identical runs"
cmp -s "$tmp/a/design_1.urdf" "$tmp/b/design_1.urdf" && ok || bad "URDF differs between runs"
diff <(strip_time "$tmp/a/result.json" | grep -v '"threads"') <(strip_time "$tmp/c/result.json" | grep -v '"threads"') \
  >/dev/null && ok || bad "1 thread and 2 threads disagree"

# One actuator type in the strongest-first order: 1 * 4^2 * 18 = 288 candidates with 3
# joints, raced as before.
sed -e 's/  order: any/  order: strongest-first/' -e 's/alphabet: \[X5-1, X5-4, X5-9, X8-3, X8-9, X8-16,/alphabet: [X8-9,/' \
  "$task" > "$tmp/small.yaml"
grep -q 'alphabet: \[X8-9, link' "$tmp/small.yaml" && ok || bad "the task's alphabet line changed: update this script"
sed -i 's/^  dof: {min: 3, max: 5}/  dof: {min: 3, max: 3}/' "$tmp/small.yaml"
"$bin" synth "$tmp/small.yaml" -o "$tmp/small" "${flags[@]}" >/dev/null 2>&1
grep -q '"search": "race"' "$tmp/small/result.json" && ! grep -q '"search": "genetic"' "$tmp/small/result.json" \
  && ok || bad "a level of 288 candidates was not raced"

# A target 5 m away is proved out of reach without listing a level: the genetic
# search's bound holds for every candidate.
python3 - "$task" "$tmp/far.yaml" <<'PY'
import sys
text = open(sys.argv[1]).read()
last = "  - {position: [0.53, 0.06, 0.12], tip_axis: [1, 0, 0]}\n"
assert last in text, "the task's last target changed: update this script"
open(sys.argv[2], "w").write(text.replace(last, last + "  - {position: [5.0, 0.0, 0.2]}\n"))
PY
"$bin" synth "$tmp/far.yaml" -o "$tmp/far" "${flags[@]}" >/dev/null 2>&1; rc=$?
[ "$rc" = 3 ] && ok || bad "a task with a target 5 m away exited $rc, expected 3"
python3 - "$tmp/far/result.json" <<'PY' && ok || bad "the far target's reason (above)"
import json, sys
r = json.load(open(sys.argv[1]))
far = [u for u in r["unreached"] if u["target"] == 8]
assert far and far[0]["reason"] == "beyond-reach" and far[0]["proved"], r["unreached"]
assert r["designs"] and len(r["designs"][0]["targets"]) >= 8, "the other eight targets were not searched"
PY

# The race asked for on a level too large to build: bad input at the key, nothing written.
sed 's/^solver: {seeds: 8, rng_seed: 1}/solver: {seeds: 8, rng_seed: 1, search: race}/' "$task" > "$tmp/race.yaml"
"$bin" synth "$tmp/race.yaml" -o "$tmp/race" --quiet >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 1 ] && ok || bad "race on 62,208 candidates exited $rc"
[ ! -e "$tmp/race" ] && ok || bad "race on 62,208 candidates wrote its folder"
grep -q "race.yaml:[0-9]*:[0-9]*: solver.search: race: more than 20000 candidates with 3 joints" "$tmp/err" && ok \
  || bad "message: $(cat "$tmp/err")"

finish genetic_search
