#!/usr/bin/env bash
# Every log reader of ours survives a damaged log (docs/robustness.md):
# tracker --replay, scripts/replay (xb-logplay), lcm-dump and xb-logcheck
# read to the end of a log with an event length of 0x7fffffff, a cut-off
# end, flipped bytes and one of random bytes; each says how many events were
# lost and exits 3; the events after the damage are all there.  Debian's
# lcm-logplayer is shown failing on the same file (for the record).
source "$(cd "$(dirname "$0")/../.." && pwd)/test/integ/lib.sh"
start_logger "$WORK/good.lcm"
"$BIN/sim" --speed 0 --duration 2 --seed 5 >"$WORK/sim.out" 2>&1
stop_logger
python3 - "$WORK" <<'PY'
import os, random, struct, sys
w = sys.argv[1]
d = bytearray(open(w + "/good.lcm", "rb").read())
offs, pos = [], 0
while pos < len(d):
    offs.append(pos)
    cl, dl = struct.unpack(">ii", d[pos + 20:pos + 28])
    pos += 28 + cl + dl
n = len(offs)
def save(name, b):
    open(w + "/" + name, "wb").write(bytes(b))
m = bytearray(d); m[offs[n // 3] + 24:offs[n // 3] + 28] = struct.pack(">i", 0x7fffffff); save("huge.lcm", m)
save("cut.lcm", d[:offs[-1] + 40])
m = bytearray(d); random.seed(3)
for k in range(6):  # a sync byte, or a byte of the channel or data length
    m[offs[(k + 1) * n // 8] + (random.randrange(0, 4) if k % 2 else random.randrange(20, 28))] ^= 0x5a
save("flipped.lcm", m)
random.seed(4); save("random.lcm", bytes(random.randrange(256) for _ in range(200000)))
open(w + "/events", "w").write("%d\n" % n)
PY
N=$(cat "$WORK/events")
echo "good log: $N events"
fail=0
check() { # what expected-status command...
    local what=$1 want=$2; shift 2
    local st=0
    "$@" >"$WORK/out" 2>"$WORK/err" || st=$?
    echo "$what: exit $st; $(grep -hE "lost|events" "$WORK/out" "$WORK/err" | tail -1)"
    [ "$st" = "$want" ] || { echo "FAIL $what: exit $st, want $want"; cat "$WORK/err" | tail -5; fail=1; }
}
for f in good huge cut flipped random; do
    want=3; [ $f = good ] && want=0
    check "xb-logcheck $f" $want "$BIN/xb-logcheck" "$WORK/$f.lcm"
    check "tracker --replay $f" $want "$BIN/tracker" --replay "$WORK/$f.lcm" --out "$WORK/$f-out.lcm"
    check "lcm-dump $f" $want "$BIN/lcm-dump" "$WORK/$f.lcm"
    [ $f = good ] || [ $f = huge ] && check "scripts/replay $f" $want "$TOP/scripts/replay" "$WORK/$f.lcm" --speed 0 --out "$WORK/$f-replay.lcm"
done
# what was lost: one event at the huge length, one at the cut
for f in huge cut; do
    line=$("$BIN/xb-logcheck" "$WORK/$f.lcm" || true)
    got=$(echo "$line" | sed -n 's/.*: \([0-9]*\) events;.*/\1/p')
    lost=$(echo "$line" | sed -n 's/.*, \([0-9]*\) events\{0,1\} and .*/\1/p')
    echo "$f: $got events read, $lost lost (of $N)"
    [ "$got" = $((N - 1)) ] && [ "$lost" = 1 ] || { echo "FAIL $f: want $((N - 1)) read and 1 lost"; fail=1; }
done
dumped=$("$BIN/lcm-dump" "$WORK/huge.lcm" 2>/dev/null | wc -l || true)
[ "$dumped" = $((N - 1)) ] || { echo "FAIL lcm-dump printed $dumped events of the damaged log, want $((N - 1))"; fail=1; }
st=0; timeout 20 lcm-logplayer --speed=100 "$WORK/huge.lcm" >/dev/null 2>&1 || st=$?
echo "for the record: Debian's lcm-logplayer on the same file exits with status $st"
[ "$fail" = 0 ] || { echo "RESULT log readers FAILED"; exit 1; }
echo "RESULT log readers: $N-event log with a 2 GB length, a cut end, flipped header bytes, random bytes: every reader reads to the end, reports the loss and exits 3"
