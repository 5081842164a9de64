#!/usr/bin/env bash
# vision-capture inside scripts/netns-run: a video file and an image directory
# become FRAME messages (BGR8, calibrated size, seq from 0 in order, utime
# rising; the spacing from --fps is printed); an undecodable image is counted as bad input and skipped;
# a missing source ends the process at start with a one-line error, exit 1.
source "$(cd "$(dirname "$0")/../../.." && pwd)/test/integ/lib.sh"
"$XB_BUILD/test/xbv-render-frames" --out "$WORK/data" --frames 6 --teach-frames 1 --video "$WORK/seq.avi"
echo "not an image" >"$WORK/data/seq/0002b.png"
for bad in "--images $WORK/none" "--video $WORK/none.avi"; do
    if "$BIN/vision-capture" $bad 2>"$WORK/err"; then echo "vision-capture started without a source"; exit 1; fi
    cat "$WORK/err"
    grep -q "$WORK/none" "$WORK/err"
done
start_logger "$WORK/run.lcm"
PIDS+=($LOGGER_PID) # so a failing step cannot leave it running
"$BIN/vision-capture" --video "$WORK/seq.avi" --fps 20 --count 5 --camera-id 1
"$BIN/vision-capture" --images "$WORK/data/seq" --fps 20 --camera-id 2 2>"$WORK/images.err"
sleep 1.2
stop_logger
cat "$WORK/images.err"
grep -q "cannot decode image '.*0002b.png'" "$WORK/images.err"
"$BIN/lcm-dump" "$WORK/run.lcm" >"$WORK/dump.jsonl"
python3 - "$WORK/dump.jsonl" <<'PY'
import json, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
frames = [e["msg"] for e in ev if e["channel"] == "FRAME"]
for cam, n in ((1, 5), (2, 6)):
    f = [m for m in frames if m["camera_id"] == cam]
    seqs = [m["seq"] for m in f]
    # the logger may lose one 1.3 MB datagram on a loaded machine; the rest must be in order
    assert len(f) >= n - 1 and seqs == sorted(set(seqs)) and set(seqs) <= set(range(n)), (cam, seqs)
    assert all(m["width"] == 768 and m["height"] == 576 and m["pixel_format"] == 1 and m["stride"] == 2304
               and m["size"] == 2304 * 576 for m in f)
    dt = [(b["utime"] - a["utime"]) / 1e3 / (b["seq"] - a["seq"]) for a, b in zip(f, f[1:])]
    mean = (f[-1]["utime"] - f[0]["utime"]) / 1e3 / (f[-1]["seq"] - f[0]["seq"])
    # utime must rise; the spacing (20 fps = 50 ms) is printed, not asserted: tests never assert wall-clock time
    assert all(d > 0 for d in dt), dt
    print(f"camera {cam}: {len(f)} of {n} frames, mean {mean:.1f} ms apart ({min(dt):.0f}..{max(dt):.0f})")
st = [e["msg"] for e in ev if e["channel"] == "PROC_STATUS" and e["msg"]["name"] == "vision-capture"]
assert any(s["bad_input"] == 1 and "0002b.png" in s["last_error"] for s in st), st
PY
echo "RESULT vision-capture ok"
