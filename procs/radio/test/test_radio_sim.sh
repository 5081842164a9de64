#!/usr/bin/env bash
# The simulator back end (--sim): each cycle's framed bytes go out on
# PACKETS, the robots' reply bytes come back on PACKETS_REPLY and are decoded
# exactly as from the serial line.  The far end here is the firmware host
# build of robocon-tty --packets (what `sim` does with its robots).
. "$(dirname "$0")/radio_lib.sh"

lcm-logger --quiet "$work/run.lcm" >"$work/logger.err" 2>&1 &
logger=$!
start robots "$bin/robocon-tty" --packets --robots YELLOW:0,1 --log "$work/exec.log"
start radio "$bin/radio" --sim --config "$top/config/radio-test.cfg"
sleep 0.3
"$bin/radio-cmd" --channel COMMANDS_YELLOW --team YELLOW --duration 1 --status \
    --cmd "id=0 level=body_velocity vx=0.3 vy=0 omega=0.2" \
    --cmd "id=1 level=lissajous amp_x=0.2 amp_y=0.2 period_x=1 period_y=1 end_x=1 end_y=1" >"$work/status.txt"
"$bin/radio-cmd" --channel COMMANDS_YELLOW --team BLUE --duration 0.2 --cmd "id=0 level=voltage w0=9 w1=9 w2=9"
sleep 1.2 # one more PROC_STATUS
stop radio
stop robots
kill $logger; wait $logger 2>/dev/null
cat "$work/radio.err" "$work/robots.err"
"$bin/lcm-dump" "$work/run.lcm" >"$work/dump.jsonl"
python3 - "$work/dump.jsonl" >"$work/verdict.txt" <<'PY'
import json, sys
n = {"PACKETS": 0, "PACKETS_REPLY": 0}
framed = {"PACKETS": 0, "PACKETS_REPLY": 0}
for line in open(sys.argv[1]):
    e = json.loads(line)
    ch = e["channel"]
    if ch == "PROC_STATUS" and e["msg"]["name"] == "radio":
        last_status = e["msg"]
    if ch not in n:
        continue
    m = e["msg"]
    b = bytes.fromhex(m["bytes"]) if isinstance(m["bytes"], str) else b""
    n[ch] += 1
    framed[ch] += m["num_bytes"] == len(b) and len(b) % 13 == 0 and all(b[i] == 0xA5 for i in range(0, len(b), 13))
print(f"packets={n['PACKETS']} packets_framed={framed['PACKETS']} replies={n['PACKETS_REPLY']} replies_framed={framed['PACKETS_REPLY']}")
s = last_status if "last_status" in globals() else {"bad_input": 0, "last_error": ""}
print(f"proc_bad_input={s['bad_input']} proc_refusal_reported={int('other team' in s['last_error'])}")
PY
cat "$work/verdict.txt"
v() { sed -n "s/.*\b$1=\([0-9]*\).*/\1/p" "$work/verdict.txt"; }
r=$work/radio.err
check "PACKETS published ($(v packets)), every one whole 13-byte frames" test "$(v packets)" -gt 20 -a "$(v packets)" = "$(v packets_framed)"
check "PACKETS_REPLY published ($(v replies)), whole frames" test "$(v replies)" -gt 20 -a "$(v replies)" = "$(v replies_framed)"
check "replies decoded into STATUS ($(stat $r status))" test "$(stat $r status)" -gt 10 -a "$(stat $r replies_bad)" = 0
check "STATUS shows Y0 at body velocity" grep -q 'team=0 id=0 level=4 ' "$work/status.txt"
check "STATUS shows Y1 running the figure" grep -q 'team=0 id=1 level=6 .*busy=1' "$work/status.txt"
check "firmware executed the body velocity" grep -q 'Y0 exec .*level=4 v=0.3000,0.0000,0.2000' "$work/exec.log"
check "firmware executed the figure once" test "$(grep -c 'Y1 exec .*level=6 liss=0.2000,0.2000,50,50' "$work/exec.log")" -ge 1
check "the other team's command refused ($(stat $r refused))" test "$(stat $r refused)" -gt 0
check "refusals counted and reported on PROC_STATUS (bad_input $(v proc_bad_input))" \
    test "$(v proc_bad_input)" -gt 0 -a "$(v proc_refusal_reported)" = 1
check "nothing ever executed the refused voltages" test "$(grep -c 'v=9.0000' "$work/exec.log")" = 0
finish
