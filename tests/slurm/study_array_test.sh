#!/usr/bin/env bash
# A study sharded onto a real Slurm cluster gives the tables of a single-process run
# (ctest: slurm.study_array).
#   bash tests/slurm/study_array_test.sh MMSIM SOURCE_DIR   # the 40-trial study, with MMSIM
#   bash tests/slurm/study_array_test.sh --self-check       # the same with a stand-in mmsim
# 1. Starts a single-node cluster (munged, slurmctld, slurmd) in a temporary folder
#    (tests/slurm/cluster.sh). If it does not come up, the test fails with the daemons' logs:
#    a machine that cannot run Slurm must not pass for one where sharding works.
# 2. Submits tools/slurm/study.sbatch as a 4-task array (shards 0/4..3/4 of the study) and
#    the merge as a job depending on it (afterok), and waits for both with a deadline.
# 3. Every array task and the merge must have completed with exit 0, and the merged
#    trials.csv and summary.csv must equal those of `mmsim study run` in one process, byte
#    for byte.
# --self-check runs tests/slurm/fake_mmsim.sh on a generated study file in place of mmsim: it
# checks the cluster and the template without a build, in about 7 s.
# Every daemon started is stopped by its pid, and the temporary folder removed, on every exit.
set -euo pipefail

here=$(realpath "$(dirname "${BASH_SOURCE[0]}")")
if [[ ${1:-} == --self-check ]]; then
  self_check=1
  source=$(realpath "${2:-$here/../..}")
  mmsim=$here/fake_mmsim.sh
elif (($# == 2)); then
  self_check=0
  mmsim=$(realpath "$1")
  source=$(realpath "$2")
else
  echo "usage: $0 MMSIM SOURCE_DIR | --self-check [SOURCE_DIR]" >&2
  exit 2
fi
# The same check runs any study with any N; e.g. the 1000 random courses as 2 shards,
# against a single-process run made before (its --out folder):
#   MMSIM_SLURM_STUDY=scenarios/studies/random_courses.yaml MMSIM_SLURM_SHARDS=2 \
#   MMSIM_SLURM_LOCAL=results MMSIM_SLURM_JOB_TIMEOUT=3600 bash tests/slurm/study_array_test.sh MMSIM .
shards=${MMSIM_SLURM_SHARDS:-4}
# Seconds for the array and the merge to finish; they take about 10 s here (2 CPUs).
job_timeout=${MMSIM_SLURM_JOB_TIMEOUT:-300}

# shellcheck source=tests/slurm/cluster.sh
source "$here/cluster.sh"
tmp=$(realpath "$(mktemp -d "${TMPDIR:-/tmp}/mmsim_slurm_test.XXXXXX")")
cleanup() {
  slurm_cluster_stop
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

step() { echo "study_array_test: $*"; }
fail() {
  echo "study_array_test: FAIL: $*" >&2
  exit 1
}

if ((self_check)); then
  study=$tmp/study_40.yaml
  printf 'name: self_check\ntrials: 40\n' >"$study"
else
  study=$(realpath "${MMSIM_SLURM_STUDY:-$source/tests/slurm/study_40.yaml}")
  [[ -f $study ]] || fail "no study file $study"
fi
sbatch_file=$source/tools/slurm/study.sbatch

step "starting a single-node Slurm cluster in $tmp/cluster"
t0=$SECONDS
slurm_cluster_start "$tmp/cluster" || fail "the Slurm cluster did not start (logs above)"
step "cluster up in $((SECONDS - t0)) s"

# The jobs run in $tmp/shared (the "shared filesystem"), as a user would submit from there;
# their output files (slurm-<job>_<task>.out) land there too.
mkdir -p "$tmp/shared"
cd "$tmp/shared"
export MMSIM=$mmsim MMSIM_JOBS=1
t0=$SECONDS
array=$(sbatch --parsable --array=0-$((shards - 1)) "$sbatch_file" "$study" out) ||
  fail "sbatch of the array was refused"
# --kill-on-invalid-dep: if a shard fails, the merge is cancelled instead of pending forever.
merge=$(sbatch --parsable --dependency=afterok:"$array" --kill-on-invalid-dep=yes \
  "$sbatch_file" --merge "$study" out) || fail "sbatch of the merge was refused"
step "submitted array job $array ($shards tasks) and merge job $merge"

# Prints the jobs' output files and the daemons' logs, then fails.
fail_with_logs() {
  local f
  for f in "$tmp"/shared/slurm-*.out; do
    [[ -f $f ]] || continue
    echo "----- $f -----" >&2
    tail -n 50 "$f" >&2
  done
  slurm_cluster_dump_logs
  fail "$@"
}
jobs_done() { [[ -z $(squeue -h -j "$array,$merge" 2>/dev/null) ]]; }
deadline=$((SECONDS + job_timeout))
until jobs_done; do
  slurm_cluster_check_alive || fail "a Slurm daemon died while the jobs ran (logs above)"
  if ((SECONDS >= deadline)); then
    squeue -j "$array,$merge" >&2 || true
    fail_with_logs "the jobs did not finish within $job_timeout s"
  fi
  sleep 1
done
cluster_s=$((SECONDS - t0))

# No accounting daemon: slurmctld keeps finished jobs (MinJobAge) for scontrol. One line per
# job, and per task of the array.
states=$(scontrol -o show job "$array"; scontrol -o show job "$merge")
tasks_ok=$(grep -c 'JobState=COMPLETED .*ExitCode=0:0' <<<"$states" || true)
if ((tasks_ok != shards + 1)); then
  # One line per job: "JobId=3 ArrayTaskId=0 JobState=FAILED Reason=NonZeroExitCode ExitCode=1:0".
  while read -r line; do
    summary=
    for key in JobId ArrayTaskId JobState Reason ExitCode; do
      [[ " $line" =~ \ $key=([^ ]*) ]] && summary+="$key=${BASH_REMATCH[1]} "
    done
    echo "$summary" >&2
  done <<<"$states"
  fail_with_logs "$tasks_ok of $((shards + 1)) jobs completed with exit 0 (states above)"
fi
step "the $shards shards and the merge completed in ${cluster_s} s"

if [[ -n ${MMSIM_SLURM_LOCAL:-} ]]; then
  step "the single-process run: $MMSIM_SLURM_LOCAL"
  ln -s "$(realpath "$MMSIM_SLURM_LOCAL")" "$tmp/local"
else
  step "the same study in one process"
  t0=$SECONDS
  "$mmsim" study run "$study" --out "$tmp/local" --jobs 2 --no-progress >"$tmp/local.log" 2>&1 ||
    { cat "$tmp/local.log" >&2; fail "the single-process run failed"; }
  step "single-process run in $((SECONDS - t0)) s"
fi

# The study's folder, named after the study: the only one the local run made.
names=("$tmp"/local/*/)
((${#names[@]} == 1)) || fail "expected one study folder in $tmp/local, found: ${names[*]}"
name=$(basename "${names[0]}")
for table in trials.csv summary.csv; do
  local_table=$tmp/local/$name/$table
  merged=$tmp/shared/out/$name/$table
  [[ -s $local_table ]] || fail "the single-process run wrote no $local_table"
  [[ -f $merged ]] || fail_with_logs "the merge wrote no $merged"
  if ! cmp "$local_table" "$merged"; then
    diff "$local_table" "$merged" | head -n 20 >&2 || true
    fail "the merged $table differs from the single-process one (diff above)"
  fi
done
rows=$(($(wc -l <"$tmp/local/$name/trials.csv") - 1))
step "OK: merged trials.csv ($rows trials) and summary.csv of '$name' equal the single-process run's"
