# A robot whose agent dies stops within 200 ms (issue #12): control drives
# YELLOW 0 at 2 m/s and is SIGKILLed.  radio never pushes a velocity older
# than max_age (100 ms) — it sends STOP — so the wheel voltages are 0 within
# 200 ms of simulated time after the last command; the firmware watchdog
# stays the last line.  Once at real time (every process on the simulator's
# CLOCK) and once in lockstep (launch --speed 1).  control runs as a "once"
# line: launch does not restart a killed script.  Prints the distance the
# robot travelled after the last command.
source "$(dirname "$0")/lib.sh"
sed 's/x = 0.0; y = 0.0; phi = 0.0;/x = -2.4; y = 0.0; phi = 0.0;/' "$TOP/config/scenarios/single.cfg" \
    >"$WORK/left.cfg"
cat >"$WORK/drive.profile" <<P
include sim-truth
once control --team YELLOW --id 0 velocity 2 0 0
P
for mode in realtime lockstep; do
    speed=(); [ $mode = lockstep ] && speed=(--speed 1)
    SCENARIO=$WORK/left.cfg LOGDIR=$WORK "$TOP/scripts/launch" "$WORK/drive.profile" "${speed[@]}" --duration 6 \
        --quiet --log "$WORK/$mode.lcm" >"$WORK/$mode.out" 2>&1 &
    launch_pid=$!
    for _ in $(seq 100); do pgrep -f -- "--id 0 velocity 2 0 0" >/dev/null && break; sleep 0.1; done
    sleep 1.4   # accelerated to 2 m/s (about 0.5 s) and driving
    for p in $(pgrep -x control); do
        [ "$(readlink "/proc/$p/fd/1")" = "$WORK/$mode.control.out" ] && victim=$p
    done
    kill -KILL "$victim"
    wait "$launch_pid"
    cat "$WORK/$mode.events"
    grep -q "control exited (status 137); a once process is not restarted" "$WORK/$mode.events"
    "$BIN/lcm-dump" --channel 'SIM_TRUTH|COMMANDS_YELLOW|PACKETS' "$WORK/$mode.lcm" >"$WORK/$mode.jsonl"
    python3 - "$WORK/$mode.jsonl" "$mode" <<'PY'
import json, math, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
truth = [e["msg"] for e in ev if e["channel"] == "SIM_TRUTH"]
cmds = [e["msg"] for e in ev if e["channel"] == "COMMANDS_YELLOW"]
t_kill = cmds[-1]["utime"]  # the last command the dead agent sent
def me(m):
    return next(r for r in m["robots"] if r["team"] == 0 and r["id"] == 0)
before = [m for m in truth if m["utime"] <= t_kill]
after = [m for m in truth if m["utime"] > t_kill]
v_kill = math.hypot(me(before[-1])["vx"], me(before[-1])["vy"])
t_v0 = next(m["utime"] for m in after if all(abs(v) < 1e-3 for v in me(m)["voltage"]))
rest = next((m for m in after if math.hypot(me(m)["vx"], me(m)["vy"]) < 0.01), after[-1])
x0, y0 = me(before[-1])["x"], me(before[-1])["y"]
dist = math.hypot(me(rest)["x"] - x0, me(rest)["y"] - y0)
print("RESULT %s: agent killed at %.3f m/s; wheel voltage 0 after %.0f ms (limit 200); standstill after %.0f ms, "
      "%.0f mm travelled" % (sys.argv[2], v_kill, (t_v0 - t_kill) / 1e3, (rest["utime"] - t_kill) / 1e3, dist * 1e3))
assert v_kill > 1.8, "the robot was not at 2 m/s when its agent died"
assert t_v0 - t_kill <= 200000
PY
done
