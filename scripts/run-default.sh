#!/usr/bin/env bash
# The main job in one command: install what is missing, build, and simulate the default
# scenario (the paper's 80-mile Monterey route). Outputs go to out/monterey-80mi/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
cd "$root"
exec "${BUILD_DIR:-$root/build}/bin/vertisim" run scenarios/monterey.yaml "$@"
