#!/bin/bash
# A campaign over a Slurm job array: the array's k-th task (k = 0 .. N-1, whatever the task ids:
# --array=5-7 or --array=1-9:4 count from their SLURM_ARRAY_TASK_MIN in SLURM_ARRAY_TASK_STEP)
# runs `pmvs campaign --shard k/N` into OUT_PREFIX/shard-k (run ids with id % N == k), then one
# job merges them. Example:
#
#   jid=$(sbatch --parsable --array=0-15 scripts/campaign.sbatch scenarios/campaigns/convergence_domain.yaml runs/cd)
#   sbatch --dependency=afterok:$jid --wrap "build/pmvs campaign-merge runs/cd/shard-* --out runs/cd/merged"
#
# Each task uses --jobs $SLURM_CPUS_PER_TASK worker processes (one llvmpipe thread each). A task
# that was preempted or timed out continues where it stopped when requeued (--resume), so
# --requeue is safe. Shards are deterministic: the same campaign file gives the same runs on any
# machine, so the merge equals a single-process campaign row for row (wall times aside);
# scripts/test-slurm checks that on a real cluster. The binary is $PMVS, else build/pmvs in the
# submit folder, else pmvs on PATH (an installed one).
#SBATCH --job-name=pmvs-campaign
#SBATCH --cpus-per-task=8
#SBATCH --mem-per-cpu=1G
#SBATCH --time=04:00:00
#SBATCH --requeue
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

CAMPAIGN=${1:?usage: sbatch --array=0-N scripts/campaign.sbatch CAMPAIGN.yaml OUT_PREFIX [--set ...]}
PREFIX=${2:?usage: sbatch --array=0-N scripts/campaign.sbatch CAMPAIGN.yaml OUT_PREFIX [--set ...]}
shift 2
if [ -z "${PMVS:-}" ]; then
  if [ -x build/pmvs ]; then PMVS=build/pmvs; else PMVS=pmvs; fi
fi
: "${SLURM_ARRAY_TASK_ID:?run this as a job array (sbatch --array=0-N)}"
: "${SLURM_ARRAY_TASK_COUNT:?run this as a job array (sbatch --array=0-N)}"
min=${SLURM_ARRAY_TASK_MIN:-0}
max=${SLURM_ARRAY_TASK_MAX:-$((min + SLURM_ARRAY_TASK_COUNT - 1))}
step=${SLURM_ARRAY_TASK_STEP:-1}
count=$SLURM_ARRAY_TASK_COUNT
# Shards must be 0 .. count-1, one per task: the ids must be min, min+step, ..., max.
if [ "$step" -lt 1 ] || [ $(((max - min) % step)) -ne 0 ] || [ $(((max - min) / step + 1)) -ne "$count" ] ||
   [ $(((SLURM_ARRAY_TASK_ID - min) % step)) -ne 0 ]; then
  echo "campaign.sbatch: task ids $min-$max:$step with $count tasks are not evenly spaced; use --array=A-B or A-B:S" >&2
  exit 2
fi
shard=$(((SLURM_ARRAY_TASK_ID - min) / step))
OUT="$PREFIX/shard-$shard"

exec "$PMVS" campaign "$CAMPAIGN" --out "$OUT" \
  --shard "$shard/$count" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume --no-plot "$@"
