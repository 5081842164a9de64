#!/usr/bin/env bash
# Headless and slow viewers:
#  1. viewer --render of a 60 s log (no display, QT_QPA_PLATFORM=offscreen) into an
#     MP4: OpenCV reads back ceil(D x 25) frames at 25 fps for the log's span D, so
#     the video lasts as long as the log; into a directory: one PNG per 1/25 s;
#     one picture with --at.
#  2. a viewer that needs 200 ms per drawing, live beside 50 Hz camera frames: it
#     drops frames (keeps the newest), loses no other message, and everyone else
#     (the logger) still gets every frame at full rate.
source "$(cd "$(dirname "$0")/../../.." && pwd)/test/integ/lib.sh"
source "$TOP/procs/viewer/test/viewer_lib.sh"

# ---- 1. render ----
"$XB_BUILD/test/viewer-testlog" --out "$WORK/match.lcm" --seconds 60 --robots 6 >/dev/null
env -u DISPLAY "$BIN/viewer" --render "$WORK/match.lcm" --out "$WORK/match.mp4" --fps 25 --size 640x400 | tee "$WORK/render.out"
"$XB_BUILD/test/viewer-probe" video "$WORK/match.mp4" | tee "$WORK/probe.out"
env -u DISPLAY "$BIN/viewer" --render "$WORK/match.lcm" --out "$WORK/pngs" --from 10 --to 11 --size 320x200 >/dev/null
env -u DISPLAY "$BIN/viewer" --render "$WORK/match.lcm" --out "$WORK/one.png" --at 30 --size 320x200 >/dev/null
"$BIN/lcm-dump" "$WORK/match.lcm" | python3 -c '
import json, sys
t = [json.loads(l)["utime"] for l in sys.stdin]
print(min(t), max(t))' >"$WORK/span"
python3 - "$WORK/span" "$WORK/probe.out" "$WORK/pngs" "$WORK/one.png" <<'PY'
import math, os, sys
t0, t1 = map(int, open(sys.argv[1]).read().split())
span = (t1 - t0) * 1e-6
words = open(sys.argv[2]).read().split()
frames, fps, w, h = int(words[1]), float(words[3]), int(words[5]), int(words[7])
want = math.ceil(span * 25 - 1e-6)
print(f"log span {span:.3f} s: video {frames} frames at {fps} fps = {frames / fps:.2f} s (want {want} frames)")
assert frames == want and abs(fps - 25) < 1e-6 and (w, h) == (640, 400)
assert abs(frames / fps - span) <= 1 / 25
pngs = sorted(os.listdir(sys.argv[3]))
assert len(pngs) == 25 and pngs[0] == "frame-000000.png", pngs[:3]
png = open(sys.argv[4], "rb").read(24)
assert png[:8] == b"\x89PNG\r\n\x1a\n" and int.from_bytes(png[16:20], "big") == 320, png
print("PNG directory: 25 pictures for 1 s; one picture with --at")
PY

# ---- 2. a slow viewer ----
"$XB_BUILD/test/viewer-testlog" --out "$WORK/frames.lcm" --seconds 3 --robots 6 --frame-rate 50 >/dev/null
start_logger "$WORK/seen.lcm" --channel='FRAME|OBJECTS|PROC_STATUS'
PIDS+=($LOGGER_PID)
start_x
"$BIN/viewer" --bare --size 640x400 --slow-draw 200 >"$WORK/slow.out" 2>&1 &
VIEWER=$!
PIDS+=($VIEWER)
wait_window >/dev/null
lcm-logplayer "$WORK/frames.lcm"
sleep 1.5 # a PROC_STATUS after the frames
kill -TERM $VIEWER
wait $VIEWER
stop_logger
cat "$WORK/slow.out"
"$BIN/lcm-dump" --channel 'FRAME|OBJECTS|PROC_STATUS' "$WORK/seen.lcm" >"$WORK/seen.jsonl"
python3 - "$WORK/seen.jsonl" "$WORK/slow.out" $VIEWER <<'PY'
import json, re, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
frames = [e for e in ev if e["channel"] == "FRAME"]
objects = [e for e in ev if e["channel"] == "OBJECTS"]
status = [e["msg"] for e in ev if e["channel"] == "PROC_STATUS" and e["msg"]["pid"] == int(sys.argv[3])]
m = re.search(r"received (\d+) messages, drew (\d+) frames, frames dropped (\d+), queue dropped (\d+)", open(sys.argv[2]).read())
received, drawn, dropped, qdropped = map(int, m.groups())
# 151 frames were played in 3 s; UDP on a loaded machine may lose one now and then
print(f"logger: {len(frames)} FRAME, {len(objects)} OBJECTS; viewer: received {received}, drew {drawn}, "
      f"frames dropped {dropped}, queue dropped {qdropped}; viewer's PROC_STATUS rates {[round(s['rate'], 1) for s in status]}")
assert len(frames) >= 145, len(frames)
assert qdropped == 0
# the viewer drew a handful of pictures (200 ms each) and dropped most frames, keeping the newest
assert drawn <= 35 and dropped >= len(frames) - 3 * drawn - 20, (drawn, dropped)
assert status and max(s["rate"] for s in status) <= 6, status
PY
echo "RESULT viewer render: video frames and length, PNGs; slow viewer drops frames only"
