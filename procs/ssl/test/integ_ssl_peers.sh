# The SSL protocols against the league's own tools (ssl-go-tools v1.12.0).
# A match of ours (sim with camera noise -> tracker -> radio --sim; yellow 1
# drives a circle, blue 2 a Lissajous figure) runs 5 s with ssl-bridge
# --vision-out --tracked-out.  Meanwhile ssl-log-recorder records the vision
# and tracked multicast into an SSL log, and ssl-vision-tracker-client
# prints the tracked packets.  Then:
#  1. ssl-log-player plays that log into ssl-bridge --vision-in: every
#     DETECTIONS that comes back equals its original (ids; poses within
#     1 mm and 1 mrad);
#  2. the tracker client's frames show every robot and the ball of OBJECTS;
#  3. ssllog-to-lcm turns the SSL log into an LCM log, a fresh tracker
#     (--replay) runs on it: every simulated robot tracked with its id,
#     confirmed poses near SIM_TRUTH of the original run.
source "$(dirname "$0")/../../../test/integ/lib.sh"
source "$(dirname "$0")/ssl_test_lib.sh"
need_peers
multicast_lo
cd "$WORK"
mkdir rec

# ---- the match, recorded both ways ----
start_logger orig.lcm --channel='DETECTIONS|OBJECTS|SIM_TRUTH|PROC_STATUS'
"$BIN/tracker" 2>tracker.err & PIDS+=($!); tracker=$!
"$BIN/radio" --sim 2>radio.err & PIDS+=($!); radio=$!
"$BIN/ssl-bridge" --vision-out --tracked-out 2>bridge_out.err & PIDS+=($!); bridge=$!
"$BIN/sim" --speed 1 --duration 7 --seed 3 >sim.out 2>&1 & PIDS+=($!); sim=$!
"$BIN/control" --team YELLOW --id 1 --duration 7 circle 1.0 4 >/dev/null 2>&1 & PIDS+=($!)
"$BIN/control" --team BLUE --id 2 --duration 7 lissajous 0.4 0.3 3 2 >/dev/null 2>&1 & PIDS+=($!)
# The recorder drops data while nothing arrives (it re-joins the groups with
# a 1 s pause), so it starts once the packets flow.
sleep 1.5
(cd rec && exec "$BIN/ssl-log-recorder" -vision-legacy-enabled=false -referee-enabled=false >rec.out 2>rec.err) &
recorder=$!
"$BIN/ssl-vision-tracker-client" >client.out 2>&1 & PIDS+=($!); client=$!
wait "$sim"
kill -INT "$recorder"; wait "$recorder" || true
for p in $client $bridge $radio $tracker; do kill -TERM "$p" 2>/dev/null || true; wait "$p" 2>/dev/null || true; done
stop_logger
sslog=$(ls rec/*.log.gz)
echo "bridge out: $(tail -1 bridge_out.err)"
echo "SSL log: $sslog, $(stat -c %s "$sslog") bytes"

# ---- 1. the SSL log played back into our vision-in bridge ----
start_logger back.lcm --channel='DETECTIONS|PROC_STATUS'
"$BIN/ssl-bridge" --vision-in 2>bridge_in.err & PIDS+=($!); bin=$!
sleep 0.5
"$BIN/ssl-log-player" -file "$sslog" -vision-legacy-enabled=false -vision-tracker-enabled=false \
    -referee-enabled=false >player.out 2>&1
sleep 0.5
kill -TERM "$bin"; wait "$bin"
stop_logger
echo "bridge in: $(grep -E 'geometry|packets' bridge_in.err | tr '\n' ' ')"
grep -q "SSL geometry: 6.05 x 4.05 m field, 1 camera" bridge_in.err
lcm_json orig.lcm orig.json
lcm_json back.lcm back.json
# 5 s of recording at 50 Hz: at least 3.5 s of it must come back
python3 "$SSLCMP" detections orig.json back.json 175

# ---- 2. what the league's tracker client saw ----
python3 "$SSLCMP" tracker-client orig.json client.out 150

# ---- 3. the SSL log through ssllog-to-lcm into a fresh tracker ----
"$BIN/ssllog-to-lcm" --tracked-channel '' "$sslog" fromssl.lcm
"$BIN/tracker" --replay fromssl.lcm --out replayed.lcm
lcm_json replayed.lcm replayed.json
python3 "$SSLCMP" replay orig.json replayed.json 30 150 0.3
