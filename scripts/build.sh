#!/usr/bin/env bash
# Configures and builds wsdf-slam. Usage: scripts/build.sh [BUILD_DIR] [extra cmake args...]
# Default BUILD_DIR is build/ (Release with debug info).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-$root/build}
shift || true
"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=${WSDF_BUILD_TYPE:-RelWithDebInfo} -DWSDF_WERROR=ON "$@" >/dev/null
cmake --build "$build_dir" -j "$(nproc)"
