#!/usr/bin/env bash
# The competition container: build the image, run it on a scenario folder, or test it end to end.
#   tools/container.sh build
#   tools/container.sh run SCENARIO_DIR SOLUTION_DIR [LOG_DIR]
#   tools/container.sh test
# Uses docker where a daemon answers, else podman. On a host without a registry or with hybrid
# cgroups (../shared/reference/debian.md, containers) podman needs runc with explicit ulimits,
# given through a CONTAINERS_CONF file, and a debian:bookworm-slim base image imported from a
# debootstrap root file system: this script sets up both (as root it installs podman, runc and
# debootstrap), and the Dockerfile stays a plain one that builds unchanged on a Docker host.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
image=${FRENETIX_IMAGE:-frenetix:latest}
state=${FRENETIX_CONTAINER_STATE:-$root/build/container}
mirror=${FRENETIX_DEBIAN_MIRROR:-http://deb.debian.org/debian}
base=docker.io/library/debian:bookworm-slim

engine=""
choose_engine() {
  if command -v docker >/dev/null && docker info >/dev/null 2>&1; then
    engine=docker
    return
  fi
  if ! command -v podman >/dev/null || ! command -v runc >/dev/null ||
     ! command -v debootstrap >/dev/null; then
    if [[ $(id -u) -ne 0 ]]; then
      echo "no Docker daemon and no podman: sudo apt-get install -y podman runc debootstrap" >&2
      exit 1
    fi
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      podman runc debootstrap >/dev/null
  fi
  engine=podman
  mkdir -p "$state"
  # crun and the default ulimits fail on this kind of host; runc with explicit ones works.
  cat >"$state/containers.conf" <<'CONF'
[containers]
default_ulimits = ["nofile=1024:1024", "nproc=4096:4096"]
[engine]
runtime = "runc"
CONF
  export CONTAINERS_CONF="$state/containers.conf"
  if ! podman image exists "$base"; then
    echo "importing $base from a debootstrap root file system (about 2 minutes)" >&2
    rm -rf "$state/rootfs"
    debootstrap --variant=minbase bookworm "$state/rootfs" "$mirror" >"$state/debootstrap.log" 2>&1
    tar -C "$state/rootfs" -c . | podman import --change 'CMD ["/bin/bash"]' - "$base" >/dev/null
    rm -rf "$state/rootfs"
  fi
}

build() {
  choose_engine
  local t0=$SECONDS
  "$engine" build -t "$image" -f Dockerfile .
  echo "image $image built in $((SECONDS - t0)) s, size $("$engine" image inspect "$image" \
    --format '{{.Size}}' | awk '{printf "%.0f MB", $1 / 1e6}')" >&2
}

# run SCENARIO_DIR SOLUTION_DIR [LOG_DIR] [ENV=VALUE...]: as the competition runs it, no network.
run() {
  choose_engine
  local scenarios solutions logs
  scenarios=$(realpath "$1")
  solutions=$(realpath -m "$2")
  mkdir -p "$solutions"
  local args=(--rm --network none -v "$scenarios:/commonroad/scenarios:ro"
              -v "$solutions:/commonroad/solutions")
  if [[ $# -ge 3 && -n "$3" ]]; then
    logs=$(realpath -m "$3")
    mkdir -p "$logs"
    args+=(-v "$logs:/commonroad/logs")
  fi
  shift $(($# < 3 ? $# : 3))
  for e in "$@"; do args+=(-e "$e"); done
  "$engine" run "${args[@]}" "$image"
}

# The end-to-end test: the embedded scenario, three shared non-interactive scenarios and one
# interactive folder, run as the competition would; every solution checked outside the container
# with the host's frenetix; nothing but solution files in the solutions folder; then the whole
# shared corpus under a 60 s budget.
test_image() {
  local shared=${FRENETIX_TEST_CORPUS:-$root/../shared/scenarios}
  local host_frenetix=$root/build/bin/frenetix
  [[ -x "$host_frenetix" ]] || { echo "build the host first: tools/build.sh" >&2; exit 1; }
  [[ -d "$shared/noninteractive" ]] || { echo "no corpus at $shared" >&2; exit 1; }
  if command -v npx >/dev/null; then
    npx --yes dockerfilelint@1.8.0 Dockerfile
  else
    echo "npx not found: Dockerfile lint skipped" >&2
  fi
  build
  local work
  work=$(mktemp -d)
  trap 'rm -rf "$work"' RETURN
  mkdir -p "$work/scenarios"
  "$host_frenetix" default-scenario "$work/scenarios" >/dev/null
  for id in DEU_Flensburg-71_1_T-1 USA_Lanker-1_3_T-1 BEL_Zwevegem-3_1_T-1; do
    cp "$shared/noninteractive/$id.xml" "$work/scenarios/"
  done
  local interactive
  interactive=$(find "$shared/interactive" -mindepth 1 -maxdepth 1 -type d | sort | head -1)
  cp -r "$interactive" "$work/scenarios/"
  local t0=$SECONDS
  run "$work/scenarios" "$work/solutions" "$work/logs"
  echo "run: $((SECONDS - t0)) s" >&2
  local bad=0 n=0
  for f in "$work/solutions"/*; do
    case $(basename "$f") in
      solution_*.xml) ;;
      *) echo "not a solution file in the solutions folder: $f" >&2; bad=1; continue ;;
    esac
    n=$((n + 1))
    local id scenario
    id=$(basename "$f" .xml | cut -d: -f3)
    scenario=$(find "$work/scenarios" "$work/logs/batch" -name "$id.xml" -o -name "${id}_simulated.xml" |
               grep -E "(_simulated\.xml|/$id\.xml)$" | sort -r | head -1)
    if "$host_frenetix" check "$scenario" "$f" >"$work/check.json"; then
      echo "valid: $id" >&2
    else
      echo "NOT valid: $id: $(cat "$work/check.json")" >&2
      bad=1
    fi
  done
  echo "solutions: $n of 5 scenarios" >&2
  [[ $n -eq 5 ]] || bad=1

  # The budget: the whole shared corpus under a 60 s budget: a row for every scenario (planned,
  # or 'budget' when the budget was used up before it started) and a solution file for every
  # scenario started. How long it took is printed, not asserted: the machine may be busy (the
  # budget's arithmetic is BatchBudget's unit test, on a fake clock).
  mkdir -p "$work/corpus"
  cp "$shared"/noninteractive/*.xml "$work/corpus/"
  t0=$SECONDS
  run "$work/corpus" "$work/corpus_solutions" "$work/corpus_logs" FRENETIX_BUDGET=60s
  local took=$((SECONDS - t0))
  local scenarios rows started solved
  scenarios=$(find "$work/corpus" -name '*.xml' | wc -l)
  rows=$(tail -n +2 "$work/corpus_logs/batch/summary.csv" | wc -l)
  started=$(tail -n +2 "$work/corpus_logs/batch/summary.csv" | grep -vc ',budget,' || true)
  solved=$(find "$work/corpus_solutions" -name 'solution_*.xml' | wc -l)
  echo "budget 60s over $scenarios scenarios: $took s, $started started, $solved solution files" >&2
  [[ $rows -eq $scenarios ]] || { echo "$scenarios scenarios, but $rows summary rows" >&2; bad=1; }
  [[ $started -ge 1 ]] || { echo "the 60 s budget started no scenario" >&2; bad=1; }
  [[ $solved -ge $started ]] || { echo "started $started, but $solved solution files" >&2; bad=1; }
  return $bad
}

case ${1:-} in
  build) build ;;
  run) shift; [[ $# -ge 2 ]] || { echo "usage: $0 run SCENARIO_DIR SOLUTION_DIR [LOG_DIR]" >&2; exit 2; }; run "$@" ;;
  test) test_image ;;
  *) echo "usage: $0 build | run SCENARIO_DIR SOLUTION_DIR [LOG_DIR] | test" >&2; exit 2 ;;
esac
