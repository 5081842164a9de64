#!/usr/bin/env bash
# qemu-test: boots build/firmware/robocon-stm32f405.elf in qemu-system-arm
# (netduinoplus2, USART1 on a Unix socket, no network) and runs qemu_check
# against it.  Needs the image and $XB_BUILD/test/qemu_check (make qemu-test).
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${XB_BUILD:-$top/build}
elf=$build/firmware/robocon-stm32f405.elf
check=$build/test/qemu_check
for f in "$elf" "$check"; do
    [ -e "$f" ] || { echo "qemu-test: missing $f (run make qemu-test)" >&2; exit 1; }
done
dir=$(mktemp -d)
sock=$dir/usart1.sock
timeout 60 qemu-system-arm -M netduinoplus2 -nographic -monitor none \
    -serial "unix:$sock,server=on,wait=on" -kernel "$elf" >"$dir/qemu.log" 2>&1 &
qpid=$!
cleanup() { kill "$qpid" 2>/dev/null || true; wait "$qpid" 2>/dev/null || true; rm -rf "$dir"; }
trap cleanup EXIT
rc=0
timeout 50 "$check" "$sock" 0x00 || rc=$?
if [ "$rc" -ne 0 ]; then
    echo "qemu-test: FAILED (qemu log follows)" >&2
    cat "$dir/qemu.log" >&2
fi
exit "$rc"
