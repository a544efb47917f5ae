#!/usr/bin/env bash
# Builds the fuzz targets of tests/fuzz with clang's libFuzzer, ASan and UBSan into
# ${FUZZ_BUILD_DIR:-build-fuzz}/ and runs each for a bounded time on its seed corpus.
#
#   scripts/fuzz.sh                  every target, FUZZ_SECONDS (default 30) each
#   scripts/fuzz.sh units wind_csv   only these targets
#   FUZZ_SECONDS=600 scripts/fuzz.sh scenario
#   FUZZ_RUNS=20000 FUZZ_SEED=1 scripts/fuzz.sh
#                                    a fixed number of inputs from a fixed random seed instead of
#                                    a time: the same inputs on any machine, however loaded (CI)
#
# Targets: scenario (YAML scenario + --set overrides, core/config), units (sdk units and UTC
# times), wind_csv (wind.gridded's CSV), demand_csv (demand.csv's file), planning_inputs
# (`plan --inputs` JSON), plan_json (plan.json), grib2 (wind.grib2 through ecCodes).
# The corpus each run grows is kept in <build>/corpus/<target>/ (a second run continues from
# it); the repo's seeds in tests/fuzz/<target>/ are only read. A finding (crash, sanitizer report,
# broken invariant, escaping exception, timeout beyond 10 s or memory beyond 2.5 GB per input) is
# copied to tests/fuzz/<target>/regressions/ and the script exits 1: commit that file with the fix,
# and the fuzz.<target>.replay test of the normal suite replays it from then on.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${FUZZ_SECONDS:-30}"
runs_limit="${FUZZ_RUNS:-}"
seed="${FUZZ_SEED:-}"
if [ -n "$runs_limit" ]; then
  budget=(-runs="$runs_limit" -seed="${seed:-1}")
  budget_text="$runs_limit inputs from seed ${seed:-1}"
else
  budget=(-max_total_time="$seconds")
  [ -z "$seed" ] || budget+=(-seed="$seed")
  budget_text="${seconds} s"
fi
all_targets=(scenario units wind_csv demand_csv planning_inputs plan_json grib2)
targets=("$@")
((${#targets[@]})) || targets=("${all_targets[@]}")

"$root/scripts/setup.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g -DNDEBUG" \
  -DVERTISIM_SANITIZE=address,undefined -DVERTISIM_FUZZ=ON \
  -DVERTISIM_BUILD_TESTS=OFF -DVERTISIM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target vertisim_fuzzers

# shellcheck source=tests/sanitizers/sanitizer-env.sh
source "$root/tests/sanitizers/sanitizer-env.sh"

failed=()
for target in "${targets[@]}"; do
  exe="$build/tests/fuzz/fuzz_$target"
  [ -x "$exe" ] || { echo "fuzz: unknown target '$target' (${all_targets[*]})" >&2; exit 2; }
  corpus="$build/corpus/$target"
  artifacts="$build/artifacts/$target"
  mkdir -p "$corpus" "$artifacts"
  log="$build/fuzz-$target.log"
  echo "fuzz: $target for $budget_text"
  rc=0
  "$exe" "$corpus" "$root/tests/fuzz/$target" "${budget[@]}" -timeout=10 \
    -rss_limit_mb=2560 -print_final_stats=1 -artifact_prefix="$artifacts/" >"$log" 2>&1 || rc=$?
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  if ((rc == 0)); then
    echo "fuzz: $target clean, ${runs:-?} inputs, corpus $(find "$corpus" -type f | wc -l) files"
    continue
  fi
  failed+=("$target")
  echo "fuzz: $target FAILED (exit $rc) after ${runs:-?} inputs; log $log:" >&2
  grep -v "^ECCODES" "$log" | grep -E "ERROR|SUMMARY|runtime error|invariant|terminate|what\(\)|Test unit written" \
    | head -20 >&2 || tail -30 "$log" >&2
  for f in "$artifacts"/*; do
    [ -f "$f" ] || continue
    cp "$f" "$root/tests/fuzz/$target/regressions/"
    echo "fuzz: regression input tests/fuzz/$target/regressions/$(basename "$f") (commit it with the fix)" >&2
    rm -f "$f"
  done
done
if ((${#failed[@]})); then
  echo "fuzz: findings in ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: ${#targets[@]} targets clean"
