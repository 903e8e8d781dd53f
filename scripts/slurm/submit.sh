#!/usr/bin/env bash
# Runs an amos experiment on a Slurm cluster in N shards plus a merge job:
#   scripts/slurm/submit.sh EXPERIMENT N RESULTS [amos run options...]
# e.g. scripts/slurm/submit.sh heatmap 64 /scratch/$USER/heatmap --weights /scratch/$USER/weights.json
# Environment: AMOS (default: build/app/amos of this checkout), CPUS_PER_TASK (default 1),
# SBATCH_EXTRA (more sbatch options, e.g. "--partition=short --time=04:00:00").
# Prints the array job id and the merge job id. RESULTS must be on a file system all nodes see.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
if [[ $# -lt 3 ]]; then
  echo "usage: $0 EXPERIMENT N RESULTS [amos run options...]" >&2
  exit 2
fi
experiment="$1" n="$2" results="$3"
shift 3
amos="${AMOS:-$root/build/app/amos}"
[[ -x "$amos" ]] || { echo "$0: no amos executable at $amos (scripts/build.sh, or set AMOS)" >&2; exit 2; }
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "$0: N must be a positive integer" >&2; exit 2; }
mkdir -p "$results"
results="$(cd "$results" && pwd)"
# Fail early on a bad configuration (exit 2) instead of in every array task.
"$amos" run "$experiment" "$@" --shard "0/$n" --list >/dev/null
# The amos run options, one per line (sbatch --export cannot carry commas such as 0.02,0.05).
if [[ $# -gt 0 ]]; then printf '%s\n' "$@" > "$results/run_args"; else : > "$results/run_args"; fi
cpus="${CPUS_PER_TASK:-1}"
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_EXTRA:-} --array="0-$((n - 1))" --cpus-per-task="$cpus" \
  --chdir="$results" --export="ALL,AMOS=$amos,EXPERIMENT=$experiment,RESULTS=$results,RUN_ARGS_FILE=$results/run_args" \
  "$here/run_experiment.sbatch")
array="${array%%;*}"
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_EXTRA:-} --dependency="afterok:$array" --chdir="$results" \
  --export="ALL,AMOS=$amos,RESULTS=$results,SHARDS=$n" "$here/merge.sbatch")
merge="${merge%%;*}"
echo "array job $array ($n shards) -> $results/shard-*; merge job $merge -> $results/merged"
