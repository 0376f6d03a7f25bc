#!/usr/bin/env bash
# The shipped examples of the discrete design search, end to end: Romiti et al.'s
# peg-in-hole (romiti-peg-in-hole.yaml: no 3-joint arm, a 4-joint one on the base grid)
# and a generated alphabet task with brackets on a base grid (hebi-alphabet-grid.yaml:
# no more joints than the arm that made it). Each is solved, `modsynth verify` accepts
# its files, its design stands on one of the task's grid placements, and every level
# below the design's is searched and ends without a design; a torque-limited MuJoCo arm
# follows its motion (tests/external/mujoco_track.py, with the Python PY that has MuJoCo).
#   shipped_searches.sh MODSYNTH TASKS PY
set -u
bin=$1; tasks=$2; py=$3
. "$(dirname "$0")/lib.sh"
for spec in "romiti-peg-in-hole 4 4" "hebi-alphabet-grid 1 4"; do
  read -r t lowest most <<< "$spec"
  "$bin" synth "$tasks/$t.yaml" -o "$tmp/$t" --quiet --time-limit 1200 --plan-time 1200 --threads 2 \
    >/dev/null 2>"$tmp/$t.err"; rc=$?
  "$bin" verify "$tasks/$t.yaml" "$tmp/$t" >/dev/null 2>&1; vrc=$?
  python3 - "$tmp/$t/result.json" "$lowest" "$most" <<'PY' && [ "$rc" = 0 ] && [ "$vrc" = 0 ] && ok \
    || bad "$t: synth $rc, verify $vrc: $(cat "$tmp/$t.err") (above)"
import json, sys
r = json.load(open(sys.argv[1]))
lowest, most = int(sys.argv[2]), int(sys.argv[3])
problems = []
d = r["designs"][0] if r["designs"] else None
if r["status"] != "solved" or d is None: problems.append(f"status {r['status']}")
else:
    if not lowest <= d["dof"] <= most: problems.append(f"{d['dof']} joints, expected {lowest}..{most}")
    if not d.get("base_placement", "").startswith("grid "): problems.append(f"placement {d.get('base_placement')}")
    levels = r["searches"][0]["levels"]
    below = [l for l in levels if l["dof"] < d["dof"]]
    if any(l["outcome"] == "solved" for l in below): problems.append("a level below the design's solved")
    if [l["dof"] for l in levels] != list(range(levels[0]["dof"], d["dof"] + 1)):
        problems.append(f"levels searched {[l['dof'] for l in levels]}")
if problems: print("\n".join(problems))
sys.exit(1 if problems else 0)
PY
  if "$py" -c "import mujoco" 2>/dev/null; then
    "$py" "$(dirname "$0")/../external/mujoco_track.py" "$tasks/$t.yaml" "$tmp/$t" >"$tmp/$t.mj" 2>&1 && ok \
      || bad "$t: MuJoCo does not follow the motion: $(tail -3 "$tmp/$t.mj")"
  else
    bad "$t: no MuJoCo in $py: run scripts/setup --tests"
  fi
done
finish shipped_searches
