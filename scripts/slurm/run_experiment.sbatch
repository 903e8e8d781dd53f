#!/usr/bin/env bash
# One shard of an amos experiment, as one task of a Slurm job array.
#   sbatch --array=0-$((N-1)) --export=ALL,AMOS=/path/to/amos,EXPERIMENT=heatmap,RESULTS=/shared/results/heatmap,RUN_ARGS_FILE=/shared/results/heatmap/run_args run_experiment.sbatch
# (RUN_ARGS_FILE: optional, the `amos run` options one per line)
# (scripts/slurm/submit.sh does this and queues the merge.) Task K runs `amos run EXPERIMENT
# --shard K/N` into RESULTS/shard-K with as many parallel runs as the task has CPUs. A task
# that is killed (time limit, preemption) resumes where it stopped when resubmitted:
# finished runs are in RESULTS/shard-K/records.jsonl and are skipped.
#SBATCH --job-name=amos-run
#SBATCH --cpus-per-task=1
#SBATCH --output=amos-run-%A_%a.out
set -euo pipefail
: "${AMOS:?set AMOS to the amos executable}"
: "${EXPERIMENT:?set EXPERIMENT (convergence, weights, complex, heatmap, transfer, energy)}"
: "${RESULTS:?set RESULTS to the results base directory (shared file system)}"
: "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=0-(N-1)}"
n="${SLURM_ARRAY_TASK_COUNT:?}"
k="$SLURM_ARRAY_TASK_ID"
jobs="${SLURM_CPUS_PER_TASK:-1}"
mkdir -p "$RESULTS"
args=()
if [[ -n "${RUN_ARGS_FILE:-}" ]]; then mapfile -t args < "$RUN_ARGS_FILE"; fi
exec "$AMOS" run "$EXPERIMENT" "${args[@]}" --shard "$k/$n" --jobs "$jobs" --out "$RESULTS/shard-$k"
