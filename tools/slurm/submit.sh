#!/bin/bash
# Plans a scenario set on a Slurm cluster: one array task per shard (frenetix batch --shard K/N,
# frenetix-array.sbatch) and a merge job that runs when all of them succeeded (afterok,
# frenetix-merge.sbatch). Results: OUT_DIR/shard-K/ (each shard's summary.csv, solutions and
# pictures), OUT_DIR/merged/summary.csv and report.txt, OUT_DIR/slurm/ (job IDs and the logs).
# Submitting again with the same OUT_DIR resumes every shard (finished scenarios are kept).
set -euo pipefail

usage() {
    cat <<'USAGE'
usage: tools/slurm/submit.sh SCENARIO_DIR OUT_DIR [options] [-- frenetix batch options]
  --shards N        array tasks (default 4)
  --config FILE     planner YAML for every shard (default: the shipped one)
  --cpus C          CPUs per shard; the shard plans C scenarios at once (default 2)
  --mem M           memory per shard, as sbatch --mem (default 2G)
  --time T          wall time per shard, as sbatch --time (default 04:00:00)
  --partition P     partition (default: the cluster's)
  --account A       account to charge (default: yours)
  --name NAME       job name prefix (default frenetix)
  --frenetix BIN    the frenetix binary, on a file system the nodes see (default: $FRENETIX,
                    else the repository's build/bin/frenetix, else frenetix on PATH)
  --after JOBS      start only after these jobs succeeded (sbatch afterok list, colon-separated)
Prints "ARRAY_JOB MERGE_JOB" on stdout; the rest goes to stderr.
USAGE
}

fail() {
    echo "submit.sh: $*" >&2
    exit 2
}

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=lib.sh
source "$here/lib.sh"
[[ $# -ge 2 ]] || { usage >&2; exit 2; }
scenarios="$1" out="$2"
shift 2
shards=4 config="" cpus=2 mem=2G time=04:00:00 partition="" account="" name=frenetix after=""
bin=""
extra=()
while [[ $# -gt 0 ]]; do
    case "$1" in
        --shards) shards="${2:?--shards needs N}"; shift 2 ;;
        --config) config="${2:?--config needs a file}"; shift 2 ;;
        --cpus) cpus="${2:?--cpus needs C}"; shift 2 ;;
        --mem) mem="${2:?--mem needs a size}"; shift 2 ;;
        --time) time="${2:?--time needs a duration}"; shift 2 ;;
        --partition) partition="${2:?--partition needs a name}"; shift 2 ;;
        --account) account="${2:?--account needs a name}"; shift 2 ;;
        --name) name="${2:?--name needs a name}"; shift 2 ;;
        --frenetix) bin="${2:?--frenetix needs a path}"; shift 2 ;;
        --after) after="${2:?--after needs job IDs}"; shift 2 ;;
        -h | --help) usage; exit 0 ;;
        --) shift; extra=("$@"); break ;;
        *) usage >&2; fail "unknown option '$1'" ;;
    esac
done

[[ "$shards" =~ ^[1-9][0-9]*$ ]] || fail "--shards must be a positive whole number, not '$shards'"
[[ "$cpus" =~ ^[1-9][0-9]*$ ]] || fail "--cpus must be a positive whole number, not '$cpus'"
[[ -e "$scenarios" ]] || fail "no scenario folder or file '$scenarios'"
scenarios="$(realpath "$scenarios")"
bin="$(frenetix_binary "$bin")"
[[ -n "$bin" ]] || fail "no frenetix binary (give --frenetix BIN or set FRENETIX)"
command -v sbatch > /dev/null || fail "sbatch is not on PATH (is this a Slurm login node?)"

args=()
if [[ -n "$config" ]]; then
    [[ -f "$config" ]] || fail "no config file '$config'"
    args+=(--config "$(realpath "$config")")
fi
for a in "${extra[@]}"; do
    [[ "$a" != *$'\n'* ]] || fail "a batch argument contains a line break"
    args+=("$a")
done

# The config, before anything is submitted: a batch records a bad one as an input_error row per
# scenario, which would cost every shard's job. Planning the embedded scenario with it loads it.
if [[ -n "$config" ]]; then
    probe="$(mktemp -d)"
    "$bin" default-scenario "$probe/probe.xml" > /dev/null
    rc=0
    "$bin" plan "$probe/probe.xml" --out "$probe/out" --config "$config" \
        > /dev/null 2> "$probe/err" || rc=$?
    if [[ $rc -ge 2 ]]; then
        cat "$probe/err" >&2
        rm -rf "$probe"
        fail "the config '$config' does not load (frenetix plan exit $rc)"
    fi
    rm -rf "$probe"
fi

# The scenario list of every shard, before anything is submitted: a typo fails here, not in N
# queued jobs.
total=0
for ((k = 1; k <= shards; ++k)); do
    n=$("$bin" batch "$scenarios" --out "$out/shard-$k" --shard "$k/$shards" --dry-run | wc -l)
    total=$((total + n))
done
[[ $total -gt 0 ]] || fail "no scenarios in '$scenarios'"

mkdir -p "$out/slurm"
out="$(realpath "$out")"
if [[ ${#args[@]} -gt 0 ]]; then
    printf '%s\n' "${args[@]}" > "$out/slurm/batch-args"
else
    : > "$out/slurm/batch-args"
fi

for p in "$bin" "$scenarios" "$out"; do
    [[ "$p" != *,* ]] || fail "'$p' contains a comma, which sbatch --export cannot pass"
done
common=(--parsable --export=ALL,FRENETIX="$bin",FRENETIX_SCENARIOS="$scenarios",FRENETIX_OUT="$out",FRENETIX_SHARDS="$shards")
[[ -z "$partition" ]] || common+=(--partition="$partition")
[[ -z "$account" ]] || common+=(--account="$account")
dependency=()
[[ -z "$after" ]] || dependency=(--dependency="afterok:$after")

array=$(sbatch "${common[@]}" "${dependency[@]+"${dependency[@]}"}" --job-name="$name-shard" \
    --array="1-$shards" --cpus-per-task="$cpus" --mem="$mem" --time="$time" \
    --output="$out/slurm/shard-%a.log" "$here/frenetix-array.sbatch")
array="${array%%;*}"  # "ID;cluster" on federated clusters
merge=$(sbatch "${common[@]}" --dependency="afterok:$array" --kill-on-invalid-dep=yes \
    --job-name="$name-merge" --output="$out/slurm/merge.log" "$here/frenetix-merge.sbatch")
merge="${merge%%;*}"
printf 'array %s (%d shards, %d scenarios)\nmerge %s\n' "$array" "$shards" "$total" "$merge" \
    > "$out/slurm/jobs"
echo "submitted: $total scenarios in $shards shards, array job $array, merge job $merge" >&2
echo "results: $out/merged/summary.csv and report.txt once job $merge has finished" >&2
echo "$array $merge"
