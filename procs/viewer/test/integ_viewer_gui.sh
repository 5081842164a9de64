#!/usr/bin/env bash
# The viewer's window under Xvfb, driven with xdotool like a person:
#  1. on a recorded log (paused) every robot is drawn at its pixel position
#     (the field fitted into the window) within 2 px, read back from a screenshot;
#  2. live (the log played with lcm-logplayer), steering YELLOW: a mouse drag of
#     yellow 1 with two wheel notches gives USER_YELLOW KIND_TARGET with the
#     dropped pose within 1 cm and the heading turned by 30 degrees; a rubber band
#     around two yellow robots + menu Formation > block gives KIND_FORMATION
#     "block" for exactly those; dragging a blue robot and a formation of blue
#     robots send nothing (BLUE may not be steered) and say why.
source "$(cd "$(dirname "$0")/../../.." && pwd)/test/integ/lib.sh"
source "$TOP/procs/viewer/test/viewer_lib.sh"
CFG=$TOP/config/field-ssl2008.cfg
"$XB_BUILD/test/viewer-testlog" --out "$WORK/static.lcm" --seconds 40 --robots 6 --static >/dev/null
"$BIN/lcm-dump" --channel '^OBJECTS$' "$WORK/static.lcm" | head -1 >"$WORK/objects.jsonl"
start_x

# ---- 1. pixel positions on a log ----
"$BIN/viewer" --log "$WORK/static.lcm" --paused --seek 2 --bare --size 1200x800 --layers field,robots \
    >"$WORK/log-viewer.out" 2>&1 &
VIEWER=$!
PIDS+=($VIEWER)
read -r WX WY WW WH < <(wait_window)
sleep 1.5 # drawn
shot "$WORK/log.xwd"
kill -TERM $VIEWER
wait $VIEWER
cat "$WORK/log-viewer.out"
python3 - "$WORK/log.xwd" "$WORK/objects.jsonl" "$CFG" "$WX" "$WY" "$WW" "$WH" "$TOP/procs/viewer/test" <<'PY'
import json, sys
sys.path.insert(0, sys.argv[8])
from viewer_check import *
img = Xwd(sys.argv[1])
objects = json.loads(open(sys.argv[2]).readline())["msg"]
view = View(sys.argv[3], *map(int, sys.argv[4:8]))
r_px = ROBOT_RADIUS * view.scale
worst = 0
for r in objects["robots"]:
    u, v = view.to_screen(r["x"], r["y"])
    cu, cv, n = img.blob(TEAM_FILL[r["team"]], u, v, r_px + 3)
    assert n > 0.6 * 3.14159 * r_px ** 2, ("robot not drawn there", r["team"], r["id"], u, v, n)
    err = ((cu - u) ** 2 + (cv - v) ** 2) ** 0.5
    worst = max(worst, err)
    print(f"team {r['team']} id {r['id']}: expected ({u:.1f}, {v:.1f}) px, drawn at ({cu:.1f}, {cv:.1f}), "
          f"{err:.2f} px off, {n} px of team colour")
    assert err <= 2.0, err
print(f"pixel positions: {len(objects['robots'])} robots, worst {worst:.2f} px (limit 2 px)")
PY

# ---- 2. steering live ----
start_logger "$WORK/user.lcm" --channel='USER_.*'
PIDS+=($LOGGER_PID)
"$BIN/viewer" --steer YELLOW --bare --size 1200x800 --layers field,robots >"$WORK/live-viewer.out" 2>&1 &
VIEWER=$!
PIDS+=($VIEWER)
read -r WX WY WW WH < <(wait_window)
lcm-logplayer "$WORK/static.lcm" >/dev/null 2>&1 &
PLAYER=$!
PIDS+=($PLAYER)
sleep 2 # OBJECTS arrive
python3 - "$WORK/objects.jsonl" "$CFG" "$WX" "$WY" "$WW" "$WH" "$TOP/procs/viewer/test" >"$WORK/plan.sh" <<'PY'
import json, sys, itertools
sys.path.insert(0, sys.argv[7])
from viewer_check import *
objects = json.loads(open(sys.argv[1]).readline())["msg"]["robots"]
view = View(sys.argv[2], *map(int, sys.argv[3:7]))
pos = {(r["team"], r["id"]): view.to_screen(r["x"], r["y"]) for r in objects}
# drag yellow 1 to (1.0, -0.8) m
u, v = pos[(0, 1)]
tu, tv = view.to_screen(1.0, -0.8)
print(f"DRAG_FROM='{round(u)} {round(v)}'; DRAG_TO='{round(tu)} {round(tv)}'")
bu, bv = pos[(1, 0)]
print(f"BLUE_FROM='{round(bu)} {round(bv)}'")
# a band around two yellow robots and no blue one
for a, b in itertools.combinations([k for k in pos if k[0] == 0], 2):
    x0, x1 = sorted([pos[a][0], pos[b][0]]); y0, y1 = sorted([pos[a][1], pos[b][1]])
    x0, y0, x1, y1 = x0 - 25, y0 - 25, x1 + 25, y1 + 25
    if not any(x0 <= p[0] <= x1 and y0 <= p[1] <= y1 for k, p in pos.items() if k not in (a, b)):
        print(f"BAND='{round(x0)} {round(y0)} {round(x1)} {round(y1)}'; BAND_IDS='{a[1]} {b[1]}'")
        break
# a band around one blue robot only
print(f"BLUE_BAND='{round(bu - 25)} {round(bv - 25)} {round(bu + 25)} {round(bv + 25)}'")
# an empty spot for the menu: the boundary, top left
eu, ev = view.to_screen(-3.3, 2.3)
print(f"EMPTY='{round(eu)} {round(ev)}'")
PY
cat "$WORK/plan.sh"
source "$WORK/plan.sh"
# drag (xdotool moves in steps, as a hand does); two wheel notches up while the button is held
move_steps() { # from_u from_v to_u to_v
    for k in 1 2 3 4 5 6 7 8 9 10; do
        xdotool mousemove $(($1 + ($3 - $1) * k / 10)) $(($2 + ($4 - $2) * k / 10))
        sleep 0.03
    done
}
drag() { # from_u from_v to_u to_v [wheel clicks]
    xdotool mousemove $1 $2; sleep 0.2
    xdotool mousedown 1; sleep 0.2
    move_steps $1 $2 $3 $4
    for _ in $(seq ${5:-0}); do xdotool click 4; sleep 0.1; done
    sleep 0.2
    xdotool mouseup 1; sleep 0.5
}
menu_formation_block() { # at u v: right click, Formation, block
    xdotool mousemove $1 $2; sleep 0.2
    xdotool click 3; sleep 0.8
    xdotool key f; sleep 0.5
    xdotool key b; sleep 0.8
}
drag $DRAG_FROM $DRAG_TO 2
read -r b0 b1 b2 b3 <<<"$BAND"
drag $b0 $b1 $b2 $b3
menu_formation_block $EMPTY
drag $BLUE_FROM $DRAG_TO
read -r b0 b1 b2 b3 <<<"$BLUE_BAND"
drag $b0 $b1 $b2 $b3
menu_formation_block $EMPTY
sleep 0.5
kill -TERM $VIEWER
wait $VIEWER
kill -TERM $PLAYER 2>/dev/null || true
stop_logger
cat "$WORK/live-viewer.out"
"$BIN/lcm-dump" "$WORK/user.lcm" >"$WORK/user.jsonl"
python3 - "$WORK/user.jsonl" "$WORK/objects.jsonl" "$WORK/live-viewer.out" "$BAND_IDS" <<'PY'
import json, math, sys
cmds = [json.loads(l) for l in open(sys.argv[1])]
robots = {(r["team"], r["id"]): r for r in json.loads(open(sys.argv[2]).readline())["msg"]["robots"]}
out = open(sys.argv[3]).read()
print([(c["channel"], c["msg"]["kind"], c["msg"]["ids"], c["msg"]["name"]) for c in cmds])
assert all(c["channel"] == "USER_YELLOW" for c in cmds), "only YELLOW may be steered"
target = [c["msg"] for c in cmds if c["msg"]["kind"] == 0]
assert len(target) == 1, target
t = target[0]
assert t["team"] == 0 and t["ids"] == "01", t  # int8 arrays are hex strings in lcm-dump
err = math.hypot(t["target_x"] - 1.0, t["target_y"] + 0.8)
want_phi = math.remainder(robots[(0, 1)]["phi"] + math.radians(30), 2 * math.pi)
dphi = abs(math.remainder(t["target_phi"] - want_phi, 2 * math.pi))
print(f"drag target ({t['target_x']:.4f}, {t['target_y']:.4f}) m: {err * 100:.2f} cm from (1.0, -0.8) (limit 1 cm); "
      f"heading {math.degrees(t['target_phi']):.1f} deg, {math.degrees(dphi):.2f} deg from robot + 30")
assert err < 0.01 and dphi < 1e-6
form = [c["msg"] for c in cmds if c["msg"]["kind"] == 3]
assert len(form) == 1, form
f = form[0]
want = sorted(int(i) for i in sys.argv[4].split())
got = sorted(int(f["ids"][k:k + 2], 16) for k in range(0, len(f["ids"]), 2))
assert f["name"] == "block" and got == want, (f, want)
cx = sum(robots[(0, i)]["x"] for i in want) / len(want)
assert abs(f["target_x"] - cx) < 1e-9, (f["target_x"], cx)
print(f"formation block of yellow {got} around ({f['target_x']:.3f}, {f['target_y']:.3f})")
refused = [l for l in out.splitlines() if "refused: BLUE is not steered by this viewer" in l]
assert len(refused) == 2, refused
print("BLUE: the drag and the formation were refused, nothing sent")
PY
echo "RESULT viewer gui: positions, drag, band + formation, wrong team"
