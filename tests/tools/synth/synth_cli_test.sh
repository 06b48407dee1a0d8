#!/bin/bash
# Black-box run of wsdf-synth-recording: usage synth_cli_test.sh <program> <source dir>.
# Failures are checked by exact exit code and message (a crash, 134 or 139, is not a rejection), and a
# failed run must leave no output at all, dot-file temporaries included (`ls -A`).
set -u
program=$1
src=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# expect EXIT_CODE MESSAGE_REGEX COMMAND...: the command exits with EXIT_CODE and its stderr matches.
expect() {
  local want=$1 message=$2 rc=0
  shift 2
  "$@" >/dev/null 2>"$out/stderr" || rc=$?
  [ "$rc" -eq "$want" ] || fail "exit $rc, want $want: $* ($(cat "$out/stderr"))"
  grep -qE -- "$message" "$out/stderr" || fail "stderr of '$*' lacks /$message/: $(cat "$out/stderr")"
}
nothing_in() { [ -z "$(ls -A "$1")" ] || fail "left behind in $1: $(ls -A "$1")"; }

"$program" "$src/tests/data/carmen/mit-csail.clf" --pcap "$out/a.pcap" --candump "$out/a.log" \
  --can-map "$src/config/can/example.yaml" --max-scans 5 > "$out/stdout" || fail "good run failed"
[ -s "$out/a.pcap" ] && [ -s "$out/a.log" ] || fail "outputs missing"
grep -q "^scans 5," "$out/stdout" || fail "summary missing"
[ "$(ls -A "$out" | sort | tr '\n' ' ')" = "a.log a.pcap stdout " ] || fail "unexpected files: $(ls -A "$out")"

mkdir "$out/run"
map=$src/config/can/example.yaml
clf=$src/tests/data/carmen/mit-csail.clf
expect 1 "^wsdf-synth-recording: .*missing\.clf" \
  "$program" "$out/missing.clf" --pcap "$out/run/b.pcap" --candump "$out/run/b.log" --can-map "$map"
nothing_in "$out/run"

printf 'FLASER 3 1.0 2.0\n' > "$out/bad.clf"
expect 1 "^wsdf-synth-recording: .*bad\.clf:1" \
  "$program" "$out/bad.clf" --pcap "$out/run/c.pcap" --candump "$out/run/c.log" --can-map "$map"
nothing_in "$out/run"
expect 1 "^wsdf-synth-recording: .*rpm" \
  "$program" "$clf" --pcap "$out/run/d.pcap" --candump "$out/run/d.log" --can-map "$map" --rpm 450
expect 2 "^wsdf-synth-recording: unsupported model 'helios16p' \(only rs16\)$" \
  "$program" "$clf" --pcap "$out/run/d.pcap" --candump "$out/run/d.log" --can-map "$map" --model helios16p
nothing_in "$out/run"

# The second output cannot be written: the run fails before any work and leaves neither file.
expect 1 "^wsdf-synth-recording: cannot create $out/run/missing_dir/e\.log: No such file or directory$" \
  "$program" "$clf" --pcap "$out/run/e.pcap" --candump "$out/run/missing_dir/e.log" --can-map "$map" --max-scans 5
nothing_in "$out/run"
echo PASS
