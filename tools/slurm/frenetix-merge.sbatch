#!/bin/bash
# Merges the shards of one sharded batch (frenetix summary): $FRENETIX_OUT/merged/summary.csv,
# one row per scenario, and merged/report.txt. Submitted by submit.sh with
# --dependency=afterok on the shard array, so it runs only when every shard has finished; it
# refuses (and fails) when a scenario is missing or twice.
#SBATCH --job-name=frenetix-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=00:30:00
set -euo pipefail

: "${FRENETIX:?set by submit.sh: the frenetix binary}"
: "${FRENETIX_OUT:?set by submit.sh: the run folder}"
: "${FRENETIX_SHARDS:?set by submit.sh: the shard count}"

shards=()
for ((k = 1; k <= FRENETIX_SHARDS; ++k)); do
    shards+=("$FRENETIX_OUT/shard-$k")
done
"$FRENETIX" summary "${shards[@]}" --out "$FRENETIX_OUT/merged"
