#!/usr/bin/env bash
# The merge of one task's shards (scripts/slurm/submit-shards runs it after the array):
# every PARTS/part-I into OUTDIR, as `modsynth synth` would have written it.
#   sbatch modsynth-merge.sbatch MODSYNTH PARTS OUTDIR N
#SBATCH --job-name=modsynth-merge
#SBATCH --output=merge-%j.out
set -eu
modsynth=$1; parts=$2; out=$3; n=$4
args=()
for ((i = 0; i < n; i++)); do args+=("$parts/part-$i"); done
exec "$modsynth" merge "${args[@]}" -o "$out" --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet
