#!/usr/bin/env bash
# Installs exactly the Debian 12 packages phri needs that are missing. Idempotent; says what it
# installs; works as root or through sudo. See docs/dependencies.md for why each one is here.
set -euo pipefail

packages=(
  build-essential cmake pkg-config python3
  libfastrtps-dev libfastcdr-dev fastddsgen   # Fast DDS 2.9 and its IDL generator
  libeigen3-dev libopencv-dev libyaml-cpp-dev libspdlog-dev
  libsocketcan-dev can-utils
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev
  liborocos-kdl-dev                           # test and benchmark oracle only
  python3-matplotlib                          # the run folders' plots (scripts/phri_plot.py)
  python3-yaml                                # tests: the parameter reference against the shipped scenarios
  libespeak-ng-dev                            # phri-speech: speech synthesis (brings espeak-ng-data)
  systemd                                     # tests: systemd-analyze verify on deploy/systemd
  iproute2                                    # tests: hosts as network namespaces (ip netns, veth, bridge)
  fastdds-tools                               # tests: fast-discovery-server; fastdds shm clean
  cyclonedds-dev cyclonedds-tools             # tests: ROS 2 interoperability with a second DDS (Cyclone DDS, idlc)
  libssl-dev openssl                          # phri security init (certificates, S/MIME); tests verify with openssl
  clang libclang-rt-14-dev                    # tests: libFuzzer targets of the drivers' decoders (scripts/fuzz.sh)
  qemu-system-x86 busybox-static cpio binutils # tests: the LWA driver on a real kernel CAN stack in a VM (tests/vm)
)

# Node.js runs the MCAP reference reader in a test (npm packages into the build tree); Debian's
# unless a node is already on the PATH.
command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  SUDO=()
elif command -v sudo >/dev/null 2>&1; then
  SUDO=(sudo)
else
  echo "install-deps: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi

echo "install-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -qq
"${SUDO[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
