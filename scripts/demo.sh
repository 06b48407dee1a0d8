#!/usr/bin/env bash
# The main job, for now: builds wsdf-slam and runs the offline runner (wsdf-offline, the WSDF + LM front-end)
# on the bundled real MIT CSAIL recording, printing every pose and writing the trajectory and the map to
# out/demo/ (csail.tum, csail.pgm + csail.yaml for map_server, csail.png with the trajectory drawn on it).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/build.sh" "$root/build"
mkdir -p "$root/out/demo"
"$root/build/tools/offline/wsdf-offline" "$root/tests/data/carmen/mit-csail.clf" --config "$root/config/wsdf.yaml" \
  --print-poses --trajectory "$root/out/demo/csail.tum" --map "$root/out/demo/csail" \
  --summary-json "$root/out/demo/csail.summary.json"
