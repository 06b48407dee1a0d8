#!/usr/bin/env bash
# Black-box test of wsdf-offline's saved state (issue 9): --slam --save-state writes a state file with the
# other outputs; --load-state --localise tracks the same scans against it without changing the file; a
# truncated, bit-flipped or other-version file is refused with exit 2, a message that says which, and no
# output; --state-vocabulary saves the bag-of-words database that --relocalise-vocabulary then loads. Usage: offline_state_cli_test.sh WSDF_OFFLINE DATA_DIR
set -euo pipefail
offline=$1
data=$2
log=$data/carmen/mit-csail.clf
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
expect() {
  local want=$1 message=$2 rc=0
  shift 2
  "$@" >/dev/null 2>"$tmp/err.txt" || rc=$?
  [[ $rc -eq $want ]] || fail "exit $rc, want $want: $* ($(cat "$tmp/err.txt"))"
  grep -qE -- "$message" "$tmp/err.txt" || fail "stderr of '$*' lacks /$message/: $(cat "$tmp/err.txt")"
}
nothing_in() { [[ -z $(ls -A "$1") ]] || fail "left behind in $1: $(ls -A "$1")"; }

"$offline" "$log" --slam --max-scans 200 --trajectory "$tmp/slam.tum" --map "$tmp/m" \
  --save-state "$tmp/map.wsdfstate" >"$tmp/out.txt"
[[ -s $tmp/map.wsdfstate ]] || fail "no state file"
grep -q "saved state" "$tmp/out.txt" || fail "no 'saved state' line"
[[ $(head -c 8 "$tmp/map.wsdfstate") == WSDFSTAT ]] || fail "no magic"
cp "$tmp/map.wsdfstate" "$tmp/copy.wsdfstate"

"$offline" "$log" --load-state "$tmp/map.wsdfstate" --localise --initial-pose-from-map --max-scans 200 \
  --trajectory "$tmp/loc.tum" --summary-json "$tmp/loc.json" >"$tmp/out.txt" 2>"$tmp/loc-err.txt"
[[ $(grep -vc '^#' "$tmp/loc.tum") -eq 200 ]] || fail "expected 200 localised poses"
grep -q '"lost_episodes": 0' "$tmp/loc.json" || fail "lost on its own map: $(cat "$tmp/loc.json")"
cmp -s "$tmp/map.wsdfstate" "$tmp/copy.wsdfstate" || fail "localisation changed the state file"

grep -q "imposes its own shape" "$tmp/loc-err.txt" && fail "a shape message on the default map"

# A map made with a configured submap shape: localising with the same configuration says nothing about its
# shape; without it, the message names the submap option that differs.
printf 'slam:\n  submap_max_path_length_m: 30.0\n' >"$tmp/shape.yaml"
"$offline" "$log" --slam --config "$tmp/shape.yaml" --max-scans 100 --trajectory "$tmp/shape.tum" \
  --map "$tmp/shape-map" --save-state "$tmp/shape.wsdfstate" >/dev/null
"$offline" "$log" --config "$tmp/shape.yaml" --load-state "$tmp/shape.wsdfstate" --localise \
  --initial-pose-from-map --max-scans 20 --trajectory "$tmp/shape-loc.tum" >/dev/null 2>"$tmp/err.txt"
grep -q "imposes its own shape" "$tmp/err.txt" && fail "same configuration, yet: $(cat "$tmp/err.txt")"
"$offline" "$log" --load-state "$tmp/shape.wsdfstate" --localise --initial-pose-from-map --max-scans 20 \
  --trajectory "$tmp/shape-loc2.tum" >/dev/null 2>"$tmp/err.txt"
grep -q "imposes its own shape (configured vs saved: front_end.submaps.max_path_length_m: 40 vs 30)" \
  "$tmp/err.txt" || fail "no shape message for another submap shape: $(cat "$tmp/err.txt")"

mkdir "$tmp/run"
size=$(stat -c %s "$tmp/map.wsdfstate")
head -c $((size - 10)) "$tmp/map.wsdfstate" >"$tmp/cut.wsdfstate"
expect 2 "cut\.wsdfstate: truncated" "$offline" "$log" --load-state "$tmp/cut.wsdfstate" --localise \
  --trajectory "$tmp/run/x.tum"
nothing_in "$tmp/run"
cp "$tmp/map.wsdfstate" "$tmp/flip.wsdfstate"
printf '\xff' | dd of="$tmp/flip.wsdfstate" bs=1 seek=$((size / 2)) conv=notrunc status=none
expect 2 "flip\.wsdfstate: checksum mismatch" "$offline" "$log" --load-state "$tmp/flip.wsdfstate" --localise \
  --trajectory "$tmp/run/x.tum"
nothing_in "$tmp/run"
cp "$tmp/map.wsdfstate" "$tmp/v2.wsdfstate"
printf '\x02' | dd of="$tmp/v2.wsdfstate" bs=1 seek=8 conv=notrunc status=none
expect 2 "v2\.wsdfstate: unsupported format version 2" "$offline" "$log" --load-state "$tmp/v2.wsdfstate" \
  --localise --trajectory "$tmp/run/x.tum"
nothing_in "$tmp/run"

# --state-vocabulary: the submaps' descriptions go into the state and a localisation with the same
# vocabulary takes them; a file that is not a vocabulary is refused before the run, with nothing written.
vocabulary=$data/../../config/vocabulary/wsdf-orb-k10d3.voc
"$offline" "$log" --slam --max-scans 200 --trajectory "$tmp/slamd.tum" --map "$tmp/md" \
  --save-state "$tmp/described.wsdfstate" --state-vocabulary "$vocabulary" >"$tmp/out.txt"
grep -qE "saved state .* submaps described with wsdfvoc-k10-d3-w1000-crc32-" "$tmp/out.txt" ||
  fail "no described submaps: $(cat "$tmp/out.txt")"
"$offline" "$log" --load-state "$tmp/described.wsdfstate" --localise --initial-pose-from-map --max-scans 20 \
  --relocalise-vocabulary "$vocabulary" --trajectory "$tmp/locd.tum" --summary-json "$tmp/locd.json" >/dev/null
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); n=d['relocalisation']['submaps_described_in_map']
sys.exit(0 if n == d['state']['submaps'] and n > 0 else 1)" "$tmp/locd.json" ||
  fail "the saved descriptions were not used: $(cat "$tmp/locd.json")"
printf 'not a vocabulary\n' >"$tmp/garbage.voc"
expect 2 "--state-vocabulary: .*garbage\\.voc: not a wsdf vocabulary" "$offline" "$log" --slam --max-scans 20 \
  --trajectory "$tmp/run/x.tum" --map "$tmp/run/m" --save-state "$tmp/run/s.wsdfstate" \
  --state-vocabulary "$tmp/garbage.voc"
nothing_in "$tmp/run"
expect 107 "--state-vocabulary requires --save-state" "$offline" "$log" --slam --trajectory "$tmp/run/x.tum" \
  --map "$tmp/run/m" --state-vocabulary "$vocabulary"
nothing_in "$tmp/run"

# --loop-closure-vocabulary: every finished submap is looked up by appearance (counted in the summary);
# a file that is not a vocabulary is refused before the run, with nothing written; it needs --slam.
"$offline" "$log" --slam --max-scans 1200 --trajectory "$tmp/lc.tum" --map "$tmp/lc" \
  --loop-closure-vocabulary "$vocabulary" --summary-json "$tmp/lc.json" >"$tmp/out.txt"
grep -q "by appearance .* submaps looked up" "$tmp/out.txt" || fail "no 'by appearance' line: $(cat "$tmp/out.txt")"
python3 -c "import json,sys; d=json.load(open(sys.argv[1]))['slam']['loop_closures']
sys.exit(0 if d['appearance_queries'] > 0 and d['appearance_accepted'] <= d['appearance_proposals'] else 1)" \
  "$tmp/lc.json" || fail "no appearance queries in the summary: $(cat "$tmp/lc.json")"
expect 2 "--loop-closure-vocabulary: .*garbage\\.voc: not a wsdf vocabulary" "$offline" "$log" --slam \
  --max-scans 20 --trajectory "$tmp/run/x.tum" --map "$tmp/run/m" --loop-closure-vocabulary "$tmp/garbage.voc"
nothing_in "$tmp/run"
expect 107 "--loop-closure-vocabulary requires --slam" "$offline" "$log" --trajectory "$tmp/run/x.tum" \
  --map "$tmp/run/m" --loop-closure-vocabulary "$vocabulary"
nothing_in "$tmp/run"

# --relocalise-benchmark: issue 9's benchmark on the first 1500 scans (48 queries; brute force, seconds
# each, left out), the JSON on stdout and in --summary-json, the --slam reference trajectory; it writes no
# map; a bad vocabulary writes nothing.
"$offline" "$log" --relocalise-benchmark "$vocabulary" --brute-force-every 0 --max-scans 1500 \
  --trajectory "$tmp/ref.tum" --summary-json "$tmp/bench.json" >"$tmp/bench.out"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); b=d['bow']
sys.exit(0 if d['map_submaps'] > 0 and b['queries'] > 0 and 0 <= b['success_0.1m_2deg'] <= 1 and
         b['wrong_accepted'] == 0 and 'brute_force' not in d else 1)" "$tmp/bench.json" ||
  fail "no benchmark summary: $(cat "$tmp/bench.json")"
cmp -s <(python3 -c "import json,sys; print(json.dumps(json.load(open(sys.argv[1])), indent=2))" "$tmp/bench.json") \
  <(python3 -c "import json,sys; print(json.dumps(json.load(sys.stdin), indent=2))" <"$tmp/bench.out") ||
  fail "stdout and --summary-json differ"
[[ $(grep -vc '^#' "$tmp/ref.tum") -gt 1000 ]] || fail "no reference trajectory"
expect 2 "--relocalise-benchmark writes no map" "$offline" "$log" --relocalise-benchmark "$vocabulary" \
  --trajectory "$tmp/run/x.tum" --map "$tmp/run/m"
nothing_in "$tmp/run"
expect 2 "--relocalise-benchmark: .*garbage\\.voc: not a wsdf vocabulary" "$offline" "$log" \
  --relocalise-benchmark "$tmp/garbage.voc" --max-scans 20 --trajectory "$tmp/run/x.tum"
nothing_in "$tmp/run"

# --localise writes no map, and --save-state needs --slam.
expect 2 "--localise writes no map" "$offline" "$log" --load-state "$tmp/map.wsdfstate" --localise \
  --trajectory "$tmp/run/x.tum" --map "$tmp/run/m"
expect 107 "--save-state requires --slam" "$offline" "$log" --save-state "$tmp/run/s.wsdfstate" \
  --trajectory "$tmp/run/x.tum" --map "$tmp/run/m"
nothing_in "$tmp/run"
echo "offline state CLI: all good"
