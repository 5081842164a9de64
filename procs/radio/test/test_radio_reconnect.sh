#!/usr/bin/env bash
# The port vanishing and coming back: the relay (the line) is killed, its
# device links disappear as a pulled USB modem's would, and it is restarted.
# The radio reopens the port with back-off and resumes: the firmware
# executes commands and STATUS flows again, and the Lissajous figure the
# firmware watchdog stopped during the outage is sent again; nothing crashes.
. "$(dirname "$0")/radio_lib.sh"

relay() { "$bin/pty-relay" --a "$work/radio.tty" --b "$work/robot.tty" >>"$work/relay.err" 2>&1 & relay_pid=$!; pids+=($relay_pid); }
relay
wait_for_file "$work/radio.tty" "$work/robot.tty" || exit 1
start robots "$bin/robocon-tty" --tty "$work/robot.tty" --robots YELLOW:0,1,2 --log "$work/exec.log"
start radio "$bin/radio" --tty-raw "$work/radio.tty" --config "$top/config/radio-test.cfg"
sleep 0.3
start agent "$bin/radio-cmd" --channel COMMANDS_YELLOW --team YELLOW --duration 4.5 --sweep vx=0.001 --status \
    --cmd "id=0 level=body_velocity vx=0 vy=0.1 omega=0.5" --cmd "id=1 level=wheel_speed w0=3 w1=-3 w2=1" \
    --cmd "id=2 level=lissajous amp_x=0.3 amp_y=0.3 period_x=1 period_y=1 end_x=1 end_y=1"
sleep 1.5
kill -KILL $relay_pid
wait $relay_pid 2>/dev/null
t_kill=$(date +%s.%N)
rm -f "$work/radio.tty" "$work/robot.tty"
sleep 0.5
relay
t_back=$(date +%s.%N)
wait "$pid_agent"
sleep 0.3
stop radio
stop robots
cat "$work/radio.err" "$work/robots.err"

r=$work/radio.err
outage=$(sed -n 's/.*reopened after \([0-9.]*\) s.*/\1/p' "$r" | tail -1)
awk -v o="${outage:-nan}" -v k="$t_kill" -v b="$t_back" 'BEGIN {
    printf "port gone %.3f s; radio back %.3f s after the port returned (outage seen by the radio %.3f s)\n",
        b - k, o - (b - k), o }'
check "radio saw the line go and come back (opens $(stat $r link_opens), losses $(stat $r link_losses))" \
    test "$(stat $r link_opens)" = 2 -a "$(stat $r link_losses)" = 1
check "radio process survived and stopped cleanly" grep -q ' stats ' "$r"
back_ms=$(sed -n 's/.*reopened at \([0-9]*\) ms.*/\1/p' "$work/robots.err" | tail -1)
check "stand-in reopened its end" test -n "$back_ms"
after=$(awk -v t="${back_ms:-999999999}" '$1 > t && $3 == "exec"' "$work/exec.log" | grep -c 'level=[24]')
check "firmware executed commands again after the reconnect ($after)" test "$after" -gt 20
t_us=$(awk -v b="$t_back" 'BEGIN { printf "%.0f", b * 1e6 }')
st_after=$(awk -v t="$t_us" '{ u = $NF; sub("utime=", "", u); if (u + 0 > t) n++ } END { print n + 0 }' "$work/agent.err")
liss_after=$(awk -v t="${back_ms:-999999999}" '$1 > t && $2 == "Y2" && $3 == "exec"' "$work/exec.log" | grep -c 'level=6')
check "the figure the watchdog stopped was sent again (restarts $(stat $r path_restarts), executed $liss_after)" \
    test "$(stat $r path_restarts)" -ge 1 -a "$liss_after" -ge 1
check "STATUS flowed again after the reconnect ($st_after)" test "$st_after" -gt 10
check "commands were kept across the outage: the agent never restarted" grep -q 'published 2[0-9][0-9]' "$work/agent.err"
finish
