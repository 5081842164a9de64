# The robot's motion through the real process set, against SIM_TRUTH, in
# the system's default configuration: control (YELLOW 0: a Lissajous circle
# of 1 m at 1 m/s, 3 periods) -> COMMANDS_YELLOW (with the tracked pose from
# OBJECTS) -> radio --sim (the pose as POSE packets) -> PACKETS -> sim
# (single scenario, the firmware) -> DETECTIONS -> tracker -> OBJECTS ->
# control.  Checked in the recorded log: POSE packets reached the robot, the
# robot drove the circle (radial RMS from SIM_TRUTH about the centre its start
# pose defines, heading held), the tracker kept it CONFIRMED.
# In lockstep (every process on the simulator's CLOCK, the simulator waiting
# for their answers each frame): the POSE age is the set's time, whatever the
# machine's load (in real time a loaded machine let the radio's clock run
# ahead of the capture times and the correction pulled the wrong way).
source "$(dirname "$0")/../../../test/integ/lib.sh"
export XB_CLOCK=sim XB_LOCKSTEP=1
start_logger "$WORK/motion.lcm" --channel='SIM_TRUTH|OBJECTS|COMMANDS_YELLOW|PACKETS|PROC_STATUS'
"$BIN/tracker" 2>"$WORK/tracker.err" &
PIDS+=($!)
tracker=$!
"$BIN/radio" --sim 2>"$WORK/radio.err" &
PIDS+=($!)
radio=$!
"$BIN/control" --team YELLOW --id 0 --duration 14 circle 1.0 3.1416 periods=3 >"$WORK/control.out" 2>&1 &
PIDS+=($!)
# The simulator starts once tracker, radio and control have joined.
"$BIN/sim" --config "$TOP/config/scenarios/single.cfg" --speed max --duration 16 --seed 5 \
    --lockstep tracker,radio,control-yellow-0 >"$WORK/sim.out" 2>&1 &
sim=$!
PIDS+=($sim)
# 16 simulated seconds as fast as the set answers; a sim not done in 120 s is stuck.
for _ in $(seq 240); do kill -0 "$sim" 2>/dev/null || break; sleep 0.5; done
if kill -0 "$sim" 2>/dev/null; then tail -3 "$WORK/sim.out"; echo "FAIL: sim did not finish its 16 s"; exit 1; fi
wait "$sim" || { cat "$WORK/sim.out"; echo "sim failed"; exit 1; }
sleep 0.5
kill -TERM "$tracker" "$radio"
wait "$tracker" || true
stop_logger
"$BIN/lcm-dump" "$WORK/motion.lcm" >"$WORK/motion.jsonl"
python3 - "$WORK/motion.jsonl" <<'PY'
import json, math, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
by = {}
for e in ev:
    if "msg" in e:
        by.setdefault(e["channel"], []).append(e["msg"])
def fail(m):
    print("FAIL:", m)
    sys.exit(1)
cmds = [c for m in by.get("COMMANDS_YELLOW", []) for c in m["commands"]]
with_pose = sum(1 for c in cmds if c["pose_valid"])
# POSE packets (code 0x0B) in the radio's byte stream: 13-byte frames.
poses = 0
for m in by.get("PACKETS", []):
    raw = bytes.fromhex(m["bytes"])  # lcm-dump writes byte arrays as hex
    for k in range(0, len(raw) - 12, 13):
        if raw[k] == 0xA5 and raw[k + 1] == 0x00 and (raw[k + 3] & 0x7F) == 0x0B:
            poses += 1
print("%d commands, %d with the tracked pose; %d POSE packets to YELLOW 0" % (len(cmds), with_pose, poses))
if with_pose < 0.8 * len(cmds): fail("commands without the tracked pose")
if poses < 300: fail("too few POSE packets")
truth = [(m["utime"], next(r for r in m["robots"] if r["team"] == 0 and r["id"] == 0)) for m in by["SIM_TRUTH"]]
moving = [i for i, (t, r) in enumerate(truth) if math.hypot(r["vx"], r["vy"]) > 0.02]
if not moving: fail("the robot never moved")
i0, i1 = moving[0], moving[-1]
s = truth[max(i0 - 1, 0)][1]
A = 0.5
cx, cy = s["x"] - A * math.cos(s["phi"]), s["y"] - A * math.sin(s["phi"])
rad = [math.hypot(r["x"] - cx, r["y"] - cy) - A for _, r in truth[i0:i1 + 1]]
rms = math.sqrt(sum(e * e for e in rad) / len(rad))
heading = max(abs(math.remainder(r["phi"] - s["phi"], 2 * math.pi)) for _, r in truth[i0:i1 + 1])
swept = 0.0
prev = None
for _, r in truth[i0:i1 + 1]:
    a = math.atan2(r["y"] - cy, r["x"] - cx)
    if prev is not None:
        swept += math.remainder(a - prev, 2 * math.pi)
    prev = a
speed = max(math.hypot(r["vx"], r["vy"]) for _, r in truth[i0:i1 + 1])
objs = [o for o in by.get("OBJECTS", []) if truth[i0][0] <= o["utime"] <= truth[i1][0]]
confirmed = sum(1 for o in objs for r in o["robots"] if r["id"] == 0 and r["track_state"] == 1)
print("RESULT circle 1 m at 1 m/s through control, radio, sim, tracker: radial RMS %.1f mm (max %.1f), heading "
      "within %.2f deg, %.2f turns in %.1f s, top speed %.2f m/s, %d/%d OBJECTS confirmed"
      % (rms * 1e3, max(abs(e) for e in rad) * 1e3, math.degrees(heading), abs(swept) / (2 * math.pi),
         (truth[i1][0] - truth[i0][0]) * 1e-6, speed, confirmed, len(objs)))
if abs(abs(swept) / (2 * math.pi) - 3) > 0.1: fail("not three turns")
if speed < 0.95: fail("not at 1 m/s")
if rms > 0.010: fail("radial RMS above 10 mm")
if math.degrees(heading) > 2: fail("heading not held")
if confirmed < 0.95 * len(objs): fail("track not confirmed throughout")
PY
