# tracker on the simulator: sim (default scenario: 12 robots standing at
# kick-off positions, ball on the centre spot; camera noise 2 mm / 0.02 rad,
# 2 % dropouts, 0.5 % ID misreads, 30 ms latency) runs 3 s beside a tracker.
# Against SIM_TRUTH: the position RMSE must be below half the raw DETECTIONS
# error, the orientation RMSE below 0.5 deg, exactly the 12 robots tracked
# with their ids despite misreads.  Then the recorded DETECTIONS are replayed
# into a fresh tracker: its OBJECTS must be byte-identical to the live ones.
source "$(dirname "$0")/../../../test/integ/lib.sh"
WAIT="$TOP/procs/tracker/test/lcmlog.py"
start_logger "$WORK/live.lcm" --channel='DETECTIONS|SIM_TRUTH|OBJECTS|PROC_STATUS'
"$BIN/tracker" 2>"$WORK/tracker.err" &
tracker=$!
PIDS+=($tracker)
python3 "$WAIT" wait "$WORK/live.lcm" PROC_STATUS tracker 20 # subscribed
"$BIN/sim" --speed 1 --duration 3 --epoch 1700000000000000 --seed 7 >"$WORK/sim.out" 2>&1
sleep 1
kill -TERM "$tracker"
wait "$tracker"
stop_logger
echo "tracker stderr:"
head -5 "$WORK/tracker.err"

start_logger "$WORK/replay.lcm" --channel='OBJECTS|PROC_STATUS'
"$BIN/tracker" 2>/dev/null &
tracker=$!
PIDS+=($tracker)
python3 "$WAIT" wait "$WORK/replay.lcm" PROC_STATUS tracker 20
lcm-logplayer --speed=2 --regexp='^DETECTIONS$' "$WORK/live.lcm"
sleep 1
kill -TERM "$tracker"
wait "$tracker"
stop_logger

"$BIN/lcm-dump" "$WORK/live.lcm" >"$WORK/live.jsonl"
PYTHONPATH="$TOP/procs/tracker/test" python3 - "$WORK" <<'PY'
import bisect, json, math, sys
from lcmlog import payloads
work = sys.argv[1]

ev = [json.loads(l) for l in open(work + "/live.jsonl")]
truth = [e["msg"] for e in ev if e["channel"] == "SIM_TRUTH"]
dets = [e["msg"] for e in ev if e["channel"] == "DETECTIONS"]
objs = [e["msg"] for e in ev if e["channel"] == "OBJECTS"]
times = [t["utime"] for t in truth]

def truth_at(utime):
    k = bisect.bisect_left(times, utime)
    k = min(range(max(k - 1, 0), min(k + 1, len(times))), key=lambda j: abs(times[j] - utime))
    return {(r["team"], r["id"]): r for r in truth[k]["robots"]}

def rms(v):
    return math.sqrt(sum(x * x for x in v) / len(v))

raw, raw_phi, pos, phi, misread = [], [], [], [], 0
for d in dets:
    tr = truth_at(d["frame_utime"])
    for r in d["robots"]:
        t = tr.get((r["team"], r["id"]))
        err = math.hypot(r["x"] - t["x"], r["y"] - t["y"]) if t else 1e9
        if err > 0.09:  # an ID misread: another robot's place
            misread += 1
            continue
        raw.append(err)
        raw_phi.append(math.remainder(r["phi"] - t["phi"], 2 * math.pi))
for o in objs[10:]:
    tr = truth_at(o["predict_utime"])
    ids = sorted((r["team"], r["id"]) for r in o["robots"])
    assert ids == sorted(tr), "frame %d: tracked ids %s" % (o["seq"], ids)
    for r in o["robots"]:
        t = tr[(r["team"], r["id"])]
        pos.append(math.hypot(r["x"] - t["x"], r["y"] - t["y"]))
        phi.append(math.remainder(r["phi"] - t["phi"], 2 * math.pi))
live, replay = payloads(work + "/live.lcm", "OBJECTS"), payloads(work + "/replay.lcm", "OBJECTS")
print("RESULT %d frames, %d misread ids: raw %.2f mm %.3f deg, tracked %.2f mm %.3f deg; replay identical: %s"
      % (len(objs), misread, rms(raw) * 1e3, math.degrees(rms(raw_phi)), rms(pos) * 1e3, math.degrees(rms(phi)),
         live == replay))
assert len(objs) >= 140 and len(objs) == len(dets), (len(objs), len(dets))
assert rms(pos) < 0.5 * rms(raw), "position"
assert math.degrees(rms(phi)) < 0.5, "angle"
assert all(r["track_state"] == 1 for r in objs[-1]["robots"]), objs[-1]["robots"]
assert live == replay, "replayed OBJECTS differ from the live ones"
PY
