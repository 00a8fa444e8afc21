#!/usr/bin/env bash
# Configures and builds one CMake preset (default: release, into build/).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
tools/setup_deps.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
