# sim as a process: 5 simulated seconds of the default scenario at real
# time, recorded by lcm-logger; one robot driven over PACKETS, one malformed
# PACKETS message; SIM_TRUTH, DETECTIONS, PACKETS_REPLY and PROC_STATUS are
# checked in the log (lcm-dump) by sim_integ_check.py.
source "$(dirname "$0")/../../../test/integ/lib.sh"
CHECK="$TOP/procs/sim/test/sim_integ_check.py"
EPOCH=1700000000000000
python3 "$CHECK" packets "$WORK"
start_logger "$WORK/sim.lcm"
"$BIN/sim" --speed 1 --duration 5 --epoch $EPOCH --seed 7 >"$WORK/sim.out" 2>&1 &
SIM=$!
PIDS+=("$SIM")
sleep 0.3
for i in $(seq 20); do
    "$BIN/xb-lcm-send" PACKETS="$WORK/drive.bin"
    sleep 0.1
done
"$BIN/xb-lcm-send" PACKETS="$WORK/bad.bin"  # sim is surely listening by now
sleep 1.2                                   # and reports it on the next PROC_STATUS
wait "$SIM" || { cat "$WORK/sim.out"; echo "sim exited with an error"; exit 1; }
stop_logger
"$BIN/lcm-dump" "$WORK/sim.lcm" >"$WORK/dump.jsonl"
python3 "$CHECK" check "$WORK/dump.jsonl" $EPOCH

# --render: FRAMEs (768 x 576 RGB8) at 50 Hz of simulated time, as fast as
# possible, and no DETECTIONS (vision makes them from the frames).
start_logger "$WORK/render.lcm"
"$BIN/sim" --render --speed 0 --duration 0.5 --epoch $EPOCH --camera-out "$WORK/camera.yml" >"$WORK/render.out" 2>&1 \
    || { cat "$WORK/render.out"; echo "sim --render failed"; exit 1; }
stop_logger
grep -q camera_matrix "$WORK/camera.yml" || { echo "no calibration written by --camera-out"; exit 1; }
"$BIN/lcm-dump" "$WORK/render.lcm" | python3 -c '
import json, sys
events = [json.loads(line) for line in sys.stdin]
frames = [e["msg"] for e in events if e["channel"] == "FRAME"]
if any(e["channel"] == "DETECTIONS" for e in events):
    print("--render published DETECTIONS too: vision owns that channel then"); sys.exit(1)
ok = [f for f in frames if f["width"] == 768 and f["height"] == 576 and f["size"] == 768 * 576 * 3 and f["pixel_format"] == 0]
print("FRAME: %d rendered, %d with 768x576 RGB8, seq %s..%s" % (len(frames), len(ok), frames[0]["seq"] if frames else "-", frames[-1]["seq"] if frames else "-"))
sys.exit(0 if len(ok) >= 20 and len(ok) == len(frames) else 1)'
