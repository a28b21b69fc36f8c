#!/bin/bash
# A campaign over a Slurm job array: task i of N runs `pmvs campaign --shard i/N` into its own
# folder (run ids with id % N == i), then one job merges them. Example:
#
#   jid=$(sbatch --parsable --array=0-15 scripts/campaign.sbatch scenarios/campaigns/convergence_domain.yaml runs/cd)
#   sbatch --dependency=afterok:$jid --wrap "build/pmvs campaign-merge runs/cd/shard-* --out runs/cd/merged"
#
# Each task uses --jobs $SLURM_CPUS_PER_TASK worker processes (one llvmpipe thread each). A task
# that was preempted or timed out continues where it stopped when requeued (--resume), so
# --requeue is safe. Shards are deterministic: the same campaign file gives the same runs on any
# machine, so the merge equals a single-process campaign row for row (wall times aside).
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
PMVS=${PMVS:-build/pmvs}
: "${SLURM_ARRAY_TASK_ID:?run this as a job array (sbatch --array=0-N)}"
: "${SLURM_ARRAY_TASK_COUNT:?run this as a job array (sbatch --array=0-N)}"
OUT="$PREFIX/shard-$SLURM_ARRAY_TASK_ID"

exec "$PMVS" campaign "$CAMPAIGN" --out "$OUT" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume --no-plot "$@"
