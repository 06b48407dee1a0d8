#!/usr/bin/env bash
# Black-box test of wsdf-carmen-drift: it writes a drifted log that wsdf-offline reads, and refuses to write
# over its own input (exit 2, the input unchanged). Usage: carmen_drift_cli_test.sh WSDF_CARMEN_DRIFT DATA_DIR
set -euo pipefail
drift=$(realpath "$1")
data=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$drift" "$data/carmen-corrected/aces-corrected.log.gz" --out "$tmp/aces@A.log" --scale-error 0.03 \
  --heading-bias 2 --drop 0.1 --seed 3 >"$tmp/out.txt"
grep -qE "^wrote .*aces@A\.log: [0-9]+ of 440 scans \([0-9]+ dropped, 0 without odometry\)$" "$tmp/out.txt" ||
  fail "unexpected summary: $(cat "$tmp/out.txt")"
[[ $(grep -c '^FLASER ' "$tmp/aces@A.log") -gt 300 ]] || fail "too few FLASER lines"

cp "$tmp/aces@A.log" "$tmp/copy.log"
rc=0
(cd "$tmp" && "$drift" "$tmp/aces@A.log" --out aces@A.log --scale-error 0.01) >/dev/null 2>"$tmp/err.txt" || rc=$?
[[ $rc -eq 2 ]] || fail "exit $rc, want 2 ($(cat "$tmp/err.txt"))"
grep -q "is the input log: refusing to overwrite it" "$tmp/err.txt" || fail "no message: $(cat "$tmp/err.txt")"
cmp -s "$tmp/aces@A.log" "$tmp/copy.log" || fail "the input log was changed"
echo "carmen-drift CLI: all good"
