#!/usr/bin/env bash
# radio -> the RoboCon Cortex-M4 image (build/firmware/robocon-stm32f405.elf,
# robot YELLOW 0) running in qemu-system-arm, its USART1 on a pty: commands
# are executed and acknowledged by the ARM build, status polls return its state.
. "$(dirname "$0")/radio_lib.sh"

elf=${XB_BUILD:-$top/build}/firmware/robocon-stm32f405.elf
[ -e "$elf" ] || { echo "missing $elf (make builds it)"; exit 1; }
start qemu timeout 30 qemu-system-arm -M netduinoplus2 -nographic -monitor none -serial pty -kernel "$elf"
for _ in $(seq 100); do grep -q 'redirected to /dev/pts/' "$work/qemu.err" && break; sleep 0.05; done
pts=$(sed -n 's/.*redirected to \(\/dev\/pts\/[0-9]*\).*/\1/p' "$work/qemu.err")
check "QEMU serial on a pty ($pts)" test -n "$pts"
[ -n "$pts" ] || { cat "$work/qemu.err"; finish; exit 1; }
start radio "$bin/radio" --tty-raw "$pts" --config "$top/config/radio-test.cfg"
sleep 0.3
agent() { "$bin/radio-cmd" --channel COMMANDS_YELLOW --team YELLOW --duration 2 --status "$@"; }
agent --cmd "id=0 level=body_velocity vx=0.3 vy=0 omega=0.5" --wait-status "id=0 level=4" >"$work/a.txt"
a=$?
agent --cmd "id=0 level=local_position dx=0.1 dy=0 dphi=0" --wait-status "id=0 level=5" >"$work/b.txt"
b=$?
sleep 0.5 # the agent went quiet: the radio stops the robot
agent --duration 0.3 --cmd "id=0 level=none" --wait-status "id=0 level=0" >"$work/c.txt"
c=$?
stop radio
stop qemu
grep ' stats ' "$work/radio.err"
tail -1 "$work/c.txt"
r=$work/radio.err
check "the ARM image reports body velocity in STATUS" test $a = 0
check "the ARM image reports local position in STATUS" test $b = 0
check "the ARM image reports STOP after the command timeout" test $c = 0
check "body velocity acknowledged by the ARM image ($(stat $r acked_body_velocity) of $(stat $r sent_body_velocity))" \
    test "$(stat $r acked_body_velocity)" -gt 0
check "local position acknowledged ($(stat $r acked_local_position))" test "$(stat $r acked_local_position)" -gt 0
check "timeout STOP acknowledged ($(stat $r acked_stop))" test "$(stat $r acked_stop)" -gt 0
check "no corrupt reply decoded" test "$(stat $r unexpected)" = 0
finish
