#!/usr/bin/env bash
# Builds every libFuzzer target with clang (ASan + UBSan) and runs each for a bounded time.
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 30). Fails if any target crashes.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-30}
build_dir=$root/build-fuzz
"$root/scripts/install-deps.sh"
source "$root/scripts/ccache-env.sh"
CXX=clang++ cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWSDF_BUILD_FUZZERS=ON -DWSDF_WERROR=ON \
  -DWSDF_BUILD_TESTS=OFF -DWSDF_BUILD_BENCHMARKS=OFF "${wsdf_launcher[@]}" >/dev/null
# Only the fuzz targets (and the libraries they link), not the tools.
mapfile -t names < <(cmake --build "$build_dir" --target help | sed -n 's/^\.\.\. \([a-z0-9_]*_fuzzer\)$/\1/p')
if ((${#names[@]} == 0)); then
  echo "fuzz: no fuzz targets are defined" >&2
  exit 1
fi
cmake --build "$build_dir" -j "$(nproc)" --target "${names[@]}"
mapfile -t targets < <(find "$build_dir/fuzz" -type f -executable -name '*_fuzzer' | sort)
if ((${#targets[@]} == 0)); then
  echo "fuzz: no fuzz targets were built" >&2
  exit 1
fi
for target in "${targets[@]}"; do
  name=$(basename "$target")
  corpus=$build_dir/corpus/$name
  mkdir -p "$corpus"
  seeds=()
  seed_dir=$(find "$root/fuzz" -type d -path "*/corpus/$name" | head -n 1)
  [[ -n $seed_dir ]] && seeds=("$seed_dir")
  echo "fuzz: $name for ${seconds}s"
  "$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    "$corpus" "${seeds[@]}" 2>"$build_dir/$name.log" || { tail -50 "$build_dir/$name.log"; exit 1; }
  grep -E "stat::number_of_executed_units" "$build_dir/$name.log" || true
done
