#!/usr/bin/env bash
# Runs .ci/run from a fresh clone of this repository's committed main beside two busy processes
# (`sh -c 'while :; do :; done'`, started here and ended here by PID, however CI ends), as a
# loaded machine would: CI must pass so, within its 90 minutes. The clone sits in WORK (default:
# a new temporary folder) with ../shared linked beside it, where the tests look for the corpus.
#   tools/ci_under_load.sh [WORK]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$(mktemp -d)}
mkdir -p "$work"
[[ ! -e "$work/main" ]] || { echo "$work/main exists: give an empty folder" >&2; exit 2; }
git clone -q --branch main "$repo" "$work/main"
if [[ -d "$repo/../shared" && ! -e "$work/shared" ]]; then
  ln -s "$(cd "$repo/../shared" && pwd)" "$work/shared"
fi
hogs=()
stop_hogs() {
  for pid in "${hogs[@]}"; do
    kill "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
}
trap stop_hogs EXIT
for _ in 1 2; do
  sh -c 'while :; do :; done' &
  hogs+=($!)
done
echo "busy processes: ${hogs[*]}" >&2
t0=$(date +%s)
rc=0
"$work/main/.ci/run" || rc=$?
echo "ci under load: exit $rc in $(( $(date +%s) - t0 )) s" >&2
exit "$rc"
