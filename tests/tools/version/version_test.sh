#!/usr/bin/env bash
# One program's --version: exit 0 and exactly "NAME VERSION (git COMMIT)" on stdout.
# Usage: version_test.sh PROGRAM NAME VERSION
set -euo pipefail
program=$1
name=$2
version=$3
out=$("$program" --version) || { echo "FAIL: $name --version exited $?" >&2; exit 1; }
pattern="^${name} ${version//./\\.} \(git ([0-9a-f]{7,40}(-dirty)?|unknown)\)$"
[[ $out =~ $pattern ]] || { echo "FAIL: $name --version printed '$out'" >&2; exit 1; }
echo "$out"
