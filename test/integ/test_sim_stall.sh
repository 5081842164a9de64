# No clock race after a stall (issues #11, #12): at real time the simulator
# is stopped (SIGSTOP) for 150 ms three times.  Its simulated time slips
# rather than catching up: its message times never run ahead of the host's
# clock (the logger's receive time), CLOCK never leaps more than a frame
# period plus its own 10 ms, and the set, following CLOCK, sees no stall at
# all: no radio timeout, no firmware watchdog, no negative tracker latency.
source "$(dirname "$0")/lib.sh"
cat >"$WORK/stall.profile" <<P
include sim-truth
proc control --team YELLOW --id 0 velocity 0.3 0 1
P
SCENARIO=$TOP/config/scenarios/single.cfg LOGDIR=$WORK "$TOP/scripts/launch" "$WORK/stall.profile" --duration 7 \
    --quiet --log "$WORK/stall.lcm" >"$WORK/launch.out" 2>&1 &
launch_pid=$!
for _ in $(seq 100); do pgrep -f -- "--id 0 velocity 0.3 0 1" >/dev/null && break; sleep 0.1; done
for p in $(pgrep -x sim); do
    [ "$(readlink "/proc/$p/fd/1")" = "$WORK/stall.sim.out" ] && sim_pid=$p
done
for k in 1 2 3; do
    sleep 1
    kill -STOP "$sim_pid"; sleep 0.15; kill -CONT "$sim_pid"
done
wait "$launch_pid"
cat "$WORK/stall.sim.out" "$WORK/stall.radio.out"
grep -q "fell behind the wall clock by" "$WORK/stall.sim.out"
grep -q " timeouts=0 " "$WORK/stall.radio.out"
"$BIN/lcm-dump" --channel 'CLOCK|SIM_TRUTH|DETECTIONS|OBJECTS|STATUS' "$WORK/stall.lcm" >"$WORK/dump.jsonl"
python3 - "$WORK/dump.jsonl" <<'PY'
import json, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
sim = [e for e in ev if e["channel"] in ("CLOCK", "SIM_TRUTH", "DETECTIONS")]
ahead = max(e["msg"]["utime"] - e["utime"] for e in sim)
clock = [e["msg"]["utime"] for e in ev if e["channel"] == "CLOCK"]
wall = [e["utime"] for e in ev if e["channel"] == "CLOCK"]
leap = max(b - a for a, b in zip(clock, clock[1:]))
pause = max(b - a for a, b in zip(wall, wall[1:]))
lat = [e["msg"]["latency"] for e in ev if e["channel"] == "OBJECTS"]
dog = [e for e in ev if e["channel"] == "STATUS" and e["msg"]["watchdog"]]
behind = (wall[-1] - clock[-1]) / 1e6
print("RESULT longest pause of CLOCK on the wall clock %.0f ms; largest CLOCK step %.1f ms; sim message times at most "
      "%.2f ms ahead of the host; %.2f s behind at the end; tracker latency %.1f..%.1f ms; %d watchdog flags"
      % (pause / 1e3, leap / 1e3, ahead / 1e3, behind, min(lat) * 1e3, max(lat) * 1e3, len(dog)))
assert pause >= 140000, "the stalls did not happen"
assert ahead <= 1000 and leap <= 30000 and behind >= 0.3
assert min(lat) >= 0 and not dog
PY
