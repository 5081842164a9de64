# Lockstep determinism (issue #11): the same profile, scenario and seed, run
# twice with `launch --speed max`, give byte-identical OBJECTS, COMMANDS,
# PACKETS, DETECTIONS, STATUS and SIM_TRUTH (no wall-clock field is left in
# them: a lockstep run has a fixed epoch), but for one message at the very end
# that the shutdown may cut.  Both chains: rendered frames through vision, and
# the simulator's DETECTIONS with 12 robots; a control pose sequence closes the
# loop.
source "$(dirname "$0")/lib.sh"
cat >"$WORK/poses.txt" <<'S'
30 poses 0.9,0.4,90 -0.8,0.6,-135
S
for chain in sim-chain sim-truth; do
    cat >"$WORK/$chain.profile" <<P
include $chain
once control --team YELLOW --id 0 script $WORK/poses.txt
P
    for run in 1 2; do
        LOGDIR=$WORK "$TOP/scripts/launch" "$WORK/$chain.profile" --speed max --duration 6 --no-frames --quiet \
            --log "$WORK/$chain.$run.lcm" >"$WORK/$chain.$run.out" 2>&1
        cat "$WORK/$chain.$run.sim.out"
    done
done
python3 - "$WORK" "$TOP/procs/tracker/test" <<'PY'
import sys
sys.path.insert(0, sys.argv[2])
from lcmlog import payloads
work = sys.argv[1]
for chain in ("sim-chain", "sim-truth"):
    for ch in ("DETECTIONS", "OBJECTS", "COMMANDS_YELLOW", "PACKETS", "STATUS", "SIM_TRUTH"):
        a, b = (payloads("%s/%s.%d.lcm" % (work, chain, r), ch) for r in (1, 2))
        same = sum(x == y for x, y in zip(a, b))
        print("%-9s %-15s run 1: %4d, run 2: %4d, identical: %4d" % (chain, ch, len(a), len(b), same))
        # 6 s at 50 Hz: about 300 frames, each answered.  Identical message by
        # message; only the very last one may be missing from one run: the
        # answer to the final frame races the set's shutdown (seen once: PACKETS
        # 305 / 304 at the run's end).
        n = min(len(a), len(b))
        assert n >= 250 and a[:n] == b[:n] and abs(len(a) - len(b)) <= 1, \
            "%s %s differ between the two runs" % (chain, ch)
print("RESULT two lockstep runs byte-identical message by message (rendered chain and sim-truth, 12 robots; at most a last message cut by the shutdown)")
PY
