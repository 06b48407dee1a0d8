#!/usr/bin/env bash
# --slam ATE on the corrected logs and their drifting variants (bench/drifting_variants.txt), two runs at a
# time: the figures of docs/BENCHMARKS.md §9.9-9.12. Usage:
#   bench/run_drifting_sweep.sh [OUT_DIR] [SET] [-- extra wsdf-offline args, e.g. --config C.yaml]
# SET: "tuning" (the 33 logs: intel, aces and A-L of each, freiburg-079 with A-D, K, L), "held-out" (M-Z and AA-AJ of
# all three) or "all" (default). Prints one "log ATE-RMSE-m" line per log and the sum / below 0.5 m / above 1 m.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$root/out/drifting}
set_name=${2:-all}
shift $(( $# < 2 ? $# : 2 ))
[[ ${1:-} == -- ]] && shift
build=${WSDF_BUILD_DIR:-$root/build}
mkdir -p "$out"
data=$root/tests/data/carmen-corrected
jobs=()
for dataset in intel aces freiburg-079; do
  log=$data/$dataset-corrected.log.gz
  "$build/tools/carmen2tum/wsdf-carmen2tum" "$log" --pose logged --out "$out/$dataset-reference.tum" >/dev/null 2>&1
  [[ $set_name != held-out ]] && jobs+=("$dataset $log")
  while read -r tag args; do
    [[ -z $tag || $tag == \#* ]] && continue
    held=1; [[ $tag =~ ^[A-L]$ ]] && held=0
    [[ $set_name == tuning && $held == 1 ]] && continue
    [[ $set_name == held-out && $held == 0 ]] && continue
    [[ $held == 0 && $dataset == freiburg-079 && ! $tag =~ ^[ABCDKL]$ ]] && continue
    # shellcheck disable=SC2086
    "$build/tools/carmen_drift/wsdf-carmen-drift" "$log" --out "$out/$dataset@$tag.log" $args >/dev/null
    jobs+=("$dataset@$tag $out/$dataset@$tag.log")
  done <"$root/bench/drifting_variants.txt"
done
run_one() {  # run_one TAG LOG: writes OUT/TAG.ate
  local tag=$1 log=$2
  # shellcheck disable=SC2086
  "$WSDF_OFFLINE" "$log" --slam $WSDF_EXTRA_ARGS --trajectory "$OUT/$tag.tum" --map "$OUT/$tag" >"$OUT/$tag.out" 2>&1
  "$WSDF_EVAL" ate --reference "$OUT/${tag%@*}-reference.tum" --trajectory "$OUT/$tag.tum" --json "$OUT/$tag.json" \
    >/dev/null
  python3 -c "import json,sys; print(sys.argv[2], round(json.load(open(sys.argv[1]))['translation_m']['rmse'], 3))" \
    "$OUT/$tag.json" "$tag" >"$OUT/$tag.ate"
}
export -f run_one
export WSDF_EXTRA_ARGS="$*" OUT=$out WSDF_OFFLINE=$build/tools/offline/wsdf-offline WSDF_EVAL=$build/tools/eval/wsdf-eval
printf '%s\n' "${jobs[@]}" | xargs -P 2 -L 1 bash -c 'run_one "$@"' _ 2>/dev/null || true
for job in "${jobs[@]}"; do
  tag=${job%% *}
  if [[ -s $out/$tag.ate ]]; then cat "$out/$tag.ate"; else echo "$tag FAILED"; fi
done | sort -V | tee "$out/ate.txt"
awk '{s += $2; if ($2 < 0.5) b++; if ($2 > 1 || $2 == "FAILED") a++} END {printf "sum %.2f m, below 0.5 m %d of %d, above 1 m %d\n", s, b, NR, a}' \
  "$out/ate.txt"
