#!/usr/bin/env bash
# radio -> firmware over a line that drops and corrupts bytes (pty-relay):
# no corrupted command is ever executed (every executed set-point is one an
# agent published), the stream resynchronises (most commands still get
# through), corrupt replies never become STATUS; prints the packet loss.
. "$(dirname "$0")/radio_lib.sh"

drop=${RADIO_TEST_DROP:-0.005}
corrupt=${RADIO_TEST_CORRUPT:-0.005}
start relay "$bin/pty-relay" --a "$work/radio.tty" --b "$work/robot.tty" --drop "$drop" --corrupt "$corrupt" --seed 7
wait_for_file "$work/radio.tty" "$work/robot.tty" || exit 1
start robots "$bin/robocon-tty" --tty "$work/robot.tty" --robots YELLOW:0,1,2 --log "$work/exec.log"
start radio "$bin/radio" --tty-raw "$work/radio.tty" --config "$top/config/radio-test.cfg"
sleep 0.3
# Every publication distinct: vx steps by 1 mm/s, each robot its own vy.
"$bin/radio-cmd" --channel COMMANDS_YELLOW --team YELLOW --duration 4 --sweep vx=0.001 \
    --log "$work/published.log" --status \
    --cmd "id=0 level=body_velocity vx=0 vy=0.1 omega=0.5 dribbler=on" \
    --cmd "id=1 level=body_velocity vx=0 vy=0.2 omega=-0.5" \
    --cmd "id=2 level=body_velocity vx=0 vy=0.3 omega=1.0" >"$work/status.txt"
sleep 0.4
stop radio
stop robots
stop relay
cat "$work/relay.err" "$work/robots.err"
grep ' stats ' "$work/radio.err"

python3 - "$work" <<'PY' >"$work/verdict.txt"
import re, sys
w = sys.argv[1]
pub = set()
for line in open(f"{w}/published.log"):
    m = re.match(r"\d+ id=(\d+) level=4 v=([-\d.]+),([-\d.]+),([-\d.]+)", line)
    pub.add((int(m[1]), round(float(m[2]), 3), round(float(m[3]), 3), round(float(m[4]), 3)))
checked = bad = 0
for line in open(f"{w}/exec.log"):
    m = re.match(r"\d+ Y(\d) exec n=\d+ level=(\d+)(?: v=([-\d.]+),([-\d.]+),([-\d.]+))?", line)
    if not m:
        continue
    level = int(m[2])
    if level == 0:
        continue  # the STOP of the command timeout at the end
    checked += 1
    key = (int(m[1]), round(float(m[3] or 0), 3), round(float(m[4] or 0), 3), round(float(m[5] or 0), 3))
    if level != 4 or key not in pub:
        bad += 1
        print("executed but never published:", line.strip())
statuses = weird = 0
for line in open(f"{w}/status.txt"):
    statuses += 1
    m = re.match(r"status team=(\d+) id=(\d+) level=(\d+)", line)
    if not m or m[1] != "0" or m[2] not in "012" or m[3] not in ("0", "4"):
        weird += 1
        print("implausible STATUS:", line.strip())
print(f"published={len(pub)} executed_checked={checked} executed_unpublished={bad} statuses={statuses} implausible_status={weird}")
PY
cat "$work/verdict.txt"
v() { sed -n "s/.*\b$1=\([0-9]*\).*/\1/p" "$work/verdict.txt" | tail -1; }
r=$work/radio.err
sent=$(stat $r packets)
seen=$(robot "$work/robots.err" Y0 packets)
replies_out=$(( $(sed -n 's/.*bytes_out=\([0-9]*\).*/\1/p' "$work/robots.err") / 13 ))
replies_in=$(stat $r replies)
awk -v s="$sent" -v g="$seen" -v o="$replies_out" -v i="$replies_in" 'BEGIN {
    printf "packet loss: downlink %.1f%% (%d of %d radio packets reached the robots), uplink %.1f%% (%d of %d replies decoded)\n",
        100 * (1 - g / s), g, s, 100 * (1 - i / o), i, o }'
check "the line really corrupted and dropped bytes" grep -q 'corrupted=[1-9].*dropped=[1-9]' "$work/relay.err"
check "robots rejected corrupt frames ($(robot "$work/robots.err" Y0 rejected))" test "$(robot "$work/robots.err" Y0 rejected)" -gt 0
check "radio rejected corrupt replies ($(stat $r replies_bad))" test "$(stat $r replies_bad)" -gt 0
check "no corrupted command executed" test "$(v executed_unpublished)" = 0
check "no corrupt reply published as STATUS" test "$(v implausible_status)" = 0
check "resynchronised: most commands executed ($(v executed_checked) of $(v published))" \
    test "$(v executed_checked)" -gt "$(( $(v published) / 2 ))"
check "status kept flowing ($(v statuses))" test "$(v statuses)" -gt 50
finish
