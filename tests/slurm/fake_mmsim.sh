#!/usr/bin/env bash
# A stand-in for `mmsim study run` and `mmsim study merge`, for study_array_test.sh
# --self-check: it checks the cluster and tools/slurm/study.sbatch without building mmsim.
# It follows the real command line and layout (trials i with i % N == K into
# OUT/<study>/trials/<study>_<iiiii>/, tables in OUT/<study>/), but a trial is one line of text.
# The study file holds two lines: `name: NAME` and `trials: COUNT`.
set -euo pipefail

die() {
  echo "fake_mmsim: $*" >&2
  exit 2
}

# key FILE KEY: the value of "KEY: value" in FILE.
key() { sed -n "s/^$2: *//p" "$1"; }

# tables OUT NAME COUNT: what merge writes, from the trials on disk; exit 1 if one is missing.
tables() {
  local dir=$1/$2 i trial missing=0
  echo "trial,value" >"$dir/trials.csv"
  for ((i = 0; i < $3; i++)); do
    trial=$dir/trials/$2_$(printf %05d "$i")/metrics.csv
    if [[ -f $trial ]]; then
      cat "$trial" >>"$dir/trials.csv"
    else
      echo "fake_mmsim: trial $i missing" >&2
      missing=1
    fi
  done
  echo "trials,$3" >"$dir/summary.csv"
  cat "$dir/summary.csv"
  return $missing
}

if (($# < 2)) || [[ $1 != study ]]; then die "usage: fake_mmsim study run|merge ..."; fi
command=$2
shift 2
case $command in
  run)
    study=$1
    shift
    out='' shard=0/1
    while (($#)); do
      case $1 in
        --out) out=$2; shift 2 ;;
        --shard) shard=$2; shift 2 ;;
        --jobs) shift 2 ;;
        --resume | --no-progress) shift ;;
        *) die "unknown option $1" ;;
      esac
    done
    [[ -n $out ]] || die "--out is required"
    k=${shard%/*} n=${shard#*/}
    name=$(key "$study" name) count=$(key "$study" trials)
    for ((i = k; i < count; i += n)); do
      trial=$out/$name/trials/${name}_$(printf %05d "$i")
      mkdir -p "$trial"
      # The shard must not show in a trial's result: merged and local tables are compared.
      echo "$i,$((i * i % 97))" >"$trial/metrics.csv"
    done
    echo "$count" >"$out/$name/trial_count"
    # As the real run: all trials in one process also writes the tables.
    if ((n == 1)); then tables "$out" "$name" "$count"; fi
    ;;
  merge)
    out=$1
    # The only study in OUT, as the real merge finds it.
    name=$(basename "$(dirname "$(ls -d "$out"/*/trials)")")
    count=$(cat "$out/$name/trial_count")
    tables "$out" "$name" "$count"
    ;;
  *) die "unknown command $command" ;;
esac
