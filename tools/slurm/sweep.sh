#!/bin/bash
# A parameter sweep on a Slurm cluster: the same scenarios under several planner configs, one
# sharded array per config (submit.sh) and a last job, after every config's merge succeeded, that
# puts the merged summaries side by side (frenetix summary --sweep). Results:
# OUT_DIR/<config name>/ (each run as submit.sh lays it out) and OUT_DIR/sweep/sweep.tsv and
# sweep.txt. A config's name is its file name without .yaml; two configs may not share one.
set -euo pipefail

usage() {
    cat <<'USAGE'
usage: tools/slurm/sweep.sh SCENARIO_DIR OUT_DIR --config FILE --config FILE [...]
                            [submit.sh options] [-- frenetix batch options]
  --config FILE   a planner YAML (two or more); every other option goes to submit.sh
Prints the sweep job's ID on stdout.
USAGE
}

fail() {
    echo "sweep.sh: $*" >&2
    exit 2
}

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=lib.sh
source "$here/lib.sh"
[[ $# -ge 2 ]] || { usage >&2; exit 2; }
scenarios="$1" out="$2"
shift 2
configs=() pass=() slurm=()
while [[ $# -gt 0 ]]; do
    case "$1" in
        --config) configs+=("${2:?--config needs a file}"); shift 2 ;;
        --partition | --account)
            slurm+=("$1=${2:?$1 needs a value}")
            pass+=("$1" "$2"); shift 2 ;;
        --frenetix) FRENETIX="${2:?--frenetix needs a path}"; shift 2 ;;
        -h | --help) usage; exit 0 ;;
        --) pass+=("$@"); break ;;
        *) pass+=("$1" "${2:?$1 needs a value}"); shift 2 ;;
    esac
done
[[ ${#configs[@]} -ge 2 ]] || fail "a sweep needs two or more --config files"
bin="$(frenetix_binary "${FRENETIX:-}")"
[[ -n "$bin" ]] || fail "no frenetix binary (give --frenetix BIN or set FRENETIX)"
export FRENETIX="$bin"  # every submit.sh below submits this one

names=()
for c in "${configs[@]}"; do
    [[ -f "$c" ]] || fail "no config file '$c'"
    n="$(basename "$c")"
    n="${n%.yaml}"
    for seen in "${names[@]+"${names[@]}"}"; do
        [[ "$seen" != "$n" ]] || fail "two configs are named '$n' (rename one: the name labels its column)"
    done
    names+=("$n")
done

mkdir -p "$out"
out="$(realpath "$out")"
merges=() labelled=()
for i in "${!configs[@]}"; do
    read -r _ merge < <("$here/submit.sh" "$scenarios" "$out/${names[$i]}" \
        --config "${configs[$i]}" --name "frenetix-${names[$i]}" "${pass[@]+"${pass[@]}"}")
    [[ -n "$merge" ]] || fail "submitting '${configs[$i]}' gave no merge job"
    merges+=("$merge")
    labelled+=("${names[$i]}=$out/${names[$i]}/merged")
done

mkdir -p "$out/slurm"
cmd="$(printf '%q ' "$bin" summary --sweep "${labelled[@]}" --out "$out/sweep")"
dependency="afterok$(printf ':%s' "${merges[@]}")"
job=$(sbatch --parsable "${slurm[@]+"${slurm[@]}"}" --dependency="$dependency" \
    --kill-on-invalid-dep=yes --job-name=frenetix-sweep --cpus-per-task=1 --mem=1G \
    --time=00:30:00 --output="$out/slurm/sweep.log" --wrap "$cmd")
job="${job%%;*}"
echo "sweep job $job after merges ${merges[*]}: $out/sweep/sweep.tsv and sweep.txt" >&2
echo "$job"
