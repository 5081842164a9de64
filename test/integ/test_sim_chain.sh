# The whole chain in simulation (issue: launch scripts, recording, replay):
# sim renders frames -> vision -> tracker -> control (pose sequence) ->
# radio --sim -> sim.  Using only what the vision saw, the robot must end
# within 20 mm / 3 degrees of each of three poses (checked against
# SIM_TRUTH), twice:
#  1. in lockstep as fast as possible (launch --speed max);
#  2. at real time (every process on the simulator's CLOCK), where midway
#     the tracker is killed with SIGKILL: launch restarts it, the robot stops
#     meanwhile, then completes its task; the log is readable to the end, and
#     tracker --replay of it reproduces both trackers' OBJECTS exactly (from
#     the INPUTS they recorded), whatever the load made them lose.
# The two runs must reach the same poses: each within 20 mm / 3 degrees of
# the goal, so within 40 mm / 6 degrees of each other.  All times are message
# times: the set's clock.
source "$(dirname "$0")/lib.sh"
cat >"$WORK/poses.txt" <<'S'
40 poses 0.9,0.4,90 -0.8,0.6,-135 0.2,-0.6,30
S
cat >"$WORK/chain.profile" <<P
include sim-chain
after 2
once control --team YELLOW --id 0 script $WORK/poses.txt
P
export SCENARIO=$TOP/config/scenarios/single.cfg LOGDIR=$WORK
"$TOP/scripts/launch" "$WORK/chain.profile" --speed max --duration 15 --no-frames --quiet --log "$WORK/fast.lcm" \
    >"$WORK/fast.out" 2>&1
cat "$WORK/fast.events"
"$TOP/scripts/launch" "$WORK/chain.profile" --duration 18 --no-frames --quiet --log "$WORK/chain.lcm" \
    >"$WORK/launch.out" 2>&1 &
launch_pid=$!
for _ in $(seq 100); do pgrep -f "script $WORK/poses.txt" >/dev/null && break; sleep 0.2; done
sleep 3   # the control script has been driving for 3 s: kill mid-task
# this chain's own tracker: the one writing into this run's output file
for p in $(pgrep -x tracker); do
    [ "$(readlink "/proc/$p/fd/1")" = "$WORK/chain.tracker.out" ] && tracker_pid=$p
done
kill -KILL "$tracker_pid"
echo "killed tracker $tracker_pid"
wait "$launch_pid"
cat "$WORK/chain.events"
grep -q "tracker exited (status 137), restarting" "$WORK/chain.events"
"$BIN/lcm-dump" "$WORK/fast.lcm" >"$WORK/fast.jsonl"
"$BIN/lcm-dump" "$WORK/chain.lcm" >"$WORK/dump.jsonl"
"$BIN/tracker" --replay "$WORK/chain.lcm" --out "$WORK/replay.lcm" | tee "$WORK/replay.out"
"$BIN/lcm-dump" --channel OBJECTS "$WORK/replay.lcm" >"$WORK/replay.jsonl"
python3 - "$WORK/fast.jsonl" "$WORK/dump.jsonl" "$WORK/replay.jsonl" <<'PY'
import json, math, sys
goals = [(0.9, 0.4, 90), (-0.8, 0.6, -135), (0.2, -0.6, 30)]
def robot(m):
    return next(r for r in m["robots"] if r["team"] == 0 and r["id"] == 0)
def reach(events, label):
    """Each pose in turn: truth within 20 mm / 3 deg while (nearly) at rest."""
    truth = [(e["msg"]["utime"], e["msg"]) for e in events if e["channel"] == "SIM_TRUTH"]
    t_start = next(e["msg"]["utime"] for e in events if e["channel"] == "COMMANDS_YELLOW")
    i, reached = 0, []
    for k, (gx, gy, gphi) in enumerate(goals):
        while i < len(truth):
            t, m = truth[i]
            r = robot(m)
            d = math.hypot(r["x"] - gx, r["y"] - gy)
            a = abs((math.degrees(r["phi"]) - gphi + 180) % 360 - 180)
            i += 1
            if d < 0.020 and a < 3.0 and math.hypot(r["vx"], r["vy"]) < 0.05 and abs(r["omega"]) < 0.2:
                reached.append((r["x"], r["y"], math.degrees(r["phi"])))
                print("%s: pose %d reached %.2f s after the script started: %.1f mm, %.2f deg off"
                      % (label, k, (t - t_start) / 1e6, d * 1000, a))
                break
        else:
            sys.exit("%s: pose %d (%.2f, %.2f, %d deg) never reached" % (label, k, gx, gy, gphi))
    return reached
fast_events = [json.loads(l) for l in open(sys.argv[1])]
events = [json.loads(l) for l in open(sys.argv[2])]
fast, slow = reach(fast_events, "lockstep max"), reach(events, "real time")
for k, (a, b) in enumerate(zip(fast, slow)):
    d, dphi = math.hypot(a[0] - b[0], a[1] - b[1]), abs((a[2] - b[2] + 180) % 360 - 180)
    print("pose %d: lockstep and real time %.1f mm, %.2f deg apart" % (k, d * 1000, dphi))
    assert d < 0.040 and dphi < 6.0
truth = [(e["msg"]["utime"], e["msg"]) for e in events if e["channel"] == "SIM_TRUTH"]
cmds = [(e["msg"]["utime"], e["msg"]["commands"][0], e["msg"]["frame_utime"])
        for e in events if e["channel"] == "COMMANDS_YELLOW"]
# the outage: the longest pause in OBJECTS.  control stops 0.25 s after its last
# OBJECTS arrived (its own receive time): 0.15 s slack for delivery under load.
objs = [e["msg"] for e in events if e["channel"] == "OBJECTS"]
objs_t = [m["utime"] for m in objs]
gap_start, gap_end = max(zip(objs_t, objs_t[1:]), key=lambda p: p[1] - p[0])
# A command answering a frame the restarted tracker delivered is not blind, however
# control's clock stamped it (it may be behind the new tracker's); timer commands
# (frame_utime 0) and answers to the old tracker's frames are.
old_frame = next(m["frame_utime"] for m in objs if m["utime"] == gap_start)
blind = [c for t, c, fu in cmds
         if t >= gap_start + 400000 and (0 < fu <= old_frame or (fu == 0 and t <= gap_end - 20000))]
moving = [c for c in blind if c["level"] != 0]
print("tracker down for %.2f s; %d commands meanwhile, %d of them not a stop"
      % ((gap_end - gap_start) / 1e6, len(blind), len(moving)))
assert gap_end - gap_start > 450000 and blind and not moving, "control drove the robot without a fresh pose"
# from the first stop on the robot brakes (at least 1 m/s^2) or stands
t_stop = min(t for t, c, fu in cmds if gap_start + 300000 <= t <= gap_end)
speed = [(t, math.hypot(robot(m)["vx"], robot(m)["vy"])) for t, m in truth if t_stop <= t <= gap_end]
v0, v1 = speed[0][1], speed[-1][1]
allowed = max(0.05, v0 - 1.0 * (speed[-1][0] - speed[0][0]) / 1e6)
print("robot braking while the tracker was down: %.3f m/s -> %.3f m/s in %.2f s (allowed %.3f)"
      % (v0, v1, (speed[-1][0] - speed[0][0]) / 1e6, allowed))
assert v1 <= allowed, "the robot did not brake while the tracker was down"
# replay: both trackers' OBJECTS (each counts its seq from 0), exactly
replay = [json.loads(l)["msg"] for l in open(sys.argv[3])]
first = next(k for k in range(1, len(objs)) if objs[k]["seq"] == 0)
same = sum(a == b for a, b in zip(objs, replay))
print("RESULT 3 poses reached twice; replay: %d of %d OBJECTS identical (first tracker %d, second %d); %d events"
      % (same, len(objs), first, len(objs) - first, len(events)))
assert first > 50 and len(objs) - first > 50
assert len(replay) == len(objs) and same == len(objs), "replay differs from the recorded OBJECTS"
PY
