#!/usr/bin/env bash
# One shard of a batch, as one element of a Slurm job array (scripts/slurm/submit makes
# the array). modsynth batch reads its shard from SLURM_ARRAY_TASK_ID and
# SLURM_ARRAY_TASK_COUNT; each task gets the CPUs of this element.
#   sbatch --array=0-N-1 [--time T] modsynth-array.sbatch MODSYNTH LIST OUTROOT [batch options]
#SBATCH --job-name=modsynth
#SBATCH --cpus-per-task=1
#SBATCH --output=modsynth-%A_%a.out
set -eu
modsynth=$1; list=$2; out=$3; shift 3
exec "$modsynth" batch --list "$list" -o "$out" --threads "${SLURM_CPUS_PER_TASK:-1}" "$@"
