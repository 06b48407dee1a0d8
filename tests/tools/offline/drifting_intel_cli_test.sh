#!/usr/bin/env bash
# The drifting-variant benchmark's own path for one log (bench/run_drifting_sweep.sh): wsdf-carmen-drift
# writes intel@V of bench/drifting_variants.txt, wsdf-offline --slam runs it, wsdf-eval scores it against the
# corrected log's poses. docs/BENCHMARKS.md §9.16: 1.214 m ATE with the odometry prior's σ_t at 0.6 m,
# 0.167 m at 0.5 m. Usage: drifting_intel_cli_test.sh BENCH_DIR DATA_DIR WSDF_CARMEN_DRIFT WSDF_CARMEN2TUM
# WSDF_OFFLINE WSDF_EVAL
set -euo pipefail
bench=$1 data=$2 drift=$3 carmen2tum=$4 offline=$5 eval=$6
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
log=$data/carmen-corrected/intel-corrected.log.gz
args=$(awk '$1 == "V" { $1 = ""; print }' "$bench/drifting_variants.txt")
[[ -n $args ]] || fail "no variant V in $bench/drifting_variants.txt"
# shellcheck disable=SC2086
"$drift" "$log" --out "$tmp/intel@V.log" $args >/dev/null
"$carmen2tum" "$log" --pose logged --out "$tmp/reference.tum" >/dev/null
"$offline" "$tmp/intel@V.log" --slam --trajectory "$tmp/slam.tum" --map "$tmp/slam" >"$tmp/out.txt"
"$eval" ate --reference "$tmp/reference.tum" --trajectory "$tmp/slam.tum" --json "$tmp/ate.json" >/dev/null
rmse=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['translation_m']['rmse'])" "$tmp/ate.json")
echo "intel@V --slam: ATE RMSE $rmse m"
python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < 0.5 else 1)" "$rmse" || fail "ATE $rmse m, want < 0.5 m"
