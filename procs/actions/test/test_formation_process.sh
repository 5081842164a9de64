# Formations through the processes, in a lockstep set (launch --speed max):
# sim -> tracker -> actions YELLOW -> radio --sim.  formation-cmd groups five
# robots as the stored block config/formations/block5.cfg (USER_YELLOW),
# then gives its virtual object GOTO 1.5 m on and 90 degrees round on
# ACTIONS_YELLOW, as regie would.  Asserted on the log: FORMATION_YELLOW at
# about 10 Hz with 5 bonds to the virtual object (id 16) and the masks the
# viewer draws; the virtual object at the target; every robot (SIM_TRUTH)
# within 20 mm of its published mask; no contact.
source "$(dirname "$0")/../../../test/integ/lib.sh"
cat >"$WORK/scene.cfg" <<'S'
scenario:
{
  robot_config = "robot-lukas.cfg";
  field_config = "field-ssl2008.cfg";
  robots = (
    { team = "YELLOW"; id = 0; x = -1.9; y =  0.6; phi = 0.0; },
    { team = "YELLOW"; id = 1; x = -1.2; y =  0.9; phi = 1.0; },
    { team = "YELLOW"; id = 2; x = -1.5; y = -0.4; phi = 0.0; },
    { team = "YELLOW"; id = 3; x = -0.8; y =  0.1; phi = 2.0; },
    { team = "YELLOW"; id = 4; x = -2.0; y = -0.9; phi = 0.0; },
    { team = "BLUE";   id = 0; x =  1.5; y =  1.2; phi = 3.14159; }
  );
  ball = { x = 2.5; y = -1.5; };
};
S
cp "$TOP"/config/robot-lukas.cfg "$TOP"/config/field-ssl2008.cfg "$WORK/"
cat >"$WORK/formation.profile" <<P
proc sim --config $WORK/scene.cfg
proc tracker
proc radio --sim
proc actions --team YELLOW
once formation-cmd --team YELLOW --at 0.5 group block5 0,1,2,3,4
once formation-cmd --team YELLOW --at 4 action 16 goto 0.2 0.0 90
P
LOGDIR=$WORK "$TOP/scripts/launch" "$WORK/formation.profile" --speed max --duration 13 --quiet \
    --log "$WORK/run.lcm" >"$WORK/launch.out" 2>&1 || { cat "$WORK/launch.out"; exit 1; }
"$BIN/lcm-dump" --channel 'FORMATION_YELLOW|SIM_TRUTH|PROC_STATUS' "$WORK/run.lcm" >"$WORK/run.jsonl"
python3 - "$WORK/run.jsonl" <<'PY'
import json, math, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
forms = [e["msg"] for e in ev if e["channel"] == "FORMATION_YELLOW"]
truth = [e["msg"] for e in ev if e["channel"] == "SIM_TRUTH"]
assert forms, "no FORMATION_YELLOW"
span = (forms[-1]["utime"] - forms[0]["utime"]) * 1e-6
rate = (len(forms) - 1) / span
print("FORMATION_YELLOW: %d messages over %.1f s (%.1f Hz)" % (len(forms), span, rate))
assert 9 <= rate <= 14, "about 10 Hz, more on change"
f = forms[-1]
print("formation '%s' structure %d virtual %d at (%.3f, %.3f, %.1f deg), %d bonds" % (
    f["name"], f["structure"], f["virtual_id"], f["x"], f["y"], math.degrees(f["phi"]), f["num_bonds"]))
assert f["name"] == "block5" and f["structure"] == 0 and f["virtual_id"] == 16 and f["num_bonds"] == 5
assert all(b["ref_id"] == -1 and b["free_mask"] == 0 for b in f["bonds"]), "block: fixed bonds to the virtual object"
assert math.hypot(f["x"] - 0.2, f["y"]) < 1e-3 and abs(math.remainder(f["phi"] - math.pi / 2, 2 * math.pi)) < 1e-3
# the masks are the bonds applied to the virtual object
for b in f["bonds"]:
    a = f["phi"] + b["angle"]
    assert math.hypot(f["x"] + b["distance"] * math.cos(a) - b["mask_x"], f["y"] + b["distance"] * math.sin(a) - b["mask_y"]) < 1e-6
last = truth[-1]
worst = 0
for b in f["bonds"]:
    r = next(r for r in last["robots"] if r["team"] == 0 and r["id"] == b["id"])
    d = math.hypot(r["x"] - b["mask_x"], r["y"] - b["mask_y"])
    worst = max(worst, d)
    print("robot %d at (%.3f, %.3f), mask (%.3f, %.3f): %.1f mm" % (b["id"], r["x"], r["y"], b["mask_x"], b["mask_y"], d * 1000))
assert worst < 0.02
print("robot-robot contacts: %d" % last["robot_contacts"])
assert last["robot_contacts"] == 0
print("RESULT formation through the processes: grouped from a file, moved as one object, every robot on its mask "
      "(worst %.1f mm), FORMATION_YELLOW at %.1f Hz, 0 contacts" % (worst * 1000, rate))
PY
