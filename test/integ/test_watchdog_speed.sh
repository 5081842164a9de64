# The firmware watchdog holds at any speed (issue #11): every process runs on
# the simulator's CLOCK, so at x3 the robots hear from the radio as often in
# simulated time as at x1 and the watchdog never trips while the radio lives;
# when the radio is SIGKILLed (a "once" line: launch does not bring it back)
# the firmware stops the robot 200 ms of simulated time after the last
# packet.  Real time, x3, and lockstep x3 (the simulator names the dead radio
# MISSING and goes on).
source "$(dirname "$0")/lib.sh"
sed 's/x = 0.0; y = 0.0; phi = 0.0;/x = -2.4; y = 0.0; phi = 0.0;/' "$TOP/config/scenarios/single.cfg" \
    >"$WORK/left.cfg"
for mode in x1 x3 lockstep-x3; do
    speed=() simspeed=1; case $mode in x3) simspeed=3 ;; lockstep-x3) speed=(--speed 3) ;; esac
    cat >"$WORK/$mode.profile" <<P
proc sim --config $WORK/left.cfg --speed $simspeed
proc tracker
once radio --sim
proc control --team YELLOW --id 0 velocity 1 0 0
P
    LOGDIR=$WORK "$TOP/scripts/launch" "$WORK/$mode.profile" "${speed[@]}" --duration 5 --quiet \
        --log "$WORK/$mode.lcm" >"$WORK/$mode.out" 2>&1 &
    launch_pid=$!
    for _ in $(seq 100); do pgrep -f -- "--id 0 velocity 1 0 0" >/dev/null && break; sleep 0.1; done
    sleep 1.0
    for p in $(pgrep -x radio); do
        [ "$(readlink "/proc/$p/fd/1")" = "$WORK/$mode.radio.out" ] && victim=$p
    done
    kill -KILL "$victim"
    wait "$launch_pid"
    "$BIN/lcm-dump" --channel 'SIM_TRUTH|PACKETS|STATUS|COMMANDS_YELLOW' "$WORK/$mode.lcm" >"$WORK/$mode.jsonl"
    python3 - "$WORK/$mode.jsonl" "$mode" <<'PY'
import json, math, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
truth = [e["msg"] for e in ev if e["channel"] == "SIM_TRUTH"]
t_last = [e["msg"]["utime"] for e in ev if e["channel"] == "PACKETS"][-1]  # the radio's death
t_end = truth[-1]["utime"]
commanded = sum(1 for e in ev if e["channel"] == "COMMANDS_YELLOW" and e["msg"]["utime"] > t_last)
def me(m):
    return next(r for r in m["robots"] if r["team"] == 0 and r["id"] == 0)
driving = [m for m in truth if t_last - 200000 <= m["utime"] <= t_last]
v_min = min(math.hypot(me(m)["vx"], me(m)["vy"]) for m in driving)
flagged = [e["msg"] for e in ev if e["channel"] == "STATUS" and e["msg"]["utime"] < t_last and e["msg"]["watchdog"]]
t_v0 = next(m["utime"] for m in truth if m["utime"] > t_last and all(abs(v) < 1e-3 for v in me(m)["voltage"]))
print("RESULT %s: driving at >= %.3f m/s, %d watchdog flags while the radio lived; radio dead for the last %.2f s "
      "(%d commands meanwhile): voltage 0 after %.1f ms"
      % (sys.argv[2], v_min, len(flagged), (t_end - t_last) / 1e6, commanded, (t_v0 - t_last) / 1e3))
assert v_min > 0.9 and not flagged, "the watchdog tripped while the radio was alive"
assert t_end - t_last > 300000 and commanded > 10
# watchdog 200 ms; firmware cycle 1.6 ms, SIM_TRUTH every 10 ms, transport (x3 in simulated time)
assert 200000 <= t_v0 - t_last <= 225000
PY
done
