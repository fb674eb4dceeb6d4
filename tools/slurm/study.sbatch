#!/usr/bin/env bash
# A Slurm array job for `mmsim study`: one array task per shard, then a merge job that waits
# for all of them. From the folder the results should go to (see tools/slurm/README.md):
#
#   array=$(sbatch --parsable --array=0-7 study.sbatch STUDY.yaml OUT)
#   sbatch --dependency=afterok:$array --kill-on-invalid-dep=yes study.sbatch --merge STUDY.yaml OUT
#
# Array task K of N runs `mmsim study run STUDY.yaml --out OUT --shard K/N --resume`: trials
# i with i % N == K, skipping those a previous attempt finished, so a task that failed or was
# preempted is simply run again. The merge job runs `mmsim study merge OUT`, which writes
# OUT/<study>/trials.csv and summary.csv and fails, listing them, if any trial is missing.
#
# Arguments: [--merge] STUDY OUT
#   STUDY   the study file; OUT the results folder. Both on a filesystem every node sees, and
#           relative to the folder sbatch was called from (Slurm's working folder for the job).
# Environment (sbatch passes the caller's environment on to the job):
#   MMSIM         the mmsim program              (default: mmsim, found on PATH)
#   MMSIM_JOBS    trials run at once per task     (default: SLURM_CPUS_PER_TASK, else 1)
#   MMSIM_SHARDS  N, the number of shards         (default: SLURM_ARRAY_TASK_COUNT).
#                 Set it when resubmitting only some indices (--array=3,5): N must stay the
#                 N of the first submission, or the shards would cover other trials.
#
# The #SBATCH lines below are defaults; options given to sbatch override them. Add a
# --time, --partition or --account as your cluster requires.
#SBATCH --job-name=mmsim-study
#SBATCH --cpus-per-task=1
# A preempted task is requeued; --resume then skips its finished trials.
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

die() {
  echo "study.sbatch: $*" >&2
  exit 2
}

merge=0
if [[ ${1:-} == --merge ]]; then
  merge=1
  shift
fi
(($# == 2)) || die "usage: study.sbatch [--merge] STUDY OUT (got $# arguments)"
study=$1
out=$2
mmsim=${MMSIM:-mmsim}

if ((merge)); then
  # STUDY is not read here; taking it keeps both submissions alike.
  echo "study.sbatch: merging $out on $(hostname) (job ${SLURM_JOB_ID:-none})"
  exec "$mmsim" study merge "$out"
fi

[[ -n ${SLURM_ARRAY_TASK_ID:-} ]] ||
  die "not an array task: submit with sbatch --array=0-\$((N-1)), or pass --merge"
k=$SLURM_ARRAY_TASK_ID
n=${MMSIM_SHARDS:-${SLURM_ARRAY_TASK_COUNT:-}}
[[ -n $n ]] || die "SLURM_ARRAY_TASK_COUNT is not set: set MMSIM_SHARDS to the number of shards"
# --array=1-4 would give shards 1/4..4/4: 4/4 is out of range and 0/4 never runs.
((k < n)) || die "array index $k is not below the shard count $n: use --array=0-$((n - 1))"
jobs=${MMSIM_JOBS:-${SLURM_CPUS_PER_TASK:-1}}

echo "study.sbatch: shard $k/$n of $study into $out on $(hostname)" \
  "(job ${SLURM_ARRAY_JOB_ID:-?}_$k, $jobs at once, attempt $((${SLURM_RESTART_COUNT:-0} + 1)))"
exec "$mmsim" study run "$study" --out "$out" --shard "$k/$n" --resume --jobs "$jobs" --no-progress
