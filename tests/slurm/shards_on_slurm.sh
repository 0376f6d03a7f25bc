#!/usr/bin/env bash
# One search over shards on a real Slurm (tests/slurm/slurm_cluster.sh): a ranked task
# as a 2-element job array and its merge job (scripts/slurm/submit-shards); the merged
# folder equals a local `modsynth synth` of the task (times and thread count aside).
#   shards_on_slurm.sh MODSYNTH SOURCE_DIR
set -u
bin=$1; src=$2
name=shards_on_slurm
. "$(dirname "$0")/cluster_lib.sh"

task="$src/data/tasks/hebi-ranked-designs.yaml"
job=$("$src/scripts/slurm/submit-shards" "$task" "$tmp/out" --shards 2 --time-limit 600 --wait --modsynth "$bin")
[ -n "$job" ] && ok || bad "sbatch gave no job id"
for i in 0 1; do [ -f "$tmp/out.parts/part-$i/rounds.bin" ] && ok || bad "no part $i"; done
[ -f "$tmp/out/result.json" ] && ok || bad "the merge wrote no result: $(cat "$tmp"/out.parts/merge-*.out 2>/dev/null | head -3)"
"$bin" synth "$task" -o "$tmp/local" --threads 1 --quiet >/dev/null 2>&1
python3 "$src/tests/regression/same_result.py" "$tmp/local" "$tmp/out" > "$tmp/diff.txt" && ok \
  || bad "the merged result differs from a local synth: $(head -3 "$tmp/diff.txt")"
"$bin" verify "$task" "$tmp/out" >/dev/null 2>&1 && ok || bad "verify of the merged folder"

echo "shards_on_slurm: $passed passed, $fail failed"
[ "$fail" = 0 ]
