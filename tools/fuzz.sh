#!/usr/bin/env bash
# Builds the libFuzzer targets (preset fuzz: clang-14, ASan + UBSan) and fuzzes them.
#   tools/fuzz.sh [TARGET...] [--runs N | --seconds S] [--jobs J]
# Default: every target for 60 s. Seeds come from ../shared/scenarios (or $FRENETIX_SCENARIOS),
# ../shared/checker-verdicts, configs/ and the kept regression inputs (tests/data/fuzz/TARGET),
# copied into build-fuzz/corpus/TARGET (never into the repository). A crash, leak, timeout
# (> 10 s per input: a hang, not a slow input on a busy machine; libFuzzer times it by the wall
# clock) or sanitizer report stops the target with its input in build-fuzz/artifacts;
# keep it under tests/data/fuzz/TARGET/ once fixed, so the normal test run replays it.
# Prints libFuzzer's final statistics (executions, coverage) per target; exit 1 if any failed.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
all=(scenario_reader solution_reader planner_config route_config checker_config vehicle_config
     simulation_config traci_vehicles)
targets=() limit=(-max_total_time=60)
while (($#)); do
  case "$1" in
    --runs) limit=(-runs="$2"); shift 2 ;;
    --seconds) limit=(-max_total_time="$2"); shift 2 ;;
    -h|--help) sed -n 2,10p "$0"; exit 0 ;;
    *) targets+=("$1"); shift ;;
  esac
done
((${#targets[@]})) || targets=("${all[@]}")

FRENETIX_EXTRA_PACKAGES="clang-14 libclang-rt-14-dev ${FRENETIX_EXTRA_PACKAGES:-}" \
  tools/setup_deps.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)" --target "${targets[@]/#/fuzz_}"

shared=${FRENETIX_SCENARIOS:-$root/../shared/scenarios}
verdicts=$root/../shared/checker-verdicts
seed() {  # seed TARGET: fills build-fuzz/corpus/TARGET
  local dir=$root/build-fuzz/corpus/$1
  mkdir -p "$dir"
  case "$1" in
    scenario_reader)
      # Small scenarios only: each input is read whole, and the reader must stay far below the
      # 1 s limit for a mutated one. Inputs are capped at 64 KiB.
      [[ -d "$shared" ]] && find "$shared" -name '*.xml' ! -name '*.net.xml' ! -name '*.rou.xml' \
        -size -64k -exec cp {} "$dir/" \; ;;
    solution_reader)
      if [[ -d "$verdicts" ]]; then
        mapfile -t files < <(find "$verdicts" -name '*.xml' -size -64k | sort)
        ((${#files[@]})) && cp "${files[@]:0:200}" "$dir/"
      fi ;;
    planner_config) cp configs/planner.yaml "$dir/" ;;
    route_config) cp configs/route.yaml "$dir/" ;;
    checker_config) cp configs/checker.yaml "$dir/" ;;
    vehicle_config) cp configs/vehicles/*.yaml "$dir/" ;;
    simulation_config)
      [[ -d "$shared" ]] && find "$shared" -name simulation_config.yaml |
        while read -r f; do cp "$f" "$dir/$(basename "$(dirname "$f")").yaml"; done ;;
    traci_vehicles) head -c 4096 /dev/urandom >"$dir/random" ;;
  esac
  [[ -d tests/data/fuzz/$1 ]] && cp tests/data/fuzz/"$1"/* "$dir/" 2>/dev/null || true
}

mkdir -p build-fuzz/artifacts
failed=0
for t in "${targets[@]}"; do
  seed "$t"
  dict=()
  case "$t" in
    scenario_reader|solution_reader) dict=(-dict=tests/fuzz/commonroad.dict) ;;
    *_config) dict=(-dict=tests/fuzz/yaml.dict) ;;
  esac
  echo "== fuzz_$t ${limit[*]}"
  if ! ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    build-fuzz/bin/fuzz_"$t" "${dict[@]}" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$t-" "${limit[@]}" \
      "build-fuzz/corpus/$t" 2>"build-fuzz/$t.log"; then
    echo "fuzz_$t FAILED (build-fuzz/$t.log, input in build-fuzz/artifacts/)"
    failed=1
  fi
  { grep -E "^stat::(number_of_executed_units|new_units_added|peak_rss_mb)|cov: " "build-fuzz/$t.log" || true; } |
    tail -4
done
exit "$failed"
