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
libssl-dev
clang-14 libclang-rt-14-dev
gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm
socat iproute2 util-linux python3"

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

echo "deps: installing:$missing"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing
echo "deps: done"
