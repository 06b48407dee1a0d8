# Sourced by build.sh and fuzz.sh: compile through ccache when it is installed (install-deps.sh installs it)
# and no launcher was chosen, so that rebuilding the same sources (another build tree, another clone, the
# next CI run on the same machine) is a cache hit. CCACHE_BASEDIR makes the paths inside the checkout
# relative and CCACHE_NOHASHDIR leaves the working directory out of the hash of -g builds, so that a clone
# elsewhere hits too. WSDF_NO_CCACHE=1 turns it off. Sets wsdf_launcher (cmake arguments, maybe none).
# shellcheck shell=bash
wsdf_launcher=()
if [[ -z ${WSDF_NO_CCACHE:-} && -z ${CMAKE_CXX_COMPILER_LAUNCHER:-} ]] && command -v ccache >/dev/null 2>&1; then
  wsdf_launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-true}
fi
