#!/bin/sh
# One shard of a sweep per Slurm array task (docs/sweeps-on-clusters.md).
#   sbatch scripts/sweep-array.sbatch        then, when every task is done:
#   mmsim-headless sweep-merge results.csv results-*.csv
# What a study changes comes from the environment (sbatch passes the
# submitting shell's environment on; or name it: sbatch --export=ALL,SWEEP_SAMPLES=1000 ...),
# with these defaults:
#   SWEEP_SCENARIO  paper_3r         a built-in scenario name or a .toml path
#   SWEEP_SAMPLES   100000           samples in the whole sweep
#   SWEEP_DURATION  60               simulated seconds per sample
#   SWEEP_SEED      7
#   SWEEP_SHARDS    16               must equal the number of array tasks
#   SWEEP_OUT       results          task I writes SWEEP_OUT-I.csv
#   SWEEP_ARGS      (none)           more sweep options, e.g. "--vary controller.rho_switch=3:4.5"
#   MMSIM_HEADLESS  mmsim-headless   the binary, if it is not on PATH
# A different shard count needs both SWEEP_SHARDS and --array, e.g.
#   sbatch --array=0-63 --export=ALL,SWEEP_SHARDS=64 scripts/sweep-array.sbatch
# --resume makes a requeued or resubmitted task continue where it stopped
# (sbatch --array=5 scripts/sweep-array.sbatch runs task 5 again).
#SBATCH --job-name=mmsim-sweep
#SBATCH --array=0-15
#SBATCH --cpus-per-task=2
set -eu
shards=${SWEEP_SHARDS:-16}
task=${SLURM_ARRAY_TASK_ID:?"run this with sbatch as an array job (SLURM_ARRAY_TASK_ID is not set)"}
# SWEEP_ARGS is split into words on purpose.
# shellcheck disable=SC2086
exec "${MMSIM_HEADLESS:-mmsim-headless}" sweep "${SWEEP_SCENARIO:-paper_3r}" \
  --samples "${SWEEP_SAMPLES:-100000}" --duration "${SWEEP_DURATION:-60}" --seed "${SWEEP_SEED:-7}" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --shard "$task/$shards" \
  --out "${SWEEP_OUT:-results}-$task.csv" --resume ${SWEEP_ARGS:-}
