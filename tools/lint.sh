#!/usr/bin/env bash
# Runs clang-tidy with the root .clang-tidy (no function over 80 lines) over every library and
# tool source of a configured build (its compile_commands.json; default build/). Exit 1 and the
# offending functions on stderr when a check fails.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(cd "${1:-build}" 2>/dev/null && pwd || echo "${1:-build}")
db="$build/compile_commands.json"
if [[ ! -f "$db" ]]; then
  echo "lint: $db not found: configure the build first (tools/build.sh)" >&2
  exit 2
fi
root=$(pwd)
mapfile -t files < <(grep -o '"file": *"[^"]*"' "$db" | sed 's/.*"\([^"]*\)"$/\1/' |
  grep -v -e "^$root/tests/" -e "/_deps/" -e "^$build/" | sort -u)
if ((${#files[@]} == 0)); then
  echo "lint: no sources in $db" >&2
  exit 2
fi
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 4 clang-tidy -p "$build" --quiet \
  --extra-arg=-Wno-unknown-warning-option \
  >"$log" 2>/dev/null; then
  echo "lint: ${#files[@]} files, no function over 80 lines"
else
  grep -A2 -E 'warning:|error:' "$log" >&2 || cat "$log" >&2
  exit 1
fi
