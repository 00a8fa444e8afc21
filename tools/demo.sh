#!/usr/bin/env bash
# Builds Release and plans the embedded default scenario: writes the scenario to out/, plans it
# (out/solution_KS1:TR1:<id>:2020a.xml and out/<id>.svg, one JSON line with validity and TR1), and
# draws the candidate bundle of the planning cycle at time step 25 (out/<id>_candidates.svg).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh release
mkdir -p out
scenario=$(build/bin/frenetix default-scenario out)
echo "scenario: $scenario"
id=$(basename "$scenario" .xml)
build/bin/frenetix plan "$scenario" --out out
echo "solution: out/solution_KS1:TR1:$id:2020a.xml"
echo "picture: out/$id.svg"
build/bin/frenetix render "$scenario" "out/solution_KS1:TR1:$id:2020a.xml" --step 25 --candidates \
  --out "out/${id}_candidates.svg" >/dev/null
echo "candidates: out/${id}_candidates.svg"
