#!/usr/bin/env bash
# The merge step after all shards (queued by submit.sh with --dependency=afterok:ARRAY_JOB):
# amos merge RESULTS/merged RESULTS/shard-0 ... RESULTS/shard-(N-1).
#SBATCH --job-name=amos-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=amos-merge-%j.out
set -euo pipefail
: "${AMOS:?}" "${RESULTS:?}" "${SHARDS:?set SHARDS to N}"
dirs=()
for ((k = 0; k < SHARDS; k++)); do dirs+=("$RESULTS/shard-$k"); done
exec "$AMOS" merge "$RESULTS/merged" "${dirs[@]}"
