#!/usr/bin/env bash
# Across machines (docs/robustness.md): the field (sim, tracker, radio,
# referee, the logger) in one network namespace and each team (control
# driving robot 0 in a circle, regie) in its own, joined by a bridge with
# multicast as on a lab LAN; LCM with ttl=1.  All inside the private
# namespace of scripts/netns-run, so nothing leaves the machine.  After the
# robots run, the yellow team's link is cut for 5 s: no COMMANDS_YELLOW may
# reach the field, yellow 0 must come to a standstill while blue 0 keeps
# driving, and after the link is back yellow 0 drives again.  Checked on
# SIM_TRUTH as the field's logger received it.
source "$(cd "$(dirname "$0")/../.." && pwd)/test/integ/lib.sh"
URL="udpm://239.255.76.67:7667?ttl=1&recv_buf_size=4194304"
BR=xbbr0
declare -A NS

# mkns NAME ADDR: a namespace held by a sleeping process, its eth0 on the bridge.
mkns() {
    local name=$1 addr=$2 pid
    unshare -n sleep 600 &
    pid=$!
    PIDS+=("$pid")
    for _ in $(seq 50); do
        [ "$(readlink /proc/$pid/ns/net)" != "$(readlink /proc/$$/ns/net)" ] && break
        sleep 0.02
    done
    NS[$name]=$pid
    ip link add "v-$name" type veth peer name eth0 netns "$pid"
    ip link set "v-$name" master $BR up
    nsenter -t "$pid" -n sh -c "ip link set lo up && ip addr add $addr/24 dev eth0 && ip link set eth0 up &&
                                ip route add 224.0.0.0/4 dev eth0"
}

# in_ns NAME CMD...: CMD in namespace NAME with the LAN's LCM URL (exec, so $! is CMD).
in_ns() {
    local name=$1; shift
    exec nsenter -t "${NS[$name]}" -n env LCM_DEFAULT_URL="$URL" "$@"
}

now_us() { date +%s%6N; }

ip link add $BR type bridge
ip link set $BR type bridge mcast_snooping 0 # flood multicast to every port, as a plain switch does
ip link set $BR up
mkns field 10.77.0.1
mkns yellow 10.77.0.2
mkns blue 10.77.0.3

in_ns field "$BIN/xb-logger" --quiet "$WORK/field.lcm" >"$WORK/logger.out" 2>&1 &
LOGGER_PID=$!
PIDS+=("$LOGGER_PID")
sleep 0.5
in_ns field "$BIN/sim" --speed 1 >"$WORK/sim.out" 2>&1 &
PIDS+=($!)
in_ns field "$BIN/tracker" >"$WORK/tracker.out" 2>&1 &
PIDS+=($!)
in_ns field "$BIN/radio" --sim >"$WORK/radio.out" 2>&1 &
PIDS+=($!)
in_ns field "$BIN/referee" >"$WORK/referee.out" 2>&1 &
PIDS+=($!)
for team in yellow blue; do
    T=${team^^}
    in_ns $team "$BIN/control" --team "$T" --id 0 velocity 0.6 0 1.2 >"$WORK/control-$team.out" 2>&1 &
    PIDS+=($!)
    in_ns $team "$BIN/regie" --team "$T" >"$WORK/regie-$team.out" 2>&1 &
    PIDS+=($!)
done
sleep 5
t_cut=$(now_us)
ip link set v-yellow down
sleep 5
t_back=$(now_us)
ip link set v-yellow up
sleep 4
t_end=$(now_us)
for p in "${PIDS[@]}"; do
    [ "$p" = "$LOGGER_PID" ] && continue
    kill -0 "$p" 2>/dev/null || { echo "FAIL: process $p died"; cat "$WORK"/*.out | tail -20; exit 1; }
done
stop_logger

"$BIN/lcm-dump" --channel 'SIM_TRUTH|COMMANDS_.*|PROC_STATUS|REFEREE' "$WORK/field.lcm" >"$WORK/field.jsonl"
python3 - "$WORK/field.jsonl" "$t_cut" "$t_back" "$t_end" <<'PY'
import json, math, sys
ev = [json.loads(l) for l in open(sys.argv[1])]
t_cut, t_back, t_end = (int(a) for a in sys.argv[2:5])
truth = [(e["utime"], e["msg"]) for e in ev if e["channel"] == "SIM_TRUTH"]

def speed(m, team):
    r = next(r for r in m["robots"] if r["team"] == team and r["id"] == 0)
    return math.hypot(r["vx"], r["vy"])

def speeds(team, t0, t1):
    return [(t, speed(m, team)) for t, m in truth if t0 <= t < t1]

def count(channel, t0, t1):
    return sum(1 for e in ev if e["channel"] == channel and t0 <= e["utime"] < t1)

y_before = max(v for _, v in speeds(0, t_cut - 2000000, t_cut))
stand = next((t for t, v in speeds(0, t_cut, t_back) if v < 0.01), None)
y_cut_late = max(v for _, v in speeds(0, t_cut + 1500000, t_back))
b_cut = max(v for _, v in speeds(1, t_cut + 1500000, t_back))
again = next((t for t, v in speeds(0, t_back, t_end) if v > 0.3), None)
cmd_cut = count("COMMANDS_YELLOW", t_cut + 100000, t_back)
cmd_y, cmd_b = count("COMMANDS_YELLOW", t_back + 1000000, t_end), count("COMMANDS_BLUE", t_cut, t_back)
status_y = sum(1 for e in ev if e["channel"] == "PROC_STATUS" and e["utime"] > t_back + 1000000
               and e["msg"]["name"] == "regie-YELLOW")
print("RESULT namespaces: yellow 0 at %.2f m/s before the cut; standstill %s ms after the cut (%.3f m/s max from "
      "1.5 s on); blue 0 at %.2f m/s meanwhile; %d COMMANDS_YELLOW reached the field during the cut, %d BLUE; "
      "yellow 0 above 0.3 m/s %s ms after the link came back; %d COMMANDS_YELLOW and %d regie-YELLOW statuses after"
      % (y_before, "%.0f" % ((stand - t_cut) / 1e3) if stand else "never", y_cut_late, b_cut, cmd_cut, cmd_b,
         "%.0f" % ((again - t_back) / 1e3) if again else "never", cmd_y, status_y))
assert y_before > 0.4, "yellow 0 did not drive across the bridge before the cut"
assert cmd_cut == 0, "commands crossed a cut link"
assert stand is not None and y_cut_late < 0.01, "yellow 0 did not stop while its team was cut off"
assert b_cut > 0.4 and cmd_b > 100, "the blue team did not go on during the cut"
assert again is not None and cmd_y > 50 and status_y > 0, "the yellow team did not recover"
PY
