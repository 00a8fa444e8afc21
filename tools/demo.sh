#!/usr/bin/env bash
# Builds Release and runs the embedded default scenario: writes it to out/, prints its `info` and
# its route, and draws it (out/<id>.svg). The planner that writes the solution file follows.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh release
mkdir -p out
scenario=$(build/bin/frenetix default-scenario out)
echo "scenario: $scenario"
build/bin/frenetix info "$scenario"
build/bin/frenetix route "$scenario"
picture=$(build/bin/frenetix render "$scenario" --out "out/$(basename "$scenario" .xml).svg" --step 30)
echo "picture: $picture"
