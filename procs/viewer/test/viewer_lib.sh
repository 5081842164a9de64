# Helpers of the viewer's integration tests (sourced after test/integ/lib.sh):
# a private X server (Xvfb), the viewer's window, screenshots as XWD.

# start_x: Xvfb on a free display (it picks one itself); exports DISPLAY.
start_x() {
    exec 3>"$WORK/display"
    Xvfb -displayfd 3 -screen 0 1400x1000x24 -nolisten tcp >"$WORK/xvfb.log" 2>&1 &
    PIDS+=($!)
    for _ in $(seq 100); do [ -s "$WORK/display" ] && break; sleep 0.1; done
    exec 3>&-
    [ -s "$WORK/display" ] || { echo "Xvfb did not start" >&2; cat "$WORK/xvfb.log" >&2; exit 1; }
    export DISPLAY=":$(cat "$WORK/display")"
}

# wait_window: prints the geometry of the viewer's window as "X Y W H" once it is mapped.
wait_window() {
    local wid
    wid=$(timeout 30 xdotool search --sync --onlyvisible --name "xb viewer" | head -1)
    [ -n "$wid" ] || { echo "no viewer window" >&2; exit 1; }
    eval "$(xdotool getwindowgeometry --shell "$wid")"
    echo "$X $Y $WIDTH $HEIGHT"
}

# shot FILE: the whole screen as XWD.
shot() { xwd -root -silent >"$1"; }
