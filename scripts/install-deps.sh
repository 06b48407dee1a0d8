#!/usr/bin/env bash
# Installs every build, test and run-time dependency of wsdf-slam from Debian 12 packages.
# Idempotent: does nothing when all packages are already installed.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git ccache
  libeigen3-dev libceres-dev libboost-dev libspdlog-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev libpcap-dev nlohmann-json3-dev libcli11-dev
  libpng-dev zlib1g-dev libsystemd-dev libprotobuf-dev protobuf-compiler libopencv-dev
  clang libclang-rt-14-dev clang-format
  can-utils iproute2 python3 socat
  dpkg-dev file
  nodejs chromium chromium-driver python3-selenium  # live-view tests (tests/tools/live_view)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm (for the live-view test clients): Debian's `npm` package, unless the installed nodejs already brings npm
# (NodeSource's nodejs does, and conflicts with Debian's npm).
command -v npm >/dev/null 2>&1 || missing+=(npm)
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}" >&2
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
