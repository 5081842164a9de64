#!/usr/bin/env bash
# vision capturing itself (large cameras: no FRAME in between), inside
# scripts/netns-run: 20 rendered frames under uneven light (+-30 % ramp,
# +-15 % tint) from an image directory at 20 fps, colours taught from one
# click per class, online refinement every 0.2 s of frames written to files,
# FRAME for viewers at 5 Hz.  Every frame gives DETECTIONS in order, from the
# third rebuild on with every robot of the truth; FRAME arrives at the viewer rate; no capture gap, no
# bad input; the refined LUT and statistics are written and load again
# (vision --refine starts from them), and teach-colors --refine works on the
# FRAMEs the log recorded.  A statistics file that is not
# one ends vision at start with a one-line error naming it.
source "$(cd "$(dirname "$0")/../../.." && pwd)/test/integ/lib.sh"
N=20
"$XB_BUILD/test/xbv-render-frames" --out "$WORK/data" --frames $N --teach-frames 1 --light-ramp 0.3 --light-tint 0.15 \
    >/dev/null
# one click per class on the two robots nearest the image centre of the teach frame, from its truth labels
python3 - "$WORK/data/teach.labels" >"$WORK/clicks.labels" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
out, seen = [], set()
centre = lambda xs: (sum(xs[0::2]) / (len(xs) // 2), sum(xs[1::2]) / (len(xs) // 2))
regions = []
for l in lines:
    if l.startswith("image"):
        out.append(l)
    elif l and not l.startswith("#"):
        w = l.split()
        x, y = centre([float(v) for v in w[2:]])
        regions.append(((x - 384) ** 2 + (y - 288) ** 2, w[0], x, y))
for d, cls, x, y in sorted(regions):
    if cls not in seen:
        seen.add(cls)
        out.append(f"{cls} point {x:.0f} {y:.0f}")
print("\n".join(out))
PY
"$BIN/teach-colors" --labels "$WORK/clicks.labels" --image-dir "$WORK/data/teach" --lut "$WORK/taught.lut" --stats "$WORK/taught.yaml" >/dev/null
start_logger "$WORK/run.lcm"
"$BIN/vision" --lut "$WORK/taught.lut" --calibration "$WORK/data/camera.yaml" --images "$WORK/data/seq" --fps 20 \
    --count $N --camera-id 3 --frame-rate 5 --refine --stats "$WORK/taught.yaml" --refine-period 0.2 \
    --refine-out "$WORK/refined" 2>"$WORK/vision.err"
stop_logger
cat "$WORK/vision.err"
# the viewers' FRAMEs of the log refine offline too
"$BIN/teach-colors" --labels "$WORK/clicks.labels" --image-dir "$WORK/data/teach" --refine "$WORK/run.lcm" --calibration "$WORK/data/camera.yaml" \
    --refine-passes 2 --lut "$WORK/again.lut" | grep "refine pass"
# the refined statistics are a starting point again
"$BIN/vision" --lut "$WORK/refined.lut" --calibration "$WORK/data/camera.yaml" --images "$WORK/data/seq" --count 2 \
    --refine --stats "$WORK/refined.yaml" --no-segments 2>/dev/null
echo "not statistics" >"$WORK/bad.yaml"
if "$BIN/vision" --lut "$WORK/taught.lut" --calibration "$WORK/data/camera.yaml" --refine --stats "$WORK/bad.yaml" \
    2>"$WORK/bad.err"; then
    echo "vision accepted a bad statistics file" >&2
    exit 1
fi
grep -q "bad.yaml" "$WORK/bad.err" && [ "$(wc -l <"$WORK/bad.err")" -eq 1 ]
"$BIN/lcm-dump" "$WORK/run.lcm" >"$WORK/dump.jsonl"
python3 - "$WORK/dump.jsonl" "$WORK/data/truth.csv" $N <<'PY'
import json, math, sys
events = [json.loads(l) for l in open(sys.argv[1])]
n = int(sys.argv[3])
truth = {}
for line in open(sys.argv[2]).readlines()[1:]:
    f, team, rid, x, y, phi = line.split(",")
    truth.setdefault(int(f), []).append((int(team), int(rid), float(x), float(y)))
dets = [e["msg"] for e in events if e["channel"] == "DETECTIONS"]
frames = [e["msg"] for e in events if e["channel"] == "FRAME"]
status = [e["msg"] for e in events if e["channel"] == "PROC_STATUS" and e["msg"]["name"] == "vision"]
assert len(dets) == n, len(dets)
assert [d["seq"] for d in dets] == list(range(n))
assert all(d["camera_id"] == 3 for d in dets)
assert all(b["frame_utime"] > a["frame_utime"] for a, b in zip(dets, dets[1:]))
# the taught LUT misses a robot now and then in the corners; from the third rebuild (0.6 s) on, none
found = total = 0
for k, d in enumerate(dets):
    for team, rid, x, y in truth[k]:
        ok = any(r["team"] == team and r["id"] == rid and math.hypot(r["x"] - x, r["y"] - y) < 0.02
                 for r in d["robots"])
        assert ok or k < 12, f"frame {k}: team {team} id {rid} not found"
        found += ok
        total += 1
# 1 s of frames, FRAME for viewers at 5 Hz: 5, one more or less at the edges
assert 4 <= len(frames) <= 6 and all(f["width"] == 768 and f["camera_id"] == 3 for f in frames), len(frames)
last = status[-1]
assert last["bad_input"] == 0 and last["seq_gaps"] == 0, last
print(f"{len(dets)} DETECTIONS in order, {found} of {total} robot-frames found, {len(frames)} FRAMEs for viewers")
PY
grep -q "refinement" "$WORK/vision.err"
[ -s "$WORK/refined.lut" ] && [ -s "$WORK/refined.yaml" ]
echo "RESULT vision capturing itself ok"
