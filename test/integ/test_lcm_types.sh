# One message of every type goes through udpm while lcm-logger records; every
# field that lcm-dump decodes from the log must equal what was sent.
# Writers: Python bindings; checkers on the way: C bindings (xb-lcm-send
# re-encodes each message), Java bindings (lcm-dump).
source "$(dirname "$0")/lib.sh"
python3 "$TOP/test/integ/lcm_types_sample.py" write "$WORK"
start_logger "$WORK/types.lcm"
args=()
for f in "$WORK"/*.bin; do args+=("$(basename "$f" .bin)=$f"); done
"$BIN/xb-lcm-send" "${args[@]}"
stop_logger
"$BIN/lcm-dump" "$WORK/types.lcm" >"$WORK/dump.jsonl"
echo "log: $(wc -l <"$WORK/dump.jsonl") events"
python3 "$TOP/test/integ/lcm_types_sample.py" check "$WORK" "$WORK/dump.jsonl"
