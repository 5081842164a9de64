# Helpers for integration tests (sourced). Tests run inside scripts/netns-run.
# KEEP_WORK=1 keeps the scratch directory (logs, dumps) for a look afterwards.
set -euo pipefail
: "${XB_BUILD:?XB_BUILD must point at the build directory}"
BIN=$XB_BUILD/bin
TOP=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
WORK=$(mktemp -d)
PIDS=()
cleanup() {
    for p in "${PIDS[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
    wait 2>/dev/null || true
    if [ -n "${KEEP_WORK:-}" ]; then echo "kept $WORK" >&2; else rm -rf "$WORK"; fi
}
trap cleanup EXIT
[ -n "${XB_IN_NETNS:-}" ] || { echo "integration tests must run inside scripts/netns-run" >&2; exit 1; }

# start_logger LOG [--channel=REGEX]: records every channel (xb-logger: no
# loss at LCM's queue, nothing dropped at exit); waits until it listens.
start_logger() {
    local log=$1; shift
    "$BIN/xb-logger" --quiet "$@" "$log" >"$WORK/logger.out" 2>&1 &
    LOGGER_PID=$!
    PIDS+=("$LOGGER_PID") # a test that fails before stop_logger must not wait for it forever
    sleep 0.5
}

# stop_logger: the logger goes last so it writes everything it received.
stop_logger() {
    sleep 0.3
    kill -INT "$LOGGER_PID" 2>/dev/null || true
    wait "$LOGGER_PID" 2>/dev/null || true
}
