#!/usr/bin/env bash
# Black-box test of wsdf-offline's command line: a good run writes every output, and bad input (a
# malformed log line, a bad config key, an unknown front-end) fails with a clear message, a non-zero
# exit and no half-written outputs. Usage: offline_cli_test.sh WSDF_OFFLINE DATA_DIR
set -euo pipefail
offline=$1
data=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# A good run on the first 60 scans writes the trajectory, the three map files and the JSON summary.
"$offline" "$data/carmen/mit-csail.clf" --max-scans 60 --trajectory "$tmp/t.tum" --map "$tmp/m" \
  --summary-json "$tmp/s.json" >"$tmp/out.txt"
for f in t.tum m.pgm m.yaml m.png s.json; do [[ -s $tmp/$f ]] || fail "missing $f"; done
[[ $(grep -vc '^#' "$tmp/t.tum") -eq 60 ]] || fail "expected 60 poses"
grep -q "real-time factor" "$tmp/out.txt" || fail "no summary"
grep -q '"scans": 60' "$tmp/s.json" || fail "summary JSON"

# A malformed line: file:line message, exit 2, nothing written.
head -n 10 "$data/carmen/mit-csail.clf" >"$tmp/bad.clf"
echo "FLASER 361 1.0 2.0 oops" >>"$tmp/bad.clf"
if "$offline" "$tmp/bad.clf" --trajectory "$tmp/bad.tum" --map "$tmp/bad" 2>"$tmp/err.txt"; then
  fail "malformed log accepted"
fi
grep -q "bad.clf:11:" "$tmp/err.txt" || fail "no file:line in: $(cat "$tmp/err.txt")"
ls "$tmp" | grep -q '^bad\.\(tum\|pgm\|png\|yaml\)$' && fail "outputs written for a failed run"

# A config with a typo is rejected with its key path.
printf 'front_end:\n  wsdf_lm:\n    map: {resolutoin_m: 0.1}\n' >"$tmp/typo.yaml"
if "$offline" "$data/carmen/mit-csail.clf" --config "$tmp/typo.yaml" --trajectory "$tmp/x.tum" --map "$tmp/x" \
  2>"$tmp/err.txt"; then
  fail "config typo accepted"
fi
grep -q "front_end.wsdf_lm.map.resolutoin_m: unknown key" "$tmp/err.txt" || fail "config error: $(cat "$tmp/err.txt")"

# An unknown front-end and a missing log are usage errors.
"$offline" "$data/carmen/mit-csail.clf" --frontend gmapping --trajectory "$tmp/x.tum" --map "$tmp/x" 2>/dev/null &&
  fail "unknown front-end accepted"
"$offline" "$tmp/missing.clf" --trajectory "$tmp/x.tum" --map "$tmp/x" 2>/dev/null && fail "missing log accepted"
# An output directory that does not exist: a clear error, exit 1.
if "$offline" "$data/carmen/mit-csail.clf" --max-scans 5 --trajectory "$tmp/no/dir/x.tum" --map "$tmp/x" \
  2>"$tmp/err.txt" >/dev/null; then
  fail "unwritable output accepted"
fi
grep -q "no/dir" "$tmp/err.txt" || fail "output error: $(cat "$tmp/err.txt")"
echo "offline CLI: all checks passed"
