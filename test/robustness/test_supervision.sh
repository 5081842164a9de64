#!/usr/bin/env bash
# Supervision in scripts/launch (docs/robustness.md): a killed lcm-logger is
# restarted appending to the log and the gap is reported; a killed sim
# resumes where SIM_TRUTH last had the robots (a moving robot does not jump
# back to its start); the restart back-off doubles for a process that keeps
# dying and starts again at 0.5 s after 10 s of healthy running; the log
# reads to its end with the damage and the logger restart counted.
source "$(cd "$(dirname "$0")/../.." && pwd)/test/integ/lib.sh"
cat >"$WORK/sup.profile" <<'PROFILE'
proc sim --config $TOP/config/scenarios/default.cfg
proc tracker
proc radio --sim
after 1
proc control --team YELLOW --id 0 --duration 60 velocity 0.4 0 0
PROFILE
LOGDIR=$WORK "$TOP/scripts/launch" "$WORK/sup.profile" --log "$WORK/sup.lcm" --quiet --duration 24 \
    >"$WORK/launch.out" 2>&1 &
LAUNCH=$!
PIDS+=("$LAUNCH")
# pid of the newest process whose command line starts with $1 (the children of launch)
newest() { pgrep -n -f "^$1( |$)"; }
kill_at() { # seconds-since-start pattern
    while [ $SECONDS -lt "$1" ]; do sleep 0.1; done
    local pid; pid=$(newest "$2") || { echo "nothing to kill: $2"; return 1; }
    kill -9 "$pid"
    echo "t=${SECONDS}s: kill -9 $2 ($pid)"
}
SECONDS=0
kill_at 4 "$BIN/xb-logger"
kill_at 7 "$BIN/sim"
kill_at 10 "$BIN/tracker"
sleep 0.8
pkill -9 -n -f "^$BIN/tracker( |$)" && echo "t=${SECONDS}s: kill -9 tracker again, 0.8 s after its restart"
kill_at 23 "$BIN/tracker"
wait "$LAUNCH" || true
cat "$WORK/sup.events"
"$BIN/xb-logcheck" "$WORK/sup.lcm" || true
"$BIN/lcm-dump" --channel 'SIM_TRUTH' "$WORK/sup.lcm" >"$WORK/truth.jsonl" 2>/dev/null || true
python3 - "$WORK/sup.events" "$WORK/truth.jsonl" "$WORK/sup.sim.out" <<'PY'
import json, re, sys
events = open(sys.argv[1]).read()
fail = []
def need(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        fail.append(what)
need(re.search(r"xb-logger exited \(status 137\), restarted appending to the log: about [0-9.]+ s not recorded", events),
     "the killed logger is restarted and its gap noted")
need(re.search(r"log gaps \(logger restarted\): 1 at", events), "the gap is reported with the log")
need(re.search(r"sup.lcm: \d+ events; .*1 logger restart", events), "the checked reader reads the log to its end, restart counted")
m = [(b, a) for a, b in re.findall(r"tracker exited \(status 137\), restarting in ([0-9.]+)s \(it ran (\d+) s\)", events)]
need(len(m) == 3, "three tracker restarts: %s" % m)
if len(m) == 3:
    need(m[0][1] == "0.5" and m[1][1] == "1" and m[2][1] == "0.5",
         "back-off 0.5 s, doubled to 1 s after a quick death, 0.5 s again after %s s of healthy running" % m[2][0])
need(re.search(r"sim exited \(status 137\), .*resuming from the log's last SIM_TRUTH", events), "sim restarted with --resume")
need("sim: resuming from" in open(sys.argv[3]).read(), "sim says it resumed")
truth = [json.loads(l) for l in open(sys.argv[2])]
def yellow0(ev):
    for r in ev["msg"]["robots"]:
        if r["team"] == 0 and r["id"] == 0:
            return r["x"], r["y"]
# the restart: the sim's seq starts again at 0
restart = [i for i in range(1, len(truth)) if truth[i]["msg"]["seq"] < truth[i - 1]["msg"]["seq"]]
need(len(restart) == 1, "one sim restart in SIM_TRUTH")
if restart:
    i = restart[0]
    start, before, after = yellow0(truth[0]), yellow0(truth[i - 1]), yellow0(truth[i])
    moved = abs(before[0] - start[0])
    jump = ((after[0] - before[0]) ** 2 + (after[1] - before[1]) ** 2) ** 0.5
    print("yellow 0: start x %.3f, last before the kill x %.3f, first after the restart x %.3f (moved %.2f m, jump %.3f m)"
          % (start[0], before[0], after[0], moved, jump))
    need(moved > 0.5, "the robot had moved before the kill")
    need(jump < 0.05, "the resumed sim has it where it was (within 5 cm; the logger flushes every 100 ms)")
    gap_s = (truth[i]["msg"]["utime"] - truth[i - 1]["msg"]["utime"]) * 1e-6
    need(0 <= gap_s < 0.2, "the simulated clock continues (%.3f s between the last and the first SIM_TRUTH)" % gap_s)
print("RESULT supervision: %s" % ("ok" if not fail else "FAILED: " + "; ".join(fail)))
sys.exit(1 if fail else 0)
PY
