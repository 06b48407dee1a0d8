#!/bin/bash
# Daemon CPU, latency and drops at a replay speed, on loopback (docs/BENCHMARKS.md §5).
# usage: bench/daemon/measure_daemon.sh BUILD_DIR SPEED [SCANS]
#   synthesises an RS-16 + CAN recording from scans 55.. of the real CSAIL log (once, into out/bench-daemon),
#   runs wsdf-slamd on it (UDP 41699/41788, CAN unix: socket), replays at SPEED (0 = max), prints the
#   daemon's user+sys CPU over the replay's wall time and its status (datagrams, gaps, drops, latency).
set -euo pipefail
BUILD=${1:?build dir}; SPEED=${2:?speed}; SCANS=${3:-600}
SRC=$(cd "$(dirname "$0")/../.." && pwd)
OUT=$SRC/out/bench-daemon; mkdir -p "$OUT"
REC=$OUT/csail$SCANS
[[ -f $REC.pcap ]] || "$BUILD/tools/synth/wsdf-synth-recording" "$SRC/tests/data/carmen/mit-csail.clf" \
  --pcap "$REC.pcap" --candump "$REC.log" --can-map "$SRC/config/can/example.yaml" --first-scan 55 --max-scans "$SCANS"
cat > "$OUT/slamd.yaml" <<YAML
state: {directory: $OUT/state}
lidar: {bind_address: 127.0.0.1, msop_port: 41699, difop_port: 41788}
can: {config_file: $SRC/config/can/example.yaml, interface: 'unix:$OUT/can.sock'}
pose_server: {unix_socket_path: $OUT/pose.sock, tcp_port: 0}
runtime: {status_interval_s: 10.0}
YAML
rm -rf "$OUT/state"
"$BUILD/daemon/main/wsdf-slamd" --config "$OUT/slamd.yaml" > "$OUT/daemon_$SPEED.log" 2>&1 &
PID=$!
trap 'kill -TERM $PID 2>/dev/null || true' EXIT
sleep 1
python3 "$SRC/bench/daemon/loopback_send.py" "$REC.pcap" "$REC.log" 41699 41788 "$OUT/can.sock" "$SPEED" "$PID"
echo '{"request":"status"}' | socat -t 2 - "UNIX-CONNECT:$OUT/pose.sock" | python3 -c '
import json, sys
for line in sys.stdin:
    s = json.loads(line)
    if s.get("class") != "STATUS": continue
    for key in ("lidar", "queues", "latency", "front_end", "projection"): print(key, json.dumps(s[key]))'
kill -TERM $PID; RC=0; wait $PID || RC=$?; trap - EXIT
echo "daemon exit code $RC"; grep "map saved" "$OUT/daemon_$SPEED.log"
