# tracker replay: a generated DETECTIONS + COMMANDS log (8 robots, the ball
# kicked at 1 s by BLUE 15) is played twice into fresh tracker processes;
# the OBJECTS payloads of both runs must be byte-identical, and their
# content right (one OBJECTS per frame, every robot, the kick and kicker,
# the latency, PATHS at 10 Hz, no bad input on PROC_STATUS).  Then a log whose
# first DETECTIONS has a corrupt count: counted as bad input, the tracker
# goes on with the next 20 frames.
source "$(dirname "$0")/../../../test/integ/lib.sh"
FRAMES=150
"$BIN/tracker-scene-log" --out "$WORK/in.lcm" --frames $FRAMES --commands
LCMLOG="$TOP/procs/tracker/test/lcmlog.py"
play() { # play RUN: the log into a fresh tracker, its output recorded in out$RUN.lcm
    rm -f "$WORK/out$1.lcm"
    start_logger "$WORK/out$1.lcm" --channel='OBJECTS|PATHS|PROC_STATUS'
    "$BIN/tracker" --config "$TOP/procs/tracker/tracker.cfg" 2>"$WORK/tracker$1.err" &
    tracker=$!
    PIDS+=($tracker)
    # Its first PROC_STATUS (1 s after start) shows it is subscribed.
    python3 "$LCMLOG" wait "$WORK/out$1.lcm" PROC_STATUS tracker 20
    lcm-logplayer --speed=2 "$WORK/in.lcm"
    sleep 1.2 # the last frames handled, one more PROC_STATUS out
    kill -TERM "$tracker"
    wait "$tracker" # a clean exit on SIGTERM: status 0
    stop_logger
}
for run in 1 2; do
    # UDP on a loaded machine may lose a datagram: that run is repeated
    # (at most twice), said so, and never taken for a tracker fault.
    for attempt in 1 2 3; do
        play $run
        n=$(python3 "$LCMLOG" count "$WORK/out$run.lcm" OBJECTS)
        [ "$n" = $FRAMES ] && break
        echo "run $run attempt $attempt: $n OBJECTS for $FRAMES frames: a message was lost, again"
    done
    "$BIN/lcm-dump" "$WORK/out$run.lcm" >"$WORK/out$run.jsonl"
done
cat "$WORK/tracker1.err"
PYTHONPATH="$TOP/procs/tracker/test" python3 - "$WORK" <<'PY'
import struct, sys
from lcmlog import payloads, write_log
work = sys.argv[1]
good = payloads(work + "/in.lcm", "DETECTIONS")[:21]
bad = bytearray(good[0])
bad[34:38] = struct.pack(">i", -7)  # num_robots
utime = lambda p: struct.unpack_from(">q", p, 8)[0]
write_log(work + "/bad.lcm", [("DETECTIONS", utime(good[0]), bytes(bad))] + [("DETECTIONS", utime(p), p) for p in good[1:]])
PY
start_logger "$WORK/bad_out.lcm" --channel='OBJECTS|PROC_STATUS'
"$BIN/tracker" 2>"$WORK/bad.err" &
tracker=$!
PIDS+=($tracker)
python3 "$LCMLOG" wait "$WORK/bad_out.lcm" PROC_STATUS tracker 20
lcm-logplayer --speed=2 "$WORK/bad.lcm"
sleep 1.2
kill -TERM "$tracker"
wait "$tracker"
stop_logger
cat "$WORK/bad.err"
grep -q "DETECTIONS: robots: count -7 is negative" "$WORK/bad.err"
"$BIN/lcm-dump" "$WORK/bad_out.lcm" >"$WORK/bad_out.jsonl"
PYTHONPATH="$TOP/procs/tracker/test" python3 - "$WORK" $FRAMES <<'PY'
import json, sys
from lcmlog import payloads
work, frames = sys.argv[1], int(sys.argv[2])

a, b = (payloads("%s/out%d.lcm" % (work, r), "OBJECTS") for r in (1, 2))
assert len(a) == frames, "run 1: %d OBJECTS for %d frames" % (len(a), frames)
assert a == b, "OBJECTS differ between the runs"
ev = [json.loads(l) for l in open(work + "/out1.jsonl")]
obj = [e["msg"] for e in ev if e["channel"] == "OBJECTS"]
paths = [e["msg"] for e in ev if e["channel"] == "PATHS"]
status = [e["msg"] for e in ev if e["channel"] == "PROC_STATUS" and e["msg"]["name"] == "tracker"]
assert [o["seq"] for o in obj] == list(range(frames))
assert all(abs(o["latency"] - 0.004) < 1e-9 for o in obj)
assert all(o["num_robots"] == 8 for o in obj[5:]), [o["num_robots"] for o in obj[:10]]
assert all(r["track_state"] == 1 for r in obj[-1]["robots"]), "all confirmed at the end"
kicks = [o for o in obj if o["ball"]["kicked"]]
assert len(kicks) == 1, "%d kicks" % len(kicks)
k = kicks[0]["ball"]
assert (k["last_touch_team"], k["last_touch_id"]) == (1, 15), k
speed = (obj[-1]["ball"]["vx"] ** 2 + obj[-1]["ball"]["vy"] ** 2) ** 0.5
since = (obj[-1]["predict_utime"] - 1700000001000000) * 1e-6  # kicked at 1 s
t_slide = 1.8 * 2 / 7 / 3.4  # slides down to 5/7 of 1.8 m/s, then rolls (scene.h)
truth = 1.8 * 5 / 7 - 0.34 * (since - t_slide)
assert abs(speed - truth) < 0.05 * truth, (speed, truth)
assert len(paths) == frames // 5, len(paths)
assert paths[-1]["num_paths"] == 9
assert status and status[-1]["bad_input"] == 0 and status[-1]["messages_in"] == 3 * frames, status[-1]
ev_bad = [json.loads(l) for l in open(work + "/bad_out.jsonl")]
bad_obj = [e for e in ev_bad if e["channel"] == "OBJECTS"]
bad_status = [e["msg"] for e in ev_bad if e["channel"] == "PROC_STATUS" and e["msg"]["name"] == "tracker"]
assert len(bad_obj) >= 19, "%d OBJECTS after the corrupt message" % len(bad_obj)
assert bad_status[-1]["bad_input"] == 1, bad_status[-1]
print("RESULT %d OBJECTS identical in 2 runs (%d bytes), kick by %d/%d, ball %.3f m/s (truth %.3f), %d PATHS"
      % (len(a), sum(map(len, a)), k["last_touch_team"], k["last_touch_id"], speed, truth, len(paths)))
PY
