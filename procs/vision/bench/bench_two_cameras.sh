#!/usr/bin/env bash
# Two 1920x1200 cameras at 75 Hz with the rest of the chain, inside
# scripts/netns-run.  Each camera is a vision process that captures itself
# (--images, preloaded: 12 rendered frames, 4 copies each in memory, 330 MB
# per camera, so the frames come from beyond the last-level cache as a
# camera's fresh buffers do) and publishes DETECTIONS, SEGMENTS and, for
# viewers, FRAME twice a second; tracker, a control agent (a circle) and
# radio --sim run beside them, lcm-logger records everything but FRAME.
# Prints per camera: frames captured, handled and dropped, the loop time
# (PROC_STATUS, every handler) against the pipeline time measured in the
# same process, and the CPU share of every process over the steady part.
# Then the same camera size through LCM for comparison: vision-capture
# publishes FRAME at 75 Hz and vision subscribes (frames decoded in place).
source "$(cd "$(dirname "$0")/../../.." && pwd)/test/integ/lib.sh"
FPS=75
SECS=${BENCH_SECONDS:-20}
N=$((FPS * SECS))
"$XB_BUILD/test/xbv-render-frames" --out "$WORK/data" --frames 12 --teach-frames 1 --width 1920 --height 1200 \
    --max-speed 3 >/dev/null
"$BIN/teach-colors" --labels "$WORK/data/teach.labels" --lut "$WORK/colors.lut" >/dev/null
CAL=$WORK/data/camera.yaml

ticks() { awk '{print $14 + $15}' "/proc/$1/stat" 2>/dev/null || echo 0; }
now() { date +%s.%N; }

# run_set NAME PID... : CPU ticks of every process between 3 s and SECS-2 s after the start
sample_cpu() {
    local out=$1; shift
    sleep 3
    local t0; t0=$(now)
    local a=(); for p in "$@"; do a+=("$(ticks "$p")"); done
    sleep $((SECS - 5))
    local t1; t1=$(now)
    local i=0
    for p in "$@"; do echo "$p ${a[$i]} $(ticks "$p") $t0 $t1" >>"$out"; i=$((i + 1)); done
}

# ---- 1. capture and vision in one process per camera ----
start_logger "$WORK/run.lcm" -c 'DETECTIONS|OBJECTS|PROC_STATUS|COMMANDS_.*|PACKETS|SEGMENTS'
"$BIN/tracker" >"$WORK/tracker.out" 2>&1 &
TR=$!; PIDS+=($TR)
"$BIN/radio" --sim >"$WORK/radio.out" 2>&1 &
RA=$!; PIDS+=($RA)
"$BIN/control" --team YELLOW --id 0 circle 1.0 6 periods=100 >"$WORK/control.out" 2>&1 &
CO=$!; PIDS+=($CO)
V=()
for cam in 0 1; do
    "$BIN/vision" --lut "$WORK/colors.lut" --calibration "$CAL" --images "$WORK/data/seq" --preload 4 --fps $FPS \
        --loop --count $N --camera-id $cam --frame-rate 2 2>"$WORK/vision$cam.err" &
    V+=($!); PIDS+=($!)
done
sample_cpu "$WORK/cpu1" "${V[0]}" "${V[1]}" $TR $RA $CO $LOGGER_PID &
SAMPLER=$!
wait "${V[0]}" "${V[1]}"
wait $SAMPLER
kill -TERM $CO $RA $TR; wait $CO $RA $TR 2>/dev/null || true
stop_logger
cat "$WORK/vision0.err" "$WORK/vision1.err" | grep -E "^vision: [0-9]+ frames|dropped" || true

# ---- 2. the LCM path: vision-capture publishes FRAME, vision subscribes ----
"$BIN/vision" --lut "$WORK/colors.lut" --calibration "$CAL" 2>"$WORK/vision_lcm.err" &
VL=$!; PIDS+=($VL)
lcm-logger --quiet -c 'PROC_STATUS|DETECTIONS' "$WORK/lcm.lcm" >/dev/null 2>&1 &
LL=$!; PIDS+=($LL)
sleep 0.5
"$BIN/vision-capture" --images "$WORK/data/seq" --preload 4 --fps $FPS --loop --count $N 2>"$WORK/capture.err" &
VC=$!; PIDS+=($VC)
sample_cpu "$WORK/cpu2" $VL $VC $LL &
SAMPLER=$!
wait $VC
wait $SAMPLER
sleep 1.5   # the last PROC_STATUS
kill -TERM $VL; wait $VL || true
sleep 0.3; kill -INT $LL; wait $LL 2>/dev/null || true
grep -E "^vision: [0-9]+ frames" "$WORK/vision_lcm.err" || true

"$BIN/lcm-dump" "$WORK/run.lcm" >"$WORK/run.jsonl"
"$BIN/lcm-dump" "$WORK/lcm.lcm" >"$WORK/lcm.jsonl"
python3 - "$WORK" $N "${V[0]}" "${V[1]}" $TR $RA $CO $LOGGER_PID $VL $VC $LL <<'PY'
import json, re, statistics, sys
work, n = sys.argv[1], int(sys.argv[2])
v0, v1, tr, ra, co, lg, vl, vc, ll = (int(x) for x in sys.argv[3:12])
names = {v0: "vision cam 0", v1: "vision cam 1", tr: "tracker", ra: "radio --sim", co: "control", lg: "lcm-logger",
         vl: "vision (FRAME over LCM)", vc: "vision-capture", ll: "lcm-logger"}
hz = 100.0  # clock ticks per second (USER_HZ)

def report(path):
    line = [l for l in open(path) if re.match(r"vision: \d+ frames", l)][0]
    nums = dict(re.findall(r"(handler|pipeline|SEGMENTS|DETECTIONS|viewers) ([0-9.]+)", line))
    nums.update({k + "_cpu": v for k, v in re.findall(r"(handler|pipeline) [0-9.]+ \(cpu ([0-9.]+)\)", line)})
    frames = int(re.match(r"vision: (\d+) frames", line).group(1))
    drop = [l for l in open(path) if "dropped" in l]
    dropped = int(re.search(r"(\d+) captured", drop[0]).group(1)) if drop else None
    return frames, {k: float(v) for k, v in nums.items()}, dropped

def loop_times(events, pid):
    st = [e["msg"] for e in events if e["channel"] == "PROC_STATUS" and e["msg"]["pid"] == pid and e["msg"]["rate"] > 0]
    st = st[2:-1] or st  # the steady seconds
    return statistics.median(s["loop_time"] for s in st) * 1e3, max(s["loop_time_max"] for s in st) * 1e3, st

def cpu(path):
    rows = []
    for l in open(path):
        pid, a, b, t0, t1 = l.split()
        rows.append((int(pid), (float(b) - float(a)) / hz / (float(t1) - float(t0))))
    return rows

run = [json.loads(l) for l in open(f"{work}/run.jsonl")]
ok = True
load = open("/proc/loadavg").read().split()[:3]
print(f"two 1920x1200 cameras at 75 Hz, {n} frames each, capture and vision in one process per camera "
      f"(machine load average {' '.join(load)} on 2 cores, other jobs included):")
for cam, pid in ((0, v0), (1, v1)):
    frames, t, dropped = report(f"{work}/vision{cam}.err")
    dets = [e["msg"] for e in run if e["channel"] == "DETECTIONS" and e["msg"]["camera_id"] == cam]
    lt, lmax, st = loop_times(run, pid)
    gaps = st[-1]["seq_gaps"] if st else -1
    print(f"  camera {cam}: {frames} frames handled, {dropped} dropped by the capture ring, {len(dets)} DETECTIONS "
          f"logged, capture seq gaps {gaps}")
    print(f"    per frame, CPU time: handler {t['handler_cpu']:.2f} ms = {t['handler_cpu'] / t['pipeline_cpu']:.2f}x "
          f"the pipeline ({t['pipeline_cpu']:.2f} ms)")
    print(f"    wall: loop time (PROC_STATUS) median {lt:.2f} ms, max {lmax:.2f} ms; handler mean {t['handler']:.2f} = "
          f"{t['handler'] / t['pipeline']:.2f}x the pipeline ({t['pipeline']:.2f}; SEGMENTS {t['SEGMENTS']:.2f}, "
          f"DETECTIONS {t['DETECTIONS']:.2f}, FRAME for viewers {t['viewers']:.2f})")
    ok = ok and frames == n and dropped == 0 and len(dets) == n
objs = [e for e in run if e["channel"] == "OBJECTS"]
pk = [e for e in run if e["channel"] == "PACKETS"]
print(f"  tracker: {len(objs)} OBJECTS; radio: {len(pk)} PACKETS")
total = 0
for pid, share in cpu(f"{work}/cpu1"):
    total += share
    print(f"    CPU {names[pid]:<24} {100 * share:5.1f} % of one core")
print(f"    CPU all of them            {100 * total:5.1f} % of one core = {50 * total:.1f} % of the 2-core machine")

lcm = [json.loads(l) for l in open(f"{work}/lcm.jsonl")]
frames, t, _ = report(f"{work}/vision_lcm.err")
lt, lmax, st = loop_times(lcm, vl)
dets = [e for e in lcm if e["channel"] == "DETECTIONS"]
print(f"the same camera through LCM (vision-capture -> FRAME -> vision), 75 Hz: {frames} of {n} frames handled, "
      f"{len(dets)} DETECTIONS, FRAME seq gaps {st[-1]['seq_gaps'] if st else -1}")
print(f"    per frame, CPU time: handler {t['handler_cpu']:.2f} ms = {t['handler_cpu'] / t['pipeline_cpu']:.2f}x "
      f"the pipeline ({t['pipeline_cpu']:.2f} ms); the rest of the process (LCM's receive thread: kernel copy and "
      f"reassembly) is in its CPU share below")
print(f"    wall: loop time (PROC_STATUS) median {lt:.2f} ms, max {lmax:.2f} ms; pipeline {t['pipeline']:.2f} ms")
for pid, share in cpu(f"{work}/cpu2"):
    print(f"    CPU {names[pid]:<24} {100 * share:5.1f} % of one core")
print("RESULT" if ok else "RESULT frames dropped (see above)")
sys.exit(0 if ok else 1)
PY
