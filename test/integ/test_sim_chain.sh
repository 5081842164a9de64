# The whole chain in simulation (issue: launch scripts, recording, replay):
# sim renders frames -> vision -> tracker -> control (pose sequence) ->
# radio --sim -> sim.  Using only what the vision saw, the robot must end
# within 20 mm / 3 degrees of each of three poses (checked against SIM_TRUTH).
# Midway the tracker is killed with SIGKILL: launch restarts it, the robot
# stops meanwhile, then completes its task; the log is readable to the end;
# and the recorded DETECTIONS replayed into a fresh tracker reproduce the
# first tracker's OBJECTS exactly.
source "$(dirname "$0")/lib.sh"
cat >"$WORK/poses.txt" <<'S'
40 poses 0.9,0.4,90 -0.8,0.6,-135 0.2,-0.6,30
S
cat >"$WORK/chain.profile" <<P
include sim-chain
after 2
proc control --team YELLOW --id 0 script $WORK/poses.txt
P
SCENARIO=$TOP/config/scenarios/single.cfg LOGDIR=$WORK \
    "$TOP/scripts/launch" "$WORK/chain.profile" --duration 36 --no-frames --quiet --log "$WORK/chain.lcm" \
    >"$WORK/launch.out" 2>&1 &
launch_pid=$!
for _ in $(seq 100); do pgrep -f "script $WORK/poses.txt" >/dev/null && break; sleep 0.2; done
sleep 3   # the control script has been driving for 3 s: kill mid-task
# this chain's own tracker: the one writing into this run's output file
for p in $(pgrep -x tracker); do
    [ "$(readlink "/proc/$p/fd/1")" = "$WORK/chain.tracker.out" ] && tracker_pid=$p
done
kill_utime=$(date +%s%6N)
kill -KILL "$tracker_pid"
echo "killed tracker $tracker_pid at $kill_utime"
wait "$launch_pid"
cat "$WORK/chain.events"
grep -q "tracker exited (status 137), restarting" "$WORK/chain.events"
"$BIN/lcm-dump" "$WORK/chain.lcm" >"$WORK/dump.jsonl"
"$BIN/tracker" --replay "$WORK/chain.lcm" --out "$WORK/replay.lcm"
"$BIN/lcm-dump" --channel OBJECTS "$WORK/replay.lcm" >"$WORK/replay.jsonl"
python3 - "$WORK/dump.jsonl" "$WORK/replay.jsonl" "$kill_utime" <<'PY'
import json, math, sys
events = [json.loads(l) for l in open(sys.argv[1])]
kill_t = int(sys.argv[3])
truth = [(e["utime"], e["msg"]) for e in events if e["channel"] == "SIM_TRUTH"]
def robot(m):
    return next(r for r in m["robots"] if r["team"] == 0 and r["id"] == 0)
goals = [(0.9, 0.4, 90), (-0.8, 0.6, -135), (0.2, -0.6, 30)]
# each pose in turn: truth within 20 mm / 3 deg while (nearly) at rest
i, reached = 0, []
for k, (gx, gy, gphi) in enumerate(goals):
    while i < len(truth):
        t, m = truth[i]
        r = robot(m)
        d = math.hypot(r["x"] - gx, r["y"] - gy)
        a = abs((math.degrees(r["phi"]) - gphi + 180) % 360 - 180)
        v = math.hypot(r["vx"], r["vy"])
        i += 1
        if d < 0.020 and a < 3.0 and v < 0.05 and abs(r["omega"]) < 0.2:
            reached.append((k, t, d * 1000, a))
            break
    else:
        sys.exit("pose %d (%.2f, %.2f, %d deg) never reached; reached %s" % (k, gx, gy, gphi, reached))
for k, t, d, a in reached:
    print("pose %d reached %.1f s after the start: %.1f mm, %.2f deg off" % (k, (t - truth[0][0]) / 1e6, d, a))
# after the kill: no OBJECTS arrive; control must command only stops once its
# last pose is stale, and the robot must brake until the new tracker runs
objs_t = [e["utime"] for e in events if e["channel"] == "OBJECTS"]
# the outage: the longest pause in OBJECTS that begins around the kill
gap_start, gap_end = max(((a, b) for a, b in zip(objs_t, objs_t[1:]) if kill_t - 200000 <= a <= kill_t + 500000),
                         key=lambda p: p[1] - p[0])
cmds = [(e["utime"], e["msg"]["commands"][0]) for e in events if e["channel"] == "COMMANDS_YELLOW"]
blind = [c for t, c in cmds if gap_start + 300000 <= t <= gap_end]
moving = [c for c in blind if c["level"] != 0]
print("tracker down for %.2f s; %d commands meanwhile, %d of them not a stop" % ((gap_end - gap_start) / 1e6, len(blind), len(moving)))
assert blind and not moving, "control drove the robot without a fresh pose"
# from the first stop on the robot brakes (at least 1 m/s^2) or stands
t_stop = min(t for t, c in cmds if gap_start + 300000 <= t <= gap_end)
speed = [(t, math.hypot(robot(m)["vx"], robot(m)["vy"])) for t, m in truth if t_stop <= t <= gap_end]
v0, v1 = speed[0][1], speed[-1][1]
allowed = max(0.05, v0 - 1.0 * (speed[-1][0] - speed[0][0]) / 1e6)
print("robot braking while the tracker was down: %.3f m/s -> %.3f m/s in %.2f s (allowed %.3f)"
      % (v0, v1, (speed[-1][0] - speed[0][0]) / 1e6, allowed))
assert v1 <= allowed, "the robot did not brake while the tracker was down"
objs = [e["msg"] for e in events if e["channel"] == "OBJECTS"]
first = []
for m in objs:                       # the first tracker's messages: seq counts up from 0
    if m["seq"] != len(first):
        break
    first.append(m)
replay = [json.loads(l)["msg"] for l in open(sys.argv[2])]
same = sum(a == b for a, b in zip(first, replay))
print("RESULT 3 poses reached; replay: %d of the first tracker's %d OBJECTS identical; %d events in the log"
      % (same, len(first), len(events)))
assert len(first) > 100 and same == len(first), "replay differs from the recorded OBJECTS"
PY
