#!/bin/bash
# Opt-in test against a real Slurm (FRENETIX_SLURM_TEST=1; as root it installs Debian's slurm-wlm
# and munge when missing). Starts a one-node cluster on this machine (munged, slurmctld and slurmd
# on the loopback, a generated slurm.conf in a temporary folder), submits a handful of corpus
# scenarios as a 3-shard array with submit.sh, waits for the merge job and checks that the merged
# summary equals a plain `frenetix batch` of the same scenarios (statuses, validity, TR1); then a
# 2-config sweep (sweep.sh) against the same plain batch. Every daemon it started is stopped by
# PID on exit, failed or not.
#
#   tools/slurm/slurm_test.sh FRENETIX_BINARY [SCENARIO_ROOT]
# SCENARIO_ROOT: the corpus (default $FRENETIX_SCENARIOS, else ../shared/scenarios beside the
# source tree). Exit 0 passed, 1 failed, 77 skipped (not opted in, or no corpus).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if [[ "${FRENETIX_SLURM_TEST:-}" != 1 ]]; then
    echo "skipped: the real-Slurm test is opt-in (FRENETIX_SLURM_TEST=1; it installs slurm-wlm and munge as root)"
    exit 77
fi
bin="$(realpath "${1:?usage: slurm_test.sh FRENETIX_BINARY [SCENARIO_ROOT]}")"
root="${2:-${FRENETIX_SCENARIOS:-$here/../../../shared/scenarios}}"
if [[ ! -f "$root/MANIFEST.tsv" ]]; then
    echo "skipped: no scenario corpus at '$root' (set FRENETIX_SCENARIOS)"
    exit 77
fi
started=$SECONDS

fail() {
    echo "FAILED: $*" >&2
    exit 1
}

if ! command -v sbatch > /dev/null || ! command -v slurmctld > /dev/null ||
    ! command -v slurmd > /dev/null || ! command -v munged > /dev/null; then
    [[ $(id -u) -eq 0 ]] || fail "slurm-wlm and munge are not installed and this is not root"
    echo "installing slurm-wlm and munge"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
        slurm-wlm munge > /dev/null || fail "apt-get install slurm-wlm munge"
fi

work="$(mktemp -d /tmp/frenetix-slurm.XXXXXX)"
pids=()
stop_daemons() {
    local rc=$?
    for pid in "${pids[@]+"${pids[@]}"}"; do
        kill "$pid" 2> /dev/null || true
    done
    for pid in "${pids[@]+"${pids[@]}"}"; do
        for _ in $(seq 50); do
            kill -0 "$pid" 2> /dev/null || break
            sleep 0.1
        done
        kill -9 "$pid" 2> /dev/null || true
    done
    if [[ $rc -ne 0 && $rc -ne 77 ]]; then
        echo "--- logs (kept in $work)" >&2
        tail -n 20 "$work"/log/* "$work"/*/slurm/*.log 2> /dev/null >&2 || true
    else
        rm -rf "$work"
    fi
    exit "$rc"
}
trap stop_daemons EXIT
trap 'exit 1' INT TERM

# Two free loopback ports (none listening in /proc/net/tcp).
listening() {
    local hex
    hex=$(printf '%04X' "$1")
    grep -qE "^ *[0-9]+: [0-9A-F]+:$hex [0-9A-F]+:[0-9A-F]+ 0A" /proc/net/tcp /proc/net/tcp6 2> /dev/null
}
ports=()
for p in $(seq $((20000 + RANDOM % 20000)) 65000); do
    listening "$p" || listening $((p + 1)) || { ports=("$p" $((p + 1))); break; }
done
[[ ${#ports[@]} -eq 2 ]] || fail "no free ports"

mkdir -p "$work"/{key,run,state,spool,log}
chmod 700 "$work/key"
chmod 755 "$work" "$work/run"
mungekey --create --keyfile="$work/key/munge.key"
socket="$work/run/munge.socket"
munged --foreground --force --socket="$socket" --key-file="$work/key/munge.key" \
    --log-file="$work/log/munged.log" --pid-file="$work/run/munged.pid" \
    --seed-file="$work/run/munged.seed" > "$work/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do
    [[ -S "$socket" ]] && break
    sleep 0.1
done
[[ -S "$socket" ]] || fail "munged did not create its socket"

node="$(hostname -s)"
cpus="$(nproc)"
export SLURM_CONF="$work/slurm.conf"
cat > "$SLURM_CONF" << CONF
ClusterName=frenetixtest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=${ports[0]}
SlurmdPort=${ports[1]}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1024 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -i -f "$SLURM_CONF" > "$work/log/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$node" > "$work/log/slurmd.log" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 120); do
    state="$(sinfo -h -o %T 2> /dev/null || true)"
    [[ "$state" == idle ]] && break
    sleep 0.5
done
[[ "$state" == idle ]] || fail "the node did not come up (sinfo says '$state')"
echo "cluster up: slurmctld port ${ports[0]}, slurmd port ${ports[1]}, $cpus CPUs ($((SECONDS - started)) s)"

# A handful of corpus scenarios (the smallest files of the manifest), and configs with the cycle
# budget off: planning is then deterministic, so the array must reproduce the plain batch exactly.
mkdir -p "$work/scenarios"
while read -r path; do
    ln -s "$root/$path" "$work/scenarios/$(basename "$path")"
done < <(awk -F'\t' 'NR > 1 && $4 == "noninteractive" { print $2 }' "$root/MANIFEST.tsv" |
    while read -r p; do [[ -f "$root/$p" ]] && echo "$(stat -c %s "$root/$p") $p"; done |
    sort -n | head -n 8 | cut -d' ' -f2)
count=$(find "$work/scenarios" -name '*.xml' | wc -l)
[[ $count -ge 3 ]] || fail "fewer than 3 corpus scenarios found"
configs="$(dirname "$bin")/../../configs"
[[ -f "$configs/planner.yaml" ]] || configs="$here/../../configs"
cp -r "$configs" "$work/budget_off"
sed -i 's/^\(  cycle_budget_work:\) *[0-9]*/\1 0/' "$work/budget_off/planner.yaml"
grep -q '^  cycle_budget_work: 0$' "$work/budget_off/planner.yaml" || fail "could not turn the budget off"
cp -r "$work/budget_off" "$work/slow_approach"
sed -i -e 's/^\(  approach_speed_factors:\).*/\1 [0.5]/' \
    -e 's/^\(  initial_steering_factors:\).*/\1 [0.5]/' "$work/slow_approach/planner.yaml"
mv "$work/budget_off/planner.yaml" "$work/budget_off/off.yaml"
mv "$work/slow_approach/planner.yaml" "$work/slow_approach/slow.yaml"

# The reference: a plain batch on this machine.
rc=0
"$bin" batch "$work/scenarios" --out "$work/plain" --jobs 2 \
    --config "$work/budget_off/off.yaml" > "$work/log/plain.out" 2>&1 || rc=$?
[[ $rc -le 1 && -f "$work/plain/summary.csv" ]] || fail "the plain batch failed (exit $rc)"

wait_job() {
    local job="$1" state=""
    for _ in $(seq 1200); do
        state="$(scontrol show job "$job" 2> /dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')"
        case "$state" in
            COMPLETED) return 0 ;;
            FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE)
                fail "job $job ended $state" ;;
        esac
        sleep 0.5
    done
    fail "job $job did not finish in 10 minutes (state '$state')"
}

# Statuses, validity and TR1 of A equal B's, scenario by scenario (frenetix summary --compare).
same_outcomes() {
    local a="$1" b="$2" out="$3" counts
    counts="$("$bin" summary --compare "$a" "$b" --out "$out")"
    echo "  $counts"
    [[ "$counts" == *"only in A 0, only in B 0; TR1 (valid in both) lower in B 0, higher 0"* ]] ||
        fail "$a and $b differ: $counts"
    [[ "$counts" != *"not in both"* ]] || fail "$a and $b hold other scenarios: $counts"
    awk -F'\t' 'NR > 1 && ($2 != $3 || $4 != $5 || $6 != $7) { bad = 1; print "  differs: " $0 }
        END { exit bad }' "$out/compare.tsv" || fail "$a and $b differ in a status"
    [[ $(($(wc -l < "$out/compare.tsv") - 1)) -eq $count ]] || fail "not $count rows in $out"
}

read -r array merge < <("$here/submit.sh" "$work/scenarios" "$work/run" --shards 3 --cpus 1 \
    --mem 512M --time 00:20:00 --config "$work/budget_off/off.yaml" --frenetix "$bin")
echo "submitted array $array and merge $merge"
wait_job "$merge"
for k in 1 2 3; do
    [[ -f "$work/run/shard-$k/summary.csv" ]] || fail "shard $k wrote no summary"
done
echo "merged ($((SECONDS - started)) s):"
sed 's/^/  /' "$work/run/merged/report.txt"
same_outcomes "$work/plain" "$work/run/merged" "$work/cmp_run"

# A sweep of two configs: its first column is the plain batch again.
sweep_job="$("$here/sweep.sh" "$work/scenarios" "$work/sweep" --config "$work/budget_off/off.yaml" \
    --config "$work/slow_approach/slow.yaml" --shards 2 --cpus 1 --mem 512M --time 00:20:00 \
    --frenetix "$bin")"
wait_job "$sweep_job"
echo "sweep ($((SECONDS - started)) s):"
sed 's/^/  /' "$work/sweep/sweep/sweep.txt"
same_outcomes "$work/plain" "$work/sweep/off/merged" "$work/cmp_sweep"
[[ $(($(wc -l < "$work/sweep/sweep/sweep.tsv") - 1)) -eq $count ]] || fail "sweep.tsv has not $count rows"
head -n 1 "$work/sweep/sweep/sweep.tsv" | grep -q $'status off\tTR1 off\tstatus slow\tTR1 slow\tbest' ||
    fail "sweep.tsv's header: $(head -n 1 "$work/sweep/sweep/sweep.tsv")"
echo "passed: $count scenarios, 3 shards and a 2-config sweep on a real Slurm in $((SECONDS - started)) s"
