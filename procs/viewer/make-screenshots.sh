#!/usr/bin/env bash
# make-screenshots.sh: the pictures of docs/viewer.md, drawn by the headless
# mode (viewer --render --at), never by hand:
#   viewer-live-image.png   the demo profile (sim renders camera frames, vision, tracker,
#                           control) recorded with frames: the camera image under the
#                           overlay in the field view, with detections and segments
#   viewer-pixel.png        the same moment in the camera's pixel view
#   viewer-classes.png      the colour classes of the same frame (the sim's taught LUT)
#   viewer-match.png        a made-up match (viewer-testlog): formations, targets,
#                           actions and roles, referee and plays
# Runs the demo inside scripts/netns-run; takes about half a minute.
set -euo pipefail
TOP=$(cd "$(dirname "$0")/../.." && pwd)
B=${XB_BUILD:-$TOP/build}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
"$TOP/scripts/netns-run" "$TOP/scripts/launch" demo --duration 14 --quiet --log "$WORK/demo.lcm" >"$WORK/launch.out"
# the moment: shortly before the last world model of the run (a loaded machine may end the frames early)
AT=$("$B/bin/lcm-dump" --channel '^OBJECTS$' "$WORK/demo.lcm" | python3 -c '
import json, sys
t = [json.loads(l)["utime"] for l in sys.stdin]
print(max(0.0, (t[-1] - t[0]) * 1e-6 - 0.3) + 0.0)')
START=$("$B/bin/lcm-dump" "$WORK/demo.lcm" | head -1 | python3 -c 'import json, sys; print(json.loads(sys.stdin.read())["utime"])')
FIRST=$("$B/bin/lcm-dump" --channel '^OBJECTS$' "$WORK/demo.lcm" | head -1 | python3 -c 'import json, sys; print(json.loads(sys.stdin.read())["utime"])')
AT=$(python3 -c "print($AT + ($FIRST - $START) * 1e-6)")
V="$B/bin/viewer --render $WORK/demo.lcm --size 1024x700 --at $AT --calibration $WORK/demo.camera.yaml"
$V --out "$TOP/docs/viewer-live-image.png" --layers +detections,+segments
$V --out "$TOP/docs/viewer-pixel.png" --view pixel --layers +detections,+segments
$V --out "$TOP/docs/viewer-classes.png" --view pixel --image classes --lut "$WORK/demo.colors/sim.lut"
"$B/test/viewer-testlog" --out "$WORK/match.lcm" --seconds 20 --robots 12 >/dev/null
"$B/bin/viewer" --render "$WORK/match.lcm" --size 1024x700 --at 12 --out "$TOP/docs/viewer-match.png" --layers -image
ls -l "$TOP"/docs/viewer-*.png
