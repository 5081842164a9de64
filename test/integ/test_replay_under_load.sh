# Exact replay under load (issue #11): at real time, beside two CPU hogs, a
# tracker whose socket buffer is small (a misconfigured host: 64 kB) and
# that is stopped twice for 0.4 s loses messages the logger recorded.  It
# records what it consumed (INPUTS), so tracker --replay of the log
# reproduces its OBJECTS byte for byte; the log order alone does not.
source "$(dirname "$0")/lib.sh"
cat >"$WORK/poses.txt" <<'S'
30 poses 0.9,0.4,90 -0.8,0.6,-135 0.2,-0.6,30
S
cat >"$WORK/load.profile" <<P
proc sim --config $TOP/config/scenarios/default.cfg
proc tracker --lcm-url 'udpm://239.255.76.67:7667?ttl=0&recv_buf_size=65536'
proc radio --sim
once control --team YELLOW --id 0 script $WORK/poses.txt
P
for k in 1 2; do (while :; do :; done) & PIDS+=($!); done   # the hogs
LOGDIR=$WORK "$TOP/scripts/launch" "$WORK/load.profile" --duration 9 --quiet --log "$WORK/load.lcm" \
    >"$WORK/launch.out" 2>&1 &
launch_pid=$!
for _ in $(seq 100); do pgrep -f "script $WORK/poses.txt" >/dev/null && break; sleep 0.1; done
for p in $(pgrep -x tracker); do
    [ "$(readlink "/proc/$p/fd/1")" = "$WORK/load.tracker.out" ] && tracker_pid=$p
done
for k in 1 2; do sleep 1.5; kill -STOP "$tracker_pid"; sleep 0.4; kill -CONT "$tracker_pid"; done
wait "$launch_pid"
kill "${PIDS[@]}" 2>/dev/null; PIDS=()
"$BIN/tracker" --replay "$WORK/load.lcm" --out "$WORK/replay.lcm" | tee "$WORK/replay.out"
"$BIN/tracker" --replay "$WORK/load.lcm" --out "$WORK/order.lcm" --log-order >/dev/null
grep -q "as consumed by 1 live tracker(s) (INPUTS): 0 input(s) not in the log, 0 INPUTS lost" "$WORK/replay.out"
"$BIN/lcm-dump" --channel PROC_STATUS "$WORK/load.lcm" >"$WORK/status.jsonl"
python3 - "$WORK" "$TOP/procs/tracker/test" <<'PY'
import json, sys
sys.path.insert(0, sys.argv[2])
from lcmlog import payloads
w = sys.argv[1]
live, replay, order = (payloads("%s/%s.lcm" % (w, f), "OBJECTS") for f in ("load", "replay", "order"))
logged = len(payloads(w + "/load.lcm", "DETECTIONS"))
gaps = max(json.loads(l)["msg"]["seq_gaps"] for l in open(w + "/status.jsonl") if '"name": "tracker"' in l)
same = sum(a == b for a, b in zip(live, replay))
print("RESULT live tracker: %d OBJECTS from %d DETECTIONS logged, %d messages lost (seq gaps); replay from INPUTS: "
      "%d of %d identical; in log order: %d OBJECTS, %d identical"
      % (len(live), logged, gaps, same, len(live), len(order), sum(a == b for a, b in zip(live, order))))
assert gaps > 0 and len(live) < logged, "the tracker lost nothing: the test did not load it"
assert len(replay) == len(live) > 200 and same == len(live)
assert order != live
PY
