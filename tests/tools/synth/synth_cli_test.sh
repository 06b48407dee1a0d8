#!/bin/bash
# Black-box run of wsdf-synth-recording: usage synth_cli_test.sh <program> <source dir>.
set -u
program=$1
src=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$program" "$src/tests/data/carmen/mit-csail.clf" --pcap "$out/a.pcap" --candump "$out/a.log" \
  --can-map "$src/config/can/example.yaml" --max-scans 5 > "$out/stdout" || fail "good run failed"
[ -s "$out/a.pcap" ] && [ -s "$out/a.log" ] || fail "outputs missing"
grep -q "^scans 5," "$out/stdout" || fail "summary missing"
ls "$out" | grep -q tmp && fail "temporary file left behind"

if "$program" "$out/missing.clf" --pcap "$out/b.pcap" --candump "$out/b.log" \
     --can-map "$src/config/can/example.yaml" 2> "$out/stderr"; then fail "missing log accepted"; fi
grep -q "wsdf-synth-recording:" "$out/stderr" || fail "no error message"
[ -e "$out/b.pcap" ] || [ -e "$out/b.log" ] && fail "output written for bad input"

printf 'FLASER 3 1.0 2.0\n' > "$out/bad.clf"
if "$program" "$out/bad.clf" --pcap "$out/c.pcap" --candump "$out/c.log" \
     --can-map "$src/config/can/example.yaml" 2> /dev/null; then fail "malformed log accepted"; fi
if "$program" "$src/tests/data/carmen/mit-csail.clf" --pcap "$out/d.pcap" --candump "$out/d.log" \
     --rpm 450 2> /dev/null; then fail "bad rpm accepted"; fi
if "$program" "$src/tests/data/carmen/mit-csail.clf" --pcap "$out/d.pcap" --candump "$out/d.log" \
     --model helios16p 2> /dev/null; then fail "unsupported model accepted"; fi
echo PASS
