#!/usr/bin/env bash
# make bench, the viewer: (1) drawing one frame with 22 robots and a new camera
# frame each time, field and pixel view, per layer, against filling the picture;
# (2) seeking a 30-minute log, against replaying to the middle without the index;
# (3) headless rendering of a 60 s log to MP4, its speed against real time.
# The logs are made here (viewer-testlog) and removed afterwards.
source "$(cd "$(dirname "$0")/../../.." && pwd)/test/integ/lib.sh"
echo "-- drawing (8 s log, 22 robots, 768x576 frames at 50 Hz)"
"$XB_BUILD/test/viewer-testlog" --out "$WORK/draw.lcm" --seconds 8 --robots 22 --frame-rate 50
nice -n 5 "$XB_BUILD/bench/bench_viewer" draw "$WORK/draw.lcm"
rm -f "$WORK/draw.lcm"
echo "-- seeking (30-minute log, 22 robots, no frames)"
nice -n 5 "$XB_BUILD/test/viewer-testlog" --out "$WORK/long.lcm" --seconds 1800 --robots 22
nice -n 5 "$XB_BUILD/bench/bench_viewer" seek "$WORK/long.lcm"
rm -f "$WORK/long.lcm"
echo "-- headless rendering (60 s log, 22 robots, frames at 5 Hz, 1280x800, 25 fps MP4)"
"$XB_BUILD/test/viewer-testlog" --out "$WORK/match.lcm" --seconds 60 --robots 22 --frame-rate 5
nice -n 5 env -u DISPLAY "$BIN/viewer" --render "$WORK/match.lcm" --out "$WORK/match.mp4" 2>&1 | grep -v XDG_RUNTIME
