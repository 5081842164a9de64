# End to end: radio --sim between an agent's COMMANDS and the simulator.
# radio-cmd commands YELLOW 2 at body velocity 0.5 m/s forward and BLUE 1 to
# a Lissajous circle; radio turns that into PACKETS, sim's firmware drives
# the robots, the reply bytes come back as PACKETS_REPLY and radio publishes
# STATUS.  Checked in the lcm-logger log: STATUS of both robots at their
# levels, the battery and kicker voltage the sim feeds the firmware, the
# robots' motion in SIM_TRUTH, and the robots nobody commanded at rest.
source "$(dirname "$0")/../../../test/integ/lib.sh"
start_logger "$WORK/e2e.lcm"
"$BIN/sim" --speed 1 --duration 4 --epoch 1700000000000000 >"$WORK/sim.out" 2>&1 &
SIM=$!
PIDS+=("$SIM")
"$BIN/radio" --sim --config "$TOP/config/radio.cfg" >"$WORK/radio.out" 2>&1 &
RADIO=$!
PIDS+=("$RADIO")
sleep 0.3
"$BIN/radio-cmd" --channel COMMANDS_YELLOW --team YELLOW --duration 2 \
    --cmd "id=2 level=body_velocity vx=0.5 vy=0 omega=0" >"$WORK/cmd-y.out" 2>&1 &
CMD=$!
"$BIN/radio-cmd" --channel COMMANDS_BLUE --team BLUE --duration 2 \
    --cmd "id=1 level=lissajous amp_x=0.2 amp_y=0.2 period_x=2 period_y=2 phase=1.5708 periods=1" \
    >"$WORK/cmd-b.out" 2>&1 || { cat "$WORK/cmd-b.out"; exit 1; }
wait "$CMD" || { cat "$WORK/cmd-y.out"; exit 1; }
wait "$SIM" || { cat "$WORK/sim.out"; echo "sim failed"; exit 1; }
kill -TERM "$RADIO"; wait "$RADIO" 2>/dev/null || true
stop_logger
"$BIN/lcm-dump" "$WORK/e2e.lcm" | python3 -c '
import json, math, sys
ev = {}
for line in sys.stdin:
    e = json.loads(line)
    if "msg" in e:
        ev.setdefault(e["channel"], []).append(e["msg"])
def fail(m):
    print("FAIL:", m); sys.exit(1)
status = ev.get("STATUS", [])
y2 = [s for s in status if s["team"] == 0 and s["id"] == 2]
b1 = [s for s in status if s["team"] == 1 and s["id"] == 1]
print("STATUS: %d messages, %d of Y2, %d of B1" % (len(status), len(y2), len(b1)))
if not any(s["level"] == 4 for s in y2): fail("no STATUS of Y2 at level 4 (body velocity)")
if not any(s["level"] == 6 for s in b1): fail("no STATUS of B1 at level 6 (Lissajous)")
if not any(abs(s["battery"] - 14.8) < 0.2 and s["kicker_voltage"] > 20 for s in y2):
    fail("STATUS does not carry the battery and kicker voltage the sim feeds")
truth = ev["SIM_TRUTH"]
def track(team, rid):
    return [next(r for r in m["robots"] if r["team"] == team and r["id"] == rid) for m in truth]
y = track(0, 2)
dx = y[-1]["x"] - y[0]["x"]
b = track(1, 1)
span = max(math.hypot(p["x"] - b[0]["x"], p["y"] - b[0]["y"]) for p in b)
rest = max(math.hypot(t[-1]["x"] - t[0]["x"], t[-1]["y"] - t[0]["y"])
           for t in (track(0, i) for i in (0, 1, 3, 4, 5)))
print("Y2 drove %.3f m forward; B1 went up to %.3f m from its start (circle of 0.4 m); idle robots moved %.4f m" % (dx, span, rest))
if dx < 0.6: fail("Y2 did not follow the body velocity command")
if not 0.3 < span < 0.55: fail("B1 did not drive the 0.4 m circle")
if rest > 0.01: fail("robots nobody commanded moved")
sim = [m for m in ev.get("PROC_STATUS", []) if m["name"] == "sim"]
if not sim or sim[-1]["bad_input"] != 0: fail("sim PROC_STATUS missing or bad input counted")
print("RESULT radio + sim + firmware end to end ok")'
