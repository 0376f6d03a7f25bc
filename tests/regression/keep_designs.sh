#!/usr/bin/env bash
# solver.keep (lexicographic ranking): on a HEBI search with four 3-joint candidates,
# keep 3 writes three designs of different module sequences, each verified, ranked by
# the NLP's objective with design 1 the best; the design keep 1 takes (the first found)
# is among them with the same objective (the same search streams) or, left out, worse
# than each of them, so keep 3's best is at least as good; the status is solved; and a
# 2-joint level that fails is not kept.
# solver.rank: effort orders them by their motion's effort instead.
set -u
bin=$1; tasks=$2
. "$(dirname "$0")/lib.sh"
cat > "$tmp/keep.yaml" <<'YAML'
format: 1
name: keep-three
catalog: hebi-x
robot:
  dof: {min: 2, max: 3}
  alphabet: [X5-4, X5-9, link, end-effector]
link_length: {min: 0.05, max: 0.4}
targets:
  - position: [0.35, 0.1, 0.25]
  - position: [0.3, -0.15, 0.2]
  - position: [0.25, 0.05, 0.35]
obstacles:
  - {type: ground, z: -0.01}
solver: {seeds: 8, rng_seed: 1, keep: 3}
YAML
sed 's/keep: 3/keep: 1/' "$tmp/keep.yaml" > "$tmp/first.yaml"
flags=(--quiet --time-limit 1200 --plan-time 1200 --threads 2)
"$bin" synth "$tmp/keep.yaml" -o "$tmp/keep" "${flags[@]}" >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 0 ] && ok || bad "keep 3: synth exited $rc: $(cat "$tmp/err")"
"$bin" synth "$tmp/first.yaml" -o "$tmp/first" "${flags[@]}" >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" = 0 ] && ok || bad "keep 1: synth exited $rc: $(cat "$tmp/err")"
"$bin" verify "$tmp/keep.yaml" "$tmp/keep" >/dev/null 2>&1 && ok || bad "verify rejected the three designs"

python3 - "$tmp/keep/result.json" "$tmp/first/result.json" <<'PY' && ok || bad "ranking (above)"
import json, sys
keep, first = (json.load(open(f)) for f in sys.argv[1:3])
problems = []
d = keep["designs"]
if keep["status"] != "solved": problems.append(f"status {keep['status']}")
if len(d) != 3: problems.append(f"{len(d)} designs, expected 3")
if len({tuple(x["modules"]) for x in d}) != len(d): problems.append("two designs with the same modules")
if any(x["dof"] != 3 for x in d): problems.append("a design without 3 joints")
if any(not x["trajectory_ok"] or len(x["targets"]) != 3 for x in d): problems.append("a design not verified whole")
objectives = [x["objective"] for x in d]
if objectives != sorted(objectives): problems.append(f"not ranked by objective: {objectives}")
f = first["designs"]
if len(f) != 1: problems.append(f"keep 1 wrote {len(f)} designs")
else:
    same = [x for x in d if x["modules"] == f[0]["modules"]]
    if same and abs(same[0]["objective"] - f[0]["objective"]) > 1e-9 * max(1.0, abs(f[0]["objective"])):
        problems.append("keep 1's design is among keep 3's with another objective")
    if not same and objectives and f[0]["objective"] < objectives[-1]:
        problems.append("keep 1's design was left out of keep 3's but beats one kept")
    if objectives and objectives[0] > f[0]["objective"]: problems.append("keep 3's best is worse than keep 1's")
if problems: print("\n".join(problems))
sys.exit(1 if problems else 0)
PY

# solver.rank: effort ranks the same designs (the same candidates on the same streams) by
# the effort of their motion as the written files give it: non-decreasing from design 1,
# design 1 no worse than any design the objective ranking kept, and keep 1 takes it too.
sed 's/keep: 3}/keep: 3, rank: effort}/' "$tmp/keep.yaml" > "$tmp/effort.yaml"
sed 's/keep: 3}/keep: 1, rank: effort}/' "$tmp/keep.yaml" > "$tmp/effort1.yaml"
"$bin" synth "$tmp/effort.yaml" -o "$tmp/effort" "${flags[@]}" >/dev/null 2>&1; rc=$?
"$bin" synth "$tmp/effort1.yaml" -o "$tmp/effort1" "${flags[@]}" >/dev/null 2>&1; rc1=$?
[ "$rc" = 0 ] && [ "$rc1" = 0 ] && ok || bad "rank: effort exited $rc (keep 3) and $rc1 (keep 1)"
"$bin" verify "$tmp/effort.yaml" "$tmp/effort" >/dev/null 2>&1 && ok || bad "verify rejected the effort-ranked designs"
python3 - "$tmp/effort/result.json" "$tmp/effort1/result.json" "$tmp/keep/result.json" <<'PY' && ok || bad "effort ranking (above)"
import json, sys
effort, effort1, keep = (json.load(open(f)) for f in sys.argv[1:4])
problems = []
d = effort["designs"]
e = [x["motion"]["effort"] for x in d]
if len(d) != 3 or effort["status"] != "solved": problems.append(f"{len(d)} designs, status {effort['status']}")
if e != sorted(e): problems.append(f"not ranked by effort: {e}")
if any(x["motion"]["effort"] <= 0 for x in d): problems.append(f"an effort of zero: {e}")
if e and any(e[0] > x["motion"]["effort"] * (1 + 1e-6) for x in keep["designs"]):
    problems.append(f"design 1's effort {e[0]} is above one the objective ranking kept")
by_modules = {tuple(x["modules"]): x["objective"] for x in d}
for x in keep["designs"]:
    o = by_modules.get(tuple(x["modules"]))
    if o is not None and abs(o - x["objective"]) > 1e-9 * max(1.0, abs(o)):
        problems.append(f"{x['modules']}: another design than the objective ranking's")
f = effort1["designs"]
if len(f) != 1 or f[0]["modules"] != d[0]["modules"] or abs(f[0]["motion"]["effort"] - e[0]) > 1e-9:
    problems.append("keep 1 with rank: effort did not take the least-effort design")
if problems: print("\n".join(problems))
sys.exit(1 if problems else 0)
PY

# A target beyond every arm's reach is proved unreachable before the search: the rest is
# ranked as before, and the status is partial (no design reaches that target).
sed 's/^  - position: \[0.25, 0.05, 0.35\]/&\n  - position: [3.0, 0.0, 0.0]/' "$tmp/keep.yaml" > "$tmp/far.yaml"
"$bin" synth "$tmp/far.yaml" -o "$tmp/far" "${flags[@]}" >/dev/null 2>&1; rc=$?
python3 - "$tmp/far/result.json" "$tmp/keep/result.json" <<'PY' && [ "$rc" = 3 ] && ok || bad "beyond reach with keep 3: exit $rc (above)"
import json, sys
far, keep = (json.load(open(f)) for f in sys.argv[1:3])
problems = []
if far["status"] != "partial": problems.append(f"status {far['status']}")
if [u["reason"] for u in far["unreached"]] != ["beyond-reach"]: problems.append(f"unreached {far['unreached']}")
if [d["objective"] for d in far["designs"]] != [d["objective"] for d in keep["designs"]]:
    problems.append("the designs of the reachable targets differ from the task without the far one")
if problems: print("\n".join(problems))
sys.exit(1 if problems else 0)
PY

# The shipped ranked example, with its progress lines (plain, once a second, since stderr
# is a file): once a design reaches every target the line counts the designs found, not
# a residual of 0, and the count never falls.
"$bin" synth "$tasks/hebi-ranked-designs.yaml" -o "$tmp/ranked" --time-limit 1200 --plan-time 1200 --threads 2 \
  >/dev/null 2>"$tmp/ranked.err"; rc=$?
"$bin" verify "$tasks/hebi-ranked-designs.yaml" "$tmp/ranked" >/dev/null 2>&1; vrc=$?
python3 - "$tmp/ranked/result.json" "$tmp/ranked.err" <<'PY' && [ "$rc" = 0 ] && [ "$vrc" = 0 ] && ok \
  || bad "hebi-ranked-designs: synth $rc, verify $vrc (above)"
import json, re, sys
r = json.load(open(sys.argv[1]))
lines = [l for l in open(sys.argv[2]).read().splitlines() if l.startswith("dof ")]
problems = []
if r["status"] != "solved" or len(r["designs"]) != 4: problems.append(f"status {r['status']}, {len(r['designs'])} designs")
if not lines: problems.append("no progress line")
if any(re.search(r"best residual 0 ", l) for l in lines): problems.append("a line says best residual 0")
counts = [int(m.group(1)) for l in lines for m in [re.search(r"designs found (\d+)", l)] if m]
if counts != sorted(counts): problems.append(f"designs found fell: {counts}")
# A run of over 2 s has a line after its first design (the 3-joint level's first
# candidate solves; the level runs on to rank them all).
if r["time_s"] > 2.0 and not counts: problems.append("no line counts the designs found")
if problems: print("\n".join(problems))
sys.exit(1 if problems else 0)
PY

finish keep_designs
