#!/bin/bash
# A campaign as a Slurm job array: one shard per array task, all writing into one shared
# directory (each run's files have their own names, so shards never write the same file).
#
#   sbatch --array=0-15 deploy/slurm/campaign.sbatch campaigns/envelope.toml /shared/envelope
#   # when every task has finished (or: sbatch --dependency=afterok:<jobid> ...):
#   ftc campaign merge /shared/envelope --out /shared/envelope
#
# `--shard N` takes the shard index from SLURM_ARRAY_TASK_ID. A task that is preempted or
# times out is resumed by resubmitting the same array index: its finished runs are kept.
#SBATCH --job-name=ftc-campaign
#SBATCH --cpus-per-task=8
#SBATCH --time=01:00:00
#SBATCH --output=ftc-campaign-%A_%a.out
set -euo pipefail
campaign=${1:?campaign file}
out=${2:?campaign directory}
shards=${SLURM_ARRAY_TASK_COUNT:?submit as a job array}
exec ftc campaign "$campaign" --out "$out" --shard "$shards" \
    --threads "${SLURM_CPUS_PER_TASK:-0}" --quiet
