#!/bin/bash
# One shard of a sharded frenetix batch: array task K of an array 1-N plans part K/N of the
# scenarios (frenetix batch --shard K/N, --jobs = the CPUs Slurm gave the task) into
# $FRENETIX_OUT/shard-K. Submitted by submit.sh, which sets the variables below and the
# resources; run again with the same folder, a shard resumes where it stopped.
#
#   FRENETIX            the frenetix binary (on a file system every node sees)
#   FRENETIX_SCENARIOS  the scenario folder (or file)
#   FRENETIX_OUT        the run's folder: shard-K/ per task, slurm/batch-args (extra arguments
#                       of frenetix batch, one per line: --config FILE, --timeout S, ...)
#   FRENETIX_SHARDS     N
#SBATCH --job-name=frenetix-shard
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=04:00:00
set -euo pipefail

: "${FRENETIX:?set by submit.sh: the frenetix binary}"
: "${FRENETIX_SCENARIOS:?set by submit.sh: the scenario folder}"
: "${FRENETIX_OUT:?set by submit.sh: the run folder}"
: "${FRENETIX_SHARDS:?set by submit.sh: the shard count}"
k="${SLURM_ARRAY_TASK_ID:?not an array task (submit with --array=1-N)}"

extra=()
if [[ -f "$FRENETIX_OUT/slurm/batch-args" ]]; then
    mapfile -t extra < "$FRENETIX_OUT/slurm/batch-args"
fi

set +e
"$FRENETIX" batch "$FRENETIX_SCENARIOS" --out "$FRENETIX_OUT/shard-$k" \
    --shard "$k/$FRENETIX_SHARDS" --jobs "${SLURM_CPUS_PER_TASK:-1}" "${extra[@]}"
rc=$?
set -e
# Exit 1: the batch ran to its end and some scenario has no valid solution (its row says why);
# the shard is complete, so the merge (afterok) may run. Anything else (bad input, an internal
# error, a signal) fails the task and keeps the merge from running.
if [[ $rc -eq 1 ]]; then
    exit 0
fi
exit "$rc"
