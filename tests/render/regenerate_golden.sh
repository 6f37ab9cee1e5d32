#!/bin/sh
# Regenerates tests/render/golden/force_chains.png on purpose (after an intended change of the
# force-chain figure). Usage: tests/render/regenerate_golden.sh [BUILD_DIR]   (default build)
# Review the new image before committing it.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
fix=$(mktemp -d)
trap 'rm -rf "$fix"' EXIT
/usr/bin/python3 "$here/make_fixtures.py" "$fix"
env -u DISPLAY "$build/bin/mhdem-render" force-chains "$fix/golden.h5" --width 480 --quiet \
  -o "$here/golden/force_chains.png"
echo "wrote $here/golden/force_chains.png"
