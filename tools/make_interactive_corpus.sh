#!/bin/bash
# Generates N interactive scenarios into OUT (frenetix make-interactive), the templates in turn
# with seeds 1..N: the same N gives the same corpus. Every folder is checked as it is made (the
# lanelet network read back and validated, SUMO's lanes on the lanelets, a route to the goal,
# traffic inserted with no teleport); one that fails is moved to OUT/.rejected/ and named.
#   tools/make_interactive_corpus.sh N OUT [FRENETIX]
# With --from DIR it converts real maps instead: the first N scenarios (*.xml, by name) of DIR
# become interactive folders with their recorded traffic (make-interactive --from), each checked
# (SUMO's lanes on the lanelets, the connections the successors, the vehicles where recorded, a
# replay without teleport or collision); OUT/converted.jsonl has each one's checks.
#   tools/make_interactive_corpus.sh --from DIR [--random] N OUT [FRENETIX]
# With --random the traffic is random instead (make-interactive --traffic random), the k-th
# scenario seeded k: the same N gives the same corpus.
# Exit 0 when all N pass, 1 when some were rejected, 2 on bad usage.
set -euo pipefail

if [[ "${1:-}" == "--from" ]]; then
    usage="usage: tools/make_interactive_corpus.sh --from DIR [--random] N OUT [FRENETIX]"
    dir="${2:?$usage}"
    shift 2
    random=0
    if [[ "${1:-}" == "--random" ]]; then
        random=1
        shift
    fi
    n="${1:?$usage}"
    out="${2:?$usage}"
    here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
    bin="${3:-${FRENETIX:-$here/../build/bin/frenetix}}"
    [[ -d "$dir" ]] || { echo "no folder '$dir'" >&2; exit 2; }
    [[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "N must be a positive whole number, not '$n'" >&2; exit 2; }
    [[ -x "$bin" ]] || { echo "no frenetix binary at '$bin' (build first, or pass it)" >&2; exit 2; }
    mkdir -p "$out"
    : > "$out/converted.jsonl"
    made=0 rejected=0 total=0
    while IFS= read -r f; do
        total=$((total + 1))
        traffic=()
        [[ $random -eq 0 ]] || traffic=(--traffic random --seed "$total")
        if line="$("$bin" make-interactive --from "$f" "${traffic[@]}" --out "$out" \
            2> "$out/.last.err")"; then
            made=$((made + 1))
        else
            rejected=$((rejected + 1))
            echo "rejected: $(basename "$f"): $(head -c 600 "$out/.last.err")" >&2
            id="$(sed -n 's/^{"benchmark_id": "\([^"]*\)".*/\1/p' <<< "$line")"
            if [[ -n "$id" && -d "$out/$id" ]]; then
                mkdir -p "$out/.rejected"
                rm -rf "${out:?}/.rejected/$id"
                mv "$out/$id" "$out/.rejected/"
            fi
        fi
        [[ -z "$line" ]] || echo "$line" >> "$out/converted.jsonl"
    done < <(find "$dir" -maxdepth 1 -name '*.xml' | LC_ALL=C sort | head -n "$n")
    rm -f "$out/.last.err"
    echo "converted $made of $total real maps in $out ($rejected rejected)"
    [[ $rejected -eq 0 ]]
    exit
fi

n="${1:?usage: tools/make_interactive_corpus.sh N OUT [FRENETIX]}"
out="${2:?usage: tools/make_interactive_corpus.sh N OUT [FRENETIX]}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
bin="${3:-${FRENETIX:-$here/../build/bin/frenetix}}"
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "N must be a positive whole number, not '$n'" >&2; exit 2; }
[[ -x "$bin" ]] || { echo "no frenetix binary at '$bin' (build first, or pass it)" >&2; exit 2; }
templates=(highway overtake merge lane_drop t_junction crossroads)

mkdir -p "$out"
made=0 rejected=0
: > "$out/generated.jsonl"
for ((i = 1; i <= n; ++i)); do
    t="${templates[$(((i - 1) % ${#templates[@]}))]}"
    if line="$("$bin" make-interactive --template "$t" --seed "$i" --out "$out" 2> "$out/.last.err")"; then
        made=$((made + 1))
    else
        rejected=$((rejected + 1))
        id="$(sed -n 's/.*"benchmark_id": "\([^"]*\)".*/\1/p' <<< "$line")"
        echo "rejected: template $t seed $i: $(cat "$out/.last.err")" >&2
        if [[ -n "$id" && -d "$out/$id" ]]; then
            mkdir -p "$out/.rejected"
            rm -rf "${out:?}/.rejected/$id"
            mv "$out/$id" "$out/.rejected/"
        fi
    fi
    [[ -z "$line" ]] || echo "$line" >> "$out/generated.jsonl"
done
rm -f "$out/.last.err"
echo "generated $made of $n interactive scenarios in $out ($rejected rejected)"
[[ $rejected -eq 0 ]]
