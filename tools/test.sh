#!/usr/bin/env bash
# Builds (default preset: release) and runs every test with ctest. Extra arguments go to ctest.
# Scenario-corpus tests read ../shared/scenarios, or $FRENETIX_SCENARIOS when set.
# FRENETIX_CONTAINER_TEST=1 also runs tools/container.sh test.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=release
if [[ "${1:-}" == --preset=* ]]; then
  preset=${1#--preset=}
  shift
fi
tools/build.sh "$preset"
ctest --preset "$preset" -j "$(nproc)" "$@"
# The competition container end to end (several minutes: base image, image build, two runs):
# opt-in.
if [[ "${FRENETIX_CONTAINER_TEST:-0}" == 1 ]]; then
  tools/container.sh test
fi
