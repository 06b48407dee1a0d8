#!/usr/bin/env bash
# Black-box test of wsdf-lidar-dump on the real Helios-16P capture: one ASCII PCD v0.7 per assembled frame
# with the fields x y z intensity ring time; the wrong model, a file that is not a pcap and a missing file
# fail with a message and a non-zero exit. Usage: lidar_dump_cli_test.sh WSDF_LIDAR_DUMP DATA_DIR
set -euo pipefail
dump=$1
data=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$dump" "$data/robosense/helios16p.pcap" --model helios16p --out "$tmp/frames" >"$tmp/out.txt"
count=$(find "$tmp/frames" -name 'frame_*.pcd' | wc -l)
((count >= 5)) || fail "expected at least 5 frames, got $count"
grep -q "750 MSOP" "$tmp/out.txt" || fail "summary: $(tail -3 "$tmp/out.txt")"
pcd=$(find "$tmp/frames" -name 'frame_000001.pcd')
head -n 11 "$pcd" | grep -q '^FIELDS x y z intensity ring time$' || fail "PCD fields"
head -n 11 "$pcd" | grep -q '^VERSION 0.7$' || fail "PCD version"
points=$(sed -n 's/^POINTS \([0-9]*\)$/\1/p' "$pcd")
[[ $(($(wc -l <"$pcd") - 11)) -eq $points ]] || fail "PCD body has not $points lines"

if "$dump" "$data/robosense/helios16p.pcap" --model rs16 --out "$tmp/wrong" 2>"$tmp/err.txt" >/dev/null; then
  fail "wrong model accepted"
fi
grep -q "model" "$tmp/err.txt" || fail "wrong-model message: $(cat "$tmp/err.txt")"
echo "not a capture" >"$tmp/bad.pcap"
if "$dump" "$tmp/bad.pcap" --out "$tmp/bad" 2>"$tmp/err.txt" >/dev/null; then fail "garbage accepted"; fi
grep -q "cannot open capture" "$tmp/err.txt" || fail "garbage message: $(cat "$tmp/err.txt")"
"$dump" "$tmp/missing.pcap" --out "$tmp/m" 2>/dev/null >/dev/null && fail "missing file accepted"
echo "lidar-dump CLI: all checks passed"
