# bench_match_sim: the simulator for an 11 v 11 match (22 robots, every one
# running the RoboCon firmware), no rendering, as fast as it goes: simulated
# seconds per wall second (target >= 50), against 1 robot and the 5 v 5 preset
# in the same run.
set -euo pipefail
: "${XB_BUILD:?}"
TOP=$(cd "$(dirname "$0")/../../.." && pwd)
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
SECS=${SIM_SECONDS:-20}
run() { # label scenario
    local t0 t1
    t0=$(date +%s.%N)
    "$XB_BUILD/bin/sim" --config "$2" --speed 0 --duration "$SECS" --lcm-url memq:// >/dev/null 2>&1
    t1=$(date +%s.%N)
    awk -v l="$1" -v s="$SECS" -v a="$t0" -v b="$t1" 'BEGIN { printf "%-34s %6.1f simulated s per wall s (%d s in %.2f s)\n", l, s / (b - a), s, b - a }'
}
"$TOP/scripts/match-scenario" --preset 11v11 --out "$W/m11.cfg"
"$TOP/scripts/match-scenario" --preset 5v5 --out "$W/m5.cfg"
"$TOP/scripts/match-scenario" --preset 5v5 --size 1 --out "$W/m1.cfg"
sed -i '/team = "BLUE"/d; s/^\(    { team = "YELLOW"; id = 0;.*}\),$/\1/' "$W/m1.cfg"
echo "bench_match_sim: sim --speed 0, no rendering, DETECTIONS + SIM_TRUTH to memq"
run "baseline: 1 robot" "$W/m1.cfg"
run "5 v 5 (10 robots, SSL 2008 field)" "$W/m5.cfg"
run "11 v 11 (22 robots, Division A)" "$W/m11.cfg"
