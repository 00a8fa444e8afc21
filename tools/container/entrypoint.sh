#!/bin/sh
# The competition run: every scenario under /commonroad/scenarios (files, and interactive folders
# with SUMO files) through `frenetix batch` within FRENETIX_BUDGET on FRENETIX_JOBS cores; only
# solution files go to /commonroad/solutions; summary.csv and the per-scenario logs go to
# /commonroad/logs when it is mounted, else the summary to stdout.
set -eu
scenarios=${FRENETIX_SCENARIOS:-/commonroad/scenarios}
solutions=${FRENETIX_SOLUTIONS:-/commonroad/solutions}
logs=${FRENETIX_LOGS:-/commonroad/logs}
budget=${FRENETIX_BUDGET:-6h}
jobs=${FRENETIX_JOBS:-2}

if [ ! -d "$scenarios" ]; then
  echo "error: no scenario folder at $scenarios" >&2
  exit 2
fi
mkdir -p "$solutions"
if [ -d "$logs" ]; then
  work="$logs/batch"
else
  work=$(mktemp -d)
fi
status=0
frenetix batch "$scenarios" --out "$work" --jobs "$jobs" --budget "$budget" || status=$?
# Exit 1 only says that not every scenario was solved; anything else is an error.
if [ "$status" -gt 1 ]; then
  echo "error: frenetix batch failed (exit $status)" >&2
fi
find "$work" -mindepth 2 -maxdepth 2 -name 'solution_*.xml' -exec cp {} "$solutions"/ \;
echo "frenetix: $(find "$solutions" -maxdepth 1 -name 'solution_*.xml' | wc -l) solution file(s) in $solutions" >&2
if [ ! -d "$logs" ]; then
  cat "$work/summary.csv"
  rm -rf "$work"
fi
[ "$status" -le 1 ]
