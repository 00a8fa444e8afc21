#!/usr/bin/env bash
# Builds the tests under ThreadSanitizer (preset tsan: clang-14, TBB's headers uninstrumented,
# tools/tsan/) and runs the parallel ones: the evaluator, the selection and the planning loop on
# several threads, and the batch (planner processes, each a TSan build).
#   tools/tsan.sh [ctest arguments...]     (default: the set below)
# Any race report fails its test (halt_on_error=1).
set -euo pipefail
cd "$(dirname "$0")/.."

# The suppressions silence races on std::atomic (TBB's own, see tools/tsan/suppressions.txt):
# they would hide ours too, so frenetix's own code must have none.
if grep -rln 'std::atomic' --include='*.cpp' --include='*.hpp' frenetix checks costs curvilinear \
     sampling prediction tools; then
  echo "tools/tsan.sh: std::atomic in frenetix's code: tools/tsan/suppressions.txt would hide its races" >&2
  exit 1
fi

FRENETIX_EXTRA_PACKAGES="clang-14 libclang-rt-14-dev ${FRENETIX_EXTRA_PACKAGES:-}" \
  tools/setup_deps.sh
cmake --preset tsan >/dev/null
cmake --build --preset tsan -j "$(nproc)" --target planner_tests cli_tests frenetix
if (($#)); then
  ctest --preset tsan "$@"
else
  ctest --preset tsan -j "$(nproc)" \
    -R '^(Evaluator|Selection|LazySelection|TrackingCache|Loop|Solve|Ladder|CliBatch)'
fi
