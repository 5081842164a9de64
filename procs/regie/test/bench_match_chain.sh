# bench_match_chain: the whole 11 v 11 match chain in lockstep (sim with 22
# firmware robots, tracker, radio, referee, two regies, two actions) as fast as
# it goes: simulated seconds per wall second (target >= 5), against the 5 v 5
# chain in the same run.
set -euo pipefail
: "${XB_BUILD:?}"
TOP=$(cd "$(dirname "$0")/../../.." && pwd)
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
HALF=${CHAIN_HALF:-20}
run() { # label preset
    local t0 t1
    t0=$(date +%s.%N)
    PRESET=$2 HALF=$HALF LOGDIR=$W "$TOP/scripts/match" --speed max --duration 900 --log "$W/$2.lcm" >"$W/$2.out" 2>&1
    t1=$(date +%s.%N)
    local sim_s
    sim_s=$("$TOP/scripts/match-summary" --json "$W/$2.lcm" | python3 -c 'import json,sys; print(json.load(sys.stdin)["frames"] * 0.02)')
    awk -v l="$1" -v s="$sim_s" -v a="$t0" -v b="$t1" \
        'BEGIN { printf "%-36s %6.1f simulated s per wall s (%.0f s of frames in %.1f s)\n", l, s / (b - a), s, b - a }'
}
echo "bench_match_chain: scripts/match --speed max, 2 x $HALF s"
run "baseline: 5 v 5 chain" 5v5
run "11 v 11 chain (22 robots, Division A)" 11v11
