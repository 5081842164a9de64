#!/usr/bin/env bash
# The probe suite (docs/robustness.md): every process that subscribes to LCM
# gets, on every channel it subscribes to, random bytes, the valid message cut
# at every length, negative and 2^31-1 counts and string lengths, every other
# type, NaN and infinities in every double, and timestamps a day and 10 s
# off (XB_MAX_SKEW=2) — each followed by a valid input it must answer
# (xb-probe).  Then each process must stop cleanly on SIGTERM with exit
# status 0: under `make asan` that is also "no leak, no ASan or UBSan
# report".  Prints each process's RSS before and after its probes.
source "$(cd "$(dirname "$0")/../.." && pwd)/test/integ/lib.sh"
PROBE=$XB_BUILD/test/xb-probe
export XB_MAX_SKEW=2
failed=0

rss_kb() { awk '/VmRSS/ { print $2 }' "/proc/$1/status" 2>/dev/null || echo 0; }

# probe NAME TARGET CMD...: starts CMD, probes it as TARGET, stops it.
probe() {
    local name=$1 target=$2; shift 2
    "$@" >"$WORK/$name.out" 2>"$WORK/$name.err" &
    local pid=$!
    PIDS+=("$pid")
    sleep 0.5
    local rss0 rc=0
    rss0=$(rss_kb "$pid")
    "$PROBE" "$target" >"$WORK/$name.probe" 2>&1 || rc=$?
    local rss1
    rss1=$(rss_kb "$pid")
    cat "$WORK/$name.probe"
    if ! kill -0 "$pid" 2>/dev/null; then
        echo "FAIL $name: the process died during the probes"; tail -20 "$WORK/$name.err"; failed=1
        wait "$pid" 2>/dev/null || true
        return
    fi
    kill -TERM "$pid"
    local st=0
    wait "$pid" || st=$?
    echo "$name: RSS ${rss0} kB before the probes, ${rss1} kB after; exit status $st after SIGTERM"
    if [ "$rc" -ne 0 ] || [ "$st" -ne 0 ]; then
        echo "FAIL $name (probe status $rc, process status $st)"; tail -20 "$WORK/$name.err"; failed=1
    fi
    grep -E "ERROR: (Address|Leak)Sanitizer|runtime error" "$WORK/$name.err" && failed=1
    return 0
}

# vision: a small calibrated camera (96 x 72) so every probe stays small
scripts_dir=$TOP/scripts
XB_BUILD=$XB_BUILD "$scripts_dir/sim-colors" "$WORK/colors" >/dev/null
cat >"$WORK/cam.yaml" <<'YAML'
%YAML:1.0
---
image_width: 96
image_height: 72
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 57.74, 0., 47.5, 0., 57.74, 35.5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
rvec: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 3.1415926535897931e+00, 0., 0. ]
tvec: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 0., 0., 4. ]
YAML

probe tracker tracker "$BIN/tracker"
probe radio radio "$BIN/radio" --sim
probe sim sim "$BIN/sim" --speed 1
probe vision vision "$BIN/vision" --lut "$WORK/colors/sim.lut" --calibration "$WORK/cam.yaml" --no-segments
probe control control-yellow-0 "$BIN/control" --team YELLOW --id 0 --duration 600 poses 0,0,0
probe xb-monitor xb-monitor "$BIN/xb-monitor"
probe referee referee "$BIN/referee"
probe regie regie-YELLOW "$BIN/regie" --team YELLOW
probe actions actions-YELLOW "$BIN/actions" --team YELLOW
probe match-monitor match-monitor "$BIN/match-monitor"
# the live viewer without a display (Qt's offscreen platform draws into memory)
probe viewer viewer env QT_QPA_PLATFORM=offscreen "$BIN/viewer"
probe ssl-bridge ssl-bridge "$BIN/ssl-bridge" --vision-out --tracked-out --referee-out --commands-out --sim-host 127.0.0.1
[ "$failed" = 0 ] || { echo "RESULT probe suite FAILED"; exit 1; }
echo "RESULT probe suite: $(grep -h '^RESULT' "$WORK"/*.probe | sed 's/^RESULT //; s/;.*//' | paste -sd ',' -)"
