#!/usr/bin/env bash
# vision end to end, inside scripts/netns-run: colours taught with teach-colors
# on rendered frames and their truth labels, vision-capture publishing a
# directory of 20 rendered frames, vision turning them into DETECTIONS and
# SEGMENTS; one truncated FRAME injected in between is counted as bad input
# and vision keeps going.  Every robot of every frame must be found with its
# team and ID within 2 cm of the truth (one frame lost by UDP is tolerated).
source "$(cd "$(dirname "$0")/../../.." && pwd)/test/integ/lib.sh"
N=20
"$XB_BUILD/test/xbv-render-frames" --out "$WORK/data" --frames $N --teach-frames 3
"$BIN/teach-colors" --labels "$WORK/data/teach.labels" --lut "$WORK/colors.lut" --stats "$WORK/colors.yaml" \
    >"$WORK/teach.out"
cat "$WORK/teach.out"
start_logger "$WORK/run.lcm"
PIDS+=($LOGGER_PID) # so a failing step cannot leave it running
"$BIN/vision" --lut "$WORK/colors.lut" --calibration "$WORK/data/camera.yaml" 2>"$WORK/vision.err" &
VISION=$!
PIDS+=($VISION)
# a second vision for camera 5 only: the frames of camera 0 are not its business
"$BIN/vision" --lut "$WORK/colors.lut" --calibration "$WORK/data/camera.yaml" --camera-id 5 \
    --detections-channel DET5 --no-segments &
OTHER=$!
PIDS+=($OTHER)
sleep 1
"$BIN/vision-capture" --images "$WORK/data/seq" --fps 10 --count $((N / 2))   # seq 0..9
"$BIN/xb-lcm-send" FRAME="$WORK/data/bad-frame.lcm"                     # seq 10, truncated
sleep 0.2
# the second half: a fresh capture process starts its seq at 0 again (not a gap)
mkdir "$WORK/second" && for f in $(ls "$WORK/data/seq" | tail -n $((N / 2))); do ln -s "$WORK/data/seq/$f" "$WORK/second/$f"; done
"$BIN/vision-capture" --images "$WORK/second" --fps 10
sleep 1.2   # one more PROC_STATUS from vision after the bad frame
kill -TERM $VISION $OTHER
wait $VISION $OTHER
stop_logger
cat "$WORK/vision.err"
"$BIN/lcm-dump" "$WORK/run.lcm" >"$WORK/dump.jsonl"
python3 - "$WORK/dump.jsonl" "$WORK/data/truth.csv" $N $VISION $OTHER <<'PY'
import json, math, sys
events = [json.loads(l) for l in open(sys.argv[1])]
n = int(sys.argv[3])
truth = {}
for line in open(sys.argv[2]).readlines()[1:]:
    f, team, rid, x, y, phi = line.split(",")
    truth.setdefault(int(f), []).append((int(team), int(rid), float(x), float(y), float(phi)))
frames = [e for e in events if e["channel"] == "FRAME" and e.get("type") == "xb.frame_t"]
dets = [e["msg"] for e in events if e["channel"] == "DETECTIONS"]
segs = [e["msg"] for e in events if e["channel"] == "SEGMENTS"]
status = [e["msg"] for e in events if e["channel"] == "PROC_STATUS" and e["msg"]["pid"] == int(sys.argv[4])]
other = [e["msg"] for e in events if e["channel"] == "PROC_STATUS" and e["msg"]["pid"] == int(sys.argv[5])]
# it hears camera 0's frames (counted as received, no gap, no bad input) but answers none
assert other and other[-1]["bad_input"] == 0 and other[-1]["seq_gaps"] == 0, other[-1:]
assert not [e for e in events if e["channel"] == "DET5"]
print(f"FRAME {len(frames)}, DETECTIONS {len(dets)}, SEGMENTS {len(segs)}")
# UDP on a loaded 2-core machine may lose a 1.3 MB datagram now and then: allow
# one lost frame, but every frame that arrived must be processed exactly.
assert len(frames) >= n, len(frames)              # N good frames + the truncated one
assert n - 1 <= len(dets) <= n and len(segs) == len(dets), (len(dets), len(segs))
assert [d["seq"] for d in dets] == list(range(len(dets)))
# truth index: the first capture's frames are 0..9, the second's 10..19 (seq restarts)
bad_at = next(i for i, e in enumerate(frames) if e["msg"]["size"] == 1000)
index = {e["msg"]["utime"]: (e["msg"]["seq"] if i < bad_at else n // 2 + e["msg"]["seq"])
         for i, e in enumerate(frames) if e["msg"]["size"] != 1000}
worst, found = 0.0, 0
for d in dets:
    k = index[d["frame_utime"]]
    for (team, rid, x, y, phi) in truth[k]:
        m = [r for r in d["robots"] if r["team"] == team and r["id"] == rid and math.hypot(r["x"] - x, r["y"] - y) < 0.02]
        assert m, f"frame {k}: robot team {team} id {rid} not found"
        worst = max(worst, math.hypot(m[0]["x"] - x, m[0]["y"] - y))
        found += 1
    assert len(d["robots"]) == len(truth[k]), f"frame {k}: {len(d['robots'])} robots"
    assert len(d["balls"]) == 1
assert all(s["num_segments"] > 0 for s in segs)
last = status[-1]
print(f"{found} robot-frames found, worst position error {worst * 1000:.1f} mm; vision bad_input {last['bad_input']}: {last['last_error']}")
assert last["bad_input"] == 1 and "truncated" in last["last_error"], last
assert last["messages_in"] == len(dets) + 1 and last["seq_gaps"] <= n - len(dets), last
PY
echo "RESULT vision end to end ok"
