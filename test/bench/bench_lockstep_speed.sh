# Lockstep speed (issue #11): the 60 s control-level demonstration
# (config/demo-control-levels.txt) in lockstep as fast as possible, with 12
# robots, tracker, radio and the agent, from the simulator's DETECTIONS (goal:
# <= 6 s wall, >= 10x real time), and 20 s of it with rendering and vision
# (goal: >= 2x).  Baseline in the same run: the simulator alone, free-running
# (no lockstep, no other process) on the same scenario, which bounds what the
# lockstep chain can reach.  Wall times are the simulator's own, from the
# first frame to the last (process start-up excluded).
source "$(dirname "$0")/../integ/lib.sh"
cat >"$WORK/demo-truth.profile" <<P
include sim-truth
once control --team YELLOW --id 0 script $TOP/config/demo-control-levels.txt
P
# demo.cfg's six robots and six more standing along the touch lines: 12
sed 's|^    { team = "BLUE";   id = 2; x =  1.20; y = -1.30; phi = 3.14159; }$|&,\
    { team = "YELLOW"; id = 3; x = -2.0; y = 1.7; phi = 0.0; }, { team = "YELLOW"; id = 4; x = 0.0; y = 1.7; phi = 0.0; },\
    { team = "YELLOW"; id = 5; x = 2.0; y = 1.7; phi = 0.0; }, { team = "BLUE"; id = 3; x = -2.0; y = -1.7; phi = 0.0; },\
    { team = "BLUE"; id = 4; x = 0.0; y = -1.7; phi = 0.0; }, { team = "BLUE"; id = 5; x = 2.0; y = -1.7; phi = 0.0; }|' \
    "$TOP/config/scenarios/demo.cfg" >"$WORK/demo12.cfg"
export SCENARIO=$WORK/demo12.cfg LOGDIR=$WORK
"$BIN/sim" --config "$SCENARIO" --speed max --duration 20 2>"$WORK/alone.out"
"$BIN/sim" --config "$SCENARIO" --speed max --duration 5 --render 2>"$WORK/alone-render.out"
"$TOP/scripts/launch" "$WORK/demo-truth.profile" --speed max --duration 60 --quiet --log "$WORK/truth.lcm" \
    >"$WORK/truth.out" 2>&1
"$TOP/scripts/launch" demo --speed max --duration 20 --quiet --no-frames --log "$WORK/render.lcm" \
    >"$WORK/render.out" 2>&1
summary() { grep -o '[0-9.]* s simulated in .*' "$1" | tail -1; }
ratio() { sed -n 's/.*(x\([0-9.]*\)).*/\1/p' "$1" | tail -1; }
robots=$(grep -o '[0-9]* robots' "$WORK/truth.sim.out" | head -1)
echo "scenario demo.cfg plus six robots, $robots"
printf '%-58s %s\n' "baseline: sim alone, free-running, no rendering:" "$(summary "$WORK/alone.out")"
printf '%-58s %s\n' "baseline: sim alone, free-running, rendering:" "$(summary "$WORK/alone-render.out")"
printf '%-58s %s\n' "lockstep demo, sim DETECTIONS + tracker + radio + control:" "$(summary "$WORK/truth.sim.out")"
printf '%-58s %s\n' "lockstep demo, rendered frames + vision + the rest:" "$(summary "$WORK/render.sim.out")"
grep -h "lockstep:" "$WORK/truth.sim.out" "$WORK/render.sim.out"
python3 - "$(ratio "$WORK/truth.sim.out")" "$(ratio "$WORK/render.sim.out")" <<'PY'
import sys
truth, render = float(sys.argv[1]), float(sys.argv[2])
print("ratio to real time: %.1fx without rendering (goal >= 10x: 60 s in %.1f s wall, %s), %.1fx with rendering "
      "and vision (goal >= 2x: %s)" % (truth, 60 / truth, "met" if truth >= 10 else "NOT met", render,
                                       "met" if render >= 2 else "NOT met"))
PY
