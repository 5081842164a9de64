# The actions process in a lockstep set (launch --speed max): sim (DETECTIONS)
# -> tracker -> actions YELLOW -> radio --sim, four robots given actions with
# actions-cmd: GOTO, FOLLOW_PATH, SHOOT at a ball, LINE_DEFENCE.  Asserted on
# the log: every OBJECTS answered with COMMANDS_YELLOW and ACTION_STATE_YELLOW
# of its frame_utime, the robots where their actions put them (SIM_TRUTH), a
# goal, no robot-robot contact, planned paths on PATHS.
source "$(dirname "$0")/../../../test/integ/lib.sh"
cat >"$WORK/scene.cfg" <<'S'
scenario:
{
  robot_config = "robot-lukas.cfg";
  field_config = "field-ssl2008.cfg";
  robots = (
    { team = "YELLOW"; id = 0; x = -1.5; y =  0.8; phi = 0.0; },
    { team = "YELLOW"; id = 1; x = -1.5; y = -1.0; phi = 0.0; },
    { team = "YELLOW"; id = 2; x =  0.2; y =  0.3; phi = 0.0; },
    { team = "YELLOW"; id = 3; x = -2.5; y =  0.0; phi = 0.0; },
    { team = "BLUE";   id = 0; x =  0.0; y =  0.8; phi = 3.14159; },
    { team = "BLUE";   id = 1; x =  0.3; y = -0.5; phi = 3.14159; }
  );
  ball = { x = 1.2; y = 0.0; };
};
S
cp "$TOP"/config/robot-lukas.cfg "$TOP"/config/field-ssl2008.cfg "$WORK/"
cat >"$WORK/actions.profile" <<P
proc sim --config $WORK/scene.cfg
proc tracker
proc radio --sim
proc actions --team YELLOW
once actions-cmd --team YELLOW --id 0 goto 1.2 0.6 90
once actions-cmd --team YELLOW --id 1 follow-path -1.5,-1 -0.5,-0.6 0.5,-1 1.5,-0.6 speed=1.0
once actions-cmd --team YELLOW --id 2 shoot 3.025,0
once actions-cmd --team YELLOW --id 3 line-defence -2.92,-0.3 -2.92,0.3 0 ref=ball flags=2
P
LOGDIR=$WORK "$TOP/scripts/launch" "$WORK/actions.profile" --speed max --duration 10 --quiet \
    --log "$WORK/run.lcm" >"$WORK/launch.out" 2>&1 || { cat "$WORK/launch.out"; exit 1; }
"$BIN/lcm-dump" --channel 'OBJECTS|COMMANDS_YELLOW|ACTION_STATE_YELLOW|SIM_TRUTH|PATHS' "$WORK/run.lcm" >"$WORK/run.jsonl"
python3 - "$WORK/run.jsonl" <<'PY'
import json, math, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
by = lambda ch: [e["msg"] for e in ev if e["channel"] == ch]
objects, cmds, states, truth = by("OBJECTS"), by("COMMANDS_YELLOW"), by("ACTION_STATE_YELLOW"), by("SIM_TRUTH")
frames = {m["frame_utime"] for m in objects}
answered = {m["frame_utime"] for m in cmds if m["source"] == "actions-YELLOW"}
stated = {m["frame_utime"] for m in states}
print("OBJECTS %d, COMMANDS_YELLOW %d (answering %d frames), ACTION_STATE_YELLOW %d" % (
    len(objects), len(cmds), len(answered), len(stated)))
assert len(objects) > 400, "10 s at 50 Hz"
assert answered >= frames and stated >= frames, "every OBJECTS answered, with its frame_utime"
last = truth[-1]
me = lambda i: next(r for r in last["robots"] if r["team"] == 0 and r["id"] == i)
r0, r1, r3 = me(0), me(1), me(3)
d0 = math.hypot(r0["x"] - 1.2, r0["y"] - 0.6)
a0 = abs(math.remainder(r0["phi"] - math.pi / 2, 2 * math.pi))
print("GOTO: yellow 0 at (%.3f, %.3f, %.1f deg): %.1f mm, %.2f deg off" % (r0["x"], r0["y"], math.degrees(r0["phi"]), d0 * 1000, math.degrees(a0)))
assert d0 < 0.02 and a0 < math.radians(2)
d1 = math.hypot(r1["x"] - 1.5, r1["y"] + 0.6)
print("FOLLOW_PATH: yellow 1 %.1f mm from the end of its path" % (d1 * 1000))
assert d1 < 0.05
goal = any(t["ball_x"] > 3.025 and abs(t["ball_y"]) < 0.35 for t in truth)
print("SHOOT: goal %s" % goal)
assert goal
print("LINE_DEFENCE: yellow 3 at x %.3f (line x = -2.92), |y| %.3f" % (r3["x"], abs(r3["y"])))
assert abs(r3["x"] + 2.92) < 0.03 and abs(r3["y"]) <= 0.31
print("robot-robot contacts: %d" % last["robot_contacts"])
assert last["robot_contacts"] == 0
final = {r["id"]: r for r in states[-1]["robots"]}
assert final[0]["status"] == 1 and final[0]["action"] == 1, "GOTO done"
assert final[2]["status"] == 1 and final[2]["phase_name"] == "kicked", "SHOOT done"
planned = [p for m in by("PATHS") for p in m["paths"] if p["kind"] == 1 and p["team"] == 0]
print("planned paths on PATHS: %d" % len(planned))
assert len(planned) > 10
print("RESULT actions in lockstep: every frame answered, GOTO/FOLLOW_PATH/SHOOT/LINE_DEFENCE reached, 0 contacts")
PY
