# scripts/launch: starts a profile, records it, restarts a process killed
# with SIGKILL (with a note in the events file), stops everything at
# --duration with the logger last, and the log is readable to the end.
source "$(dirname "$0")/lib.sh"
cat >"$WORK/two.profile" <<'P'
# two agents holding commands
proc control --team YELLOW --id 1 velocity 0.5 0 0
proc control --team BLUE --id 2 circle 1.0 4
P
LOGDIR=$WORK "$TOP/scripts/launch" "$WORK/two.profile" --duration 5 --log "$WORK/run.lcm" >"$WORK/launch.out" 2>&1 &
launch_pid=$!
sleep 2
victim=$(pgrep -f -- "--team YELLOW --id 1" | head -1)
kill -KILL "$victim"
wait "$launch_pid"
cat "$WORK/launch.out"
grep -q "control exited (status 137), restarting" "$WORK/run.events"
grep -q "^$WORK/run.lcm$" "$WORK/launch.out"
grep -q " up 3/3 " "$WORK/launch.out"   # the two agents and the logger
"$BIN/lcm-dump" "$WORK/run.lcm" >"$WORK/dump.jsonl"
python3 - "$WORK/dump.jsonl" <<'PY'
import json, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
yellow = [e for e in ev if e["channel"] == "COMMANDS_YELLOW"]
blue = [e for e in ev if e["channel"] == "COMMANDS_BLUE"]
sources = sorted({e["msg"]["source"] for e in yellow})
# the restarted agent (same name, so the same source) counts its seq from 0 again
restarts = sum(1 for a, b in zip(yellow, yellow[1:]) if b["msg"]["seq"] < a["msg"]["seq"])
status = {e["msg"]["name"] for e in ev if e["channel"] == "PROC_STATUS"}
print("RESULT %d events, %d yellow, %d blue, yellow sources %s (%d restart), status from %s"
      % (len(ev), len(yellow), len(blue), sources, restarts, sorted(status)))
assert sources == ["control-yellow-1"] and restarts == 1, "the restarted agent must start a new seq"
assert len(blue) > 150 and len(yellow) > 120
assert all(e["msg"]["commands"][0]["level"] == 6 for e in blue[:-1])
assert blue[-1]["msg"]["commands"][0]["level"] == 0
assert yellow[-1]["msg"]["commands"][0]["level"] == 0, "an agent stopping sends a stop last"
assert {"control-yellow-1", "control-blue-2"} <= status
PY
