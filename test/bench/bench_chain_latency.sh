# End-to-end latency of the rendered simulated chain at real time (issue
# #11), measured causally from the log (xb-logger: kernel receive times):
# for every camera frame N, from the CLOCK the simulator sends the moment the
# frame is rendered and goes out, to DETECTIONS of frame N (FRAME transfer +
# vision), OBJECTS of frame N (tracker), COMMANDS answering frame N (control,
# a pose sequence: a new body velocity every frame), PACKETS carrying frame
# N's commands (radio).  Median and p99 of each stage and of the whole, beside
# a bare LCM hop measured in the same run (xb-lcm-hop publishing beside the
# chain).  Goal on the 2-core machine: whole median <= 3 ms, p99 <= 8 ms.
source "$(dirname "$0")/../integ/lib.sh"
cat >"$WORK/poses.txt" <<'S'
60 poses 0.9,0.4,90 -0.8,0.6,-135 0.2,-0.6,30 -0.5,-0.5,0 0.9,0.4,90 -0.8,0.6,-135
S
cat >"$WORK/latency.profile" <<P
include sim-chain
after 2
once control --team YELLOW --id 0 script $WORK/poses.txt
proc xb-lcm-hop --rate 50 --duration 60
P
LOGDIR=$WORK "$TOP/scripts/launch" "$WORK/latency.profile" --duration 16 --no-frames --quiet \
    --log "$WORK/lat.lcm" >"$WORK/launch.out" 2>&1
"$BIN/lcm-dump" --channel 'CLOCK|DETECTIONS|OBJECTS|COMMANDS_YELLOW|PACKETS|BENCH_HOP' "$WORK/lat.lcm" \
    >"$WORK/dump.jsonl"
python3 - "$WORK/dump.jsonl" <<'PY'
import json, sys
clock, det, obj, cmd, pkt, hop = {}, {}, {}, {}, {}, []
for line in open(sys.argv[1]):
    e = json.loads(line)
    ch, t, m = e["channel"], e["utime"], e["msg"]
    if ch == "CLOCK":
        clock.setdefault(m["utime"], t)       # the CLOCK just before frame m.utime
    elif ch == "DETECTIONS":
        det.setdefault(m["frame_utime"], t)
    elif ch == "OBJECTS":
        obj.setdefault(m["frame_utime"], t)
    elif ch == "COMMANDS_YELLOW" and m["frame_utime"]:
        cmd.setdefault(m["frame_utime"], t)
    elif ch == "PACKETS" and m["frame_utime"]:
        pkt.setdefault(m["frame_utime"], t)
    elif ch == "BENCH_HOP":
        hop.append(t - m["utime"])
frames = [f for f in pkt if f in cmd and f in obj and f in det and f in clock]
names = ("CLOCK->DETECTIONS (frame + vision)", "DETECTIONS->OBJECTS (tracker)", "OBJECTS->COMMANDS (control)",
         "COMMANDS->PACKETS (radio)", "FRAME->PACKETS (whole)")
stages = {k: [] for k in names}
for f in frames:
    t = (clock[f], det[f], obj[f], cmd[f], pkt[f])
    for k, v in zip(names, (t[1] - t[0], t[2] - t[1], t[3] - t[2], t[4] - t[3], t[4] - t[0])):
        stages[k].append(v / 1000.0)
def pct(v, p):
    v = sorted(v)
    return v[min(len(v) - 1, int(p * len(v)))]
print("%d frames answered (their PACKETS found) of %d frames vision saw" % (len(frames), len(det)))
for k, v in stages.items():
    print("%-36s median %6.2f ms   p99 %6.2f ms" % (k, pct(v, 0.5), pct(v, 0.99)))
hop = [h / 1000.0 for h in hop]
print("%-36s median %6.2f ms   p99 %6.2f ms   (baseline: xb-lcm-hop -> logger, %d messages, same run)"
      % ("bare LCM hop", pct(hop, 0.5), pct(hop, 0.99), len(hop)))
whole = stages["FRAME->PACKETS (whole)"]
print("goal: whole median <= 3 ms (%s), p99 <= 8 ms (%s)"
      % ("met" if pct(whole, 0.5) <= 3 else "NOT met", "met" if pct(whole, 0.99) <= 8 else "NOT met"))
assert len(frames) > 300, "too few frames answered"
PY
