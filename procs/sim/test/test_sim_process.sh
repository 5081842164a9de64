# sim as a process: 4 simulated seconds of the default scenario at real
# time, recorded by lcm-logger; one robot driven over PACKETS, one malformed
# PACKETS message; SIM_TRUTH, DETECTIONS, PACKETS_REPLY and PROC_STATUS are
# checked in the log (lcm-dump) by sim_integ_check.py.
source "$(dirname "$0")/../../../test/integ/lib.sh"
CHECK="$TOP/procs/sim/test/sim_integ_check.py"
EPOCH=1700000000000000
python3 "$CHECK" packets "$WORK"
start_logger "$WORK/sim.lcm"
"$BIN/sim" --speed 1 --duration 4 --epoch $EPOCH --seed 7 >"$WORK/sim.out" 2>&1 &
SIM=$!
PIDS+=("$SIM")
sleep 0.3
"$BIN/xb-lcm-send" PACKETS="$WORK/bad.bin"
for i in $(seq 20); do
    "$BIN/xb-lcm-send" PACKETS="$WORK/drive.bin"
    sleep 0.1
done
wait "$SIM" || { cat "$WORK/sim.out"; echo "sim exited with an error"; exit 1; }
stop_logger
"$BIN/lcm-dump" "$WORK/sim.lcm" >"$WORK/dump.jsonl"
python3 "$CHECK" check "$WORK/dump.jsonl" $EPOCH
