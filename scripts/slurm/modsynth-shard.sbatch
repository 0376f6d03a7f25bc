#!/usr/bin/env bash
# One shard of one task's search, as one element of a Slurm job array
# (scripts/slurm/submit-shards makes the array): PARTS/part-I for `modsynth merge`.
#   sbatch --array=0-N-1 modsynth-shard.sbatch MODSYNTH TASK PARTS [synth options]
#SBATCH --job-name=modsynth-shard
#SBATCH --output=shard-%A_%a.out
set -eu
modsynth=$1; task=$2; parts=$3; shift 3
i=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
exec "$modsynth" synth "$task" --shard "$i/$SLURM_ARRAY_TASK_COUNT" -o "$parts/part-$i" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet "$@"
