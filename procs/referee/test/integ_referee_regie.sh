# The referee and two regie processes on a live simulated world (sim ->
# tracker), no actions: the match-start sequence HALT -> STOP -> PREPARE_KICKOFF
# -> NORMAL_START as REFEREE messages at >= 10 Hz, each team's play following it
# (kickoff-ours / kickoff-theirs), ACTIONS_<team> at 10 Hz with frame_utime and
# the STOP flags, a person's HALT (referee-cmd) stopping every robot; then a ball
# rolling into the blue goal with the referee started in play: a goal for yellow,
# a kick-off for blue and a ball placement asked of the simulator (SIM_CONTROL).
source "$(dirname "$0")/../../../test/integ/lib.sh"
"$TOP/scripts/match-scenario" --preset 5v5 --out "$WORK/match.cfg"
start_logger "$WORK/start.lcm"
"$BIN/sim" --config "$WORK/match.cfg" >"$WORK/sim.out" 2>&1 & PIDS+=($!)
"$BIN/tracker" >"$WORK/tracker.out" 2>&1 & PIDS+=($!)
"$BIN/referee" --half 30 --robots 5 >"$WORK/referee.out" 2>&1 & PIDS+=($!)
"$BIN/regie" --team YELLOW --config "$TOP/config/teams/bold.cfg" >"$WORK/regie-y.out" 2>&1 & PIDS+=($!)
"$BIN/regie" --team BLUE --config "$TOP/config/teams/cautious.cfg" >"$WORK/regie-b.out" 2>&1 & PIDS+=($!)
# wait for the kick-off to be given (simulated time runs with the wall clock here)
for _ in $(seq 100); do grep -qx "referee: 0:0 kick-off yellow" "$WORK/referee.out" 2>/dev/null && break; sleep 0.2; done
sleep 1.5
"$BIN/referee-cmd" halt
sleep 1.5
for p in "${PIDS[@]}"; do kill -TERM "$p"; done; wait "${PIDS[@]}" 2>/dev/null || true; PIDS=()
stop_logger
cat "$WORK/referee.out"

# a ball rolling into the +x (blue) goal, the referee starting in play
cat >"$WORK/goal.cfg" <<C
scenario: { robot_config = "robot-lukas.cfg"; field_config = "field-ssl2008.cfg";
  robots = ( { team = "YELLOW"; id = 0; x = -2.7; y = 1.0; phi = 0.0; }, { team = "BLUE"; id = 0; x = 2.7; y = 1.2; phi = 3.14; } );
  ball = { x = 1.0; y = 0.1; vx = 2.5; vy = 0.0; }; };
C
start_logger "$WORK/goal.lcm"
"$BIN/sim" --config "$WORK/goal.cfg" >"$WORK/sim2.out" 2>&1 & PIDS+=($!)
"$BIN/tracker" >"$WORK/tracker2.out" 2>&1 & PIDS+=($!)
"$BIN/referee" --force-start --robots 1 >"$WORK/referee2.out" 2>&1 & PIDS+=($!)
for _ in $(seq 50); do grep -q "goal for yellow" "$WORK/referee2.out" 2>/dev/null && break; sleep 0.2; done
sleep 1.5
for p in "${PIDS[@]}"; do kill -TERM "$p"; done; wait "${PIDS[@]}" 2>/dev/null || true; PIDS=()
stop_logger
cat "$WORK/referee2.out"

"$BIN/lcm-dump" --channel '^(REFEREE|REGIE_STATE_.*|ACTIONS_.*|OBJECTS)$' "$WORK/start.lcm" >"$WORK/start.jsonl"
"$BIN/lcm-dump" --channel '^(REFEREE|SIM_CONTROL)$' "$WORK/goal.lcm" >"$WORK/goal.jsonl"
python3 - "$WORK/start.jsonl" "$WORK/goal.jsonl" <<'PY'
import json, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
ref = [e["msg"] for e in ev if e["channel"] == "REFEREE"]
cmds = []
for m in ref:
    if not cmds or cmds[-1] != m["command"]:
        cmds.append(m["command"])
print("referee commands:", cmds)
HALT, STOP, NORMAL, PREP_Y = 0, 1, 2, 4
assert cmds[:5] == [HALT, STOP, PREP_Y, NORMAL, HALT], cmds
t = [e["utime"] for e in ev if e["channel"] == "REFEREE"]
rate = (len(t) - 1) / ((t[-1] - t[0]) / 1e6)
print("REFEREE %d messages, %.1f Hz" % (len(t), rate))
assert rate >= 9.0, rate   # 10 Hz timer on a loaded machine
assert any(m["stage"] == 1 for m in ref), "the first half never began"
assert ref[-1]["reason"] == "halted by a person", ref[-1]["reason"]
plays = {}
for e in ev:
    if e["channel"].startswith("REGIE_STATE_"):
        p = plays.setdefault(e["channel"], [])
        if not p or p[-1] != e["msg"]["play"]:
            p.append(e["msg"]["play"])
print("plays:", plays)
# before the referee's first message a regie plays as in free play
for ch in plays:
    plays[ch] = plays[ch][plays[ch].index("halt"):]
assert plays["REGIE_STATE_YELLOW"][:4] == ["halt", "stop", "kickoff-ours", "halt"], plays
assert plays["REGIE_STATE_BLUE"][:4] == ["halt", "stop", "kickoff-theirs", "halt"], plays
# ACTIONS: the referee state at each message decides what must hold
state, checked = None, {"stop": 0, "halt": 0, "shoot": 0}
acts = {"ACTIONS_YELLOW": [], "ACTIONS_BLUE": []}
objects_frames = {e["msg"]["frame_utime"] for e in ev if e["channel"] == "OBJECTS"}
for e in ev:
    if e["channel"] == "REFEREE":
        state = e["msg"]["command"]
    elif e["channel"].startswith("ACTIONS_") and state is not None:
        m = e["msg"]
        acts[e["channel"]].append(e["utime"])
        assert m["frame_utime"] in objects_frames, "frame_utime is not an OBJECTS frame"
        assert len(m["actions"]) == 5
        for a in m["actions"]:
            if state == STOP and a["action"] != 0:
                fi = 4 if a["action"] == 6 else 5 if a["action"] in (3, 7) else 3
                assert int(a["params"][fi]) & 28 == 28, ("STOP flags missing", a)
                checked["stop"] += 1
            if state == HALT and ref[0]["command"] == HALT and m["utime"] > t[-1] - 1e6:
                assert a["action"] == 0, ("moving in HALT", a)
                checked["halt"] += 1
            if state == NORMAL and e["channel"] == "ACTIONS_YELLOW" and a["action"] == 4:
                checked["shoot"] += 1
print("checked actions:", checked)
assert all(checked.values()), checked
for ch, ts in acts.items():
    r = (len(ts) - 1) / ((ts[-1] - ts[0]) / 1e6)
    print("%s %d messages, %.1f Hz" % (ch, len(ts), r))
    assert r >= 9.0, (ch, r)

gev = [json.loads(l) for l in open(sys.argv[2])]
goal = [e["msg"] for e in gev if e["channel"] == "REFEREE" and e["msg"]["event"] == 1]
assert goal, "no goal"
g = goal[0]
print("goal:", g["reason"], "score %d:%d" % (g["yellow"]["score"], g["blue"]["score"]))
assert g["yellow"]["score"] == 1 and g["blue"]["score"] == 0 and g["event_team"] == 0
assert g["command"] == STOP and g["next_command"] == 5 and g["designated_valid"]
place = [e["msg"] for e in gev if e["channel"] == "SIM_CONTROL"]
assert place and place[0]["ball_valid"] and abs(place[0]["ball_x"]) < 1e-9 and abs(place[0]["ball_y"]) < 1e-9, place
print("RESULT start sequence, plays, flags, rates, person's HALT, goal and placement request all as expected")
PY
