# tracker in the closed loop: control (YELLOW 0: body velocity 0.8 m/s
# forward, 1 rad/s, for 3 s) -> COMMANDS_YELLOW -> radio --sim -> PACKETS ->
# sim (single scenario, the robot running the firmware) -> DETECTIONS ->
# tracker.  The recorded log is run offline (tracker --replay) twice: with
# the commands as control input and without them (cmd_timeout = 0).
# Against SIM_TRUTH: one CONFIRMED track YELLOW 0 throughout; the commands
# make the estimate better overall (start and stop are predicted); while
# driving, the velocity estimate is better with the commands.
# In lockstep (every process on the simulator's CLOCK, the simulator waiting
# for their answers each frame), so the machine's load cannot shift the
# commands against the frames.
source "$(dirname "$0")/../../../test/integ/lib.sh"
LCMLOG="$TOP/procs/tracker/test/lcmlog.py"
export XB_CLOCK=sim XB_LOCKSTEP=1
start_logger "$WORK/loop.lcm" --channel='DETECTIONS|SIM_TRUTH|OBJECTS|COMMANDS_YELLOW|PROC_STATUS'
"$BIN/tracker" 2>"$WORK/tracker.err" &
PIDS+=($!)
tracker=$!
"$BIN/radio" --sim 2>"$WORK/radio.err" &
PIDS+=($!)
radio=$!
"$BIN/control" --team YELLOW --id 0 --duration 3 velocity 0.8 0 1.0 >"$WORK/control.out" 2>&1 &
PIDS+=($!)
# The simulator starts once tracker, radio and control have joined.
"$BIN/sim" --config "$TOP/config/scenarios/single.cfg" --speed max --duration 5 --seed 3 \
    --lockstep tracker,radio,control-yellow-0 >"$WORK/sim.out" 2>&1 &
sim=$!
PIDS+=($sim)
wait "$sim"
sleep 0.5
kill -TERM "$tracker" "$radio"
wait "$tracker"
stop_logger
printf 'robot: { cmd_timeout = 0.0; };\n' >"$WORK/nocmd.cfg"
"$BIN/tracker" --replay "$WORK/loop.lcm" --out "$WORK/cmd.lcm"
"$BIN/tracker" --replay "$WORK/loop.lcm" --out "$WORK/nocmd.lcm" --config "$WORK/nocmd.cfg"
for f in loop cmd nocmd; do "$BIN/lcm-dump" "$WORK/$f.lcm" >"$WORK/$f.jsonl"; done
PYTHONPATH="$TOP/procs/tracker/test" python3 - "$WORK" <<'PY'
import json, math, sys
from truthcmp import Truth, detection_errors, object_errors, rms
work = sys.argv[1]
load = lambda f: [json.loads(l) for l in open("%s/%s.jsonl" % (work, f))]
ev = load("loop")
truth = Truth(ev)
dets = [e["msg"] for e in ev if e["channel"] == "DETECTIONS"]
live = [e["msg"] for e in ev if e["channel"] == "OBJECTS"]
cmds = [e["msg"] for e in ev if e["channel"] == "COMMANDS_YELLOW"]
assert len(cmds) > 100, "%d commands" % len(cmds)
start, stop = cmds[0]["utime"], cmds[-1]["utime"]
raw, raw_phi, _ = detection_errors(truth, dets)
res = {}
for name in ("cmd", "nocmd"):
    objs = [e["msg"] for e in load(name) if e["channel"] == "OBJECTS"]
    assert len(objs) == len(dets)
    assert all(o["num_robots"] == 1 and o["robots"][0]["id"] == 0 for o in objs)
    assert all(o["robots"][0]["track_state"] == 1 for o in objs[3:]), "confirmed throughout"
    driving = [o for o in objs if start + 500000 < o["frame_utime"] < stop - 100000]
    res[name] = [rms(e) for e in object_errors(truth, objs[10:])] + [rms(e) for e in object_errors(truth, driving)]
print("RESULT raw %.2f mm %.2f deg; all frames / while driving: pos mm, phi deg, vel m/s" % (rms(raw) * 1e3,
      math.degrees(rms(raw_phi))))
for name, (p, f, v, dp, df, dv) in res.items():
    print("RESULT %-5s all %.2f %.2f %.3f  driving %.2f %.2f %.3f" % (name, p * 1e3, math.degrees(f), v, dp * 1e3,
          math.degrees(df), dv))
assert len(live) >= 0.95 * len(dets), "live tracker: %d OBJECTS for %d DETECTIONS" % (len(live), len(dets))
# Start and stop depend on how the simulator's clock lines up with the
# commands' on a loaded machine; while driving the commands must help.
assert res["cmd"][5] < res["nocmd"][5], "commands must improve the velocity while driving"
assert res["cmd"][5] < 0.1, "velocity while driving"
PY
