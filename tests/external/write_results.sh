#!/usr/bin/env bash
# The results the independent clients read (tests/external/CMakeLists.txt): the shipped
# HEBI tasks, three generated HEBI tasks and a generated alphabet task on a base grid, a
# dh task, one with joint limits, one with load limits and the task with every obstacle
# type (a mesh among them), each solved into
# OUT/<name>, with OUT/tasks.txt listing "TASK_FILE OUTDIR" per line. Any run that does not exit 0 (solved) fails this, and so
# does a shipped HEBI task whose tool path is not under twice the tour of its targets.
set -u
bin=$1; tasks=$2; out=$3
rm -rf "$out"; mkdir -p "$out"
"$bin" gen-tasks --catalog hebi-x --dof 3 --points 3 --count 3 --seed 5 -o "$out/gen" >/dev/null || exit 1
# An alphabet search over brackets and a base grid: the design at its grid placement
# (off the origin, as the clients read it from the files).
"$bin" gen-tasks --catalog hebi-x --alphabet --brackets --base-grid --dof 3 --points 4 --count 1 --seed 4 \
  -o "$out/gen" >/dev/null || exit 1
fail=0
: > "$out/tasks.txt"
for t in "$tasks/hebi-wearable.yaml" "$tasks/hebi-square-4.yaml" "$tasks/hebi-ranked-designs.yaml" "$tasks/hebi-weak-base.yaml" "$tasks/peg-in-hole-big-alphabet.yaml" "$tasks/whitman-fig9-eliminate.yaml" \
         "$tasks/campos-dh-3pt.yaml" "$tasks/dh-joint-limits.yaml" "$tasks/hebi-load-limits.yaml" \
         "$tasks/mount-floor.yaml" "$tasks/mount-table.yaml" "$tasks/mount-wall.yaml" "$tasks/mount-ceiling.yaml" \
         "$tasks/obstacles-every-type.yaml" "$out"/gen/*.yaml; do
  name=$(basename "$t" .yaml)
  "$bin" synth "$t" -o "$out/$name" --quiet --time-limit 1200 >/dev/null 2>"$out/$name.err"; rc=$?
  if [ $rc != 0 ]; then echo "FAIL: $name: synth exit $rc: $(head -c 300 "$out/$name.err")"; fail=1; continue; fi
  echo "$t $out/$name" >> "$out/tasks.txt"
  # Path quality (issue: the shipped HEBI tasks' tool path under twice the target tour)
  # and the motion within its limits, from result.json.
  python3 - "$out/$name/result.json" "$name" <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1]))
bad = [f"design {d['id']}: path_length_ratio {d['path_length_ratio']}" for d in r["designs"]
       if sys.argv[2].startswith("hebi-") and not (d["path_length_ratio"] or 0) < 2]
bad += [f"design {d['id']}: motion limits not kept" for d in r["designs"] if not d["motion"]["limits_ok"]]
print(("FAIL: " + sys.argv[2] + ": " + "; ".join(bad)) if bad else "ok   " + sys.argv[2])
sys.exit(1 if bad else 0)
PY
done
exit $fail
