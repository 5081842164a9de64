"""Raw message payloads from an LCM log file, for byte-exact comparisons
(lcm-dump gives the decoded fields; the tracker tests need the bytes)."""
import struct


def payloads(path, channel):
    """The encoded messages of one channel, in log order."""
    out, data, i = [], open(path, "rb").read(), 0
    while i < len(data):
        sync, _num, _ts, clen, dlen = struct.unpack_from(">IqqII", data, i)
        assert sync == 0xEDA1DA01, "bad sync word in %s at byte %d" % (path, i)
        i += 28
        chan = data[i:i + clen].decode()
        i += clen
        if chan == channel:
            out.append(data[i:i + dlen])
        i += dlen
    return out


def write_log(path, events):
    """Writes [(channel, utime, payload)] as an LCM log file."""
    with open(path, "wb") as f:
        for n, (channel, utime, data) in enumerate(events):
            ch = channel.encode()
            f.write(struct.pack(">IqqII", 0xEDA1DA01, n, utime, len(ch), len(data)) + ch + data)


def wait_for(path, channel, text, timeout):
    """Polls a growing log until a message on channel contains text."""
    import time
    end = time.time() + timeout
    while time.time() < end:
        try:
            if any(text in p for p in payloads(path, channel)):
                return True
        except (OSError, struct.error, AssertionError):
            pass  # not yet written, or a half-written event at the end
        time.sleep(0.1)
    return False


if __name__ == "__main__":
    import sys
    # lcmlog.py wait LOG CHANNEL TEXT TIMEOUT: exit 0 once seen, 1 on timeout.
    # lcmlog.py count LOG CHANNEL: prints how many messages the channel has.
    if len(sys.argv) == 4 and sys.argv[1] == "count":
        print(len(payloads(sys.argv[2], sys.argv[3])))
        sys.exit(0)
    if len(sys.argv) == 6 and sys.argv[1] == "wait":
        ok = wait_for(sys.argv[2], sys.argv[3], sys.argv[4].encode(), float(sys.argv[5]))
        if not ok:
            print("lcmlog: no %s with '%s' in %s after %s s" % tuple(sys.argv[3:6]), file=sys.stderr)
        sys.exit(0 if ok else 1)
    print("usage: lcmlog.py wait LOG CHANNEL TEXT TIMEOUT_S | count LOG CHANNEL", file=sys.stderr)
    sys.exit(2)
