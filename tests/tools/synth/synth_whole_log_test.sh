#!/bin/bash
# The whole MIT CSAIL log synthesises into the RS-16 + CAN recording the hardware-in-loop tests replay
# (a CTest fixture: tests/tools/hil require it). Usage: synth_whole_log_test.sh <program> <source dir> <out dir>.
# The log's odometry jumps at 1134864967.695 s (407 deg/s): the gyro clips at its range and is counted.
set -u
program=$1
src=$2
out=$3
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$out" || fail "cannot create $out"
start=$(date +%s)
"$program" "$src/tests/data/carmen/mit-csail.clf" --pcap "$out/csail-rs16.pcap" \
  --candump "$out/csail-can.log" --can-map "$src/config/can/example.yaml" > "$out/synth.stdout" ||
  fail "the whole log did not synthesise: $(cat "$out/synth.stdout")"
cat "$out/synth.stdout"
echo "synthesised in $(( $(date +%s) - start )) s"
grep -q "^scans 1988, rotations 4240," "$out/synth.stdout" || fail "not the whole log"
grep -Eq "saturated CAN frames [1-9][0-9]*$" "$out/synth.stdout" || fail "the odometry jump did not saturate"
grep -q "first at 1134864967.695182 s): imu_angular_rate.rate_z " "$out/synth.stdout" ||
  fail "saturation not reported at the known jump"
# 4240 rotations of 10 Hz: about 424 s of RS-16 packets (≈ 0.98 MB/s) and of IMU + wheel frames.
[ "$(stat -c %s "$out/csail-rs16.pcap")" -gt 400000000 ] || fail "capture too small"
[ "$(wc -l < "$out/csail-can.log")" -eq 152640 ] || fail "candump log has $(wc -l < "$out/csail-can.log") lines"
echo PASS
