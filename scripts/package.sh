#!/usr/bin/env bash
# Builds the Debian package of wsdf-slam: a GCC Release build with the /usr layout (build-release/, the one
# `scripts/test.sh --release` uses), CPack's DEB generator, then the `package` test on the result and lintian
# when it is installed. Usage: scripts/package.sh [OUT_DIR]   (default out/) -> OUT_DIR/wsdf-slam_VERSION_amd64.deb
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out_dir=$(mkdir -p "${1:-$root/out}" && cd "${1:-$root/out}" && pwd)
build_dir=$root/build-release
WSDF_BUILD_TYPE=Release "$root/scripts/build.sh" "$build_dir" -DCMAKE_INSTALL_PREFIX=/usr -DWSDF_BUILD_BENCHMARKS=OFF
rm -f "$out_dir"/wsdf-slam_*.deb
cpack --config "$build_dir/CPackConfig.cmake" -B "$build_dir/package" >"$build_dir/cpack.log" 2>&1 ||
  { cat "$build_dir/cpack.log" >&2; exit 1; }
deb=$(find "$build_dir/package" -maxdepth 1 -name 'wsdf-slam_*.deb' | head -n 1)
[[ -n $deb ]] || { echo "package: cpack made no wsdf-slam_*.deb" >&2; exit 1; }
cp "$deb" "$out_dir/"
deb=$out_dir/$(basename "$deb")
WSDF_DEB=$deb ctest --test-dir "$build_dir" -L package --output-on-failure
if command -v lintian >/dev/null; then
  echo "== lintian $(basename "$deb")"
  lintian --info "$deb" || true
fi
echo "package: $deb"
