#!/bin/sh
# Installs the Debian 12 packages this project needs, and only those missing.
# Idempotent: a second run installs nothing and says so.  Needs root (or sudo).
set -eu

PKGS="build-essential pkg-config make
liblcm-dev liblcm-bin liblcm-java libglib2.0-dev default-jdk-headless
check libsubunit-dev
libconfig-dev
libeigen3-dev libopencv-dev
libserialport-dev
libprotobuf-dev protobuf-compiler zlib1g-dev
libssl-dev
clang-14 libclang-rt-14-dev
gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm
socat iproute2 util-linux python3
qt6-base-dev qt6-qpa-plugins fonts-dejavu-core xvfb xdotool x11-apps"

missing=""
for p in $PKGS; do
    st=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
    case "$st" in
        *"install ok installed"*) ;;
        *) missing="$missing $p" ;;
    esac
done

if [ -z "$missing" ]; then
    echo "deps: all packages present"
    exit 0
fi

n=$(echo $missing | wc -w)
echo "deps: installing $n packages:$missing"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
# apt prints ~1 400 lines for a fresh machine: they go to a log, named on failure.
log=${XB_DEPS_LOG:-${TMPDIR:-/tmp}/xb-deps.log}
: >"$log"
step() { # what, command...
    echo "deps: $1"
    shift
    if ! "$@" >>"$log" 2>&1; then
        echo "deps: failed: $*" >&2
        echo "deps: the full apt output is in $log; its end:" >&2
        tail -n 15 "$log" | sed 's/^/    /' >&2
        exit 1
    fi
}
step "updating the package lists" $SUDO apt-get update
# shellcheck disable=SC2086
step "downloading and installing (this takes a few minutes on a fresh machine)" \
    $SUDO apt-get install -y --no-install-recommends $missing
echo "deps: done ($n packages installed; apt's output: $log)"
