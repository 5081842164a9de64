# Bad input to a running actions process (real time, sim on its clock):
# after a valid GOTO for YELLOW 1, ACTIONS_YELLOW gets a message for the BLUE
# team, an unknown action code, a NaN target, a robot id of 20, a
# FOLLOW_PATH of 0 points and one of 100 000 points (beyond the schema's
# limit: the checked decoder refuses it).  Each is counted on PROC_STATUS
# (bad_input, last_error), the process keeps running and answering frames,
# and the robot keeps its last valid action and reaches its target.  Real
# time: the waits are generous, a loaded machine starts the set slowly.
source "$(dirname "$0")/../../../test/integ/lib.sh"
cat >"$WORK/set.profile" <<P
include sim-truth
proc actions --team YELLOW
P
LOGDIR=$WORK "$TOP/scripts/launch" "$WORK/set.profile" --duration 24 --quiet --log "$WORK/run.lcm" \
    >"$WORK/launch.out" 2>&1 &
launch_pid=$!
PIDS+=("$launch_pid")
sleep 4
"$BIN/actions-cmd" --team YELLOW --id 1 --repeat 2 goto 0.5 -0.5 45
# the bad messages, written with the generated Python bindings
PYTHONPATH="$XB_BUILD/gen/py" python3 - "$WORK" <<'PY'
import math, sys
import xb
work = sys.argv[1]
def action(code=1, x=0.5, y=-0.5, params=(), rid=1):
    a = xb.robot_action_t()
    a.id, a.action, a.target_x, a.target_y, a.target_phi = rid, code, x, y, 0.0
    a.ref_team = a.ref_id = -1
    a.params = list(params)
    a.num_params = len(a.params)
    return a
def cmd(actions, team=0):
    m = xb.action_cmd_t()
    m.team, m.source = team, "bad-input-test"
    m.actions = actions
    m.num_actions = len(actions)
    m.auth = b""
    return m
bad = {
    "foreign": cmd([action()], team=1),
    "code": cmd([action(code=42)]),
    "nan": cmd([action(x=float("nan"))]),
    "id": cmd([action(rid=20)]),
    "path0": cmd([action(code=8, params=(0, 1.0, 0, 0))]),
    "path100k": cmd([action(code=8, params=[0, 1.0, 0, 0] + [0.001 * (i % 2000) for i in range(200000)])]),
}
for name, m in bad.items():
    open("%s/%s.bin" % (work, name), "wb").write(m.encode())
PY
for f in foreign code nan id path0; do "$BIN/xb-lcm-send" ACTIONS_YELLOW="$WORK/$f.bin"; done
"$BIN/xb-lcm-send" --raw ACTIONS_YELLOW="$WORK/path100k.bin"
# still the GOTO, and it gets there
"$BIN/actions-cmd" --team YELLOW --id 1 --repeat 1 --wait 14 goto 0.5 -0.5 45 | tee "$WORK/wait.out"
grep -q "GOTO DONE" "$WORK/wait.out"
wait "$launch_pid" || true
"$BIN/lcm-dump" --channel 'PROC_STATUS|ACTION_STATE_YELLOW|OBJECTS' "$WORK/run.lcm" >"$WORK/run.jsonl"
python3 - "$WORK/run.jsonl" <<'PY'
import json, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
status = [e["msg"] for e in ev if e["channel"] == "PROC_STATUS" and e["msg"]["name"] == "actions-YELLOW"]
bad = max(s["bad_input"] for s in status)
errors = {s["last_error"] for s in status if s["last_error"]}
print("actions-YELLOW: bad_input %d; last errors seen: %s" % (bad, " | ".join(sorted(errors))[:400]))
assert bad >= 6, "six bad messages, each counted"
t_last = status[-1]["utime"]
objects = [e["msg"] for e in ev if e["channel"] == "OBJECTS"]
states = [e["msg"] for e in ev if e["channel"] == "ACTION_STATE_YELLOW"]
late = [s for s in states if s["utime"] > t_last - 2000000]
print("ACTION_STATE_YELLOW in the last 2 s of its PROC_STATUS: %d" % len(late))
assert len(late) > 50, "still answering frames"
r1 = [r for s in late for r in s["robots"] if r["id"] == 1]
assert r1 and all(r["action"] == 1 and abs(r["target_x"] - 0.5) < 0.05 for r in r1), "yellow 1 kept its GOTO"
print("RESULT bad input counted (%d), actions kept running, yellow 1 kept its valid GOTO" % bad)
PY
