# Shared by the radio integration tests (sourced): a scratch directory, the
# processes under test started in the background and stopped by pid on exit,
# and small assertion helpers.  Runs inside scripts/netns-run.
set -u
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
bin=${XB_BUILD:-$top/build}/bin
work=$(mktemp -d /tmp/radio-test.XXXXXX)
pids=()
fails=0

cleanup() {
    for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
    for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
    rm -rf "$work"
}
trap cleanup EXIT

# start NAME CMD...: background process, stdout+stderr to $work/NAME.err
start() {
    local name=$1; shift
    "$@" >"$work/$name.err" 2>&1 &
    pids+=($!)
    eval "pid_$name=$!"
}

# stop NAME: SIGTERM and wait (the process prints its counters on the way out)
stop() {
    local v="pid_$1"
    kill "${!v}" 2>/dev/null
    wait "${!v}" 2>/dev/null
}

wait_for_file() { # PATH...: until all exist (5 s at most)
    for _ in $(seq 100); do
        local ok=1
        for f in "$@"; do [ -e "$f" ] || ok=0; done
        [ $ok = 1 ] && return 0
        sleep 0.05
    done
    echo "timeout waiting for $*"; return 1
}

check() { # DESCRIPTION CONDITION...
    local what=$1; shift
    if "$@"; then echo "ok   $what"; else echo "FAIL $what"; fails=$((fails + 1)); fi
}

# stat FILE KEY: the value of KEY=N in the last "stats" line of FILE
stat() { grep ' stats ' "$1" | tail -1 | tr ' ' '\n' | sed -n "s/^$2=//p"; }
# robot FILE NAME KEY: a robot's counter from robocon-tty's exit report
robot() { grep "robot $2 " "$1" | tail -1 | tr ' ' '\n' | sed -n "s/^$3=//p"; }

finish() {
    echo "RESULT $fails failed"
    [ "$fails" -eq 0 ]
}
