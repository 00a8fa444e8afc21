#!/usr/bin/env bash
# Builds Release and runs the embedded default scenario end to end. Until the planner lands it
# writes the scenario to out/ and prints its `frenetix info`.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh release
mkdir -p out
scenario=$(build/bin/frenetix default-scenario out)
echo "scenario: $scenario"
build/bin/frenetix info "$scenario"
