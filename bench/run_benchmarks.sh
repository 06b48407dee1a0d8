#!/usr/bin/env bash
# Reproduces every accuracy and speed figure of docs/BENCHMARKS.md in one run on this machine:
#   MIT CSAIL (relations metric): raw odometry vs hector-gn vs wsdf-lm, with and without odometry;
#   the three corrected logs (ATE vs their reference poses), with and without odometry.
# Usage: bench/run_benchmarks.sh [OUT_DIR]   (default out/bench). Prints a Markdown table.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$root/out/bench}
build=${WSDF_BUILD_DIR:-$root/build}
"$root/scripts/build.sh" "$build" >/dev/null
mkdir -p "$out"
offline=$build/tools/offline/wsdf-offline
eval_tool=$build/tools/eval/wsdf-eval
to_tum=$build/tools/carmen2tum/wsdf-carmen2tum
data=$root/tests/data

run() {  # run NAME LOG [offline args...]
  local name=$1 log=$2
  shift 2
  "$offline" "$log" --trajectory "$out/$name.tum" --map "$out/$name" --summary-json "$out/$name.summary.json" "$@" \
    >"$out/$name.log"
}

csail=$data/carmen/mit-csail.clf
relations=$data/carmen/mit-csail.relations
"$to_tum" "$csail" --pose odometry --out "$out/csail-odometry.tum" >/dev/null
"$eval_tool" relations --relations "$relations" --trajectory "$out/csail-odometry.tum" --json "$out/csail-odometry.eval.json" >/dev/null
for frontend in hector-gn wsdf-lm; do
  run "csail-$frontend" "$csail" --frontend "$frontend"
  run "csail-$frontend-noodom" "$csail" --frontend "$frontend" --no-odometry
  for variant in "" "-noodom"; do
    "$eval_tool" relations --relations "$relations" --trajectory "$out/csail-$frontend$variant.tum" \
      --json "$out/csail-$frontend$variant.eval.json" >/dev/null
  done
done

for dataset in intel aces freiburg-079; do
  log=$data/carmen-corrected/$dataset-corrected.log.gz
  "$to_tum" "$log" --pose logged --out "$out/$dataset-reference.tum" >/dev/null
  "$to_tum" "$log" --pose odometry --out "$out/$dataset-odometry.tum" >/dev/null
  "$eval_tool" ate --reference "$out/$dataset-reference.tum" --trajectory "$out/$dataset-odometry.tum" \
    --json "$out/$dataset-odometry.eval.json" >/dev/null
  for frontend in hector-gn wsdf-lm; do
    run "$dataset-$frontend" "$log" --frontend "$frontend"
    run "$dataset-$frontend-noodom" "$log" --frontend "$frontend" --no-odometry
    for variant in "" "-noodom"; do
      "$eval_tool" ate --reference "$out/$dataset-reference.tum" --trajectory "$out/$dataset-$frontend$variant.tum" \
        --json "$out/$dataset-$frontend$variant.eval.json" >/dev/null
    done
  done
done

python3 "$root/bench/benchmark_table.py" "$out"

# The SLAM back-end (issue 7): --slam against its same-run baselines, and the drifting variants.
"$root/bench/run_slam_benchmarks.sh" "$out/slam"
