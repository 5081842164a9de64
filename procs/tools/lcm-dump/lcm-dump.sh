#!/bin/sh
# lcm-dump LOG: every event of an LCM log as one JSON line (see LcmDump.java).
here=$(cd "$(dirname "$0")" && pwd)
exec java -Xss8m -cp "$here/../lcm-dump.jar:$here/../xbtypes.jar:/usr/share/java/lcm.jar" LcmDump "$@"
