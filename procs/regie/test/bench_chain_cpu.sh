# bench_chain_cpu: where the CPU of the lockstep match chain goes, per
# process: CPU seconds (user + system, from /proc, polled every 0.5 s until
# the process ends) per simulated second, for the 11 v 11 chain and, as the
# baseline in the same run, the 5 v 5 chain (scripts/match --speed max, 2 x
# CHAIN_HALF s).  Unlike the wall-clock ratio (bench_match_chain.sh) this
# hardly depends on the load of a shared machine: at 5 x real time the whole
# chain may use at most 0.4 CPU s per simulated second on 2 cores, and since
# lockstep runs it mostly in series, rather 0.2.
set -euo pipefail
: "${XB_BUILD:?}"
TOP=$(cd "$(dirname "$0")/../../.." && pwd)
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
HALF=${CHAIN_HALF:-20}
TCK=$(getconf CLK_TCK)
descendants() { local p; for p in $(cat /proc/"$1"/task/*/children 2>/dev/null); do echo "$p"; descendants "$p"; done; }
# pid, name, CPU ticks of every descendant of $1, until $1 ends
poll() {
    local top=$1 p s name
    while kill -0 "$top" 2>/dev/null; do
        for p in $(descendants "$top"); do
            s=$(cat /proc/"$p"/stat 2>/dev/null) || continue
            name=${s#*(}; name=${name%%)*}
            set -- ${s##*) } # from field 3 (state) on: utime, stime are fields 14, 15
            echo "$p $name $((${12} + ${13}))"
        done
        sleep 0.5
    done
}
run() { # label preset
    PRESET=$2 HALF=$HALF LOGDIR=$W "$TOP/scripts/match" --speed max --duration 900 --log "$W/$2.lcm" >"$W/$2.out" 2>&1 &
    local pid=$! t0 t1
    t0=$(date +%s.%N)
    poll "$pid" >"$W/$2.cpu"
    wait "$pid" || true
    t1=$(date +%s.%N)
    local sim_s
    sim_s=$("$TOP/scripts/match-summary" --json "$W/$2.lcm" | python3 -c 'import json,sys; print(json.load(sys.stdin)["frames"] * 0.02)')
    echo "$1: $sim_s simulated s in $(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }') wall s (with start, summary)"
    awk -v tck="$TCK" -v sim="$sim_s" '
        { last[$1] = $3; name[$1] = $2 }
        END {
            for (p in last) cpu[name[p]] += last[p] / tck
            for (n in cpu) if (n ~ /^(sim|tracker|radio|referee|regie|actions|xb-logger)$/) { total += cpu[n]; printf "  %-10s %6.3f CPU s per simulated s\n", n, cpu[n] / sim }
            printf "  %-10s %6.3f CPU s per simulated s (the chain and its logger)\n", "total", total / sim
        }' "$W/$2.cpu" | sort -k2 -n -r
}
echo "bench_chain_cpu: scripts/match --speed max, 2 x $HALF s, CPU per process (load $(cut -d' ' -f1-3 /proc/loadavg))"
run "baseline: 5 v 5 chain" 5v5
run "11 v 11 chain (22 robots, Division A)" 11v11
