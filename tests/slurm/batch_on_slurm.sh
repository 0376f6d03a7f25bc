#!/usr/bin/env bash
# modsynth batch on a real Slurm (tests/slurm/slurm_cluster.sh): 12 tasks over a 4-shard
# job array; one shard is cancelled mid-run (scancel); the array is submitted again with
# --resume. Then every task has exactly one complete result folder, summary.jsonl has no
# duplicate and no missing task, each result.json equals a local `modsynth synth` of the
# same task (times aside), and the collector merges the lines.
#   batch_on_slurm.sh MODSYNTH SOURCE_DIR
set -u
bin=$1; src=$2
name=batch_on_slurm
. "$(dirname "$0")/cluster_lib.sh"

# Eleven short tasks (0.05-0.4 s each) and, sixth in the list, one of about a second:
# shard 1 runs tasks 1, 5 and 9, and the cancel below must land while task 5 runs,
# which short tasks alone left to the scheduler's latency on a busy machine.
"$bin" gen-tasks --dof 3 --points 5 --count 11 --seed 70 -o "$tmp/tasks" >/dev/null
"$bin" gen-tasks --dof 4 --points 40 --count 1 --seed 90 -o "$tmp/tasks" >/dev/null
(cd "$tmp" && ls tasks/gen-3dof-*.yaml | head -5 && echo tasks/gen-4dof-40pt-s90.yaml &&
  ls tasks/gen-3dof-*.yaml | tail -n +6) > "$tmp/list.txt"
mapfile -t names < <(sed 's|^tasks/||; s|\.yaml$||' "$tmp/list.txt")
out="$tmp/out"

job=$("$src/scripts/slurm/submit" "$tmp/list.txt" "$out" --shards 4 --time-limit 30 --modsynth "$bin")
[ -n "$job" ] && ok || bad "sbatch gave no job id"
# Shard 1 takes tasks 1, 5 and 9: cancel it once task 1 is done, while task 5 runs.
for _ in $(seq 1 600); do
  grep -q "\"task\":\"${names[1]}\"" "$out/summary.jsonl" 2>/dev/null && break
  sleep 0.1
done
scancel "${job}_1"
for _ in $(seq 1 600); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && ok || bad "the first array did not end"
lines_before=$(wc -l < "$out/summary.jsonl")
[ "$lines_before" -lt 12 ] && ok || bad "the cancel came too late to test anything ($lines_before lines)"

"$src/scripts/slurm/submit" "$tmp/list.txt" "$out" --shards 4 --time-limit 30 --resume --wait --modsynth "$bin" \
  >/dev/null || bad "the resumed array failed"

# Exactly one complete folder per task, nothing half-written beside them.
for n in "${names[@]}"; do
  python3 -c "import json,sys; r=json.load(open('$out/$n/result.json')); sys.exit(1 if r['cancelled'] else 0)" \
    && ok || bad "$n: no complete result folder"
done
leftover=$(find "$out" -maxdepth 1 -name '.*tmp-*' | wc -l)
[ "$leftover" = 0 ] && ok || bad "$leftover staging folders left in OUTROOT"
python3 - "$out/summary.jsonl" "${names[@]}" <<'PY' && ok || bad "summary.jsonl has duplicate or missing tasks"
import json, sys
lines = [json.loads(l)["task"] for l in open(sys.argv[1])]
sys.exit(0 if sorted(lines) == sorted(sys.argv[2:]) else 1)
PY
# Each result equals a local synth of the same task with the same thread count.
strip() { grep -v 'time_s"' "$1"; }
for n in "${names[@]}"; do
  "$bin" synth "$tmp/tasks/$n.yaml" -o "$tmp/local/$n" --threads 1 --time-limit 30 --quiet >/dev/null 2>&1
  diff <(strip "$out/$n/result.json") <(strip "$tmp/local/$n/result.json") >/dev/null && ok \
    || bad "$n: the batch result differs from a local synth"
done
"$src/scripts/slurm/collect" "$out" --list "$tmp/list.txt" | grep -q "^12 tasks" && ok || bad "collect"
[ -s "$out/summary.csv" ] && [ -s "$out/summary.md" ] && ok || bad "collect wrote no table"

echo "batch_on_slurm: $passed passed, $fail failed"
[ "$fail" = 0 ]
