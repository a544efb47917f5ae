#!/usr/bin/env bash
# Install what is missing, build, and run the whole test suite with CTest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
"$root/scripts/build.sh"
# A user's VERTISIM_PLUGIN_PATH must not change what the tests load.
env -u VERTISIM_PLUGIN_PATH ctest --test-dir "$build" --output-on-failure -j "$(nproc)" "$@"
