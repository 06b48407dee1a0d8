#!/usr/bin/env bash
# The main job: the daemon on the bundled recording. Builds wsdf-slam, synthesises the RS-16 + CAN recording
# from the real MIT CSAIL log (once, into out/demo/recording/), starts wsdf-slamd on loopback, replays the
# recording into it with wsdf-replay at a speed the pipeline holds without drops, prints the poses a client
# (wsdf-ctl subscribe --tum) receives, stops the daemon with SIGTERM (it saves its map) and writes to out/demo/:
#   csail.pgm/.yaml/.png  the daemon's map (map_server format; PNG with the trajectory)
#   csail.tum             the daemon's trajectory in the recording's clock (scored with wsdf-eval relations)
#   time-map.json         the replay's host <-> log time map (the daemon stamps in the LiDAR's = log's clock)
#   client.tum            what the client received; status.json, wsdf-slamd.log, replay.txt
# Usage: scripts/demo.sh [--speed N] [--no-build]  (default 4; environment WSDF_DEMO_MSOP_PORT / _DIFOP_PORT)
#        scripts/demo.sh --offline        the benchmark path: wsdf-offline on the CARMEN log itself
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
speed=4
offline=false
build=true
while (($#)); do
  case $1 in
    --speed) speed=$2; shift 2 ;;
    --offline) offline=true; shift ;;
    --no-build) build=false; shift ;;
    *) echo "usage: $0 [--speed N] [--no-build] | --offline" >&2; exit 2 ;;
  esac
done
if $build; then "$root/scripts/build.sh" "$root/build"; fi
bin=$root/build
out=$root/out/demo
mkdir -p "$out"
if $offline; then
  exec "$bin/tools/offline/wsdf-offline" "$root/tests/data/carmen/mit-csail.clf" --config "$root/config/wsdf.yaml" \
    --print-poses --trajectory "$out/csail.tum" --map "$out/csail" --summary-json "$out/csail.summary.json"
fi

rec=$out/recording
if [[ ! -s $rec/csail-rs16.pcap || ! -s $rec/csail-can.log ]]; then
  mkdir -p "$rec"
  "$bin/tools/synth/wsdf-synth-recording" "$root/tests/data/carmen/mit-csail.clf" --pcap "$rec/csail-rs16.pcap" \
    --candump "$rec/csail-can.log" --can-map "$root/config/can/example.yaml"
fi

run=$(mktemp -d /tmp/wsdf-demo.XXXXXX)
rm -rf "$out/state"
cat > "$run/wsdf-slamd.yaml" <<YAML
state: {directory: $out/state, final_map_name: csail}
# The synthesised packets carry the log's time (as a PTP/GPS-synchronised LiDAR carries true time): frames
# are stamped with it and CAN frames are mapped into it (can.stamp_clock: lidar), so at N x the odometry
# integrates in the log's time and the trajectory comes out in the log's clock.
lidar: {model: rs16, bind_address: 127.0.0.1, msop_port: ${WSDF_DEMO_MSOP_PORT:-26699}, difop_port: ${WSDF_DEMO_DIFOP_PORT:-27788}, time_source: packet}
projection: {mode: ring_selection, rings: [7, 8]}  # the synthesised recording's 2D rings (tools/synth)
can: {enabled: true, config_file: $root/config/can/example.yaml, interface: 'unix:$run/can.sock', stamp_clock: lidar}
pose_server: {unix_socket_path: $run/pose.sock, tcp_enabled: false}
runtime: {front_end_priority: 0, lock_memory: false, status_interval_s: 10.0}
YAML
"$bin/daemon/main/wsdf-slamd" --config "$run/wsdf-slamd.yaml" > "$out/wsdf-slamd.log" 2>&1 &
daemon=$!
cleanup() { kill "$daemon" "${client:-}" 2>/dev/null || true; rm -rf "$run"; }
trap cleanup EXIT
for _ in $(seq 200); do [[ -S $run/pose.sock ]] && break; kill -0 "$daemon" || break; sleep 0.1; done
[[ -S $run/pose.sock ]] || { echo "demo: wsdf-slamd did not start (see $out/wsdf-slamd.log)" >&2; exit 1; }

ctl=("$bin/tools/ctl/wsdf-ctl" --socket "$run/pose.sock")
"${ctl[@]}" subscribe --tum | tee "$out/client.tum" &
client=$!
"$bin/tools/replay/wsdf-replay" --pcap "$rec/csail-rs16.pcap" --candump "$rec/csail-can.log" \
  --msop-port "${WSDF_DEMO_MSOP_PORT:-26699}" --difop-port "${WSDF_DEMO_DIFOP_PORT:-27788}" \
  --can-target "unix:$run/can.sock" --speed "$speed" --time-map "$out/time-map.json" > "$out/replay.txt"
sleep 2  # The last frames through the front-end.
"${ctl[@]}" status > "$out/status.json"
kill -TERM "$daemon"
wait "$daemon" || { echo "demo: wsdf-slamd exited with $?" >&2; exit 1; }
kill "$client" 2>/dev/null || true
wait "$client" 2>/dev/null || true

for ext in pgm yaml png; do mv "$out/state/csail.$ext" "$out/csail.$ext"; done
mv "$out/state/csail.tum" "$out/csail.tum"  # in the LiDAR's (the log's) clock
cat "$out/replay.txt"
python3 - "$out/status.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print("daemon: %d scans, %s; drops: sensor queue %d, back-end queue %d, LiDAR packet gaps %d; "
      "CPU %.1f %% of one core; frame->pose latency p50 %.2f ms, p99 %.2f ms"
      % (s["front_end"]["scans"], s["state"], s["queues"]["sensor"]["dropped"], s["queues"]["back_end"]["dropped"],
         s["lidar"]["packet_gaps"], 100 * s["cpu"]["since_start_fraction_of_one_core"], s["latency"]["p50_ms"],
         s["latency"]["p99_ms"]))
PY
echo "wrote $out/csail.{pgm,yaml,png,tum} (score: $bin/tools/eval/wsdf-eval relations --relations" \
  "tests/data/carmen/mit-csail.relations --trajectory out/demo/csail.tum --max-dt 0.06)"
