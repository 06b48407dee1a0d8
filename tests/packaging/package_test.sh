#!/usr/bin/env bash
# Builds the Debian package of a build tree with CPack (or takes $WSDF_DEB), extracts it with dpkg -x into a
# scratch root and checks it as a user would meet it: the installed wsdf-offline answers --version and --help,
# every program, config and unit is where it belongs, the configs are conffiles, dpkg-shlibdeps filled in the
# dependencies, and the maintainer scripts are there and parse. Usage: package_test.sh BUILD_DIR
# (the expected layout comes from CTest's environment: WSDF_VERSION, WSDF_BIN_DIR, WSDF_PROGRAMS, ...).
set -euo pipefail
build=$1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

deb=${WSDF_DEB:-}
if [[ -z $deb ]]; then
  cpack --config "$build/CPackConfig.cmake" -B "$scratch/cpack" >"$scratch/cpack.log" 2>&1 ||
    { cat "$scratch/cpack.log"; fail "cpack failed"; }
  deb=$(find "$scratch/cpack" -maxdepth 1 -name '*.deb' | head -n 1)
fi
[[ -f $deb ]] || fail "no package built"
[[ $(basename "$deb") == "wsdf-slam_${WSDF_VERSION}_amd64.deb" ]] || fail "package name $(basename "$deb")"

root=$scratch/root
dpkg -x "$deb" "$root"
dpkg-deb -e "$deb" "$scratch/control"

# The installed programs run from the scratch root (their libraries are the system's, as on a robot).
offline=$root$WSDF_BIN_DIR/wsdf-offline
out=$("$offline" --version) || fail "wsdf-offline --version exited $?"
[[ $out =~ ^wsdf-offline\ ${WSDF_VERSION//./\\.}\ \(git\ [0-9a-f]+ ]] || fail "--version printed '$out'"
"$offline" --help >"$scratch/help.txt" || fail "wsdf-offline --help exited $?"
grep -q -- "--trajectory" "$scratch/help.txt" || fail "--help does not list --trajectory"

daemon=$root$WSDF_SBIN_DIR/wsdf-slamd
out=$("$daemon" --version) || fail "wsdf-slamd --version exited $?"
[[ $out =~ ^wsdf-slamd\ ${WSDF_VERSION//./\\.}\ \(git\ [0-9a-f]+ ]] || fail "wsdf-slamd --version printed '$out'"

# The file list: every program, config and unit, nothing from the build tree.
dpkg-deb -c "$deb" | awk '{print $NF}' | sed 's|^\./|/|' >"$scratch/files.txt"
for program in $WSDF_PROGRAMS; do
  [[ -x $root$WSDF_BIN_DIR/$program || -x $root$WSDF_SBIN_DIR/$program ]] || fail "program $program missing"
done
for conffile in $WSDF_CONFFILES; do
  grep -qx "$conffile" "$scratch/files.txt" || fail "config $conffile missing"
  grep -qx "$conffile" "$scratch/control/conffiles" || fail "$conffile is not a conffile"
done
for unit in $WSDF_UNITS; do
  grep -qx "$WSDF_UNIT_DIR/$unit" "$scratch/files.txt" || fail "unit $unit missing"
done
grep -q "/share/doc/wsdf-slam/README.md$" "$scratch/files.txt" || fail "README missing"
if grep -E '\.(o|a|cc|h)$|CMakeFiles|_test$|_fuzzer$|_bench(mark)?$' "$scratch/files.txt"; then
  fail "build or test files in the package"
fi

# Control: dependencies from dpkg-shlibdeps, the system user's adduser, the maintainer scripts.
depends=$(dpkg-deb -f "$deb" Depends)
[[ $depends == *libc6* && $depends == *adduser* ]] || fail "Depends: $depends"
for script in postinst prerm postrm; do
  [[ -x $scratch/control/$script ]] || fail "$script missing or not executable"
  sh -n "$scratch/control/$script" || fail "$script does not parse"
done
grep -q "adduser --system" "$scratch/control/postinst" || fail "postinst does not create the system user"
echo "package: $(basename "$deb") ok ($(wc -l <"$scratch/files.txt") entries; Depends: $depends)"
