#!/bin/sh
# lcm-dump LOG: every event of an LCM log as one JSON line (see LcmDump.java).
here=$(cd "$(dirname "$0")" && pwd)
# -Xmx: a damaged count in a message must not let the decoder take the machine
exec java -Xss8m -Xmx1g -cp "$here/../lcm-dump.jar:$here/../xbtypes.jar:/usr/share/java/lcm.jar" LcmDump "$@"
