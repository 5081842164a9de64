# Match chain speed (issue #16: an 11 v 11 lockstep match chain >= 5x real
# time): scripts/launch match --speed max (scripts/profiles/match.profile:
# sim with 22 robots, every one running the firmware, DETECTIONS, no
# rendering; tracker, radio --sim, referee, per team its regie and actions;
# xb-logger), PRESET=11v11, for CHAIN_SECONDS (default 20) simulated seconds
# of the first half.  Baselines in the same run: the simulator alone,
# free-running on the same scenario (robots standing), and the 5 v 5 chain.
# Ratios are the simulator's own (first frame to last, start-up excluded).
source "$(dirname "$0")/../integ/lib.sh"
SECS=${CHAIN_SECONDS:-20}
chain() { # preset: scripts/profiles/match.profile in lockstep
    PRESET=$1 HALF=300 LOGDIR=$WORK "$TOP/scripts/launch" match --speed max --duration "$SECS" --quiet \
        --log "$WORK/chain$1.lcm" >"$WORK/chain$1.out" 2>&1
}
ratio() { sed -n 's/.*(x\([0-9.]*\)).*/\1/p' "$1" | tail -1; }
summary() { grep -o '[0-9.]* s simulated in .*' "$1" | tail -1; }
"$TOP/scripts/match-scenario" --preset 11v11 --out "$WORK/alone11.cfg"
"$BIN/sim" --config "$WORK/alone11.cfg" --speed max --duration "$SECS" --lcm-url memq:// 2>"$WORK/alone11.out"
chain 5v5
chain 11v11
for p in 5v5 11v11; do
    [ -n "$(ratio "$WORK/chain$p.sim.out")" ] || { echo "bench_match_chain_speed: the $p chain gave no ratio:" >&2; tail -5 "$WORK/chain$p.out" "$WORK/chain$p.sim.out" >&2; exit 1; }
done
echo "bench_match_chain_speed: match.profile in lockstep: sim + tracker + radio + referee + 2 x (regie + actions) + logger"
printf '%-52s %s\n' "baseline: sim alone, 11 v 11, free-running:" "$(summary "$WORK/alone11.out")"
printf '%-52s %s\n' "baseline: 5 v 5 chain (10 robots, SSL 2008 field):" "$(summary "$WORK/chain5v5.sim.out")"
printf '%-52s %s\n' "11 v 11 chain (22 robots, Division A):" "$(summary "$WORK/chain11v11.sim.out")"
grep -h "lockstep:" "$WORK/chain11v11.sim.out" | tail -1 || true
r=$(ratio "$WORK/chain11v11.sim.out")
awk -v r="$r" 'BEGIN { printf "11 v 11 chain: %.1fx real time (goal >= 5x: %s)\n", r, (r >= 5 ? "met" : "NOT met") }'
