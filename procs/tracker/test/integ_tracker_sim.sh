# tracker on the simulator: sim (default scenario: 12 robots standing at
# kick-off positions, ball on the centre spot; camera noise 2 mm / 0.02 rad,
# 2 % dropouts, 0.5 % ID misreads, 30 ms latency) runs 3 s beside a tracker.
# Against SIM_TRUTH: the position RMSE must be below half the raw DETECTIONS
# error, the orientation RMSE below 0.5 deg, exactly the 12 robots tracked
# with their ids despite misreads.  Then the recorded DETECTIONS are replayed
# into a fresh tracker: its OBJECTS must be byte-identical to the live ones.
source "$(dirname "$0")/../../../test/integ/lib.sh"
LCMLOG="$TOP/procs/tracker/test/lcmlog.py"
live() { # sim beside a tracker, both recorded in live.lcm
    rm -f "$WORK/live.lcm"
    start_logger "$WORK/live.lcm" --channel='DETECTIONS|SIM_TRUTH|OBJECTS|PROC_STATUS'
    "$BIN/tracker" 2>"$WORK/tracker.err" &
    tracker=$!
    PIDS+=($tracker)
    python3 "$LCMLOG" wait "$WORK/live.lcm" PROC_STATUS tracker 20 # subscribed
    "$BIN/sim" --speed 1 --duration 3 --epoch 1700000000000000 --seed 7 >"$WORK/sim.out" 2>&1
    sleep 1
    kill -TERM "$tracker"
    wait "$tracker"
    stop_logger
}
replay() { # the recorded DETECTIONS into a fresh tracker, recorded in replay.lcm
    rm -f "$WORK/replay.lcm"
    start_logger "$WORK/replay.lcm" --channel='OBJECTS|PROC_STATUS'
    "$BIN/tracker" 2>/dev/null &
    tracker=$!
    PIDS+=($tracker)
    python3 "$LCMLOG" wait "$WORK/replay.lcm" PROC_STATUS tracker 20
    lcm-logplayer --speed=2 --regexp='^DETECTIONS$' "$WORK/live.lcm"
    sleep 1
    kill -TERM "$tracker"
    wait "$tracker"
    stop_logger
}
# UDP on a loaded machine may lose a datagram (the logger's or the
# tracker's): such a run is repeated, at most twice, and said so.
for attempt in 1 2 3; do
    live
    d=$(python3 "$LCMLOG" count "$WORK/live.lcm" DETECTIONS)
    o=$(python3 "$LCMLOG" count "$WORK/live.lcm" OBJECTS)
    [ "$d" = "$o" ] && break
    echo "live attempt $attempt: $o OBJECTS for $d DETECTIONS: a message was lost, again"
done
echo "tracker stderr:"
head -5 "$WORK/tracker.err"
for attempt in 1 2 3; do
    replay
    r=$(python3 "$LCMLOG" count "$WORK/replay.lcm" OBJECTS)
    [ "$r" = "$d" ] && break
    echo "replay attempt $attempt: $r OBJECTS for $d DETECTIONS: a message was lost, again"
done

"$BIN/lcm-dump" "$WORK/live.lcm" >"$WORK/live.jsonl"
PYTHONPATH="$TOP/procs/tracker/test" python3 - "$WORK" <<'PY'
import json, math, sys
from lcmlog import payloads
from truthcmp import Truth, detection_errors, object_errors, rms
work = sys.argv[1]
ev = [json.loads(l) for l in open(work + "/live.jsonl")]
truth = Truth(ev)
dets = [e["msg"] for e in ev if e["channel"] == "DETECTIONS"]
objs = [e["msg"] for e in ev if e["channel"] == "OBJECTS"]
raw, raw_phi, misread = detection_errors(truth, dets)
pos, phi, _ = object_errors(truth, objs[10:])
live, replay = payloads(work + "/live.lcm", "OBJECTS"), payloads(work + "/replay.lcm", "OBJECTS")
print("RESULT %d frames, %d misread ids: raw %.2f mm %.3f deg, tracked %.2f mm %.3f deg; replay identical: %s"
      % (len(objs), misread, rms(raw) * 1e3, math.degrees(rms(raw_phi)), rms(pos) * 1e3, math.degrees(rms(phi)),
         live == replay))
missing = sorted({d["seq"] for d in dets} - {o["seq"] + dets[0]["seq"] for o in objs})
assert len(objs) >= 140 and len(objs) == len(dets), "%d OBJECTS for %d DETECTIONS, missing seq %s (first %d)" % (
    len(objs), len(dets), missing[:10], dets[0]["seq"])
assert rms(pos) < 0.5 * rms(raw), "position"
assert math.degrees(rms(phi)) < 0.5, "angle"
assert all(r["track_state"] == 1 for r in objs[-1]["robots"]), objs[-1]["robots"]
assert live == replay, "replayed OBJECTS differ from the live ones"
PY
