#!/usr/bin/env bash
# The test suite under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer:
# builds the whole project with -DVERTISIM_SANITIZE=address,undefined (every target: host, SDK,
# plugins, test plugins, tests, and the out-of-tree plugin projects the tests build against the
# installed SDK) into ${SANITIZE_BUILD_DIR:-build-sanitize}/ and runs CTest there with the
# runtime options of tests/sanitizers/sanitizer-env.sh, so any report fails its test.
# Extra arguments go to ctest (e.g. -R Cli). CI runs this after scripts/test.sh.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SANITIZE_BUILD_DIR:-$root/build-sanitize}"

"$root/scripts/setup.sh"
# -O1: the usual optimisation for sanitizer builds (readable reports, quicker to build than -O2);
# -g1: line tables for the reports. Benchmarks are not built: they are not tests.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DVERTISIM_SANITIZE=address,undefined \
  -DVERTISIM_BUILD_BENCHMARKS=OFF >/dev/null
# shellcheck source=tests/sanitizers/sanitizer-env.sh
source "$root/tests/sanitizers/sanitizer-env.sh"  # also for gtest discovery during the build
cmake --build "$build" -j "$(nproc)"

# Left out here, each run by scripts/test.sh (as is the `slurm` label, which needs the single-node
# Slurm cluster the main suite brings up):
excluded=(
  # The two long planner runs: the paper's 32-level plan and the five-vertiport plan, solved to
  # optimality with the planner's limit lifted and flown (the plans alone take 53-70 s and 40 s
  # of CPU in the main suite's build, 205 s and 177 s of wall time at load 7 on 2 cores; under
  # ASan, most of the job's time). Their time goes to CBC, which is not instrumented; the model
  # building, the plan file and the flown plan are covered under the sanitizers by the planner
  # tests and by Cli.PlanWritesSchedulesAndARunFliesItWithZeroSpill.
  Cli.ThePaperScenarioIsPlannedOptimallyAndFlownWithZeroSpill
  Cli.TheFiveVertiportNetworkIsPlannedOptimallyAndFlownWithZeroSpill
)
exclude_regex="^($(IFS='|'; echo "${excluded[*]}"))$"
env -u VERTISIM_PLUGIN_PATH ctest --test-dir "$build" --output-on-failure -j "$(nproc)" \
  -LE slurm ${exclude_regex:+-E "$exclude_regex"} "$@"
