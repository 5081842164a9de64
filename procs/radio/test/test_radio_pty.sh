#!/usr/bin/env bash
# radio -> RoboCon firmware host build through a socat pty pair: every
# command type arrives and is acknowledged, status polls return the
# firmware's state, and commands for robots outside an agent's set (the
# other team's among them) are refused and never reach a robot.
. "$(dirname "$0")/radio_lib.sh"

socat -d -d pty,raw,echo=0,link="$work/radio.tty" pty,raw,echo=0,link="$work/robot.tty" 2>"$work/socat.err" &
pids+=($!)
wait_for_file "$work/radio.tty" "$work/robot.tty" || exit 1
start robots "$bin/robocon-tty" --tty "$work/robot.tty" --robots YELLOW:0,1,2,3 --robots BLUE:0 --log "$work/exec.log"
start radio "$bin/radio" --tty-raw "$work/radio.tty" --config "$top/config/radio-test.cfg"
sleep 0.3

cmd() { "$bin/radio-cmd" "$@" --duration 0.6; }
# Phase A: the velocity-type levels, two agents of one team at once.
cmd --channel COMMANDS_YELLOW --team YELLOW --status \
    --cmd "id=0 level=voltage w0=2 w1=-2 w2=1" \
    --cmd "id=1 level=wheel_speed w0=5 w1=-5 w2=2" \
    --cmd "id=2 level=body_velocity vx=0.4 vy=0.1 omega=0.5" >"$work/status_a.txt" &
a=$!
cmd --channel COMMANDS_YELLOW_B --team YELLOW --source agent-b --cmd "id=3 level=local_position dx=0.2 dy=0.1 dphi=0.3"
wait $a
# Phase B: wheel position, the path levels (sent once), AUX.
cmd --channel COMMANDS_YELLOW --team YELLOW --status \
    --cmd "id=0 level=wheel_position w0=1 w1=-1 w2=0.5" \
    --cmd "id=1 level=lissajous amp_x=0.5 amp_y=0.3 period_x=2 period_y=2 end_x=1 end_y=1" \
    --cmd "id=2 level=track track=0:1.0:0:0:0:0:1.0:0 track=1:0.5:1.57:1.57:0:0.2:0.8:1 dribbler=on kick=on_barrier kick_speed=2 stop_on_ball=1" \
    >"$work/status_b.txt"
# Ownership: robot 3 belongs to COMMANDS_YELLOW_B, blue robots to COMMANDS_BLUE, blue 5 to nobody.
cmd --channel COMMANDS_YELLOW --team YELLOW --cmd "id=3 level=voltage w0=9 w1=9 w2=9"
cmd --channel COMMANDS_YELLOW --team BLUE --cmd "id=0 level=voltage w0=9 w1=9 w2=9"
cmd --channel COMMANDS_BLUE --team BLUE --cmd "id=5 level=voltage w0=9 w1=9 w2=9"
cmd --channel COMMANDS_RED --team BLUE --cmd "id=0 level=voltage w0=9 w1=9 w2=9"
# Phase C: an explicit stop.
cmd --channel COMMANDS_YELLOW --team YELLOW --cmd "id=0 level=stop"
sleep 0.4
stop radio
stop robots
cat "$work/radio.err" "$work/robots.err"

r=$work/radio.err
for c in stop voltage wheel_speed wheel_position body_velocity local_position lissajous track aux; do
    check "$c sent and acknowledged ($(stat $r sent_$c) sent, $(stat $r acked_$c) acked)" \
        test "$(stat $r acked_$c)" -gt 0
done
check "every status request answered: status pages 0 published ($(stat $r status)) for polls ($(stat $r polls))" \
    test "$(stat $r status)" -gt 0
check "no ACK lost, no corrupt reply on a clean line" test "$(stat $r ack_lost)" = 0 -a "$(stat $r replies_bad)" = 0
check "path levels sent once per change, not every cycle (lissajous packets $(stat $r sent_lissajous))" \
    test "$(stat $r sent_lissajous)" -le 8
ex() { grep -c "$1" "$work/exec.log"; }
check "Y0 executed the voltages" test "$(ex 'Y0 exec .*level=1 v=2.0000,-2.0000,1.0000')" -gt 0
check "Y1 executed the wheel speeds" test "$(ex 'Y1 exec .*level=2 v=5.0000,-5.0000,2.0000')" -gt 0
check "Y2 executed the body velocity" test "$(ex 'Y2 exec .*level=4 v=0.4000,0.1000,0.5000')" -gt 0
check "Y3 executed the local position of the second agent" test "$(ex 'Y3 exec .*level=5 v=0.2000,0.1000,0.3000')" -gt 0
check "Y0 executed the wheel steps" test "$(ex 'Y0 exec .*level=3 v=1.0000,-1.0000,0.5000')" -gt 0
check "Y0 executed the stop" test "$(ex 'Y0 exec .*level=0')" -gt 0
check "Y3 stopped by the radio after its agent went quiet (timeouts $(stat $r timeouts))" \
    test "$(ex 'Y3 exec .*level=0')" -gt 0 -a "$(stat $r timeouts)" -gt 0
check "Y1 executed the Lissajous figure (2 s periods = 100 ticks)" test "$(ex 'Y1 exec .*level=6 liss=0.5000,0.3000,100,100')" -gt 0
check "Y2 executed the track (straight 1 m at 1 m/s, then an arc queued)" \
    test "$(ex 'Y2 exec .*level=7 track=0,1.0000,1.0000')" -gt 0
check "Y2 executed the AUX (kick on barrier at 2 m/s, dribbler on, stop on ball)" test "$(ex 'Y2 exec .*aux=2,2.000,1,1')" -gt 0
check "no command refused by a firmware" test "$(stat $r nacked)" = 0
st() { grep -c "$2" "$work/$1"; }
check "STATUS shows Y0 at voltage level" test "$(st status_a.txt 'team=0 id=0 level=1 ')" -gt 0
check "STATUS shows Y2 at body velocity level" test "$(st status_a.txt 'team=0 id=2 level=4 ')" -gt 0
check "STATUS shows Y1 wheels near 5,-5,2 rad/s" \
    test "$(grep 'team=0 id=1 level=2 ' "$work/status_a.txt" | tail -1 | sed 's/.*wheel=//' |
           awk -F, '{ok = ($1 > 4 && $1 < 6 && $2 < -4 && $2 > -6 && $3 > 1 && $3 < 3); print ok}')" = 1
check "STATUS shows Y0 at wheel position level" test "$(st status_b.txt 'team=0 id=0 level=3 ')" -gt 0
check "STATUS shows Y1 running the Lissajous figure" test "$(st status_b.txt 'team=0 id=1 level=6 .*busy=1')" -gt 0
check "STATUS shows Y2 running the track" test "$(st status_b.txt 'team=0 id=2 level=7 .*busy=1')" -gt 0
check "commands outside an agent's set refused ($(stat $r refused))" test "$(stat $r refused)" -ge 4
check "refusals reported" test "$(grep -c 'may not command YELLOW robot 3\|other team\|may not command BLUE robot 5\|not in the ownership table' $r)" -ge 4
check "the blue robot never executed anything" test "$(robot "$work/robots.err" B0 executed)" = 0
check "no refused value ever executed" test "$(ex 'v=9.0000')" = 0
finish
