#!/usr/bin/env bash
# The example sweep (scenarios/sweep-dispatch.yaml: on_demand, no_reposition, optimized) run by
# the local executor and through a real single-node Slurm (tests/sweep/slurm_cluster.sh) with
# `--backend slurm --shards 3 --wait`: the collected database must hold the same runs, statuses,
# errors and metrics (wall times aside) as the local one, and the report must be drawn from it.
# Reduced for CI's time to 2 demand levels x 3 seeds (18 runs, 6 of them optimized plans of a
# few seconds each); the full example is the same command without the --set lines.
# The cluster is stopped whatever happens (trap); a cluster that cannot come up is a failure.
#
# usage: sweep_slurm_example.sh VERTISIM SOURCE_DIR WORK_DIR
set -euo pipefail

cli=$1
source_dir=$2
work=$3
here=$(cd "$(dirname "$0")" && pwd)
cluster_dir=$work/cluster

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

rm -rf "$work/local" "$work/slurm"
mkdir -p "$work"
stop_cluster() { "$here/slurm_cluster.sh" stop "$cluster_dir" || true; }
trap stop_cluster EXIT
if ! env_line=$("$here/slurm_cluster.sh" start "$cluster_dir"); then
  fail "the test cluster did not come up (messages above; needs root and the packages of scripts/setup.sh)"
fi
eval "$env_line"

sweep=$source_dir/scenarios/sweep-dispatch.yaml
# The sweep file's `set` with the planner's 120 s lifted to 1e6 s: both sides then prove each
# plan optimal, however loaded the machine, where a plan that ran out of time on one side only
# would fly another schedule and differ.
reduced=(--set replications=3 --set first_seed=5
  --set 'set={planning.soc_levels: 8, plugins.planner.params.time_limit: 1e6 s}'
  --set 'grid={plugins.demand.params.passengers_per_direction_per_day: [300, 500]}')

cd "$work"
t0=$(date +%s.%N)
"$cli" --log-level warn sweep "$sweep" "${reduced[@]}" --set output="$work/local" --jobs 2 ||
  fail "the local sweep failed"
t1=$(date +%s.%N)
"$cli" --log-level warn sweep "$sweep" "${reduced[@]}" --set output="$work/slurm" \
  --backend slurm --shards 3 --wait || fail "the Slurm sweep failed"
t2=$(date +%s.%N)
echo "local: $(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.1f", b - a}') s," \
  "slurm: $(awk -v a="$t1" -v b="$t2" 'BEGIN {printf "%.1f", b - a}') s"

results() {
  sqlite3 "$1" "SELECT run_id, position, variant, cell, seed, status, coalesce(error, '') FROM runs ORDER BY position;
                SELECT run_id, metric, quote(value), unit FROM metrics
                  WHERE metric NOT LIKE '%wall_s%' ORDER BY run_id, metric;"
}
results "$work/local/sweep.sqlite" >"$work/local.txt"
results "$work/slurm/sweep.sqlite" >"$work/slurm.txt"
runs=$(sqlite3 "$work/slurm/sweep.sqlite" "SELECT count(*) FROM runs WHERE status='ok'")
[ "$runs" = 18 ] || fail "expected 18 ok runs from Slurm, found $runs"
shards=$(sqlite3 "$work/slurm/sweep.sqlite" "SELECT count(DISTINCT shard) FROM runs")
[ "$shards" = 3 ] || fail "expected runs from 3 array tasks, found $shards"
for k in 1 2 3; do
  [ "$(cat "$work/slurm/slurm/task-$k.exit")" = 0 ] || fail "array task $k did not exit 0"
done
diff -u "$work/local.txt" "$work/slurm.txt" || fail "the Slurm sweep's results differ from the local sweep's"
[ "$(wc -l <"$work/local.txt")" -gt 18 ] || fail "no metrics recorded"

"$cli" --log-level warn sweep "$sweep" "${reduced[@]}" --set output="$work/slurm" --report --no-figures ||
  fail "the report failed"
grep -q "optimized" "$work/slurm/report/statistics.csv" || fail "the report has no optimized rows"
echo "PASS: $runs runs, the same results locally and through Slurm"
