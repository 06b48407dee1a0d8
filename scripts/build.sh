#!/usr/bin/env bash
# Configures and builds wsdf-slam. Usage: scripts/build.sh [BUILD_DIR] [extra cmake args...]
# Default BUILD_DIR is build/; default build type Release (-O3, as packagers build; WSDF_BUILD_TYPE overrides).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-$root/build}
shift || true
"$root/scripts/install-deps.sh"
source "$root/scripts/ccache-env.sh"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=${WSDF_BUILD_TYPE:-Release} -DWSDF_WERROR=ON \
  "${wsdf_launcher[@]}" "$@" >/dev/null
cmake --build "$build_dir" -j "$(nproc)"
