#!/usr/bin/env bash
# make soak (docs/robustness.md): a match in lockstep (scripts/launch
# --speed $SOAK_SPEED) of SOAK_MINUTES simulated minutes (default 30):
# sim, tracker, radio, referee, and per team a regie and a control agent
# driving robot 0 in a circle.  Every 20-60 s (wall) a fault: kill -9 of a
# random process of the set (the simulator too) or of the logger, a burst of
# 200 garbage messages on a random channel, or 20 s of a noisy radio line
# (radio --line-noise: 1 % of the bytes between radio and simulator
# corrupted, both ways).  Afterwards, checked on the log: the match went on
# to its end (SIM_TRUTH and REFEREE in its last 10 s), every restarted
# simulator resumed, every robot whose commands stopped was at standstill
# within 300 ms, the firmware's CRC rejected the noisy frames, the log reads
# to its end with every logger gap reported, and no process's RSS grew
# (sampled each minute, compared with the second sample).  Runs inside
# scripts/netns-run (the Makefile target wraps it).
source "$(cd "$(dirname "$0")/../.." && pwd)/test/integ/lib.sh"
MINUTES=${SOAK_MINUTES:-30}
SPEED=${SOAK_SPEED:-1}
# SOAK_SPEED=wall: no lockstep, the set on the simulator's real-time clock.  In
# lockstep the set waits (up to 2 s wall) for a killed member, so its restart
# leaves no gap of simulated time; without it a kill stops a command stream.
speed_opt=(--speed "$SPEED")
[ "$SPEED" = wall ] && speed_opt=()
SEED=${SOAK_SEED:-$$}
RANDOM=$SEED
cat >"$WORK/soak.profile" <<'PROFILE'
proc sim --config $TOP/config/scenarios/default.cfg
proc tracker
proc radio --sim --line-noise 0.01 --stats-every 10
proc referee --robots 6
proc regie --team YELLOW
proc regie --team BLUE
proc control --team YELLOW --id 0 velocity 0.6 0 1.2
proc control --team BLUE --id 0 velocity 0.6 0 -1.2
PROFILE
LOGDIR=$WORK "$TOP/scripts/launch" "$WORK/soak.profile" --log "$WORK/soak.lcm" --quiet "${speed_opt[@]}" \
    --duration $((MINUTES * 60)) >"$WORK/launch.out" 2>&1 &
LAUNCH=$!
PIDS+=("$LAUNCH")
echo "soak: $MINUTES simulated minutes at speed $SPEED, seed $SEED (SOAK_SEED), work $WORK"

# SOAK_KINDS / SOAK_VICTIMS narrow the draw (e.g. SOAK_KINDS=noise to try one kind)
victims=(${SOAK_VICTIMS:-sim tracker radio referee regie control xb-logger})
kinds=(${SOAK_KINDS:-kill kill garbage noise})
NOISE_S=20   # wall seconds of a noisy radio line
channels=(DETECTIONS OBJECTS COMMANDS_YELLOW COMMANDS_BLUE PACKETS PACKETS_REPLY REFEREE CLOCK LOCKSTEP PROC_STATUS)
# garbage: 200 messages of random bytes (some with a valid fingerprint in front)
mkdir -p "$WORK/garbage"
for i in $(seq 200); do
    head -c $((RANDOM % 300 + 1)) /dev/urandom >"$WORK/garbage/$i"
done
burst() {
    local ch=$1 args=()
    for f in "$WORK"/garbage/*; do args+=("$ch=$f"); done
    "$BIN/xb-lcm-send" --raw "${args[@]}" >/dev/null 2>&1
}
rss_sample() { # one line per process of the set: name rss_kB
    for name in sim tracker radio referee regie control xb-logger; do
        for p in $(pgrep -f "^$BIN/$name( |$)"); do
            echo "$SECONDS $name $p $(awk '/VmRSS/ { print $2 }' /proc/$p/status 2>/dev/null)"
        done
    done >>"$WORK/rss.txt"
}

# noise NOW: switches the radio's line noise on (SIGUSR1); noise_end and
# noise_pid say when and in which radio to switch it off again (a radio
# restarted meanwhile starts without noise).
noise_pid="" noise_end=0
noise_on() {
    noise_pid=$(pgrep -f "^$BIN/radio( |$)" | head -1) || true
    [ -n "$noise_pid" ] || return 1
    kill -USR1 "$noise_pid" && noise_end=$((SECONDS + NOISE_S))
}
noise_off_if_due() {
    [ -n "$noise_pid" ] && [ $SECONDS -ge $noise_end ] || return 0
    kill -USR1 "$noise_pid" 2>/dev/null && echo "t=${SECONDS}s noise off" >>"$WORK/faults.txt"
    noise_pid=""
}

sleep 5
SECONDS=0
next=$((20 + RANDOM % 41))
next_rss=0
faults=0
while kill -0 "$LAUNCH" 2>/dev/null; do
    if [ $SECONDS -ge $next_rss ]; then rss_sample; next_rss=$((next_rss + 60)); fi
    noise_off_if_due
    if [ $SECONDS -ge $next ]; then
        faults=$((faults + 1))
        kind=${kinds[RANDOM % ${#kinds[@]}]}
        if [ $kind = noise ] && [ -z "$noise_pid" ] && noise_on; then
            echo "t=${SECONDS}s fault $faults: radio line noise (1 % of the bytes) for ${NOISE_S} s in radio ($noise_pid)" |
                tee -a "$WORK/faults.txt"
        elif [ $kind = garbage ]; then
            ch=${channels[RANDOM % ${#channels[@]}]}
            burst "$ch"
            echo "t=${SECONDS}s fault $faults: 200 garbage messages on $ch" | tee -a "$WORK/faults.txt"
        else
            v=${victims[RANDOM % ${#victims[@]}]}
            pids=($(pgrep -f "^$BIN/$v( |$)")) || true
            if [ ${#pids[@]} -gt 0 ]; then
                p=${pids[RANDOM % ${#pids[@]}]}
                kill -9 "$p" 2>/dev/null && echo "t=${SECONDS}s fault $faults: kill -9 $v ($p)" | tee -a "$WORK/faults.txt"
            fi
        fi
        next=$((SECONDS + 20 + RANDOM % 41))
    fi
    sleep 1
done
wait "$LAUNCH" || true
faults=$(grep -c " fault " "$WORK/faults.txt" || true) # drawn but not injected: a victim between its restarts
echo "soak: launch ended after ${SECONDS} s wall, $faults faults"
grep -E "exited|gaps|events" "$WORK/soak.events" | tail -40 || true
grep -h "^radio: line noise" "$WORK/soak.radio.out" | tail -30 >"$WORK/noise.txt" || true
cat "$WORK/noise.txt"
grep -h "^sim: \(resuming\|.*reset\|.*already ran\)" "$WORK/soak.sim.out" >"$WORK/resume.txt" || true
cat "$WORK/resume.txt"
logcheck_rc=0
"$BIN/xb-logcheck" "$WORK/soak.lcm" >"$WORK/logcheck.txt" 2>&1 || logcheck_rc=$?
cat "$WORK/logcheck.txt"
"$BIN/lcm-dump" --channel 'SIM_TRUTH|COMMANDS_.*|REFEREE|STATUS' "$WORK/soak.lcm" >"$WORK/soak.jsonl" 2>/dev/null || true
python3 - "$WORK/soak.jsonl" "$WORK/rss.txt" "$WORK/soak.events" "$logcheck_rc" "$MINUTES" "$WORK/faults.txt" \
    "$WORK/soak.radio.out" "$WORK/soak.sim.out" <<'PY'
import collections, json, math, re, sys
truth, cmds, ref, status = [], collections.defaultdict(list), [], collections.defaultdict(list)
for line in open(sys.argv[1]):
    try:
        e = json.loads(line)
    except ValueError:
        continue
    m = e.get("msg")
    if not m:
        continue
    if e["channel"] == "SIM_TRUTH":
        truth.append(m)
    elif e["channel"] in ("COMMANDS_YELLOW", "COMMANDS_BLUE"):
        cmds[0 if e["channel"].endswith("YELLOW") else 1].append(m["utime"])
    elif e["channel"] == "REFEREE":
        ref.append(m["utime"])
    elif e["channel"] == "STATUS":
        status[(m["team"], m["id"])].append((m["utime"], m["rejected"]))  # on the set's clock
truth.sort(key=lambda m: m["utime"])
fail = []
def need(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        fail.append(what)

if not truth:
    print("FAIL no SIM_TRUTH in the log's dump (lcm-dump failed?)")
    sys.exit(1)
t0, t1 = truth[0]["utime"], truth[-1]["utime"]
need((t1 - t0) / 60e6 >= float(sys.argv[5]) * 0.95, "the match ran %.1f simulated minutes" % ((t1 - t0) / 60e6))
need(ref and ref[-1] > t1 - 10e6, "the referee was still publishing in the last 10 s")

def speed_at(team, t):
    for m in truth:  # the first SIM_TRUTH at or after t
        if m["utime"] >= t:
            r = next(r for r in m["robots"] if r["team"] == team and r["id"] == 0)
            return math.hypot(r["vx"], r["vy"]), m["utime"]
    return None, None

# A command stream that stopped for more than 400 ms (simulated): at standstill
# within 300 ms of its last command?
stops = []
for team, ts in cmds.items():
    ts.sort()
    for a, b in zip(ts, ts[1:]):
        if b - a > 400000:
            v, at = speed_at(team, a + 300000)
            if v is not None:
                stops.append((team, a, b - a, v))
worst = max((v for *_, v in stops), default=0.0)
print("command stops: %d; speed 300 ms after the last command: max %.3f m/s" % (len(stops), worst))
for team, a, gap, v in stops:
    print("  %s: commands stopped %.1f s into the match for %.2f s; %.3f m/s 300 ms later"
          % ("YELLOW BLUE".split()[team], (a - t0) / 1e6, gap / 1e6, v))
need(all(v < 0.05 for *_, v in stops), "every robot whose commands stopped was at standstill within 300 ms")

faults = open(sys.argv[6]).read() if len(sys.argv) > 6 else ""
kinds = collections.Counter()
for line in faults.splitlines():
    m = re.search(r"fault \d+: (kill -9 (\S+)|200 garbage messages on (\S+)|radio line noise)", line)
    if m:
        kinds["kill -9 " + m.group(2) if m.group(2) else "garbage on " + m.group(3) if m.group(3) else "radio line noise"] += 1
print("faults: %d: %s" % (sum(kinds.values()), ", ".join("%s %d" % kv for kv in sorted(kinds.items()))))

# Line noise: the radio corrupted bytes, and the firmware's CRC rejected frames
# (STATUS.rejected, modulo 256, counts up; a restarted simulator starts at 0).
radio_out = open(sys.argv[7], errors="replace").read() if len(sys.argv) > 7 else ""
# noise_corrupted= of the stats lines counts up within one radio run: the sum of each run's last value
seq = [int(x) for x in re.findall(r"noise_corrupted=(\d+)", radio_out)]
corrupted = sum(a for a, b in zip(seq, seq[1:] + [-1]) if b < a)
replies_bad = [int(x) for x in re.findall(r"replies_bad=(\d+)", radio_out)]
# The episodes on the set's clock.  One whose radio was killed before its end
# (the restarted radio is quiet) is taken to last to the next episode, one
# still on at the end to the end.
windows, on = [], None
for what, t in re.findall(r"^radio: line noise (on|off) at utime (\d+)", radio_out, re.M):
    if on is not None:
        windows.append((on, int(t)))
    on = int(t) if what == "on" else None
if on is not None:
    windows.append((on, float("inf")))
noisy = lambda t: any(a <= t <= b + 500000 for a, b in windows)  # + the last poll's way back
rejected = collections.Counter()
for key, s in status.items():
    s.sort()
    for (_, a), (t, b) in zip(s, s[1:]):
        d = (b - a) % 256
        if d < 128:
            rejected["noisy" if noisy(t) else "clean"] += d
print("line noise: %d episodes, %d bytes corrupted by the radio; the firmware rejected %d frames during them, %d "
      "outside (STATUS); radio's corrupt replies (replies_bad, last line): %s"
      % (len(windows), corrupted, rejected["noisy"], rejected["clean"], replies_bad[-1:] or "none"))
if windows:
    need(corrupted > 0 and rejected["noisy"] > 0, "the noisy line's frames were rejected by the firmware's CRC")

sim_out = open(sys.argv[8], errors="replace").read() if len(sys.argv) > 8 else ""
events = open(sys.argv[3]).read()
sim_restarts = len(re.findall(r"launch: sim exited", events))
resumed = len(re.findall(r"^sim: resuming from", sim_out, re.M))
need(resumed == sim_restarts, "%d simulator restarts, %d resumed from the log (none reset)" % (sim_restarts, resumed))
restarts = len(re.findall(r"xb-logger exited", events))
# launch's summary: "log gaps (logger restarted): 1 at HH:MM:SS: 0.43 s, 2 at ...: 0.43 s"
line = re.search(r"log gaps \(logger restarted\): (.*)", events)
reported = len(re.findall(r"\d+ at \d\d:\d\d:\d\d: [\d.]+ s", line.group(1))) if line else 0
need(restarts == reported, "%d logger restarts, %d reported as gaps" % (restarts, reported))
need(sys.argv[4] in ("0", "3"), "xb-logcheck read the log to its end (exit %s)" % sys.argv[4])

rss = collections.defaultdict(list)
for line in open(sys.argv[2]):
    t, name, pid, kb = line.split()[:4] if len(line.split()) >= 4 else (None,) * 4
    if kb:
        rss[(name, pid)].append((int(t), int(kb)))
grown = []
for (name, pid), s in sorted(rss.items()):
    if len(s) >= 3:
        first, last = s[1][1], s[-1][1]  # from the second sample: past start-up
        print("RSS %s (%s): %d kB -> %d kB over %d min" % (name, pid, first, last, (s[-1][0] - s[1][0]) // 60))
        if last > first * 1.25 + 2048:
            grown.append(name)
need(not grown, "RSS flat (no process grew by more than 25 %% + 2 MB): %s" % (grown or "none grew"))
print("RESULT soak: %.1f simulated minutes, %d faults, %d command stops, worst speed 300 ms after %.3f m/s, "
      "%d logger gaps, %d sim restarts, %s"
      % ((t1 - t0) / 60e6, sum(kinds.values()), len(stops), worst, restarts, sim_restarts,
         "PASSED" if not fail else "FAILED: " + "; ".join(fail)))
sys.exit(1 if fail else 0)
PY
