# End-to-end latency of the simulated chain, from the log: FRAME published
# (logger receive time) -> DETECTIONS of that frame -> OBJECTS of that frame
# -> the next COMMANDS_YELLOW -> the PACKETS that carry it.  Prints median
# and p99 of every stage and of the whole; the baselines in the same run are
# the frame period and the agent's command period (a command waits for the
# agent's next 50 Hz tick by design).
source "$(dirname "$0")/../integ/lib.sh"
cat >"$WORK/circle.profile" <<P
include sim-chain
after 2
proc control --team YELLOW --id 0 circle 1.0 6 periods=3
P
SCENARIO=$TOP/config/scenarios/single.cfg LOGDIR=$WORK \
    "$TOP/scripts/launch" "$WORK/circle.profile" --duration 12 --quiet --log "$WORK/lat.lcm" >"$WORK/launch.out" 2>&1
"$BIN/lcm-dump" "$WORK/lat.lcm" >"$WORK/dump.jsonl"
python3 - "$WORK/dump.jsonl" <<'PY'
import bisect, json, sys
frames, dets, objs, cmds, pkts = {}, {}, [], [], []
for line in open(sys.argv[1]):
    e = json.loads(line)
    ch, t = e["channel"], e["utime"]
    if ch == "FRAME":
        frames[e["msg"]["utime"]] = t
    elif ch == "DETECTIONS":
        dets[e["msg"]["frame_utime"]] = t
    elif ch == "OBJECTS":
        objs.append((t, e["msg"]["frame_utime"]))
    elif ch == "COMMANDS_YELLOW":
        cmds.append(t)
    elif ch == "PACKETS":
        pkts.append(t)
stages = {k: [] for k in ("FRAME->DETECTIONS", "DETECTIONS->OBJECTS", "OBJECTS->COMMANDS", "COMMANDS->PACKETS", "FRAME->PACKETS")}
for t_obj, fu in objs:
    # only while the agent runs: before its first command nothing answers
    if fu not in frames or fu not in dets or not cmds or t_obj < cmds[0]:
        continue
    i = bisect.bisect_right(cmds, t_obj)
    if i == len(cmds):
        continue
    j = bisect.bisect_left(pkts, cmds[i])
    if j == len(pkts):
        continue
    tf, td = frames[fu], dets[fu]
    for k, v in zip(stages, (td - tf, t_obj - td, cmds[i] - t_obj, pkts[j] - cmds[i], pkts[j] - tf)):
        stages[k].append(v / 1000.0)
def pct(v, p):
    v = sorted(v)
    return v[min(len(v) - 1, int(p * len(v)))]
print("%d frames answered" % len(stages["FRAME->PACKETS"]))
for k, v in stages.items():
    print("%-22s median %6.2f ms   p99 %6.2f ms" % (k, pct(v, 0.5), pct(v, 0.99)))
print("baseline: frame period 20.00 ms, agent command period 20.00 ms")
PY
