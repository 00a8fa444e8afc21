#!/bin/bash
# Generates N interactive scenarios into OUT (frenetix make-interactive), the templates in turn
# with seeds 1..N: the same N gives the same corpus. Every folder is checked as it is made (the
# lanelet network read back and validated, SUMO's lanes on the lanelets, a route to the goal,
# traffic inserted with no teleport); one that fails is moved to OUT/.rejected/ and named.
#   tools/make_interactive_corpus.sh N OUT [FRENETIX]
# Exit 0 when all N pass, 1 when some were rejected, 2 on bad usage.
set -euo pipefail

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
