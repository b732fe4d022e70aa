#!/bin/bash
# One study as a Slurm job array: array task K of N runs shard K/N on its node's cores.
#   sbatch --array=1-8 scripts/escort-experiment.sbatch config/experiments/intruder_avoidance.yaml results/intruder_avoidance
# When every task is done (on a file system the nodes share):
#   escort-experiment summarize results/intruder_avoidance/shard-*-of-8 --out results/intruder_avoidance
#   escort-experiment plot results/intruder_avoidance
# A task that is preempted or times out keeps its finished rows: requeue it (or sbatch again) to resume.
#SBATCH --job-name=escort-experiment
#SBATCH --cpus-per-task=8
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --output=escort-experiment-%A_%a.log
set -euo pipefail
SPEC=${1:?usage: sbatch --array=1-N escort-experiment.sbatch SPEC.yaml OUT_DIR}
OUT=${2:?usage: sbatch --array=1-N escort-experiment.sbatch SPEC.yaml OUT_DIR}
: "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=1-N}"
N=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
K=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))  # --array=0-7 works as well as 1-8
EXP=${ESCORT_EXPERIMENT:-escort-experiment}                   # or build/bin/escort-experiment
# exec: Slurm's SIGTERM reaches escort-experiment, which writes its summary and stops cleanly.
exec "$EXP" run "$SPEC" --shard "$K/$N" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$OUT/shard-$K-of-$N"
