# The bridge's receiving directions with hand-encoded datagrams: an SSL AI's
# robot command (local velocity, kick) on the yellow port becomes
# COMMANDS_YELLOW, its teleport on 10300 SIM_CONTROL, both answered; a
# referee packet becomes REFEREE.  Garbage on every port (empty, random,
# absurd lengths) is counted in PROC_STATUS.bad_input and answered with an
# error where the protocol answers; the bridges keep running throughout.
source "$(dirname "$0")/../../../test/integ/lib.sh"
source "$(dirname "$0")/ssl_test_lib.sh"
SEND="python3 $TOP/procs/ssl/test/sslsend.py"
cd "$WORK"
start_logger udp.lcm --channel='COMMANDS_YELLOW|SIM_CONTROL|REFEREE|DETECTIONS|PROC_STATUS'
"$BIN/ssl-bridge" --sim-in --sim-bind 127.0.0.1 2>simin.err & PIDS+=($!); simin=$!
"$BIN/ssl-bridge" --referee-in --vision-in 2>refin.err & PIDS+=($!); refin=$!
sleep 0.5
$SEND robot 127.0.0.1:10302 reply > robot.reply
$SEND teleport 127.0.0.1:10300 reply > teleport.reply
$SEND referee 224.5.23.1:10003
$SEND garbage 127.0.0.1:10302 reply > garbage_robot.reply
$SEND garbage 127.0.0.1:10300 reply > garbage_sim.reply
$SEND garbage 224.5.23.1:10003
$SEND garbage 224.5.23.2:10006
$SEND robot 127.0.0.1:10302 reply >> robot.reply   # still answering after the garbage
sleep 1.3   # one more PROC_STATUS
kill -0 "$simin" && kill -0 "$refin"             # both alive
kill -TERM "$simin" "$refin"; wait "$simin" "$refin"
stop_logger
lcm_json udp.lcm udp.json
python3 - udp.json robot.reply teleport.reply garbage_robot.reply garbage_sim.reply <<'PY'
import json, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
msgs = lambda ch: [e["msg"] for e in ev if e["channel"] == ch and "msg" in e]
cmds, ctl, ref = msgs("COMMANDS_YELLOW"), msgs("SIM_CONTROL"), msgs("REFEREE")
assert len(cmds) == 2, "COMMANDS_YELLOW: %d" % len(cmds)
c = cmds[0]["commands"][0]
assert cmds[0]["source"] == "ssl-bridge" and c["id"] == 3 and c["level"] == 4, c
assert abs(c["vx"] - 0.5) < 1e-6 and abs(c["vy"] + 0.2) < 1e-6 and abs(c["omega"] - 1.0) < 1e-6, c
assert c["kick_mode"] == 2 and abs(c["kick_speed"] - 2.0) < 1e-6, c
assert len(ctl) == 1 and ctl[0]["ball_valid"] and abs(ctl[0]["ball_y"] + 2) < 1e-6, ctl
r = ctl[0]["robots"][0]
assert ctl[0]["num_robots"] == 1 and r["team"] == 0 and r["id"] == 4 and abs(r["phi"] - 1.5) < 1e-6, r
assert len(ref) == 1 and ref[0]["command"] == 3 and ref[0]["yellow"]["name"] == "gelb" and ref[0]["command_counter"] == 7, ref
bad = {}
for e in ev:
    if e["channel"] == "PROC_STATUS" and "msg" in e:
        bad[e["msg"]["pid"]] = (e["msg"]["bad_input"], e["msg"]["last_error"])
total = sum(b for b, _ in bad.values())
# 5 garbage datagrams on each of 4 ports; the empty one is a valid (empty)
# RobotControl / SimulatorCommand, answered without effect.
assert total >= 16, bad
good = [l.strip() for l in open(sys.argv[2])]
assert len(good) == 2 and all(g == good[0] for g in good), good   # same answer before and after
assert len(open(sys.argv[4]).readlines()) == 5 and len(open(sys.argv[5]).readlines()) == 5
print("sim-in: 2 robot commands, 1 teleport, 1 referee; %d bad datagrams counted (%s); all answered"
      % (total, "; ".join(l for _, l in bad.values())))
PY
