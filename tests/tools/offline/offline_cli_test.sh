#!/usr/bin/env bash
# Black-box test of wsdf-offline's command line: a good run writes every output, and bad input (a
# malformed log line, a bad config key, an unknown front-end, an output that cannot be written) fails with
# a clear message, its exact exit code (so that a crash, 134 or 139, never passes as a rejection) and no
# output at all, dot-file temporaries included (`ls -A`). Exit codes: 0 done, 1 an output cannot be
# written, 2 bad input, 105 a command-line value rejected by CLI11. Usage: offline_cli_test.sh WSDF_OFFLINE
# DATA_DIR
set -euo pipefail
offline=$1
data=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# expect EXIT_CODE MESSAGE_REGEX COMMAND...: the command exits with EXIT_CODE and its stderr matches.
expect() {
  local want=$1 message=$2 rc=0
  shift 2
  "$@" >/dev/null 2>"$tmp/err.txt" || rc=$?
  [[ $rc -eq $want ]] || fail "exit $rc, want $want: $* ($(cat "$tmp/err.txt"))"
  grep -qE -- "$message" "$tmp/err.txt" || fail "stderr of '$*' lacks /$message/: $(cat "$tmp/err.txt")"
}
# nothing_in DIR: a failed run left nothing there, not even a dot-file temporary.
nothing_in() { [[ -z $(ls -A "$1") ]] || fail "left behind in $1: $(ls -A "$1")"; }

# A good run on the first 60 scans writes the trajectory, the three map files and the JSON summary.
"$offline" "$data/carmen/mit-csail.clf" --max-scans 60 --trajectory "$tmp/t.tum" --map "$tmp/m" \
  --summary-json "$tmp/s.json" >"$tmp/out.txt"
for f in t.tum m.pgm m.yaml m.png s.json; do [[ -s $tmp/$f ]] || fail "missing $f"; done
[[ $(grep -vc '^#' "$tmp/t.tum") -eq 60 ]] || fail "expected 60 poses"
grep -q "real-time factor" "$tmp/out.txt" || fail "no summary"
grep -q '"scans": 60' "$tmp/s.json" || fail "summary JSON"
[[ $(ls -A "$tmp" | sort | tr '\n' ' ') == "m.pgm m.png m.yaml out.txt s.json t.tum " ]] ||
  fail "unexpected files after a good run: $(ls -A "$tmp")"

# A malformed line: file:line message, exit 2, nothing written.
head -n 10 "$data/carmen/mit-csail.clf" >"$tmp/bad.clf"
echo "FLASER 361 1.0 2.0 oops" >>"$tmp/bad.clf"
mkdir "$tmp/run"
expect 2 "^wsdf-offline: .*bad\.clf:11: " "$offline" "$tmp/bad.clf" --trajectory "$tmp/run/bad.tum" --map "$tmp/run/bad"
nothing_in "$tmp/run"

# A config with a typo is rejected with its key path.
printf 'front_end:\n  wsdf_lm:\n    map: {resolutoin_m: 0.1}\n' >"$tmp/typo.yaml"
expect 2 "front_end\.wsdf_lm\.map\.resolutoin_m: unknown key" \
  "$offline" "$data/carmen/mit-csail.clf" --config "$tmp/typo.yaml" --trajectory "$tmp/run/x.tum" --map "$tmp/run/x"
nothing_in "$tmp/run"

# An unknown front-end and a missing log are usage errors (CLI11's ValidationError).
expect 105 "--frontend: gmapping not in" \
  "$offline" "$data/carmen/mit-csail.clf" --frontend gmapping --trajectory "$tmp/run/x.tum" --map "$tmp/run/x"
expect 105 "File does not exist: $tmp/missing.clf" \
  "$offline" "$tmp/missing.clf" --trajectory "$tmp/run/x.tum" --map "$tmp/run/x"
nothing_in "$tmp/run"
# --threads outside 1..64 and not a number.
expect 105 "--threads: Value 0 not in range 1 to 64" \
  "$offline" "$data/carmen/mit-csail.clf" --slam --threads 0 --trajectory "$tmp/run/x.tum" --map "$tmp/run/x"
expect 105 "--threads" \
  "$offline" "$data/carmen/mit-csail.clf" --slam --threads two --trajectory "$tmp/run/x.tum" --map "$tmp/run/x"
nothing_in "$tmp/run"

# Outputs that cannot be written fail before the run, with exit 1, and leave nothing: the first output in a
# missing directory, the second (the map, after the trajectory), the last (the summary), and a directory.
expect 1 "^wsdf-offline: cannot create $tmp/no/dir/x\.tum: No such file or directory$" \
  "$offline" "$data/carmen/mit-csail.clf" --max-scans 5 --trajectory "$tmp/no/dir/x.tum" --map "$tmp/run/x"
nothing_in "$tmp/run"
expect 1 "^wsdf-offline: cannot create $tmp/run/missing_dir/m\.pgm: No such file or directory$" \
  "$offline" "$data/carmen/mit-csail.clf" --max-scans 5 --trajectory "$tmp/run/t.tum" --map "$tmp/run/missing_dir/m"
nothing_in "$tmp/run"
expect 1 "^wsdf-offline: cannot create $tmp/run/missing_dir/s\.json: No such file or directory$" \
  "$offline" "$data/carmen/mit-csail.clf" --max-scans 5 --trajectory "$tmp/run/t.tum" --map "$tmp/run/m" \
  --summary-json "$tmp/run/missing_dir/s.json"
nothing_in "$tmp/run"
mkdir "$tmp/run/m.png"
expect 1 "^wsdf-offline: cannot write $tmp/run/m\.png: it is a directory$" \
  "$offline" "$data/carmen/mit-csail.clf" --max-scans 5 --trajectory "$tmp/run/t.tum" --map "$tmp/run/m"
[[ $(ls -A "$tmp/run") == m.png ]] || fail "left behind in $tmp/run: $(ls -A "$tmp/run")"
rmdir "$tmp/run/m.png"

# An output that is an input is refused before anything is written: --map PREFIX writes PREFIX.yaml, which
# here is the --config file (written with a relative path, found equal all the same).
printf 'front_end:\n  use_odometry: true\n' >"$tmp/run/cfg.yaml"
cp "$tmp/run/cfg.yaml" "$tmp/cfg-copy.yaml"
expect 2 "^wsdf-offline: output .*cfg\.yaml is the --config input .*cfg\.yaml: refusing to overwrite it$" \
  bash -c 'cd "$1" && "$2" "$3" --max-scans 5 --config cfg.yaml --trajectory t.tum --map "$1/cfg"' _ "$tmp/run" \
  "$(realpath "$offline")" "$(realpath "$data/carmen/mit-csail.clf")"
cmp -s "$tmp/run/cfg.yaml" "$tmp/cfg-copy.yaml" || fail "the --config file was changed"
[[ $(ls -A "$tmp/run") == cfg.yaml ]] || fail "left behind in $tmp/run: $(ls -A "$tmp/run")"
expect 2 "is the LOG input" "$offline" "$tmp/run/cfg.yaml" --trajectory "$tmp/run/cfg.yaml" --map "$tmp/run/m"
cmp -s "$tmp/run/cfg.yaml" "$tmp/cfg-copy.yaml" || fail "the LOG file was changed"
echo "offline CLI: all checks passed"
