# Helpers of the SSL integration tests (sourced after test/integ/lib.sh).
SSLCMP="$TOP/procs/ssl/test/sslcmp.py"

# The league's Go tools must be there: built by make when Go is installed.
need_peers() {
    local t
    for t in ssl-log-recorder ssl-log-player ssl-vision-tracker-client; do
        if [ ! -x "$BIN/$t" ]; then
            if ! command -v go >/dev/null 2>&1 && [ ! -x /usr/local/go/bin/go ]; then
                echo "FAIL: Go is not installed, so the league's $t (ssl-go-tools v1.12.0) could not be built;" >&2
                echo "      install Go >= 1.25 and run make (procs/ssl/peers/)" >&2
            else
                echo "FAIL: $BIN/$t missing: run make (it builds procs/ssl/peers with Go)" >&2
            fi
            exit 1
        fi
    done
}

# The Go tools listen only on multicast-capable interfaces: give this
# namespace's lo (nothing else is in it) the MULTICAST flag.
multicast_lo() { ip link set lo multicast on; }

# lcm_json LOG OUT: every event as a JSON line.
lcm_json() { "$BIN/lcm-dump" "$1" > "$2"; }
