#!/usr/bin/env bash
# The SLAM (front-end + back-end) figures of docs/BENCHMARKS.md, with their same-run baselines:
#   MIT CSAIL relations: raw odometry, front-end only, --slam with wsdf-lm and hector-gn, with and without odometry;
#   corrected logs (ATE): raw odometry, front-end only, --slam (wsdf-lm, hector-gn), with and without odometry;
#   drifting variants of the corrected logs (wsdf-carmen-drift): --slam wsdf-lm.
# Usage: bench/run_slam_benchmarks.sh [OUT_DIR]   (default out/bench-slam). Prints Markdown tables.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$root/out/bench-slam}
build=${WSDF_BUILD_DIR:-$root/build}
mkdir -p "$out"
offline=$build/tools/offline/wsdf-offline
eval_tool=$build/tools/eval/wsdf-eval
to_tum=$build/tools/carmen2tum/wsdf-carmen2tum
drift=$build/tools/carmen_drift/wsdf-carmen-drift
data=$root/tests/data

run() {  # run NAME LOG [offline args...]
  local name=$1 log=$2
  shift 2
  "$offline" "$log" --trajectory "$out/$name.tum" --map "$out/$name" --summary-json "$out/$name.summary.json" "$@" \
    >"$out/$name.log" 2>/dev/null
}

csail=$data/carmen/mit-csail.clf
relations=$data/carmen/mit-csail.relations
csail_eval() { "$eval_tool" relations --relations "$relations" --trajectory "$out/$1.tum" --json "$out/$1.eval.json" >/dev/null; }
"$to_tum" "$csail" --pose odometry --out "$out/csail-odometry.tum" >/dev/null 2>&1
csail_eval csail-odometry
for frontend in wsdf-lm hector-gn; do
  run "csail-fe-$frontend" "$csail" --frontend "$frontend" && csail_eval "csail-fe-$frontend"
  run "csail-slam-$frontend" "$csail" --frontend "$frontend" --slam && csail_eval "csail-slam-$frontend"
  run "csail-slam-$frontend-noodom" "$csail" --frontend "$frontend" --slam --no-odometry &&
    csail_eval "csail-slam-$frontend-noodom"
done

ate() {  # ate REFERENCE NAME
  "$eval_tool" ate --reference "$out/$1-reference.tum" --trajectory "$out/$2.tum" --json "$out/$2.eval.json" >/dev/null
}
for dataset in intel aces freiburg-079; do
  log=$data/carmen-corrected/$dataset-corrected.log.gz
  "$to_tum" "$log" --pose logged --out "$out/$dataset-reference.tum" >/dev/null 2>&1
  "$to_tum" "$log" --pose odometry --out "$out/$dataset-odometry.tum" >/dev/null 2>&1
  ate "$dataset" "$dataset-odometry"
  run "$dataset-fe-wsdf-lm" "$log" && ate "$dataset" "$dataset-fe-wsdf-lm"
  for frontend in wsdf-lm hector-gn; do
    run "$dataset-slam-$frontend" "$log" --frontend "$frontend" --slam && ate "$dataset" "$dataset-slam-$frontend"
  done
  run "$dataset-slam-wsdf-lm-noodom" "$log" --slam --no-odometry && ate "$dataset" "$dataset-slam-wsdf-lm-noodom"
  # Drifting variants: odometry scale +3 % and heading bias 2°/m; −3 %, −2°/m with noise and 10 % dropped scans;
  # −5 %, +3°/m, more noise, 5 % dropped; +2 %, −1°/m, 20 % dropped (docs/BENCHMARKS.md §9.2).
  for variant in "scale3-bias2:--scale-error 0.03 --heading-bias 2" \
                 "scale-3-bias-2-noisy-drop10:--scale-error -0.03 --heading-bias -2 --noise-m 0.02 --noise-deg 0.5 --drop 0.1" \
                 "scale-5-bias3-noisy-drop5:--scale-error -0.05 --heading-bias 3 --noise-m 0.03 --noise-deg 0.8 --drop 0.05 --seed 7" \
                 "scale2-bias-1-noisy-drop20:--scale-error 0.02 --heading-bias -1 --noise-m 0.01 --noise-deg 0.3 --drop 0.2 --seed 11"; do
    tag=${variant%%:*}
    # shellcheck disable=SC2086
    "$drift" "$log" --out "$out/$dataset-$tag.log" ${variant#*:} >/dev/null
    "$to_tum" "$out/$dataset-$tag.log" --pose odometry --out "$out/$dataset-$tag-odometry.tum" \
      >/dev/null 2>&1
    ate "$dataset" "$dataset-$tag-odometry"
    run "$dataset-$tag-fe-wsdf-lm" "$out/$dataset-$tag.log" &&
      ate "$dataset" "$dataset-$tag-fe-wsdf-lm"
    run "$dataset-$tag-slam-wsdf-lm" "$out/$dataset-$tag.log" --slam &&
      ate "$dataset" "$dataset-$tag-slam-wsdf-lm"
  done
done

python3 "$root/bench/slam_benchmark_table.py" "$out"
