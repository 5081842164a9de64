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
25 poses 0.6,0.3,90 -0.4,0.5,-135 0.2,-0.5,30
S
cat >"$WORK/chain.profile" <<P
include sim-chain
after 2
proc control --team YELLOW --id 0 script $WORK/poses.txt
P
SCENARIO=$TOP/config/scenarios/single.cfg LOGDIR=$WORK \
    "$TOP/scripts/launch" "$WORK/chain.profile" --duration 34 --no-frames --quiet --log "$WORK/chain.lcm" \
    >"$WORK/launch.out" 2>&1 &
launch_pid=$!
sleep 12
tracker_pid=$(pgrep -x tracker | head -1)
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
goals = [(0.6, 0.3, 90), (-0.4, 0.5, -135), (0.2, -0.5, 30)]
# each pose in turn: truth within 20 mm / 3 deg, at rest for 0.3 s
i, reached = 0, []
for k, (gx, gy, gphi) in enumerate(goals):
    still_since = None
    while i < len(truth):
        t, m = truth[i]
        r = robot(m)
        d = math.hypot(r["x"] - gx, r["y"] - gy)
        a = abs((math.degrees(r["phi"]) - gphi + 180) % 360 - 180)
        v = math.hypot(r["vx"], r["vy"])
        i += 1
        if d < 0.020 and a < 3.0 and v < 0.02 and abs(r["omega"]) < 0.05:
            still_since = still_since or t
            if t - still_since >= 300000:
                reached.append((k, t, d * 1000, a))
                break
        else:
            still_since = None
    else:
        sys.exit("pose %d (%.2f, %.2f, %d deg) never reached; reached %s" % (k, gx, gy, gphi, reached))
for k, t, d, a in reached:
    print("pose %d reached %.1f s after the start: %.1f mm, %.2f deg off" % (k, (t - truth[0][0]) / 1e6, d, a))
# after the kill: the robot stops (control sees no fresh OBJECTS) until the new tracker runs
after = [(t, robot(m)) for t, m in truth if kill_t + 600000 <= t <= kill_t + 900000]
speeds = [math.hypot(r["vx"], r["vy"]) for _, r in after]
print("speed 0.6-0.9 s after the kill: max %.3f m/s" % max(speeds))
assert speeds and max(speeds) < 0.05, "the robot did not stop while the tracker was down"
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
assert len(first) > 200 and same == len(first), "replay differs from the recorded OBJECTS"
PY
