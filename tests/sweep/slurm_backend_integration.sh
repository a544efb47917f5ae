#!/usr/bin/env bash
# The Slurm backend on a real single-node Slurm (tests/sweep/slurm_cluster.sh): scripts written
# by sbatch_script, submitted with sbatch, followed with squeue by wait_for_array.
#   1. 3 shards of a trivial command, in a folder whose path has spaces, quotes, $ and %: every
#      task completes with exit 0, gets --shard K/3, runs in the working folder, writes its
#      exit file and log;
#   2. task 2 of 3 exits with 3: reported as FAILED, exit 3, the others completed;
#   3. an unknown partition: sbatch's error reaches the caller.
# The cluster is stopped whatever happens (trap). A cluster that cannot come up (not root,
# packages missing) is a FAILURE with the reason, never a skip.
#
# usage: slurm_backend_integration.sh PROBE WORK_DIR
set -euo pipefail

probe=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
cluster_dir=$work/cluster

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

rm -rf "$work/jobs"
mkdir -p "$work"
stop_cluster() { "$here/slurm_cluster.sh" stop "$cluster_dir" || true; }
trap stop_cluster EXIT

t0=$(date +%s.%N)
if ! env_line=$("$here/slurm_cluster.sh" start "$cluster_dir"); then
  fail "the test cluster did not come up (messages above; needs root and the packages of scripts/setup.sh)"
fi
eval "$env_line"
t1=$(date +%s.%N)
echo "cluster up in $(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.1f", b - a}') s; $env_line"

weird="$work/jobs/dir with 'quote' \$HOME \"dq\" 100%"
mkdir -p "$weird/out"

# 1. Three shards succeed.
# shellcheck disable=SC2016
task='printf "%s\n" "$SLURM_ARRAY_TASK_ID" "$PWD" "$@" > "out/task-$SLURM_ARRAY_TASK_ID.txt"'
t2=$(date +%s.%N)
"$probe" --slurm-dir "$weird/slurm" --work-dir "$weird" --shards 3 --partition debug \
  --time 00:05:00 --mem 100M --cpus 1 --poll-ms 250 --timeout-s 120 \
  -- /bin/sh -c "$task" sh | tee "$work/probe1.txt" || fail "3-task array: not every task succeeded"
t3=$(date +%s.%N)
for k in 1 2 3; do
  expected=$(printf '%s\n' "$k" "$weird" --shard "$k/3")
  [ "$(cat "$weird/out/task-$k.txt")" = "$expected" ] ||
    fail "task $k wrote '$(cat "$weird/out/task-$k.txt" 2>&1)', expected '$expected'"
  [ "$(cat "$weird/slurm/task-$k.exit")" = 0 ] || fail "task $k exit file is not 0"
  grep -q "vertisim: task $k/3 exit 0" "$weird/slurm/task-$k.log" || fail "task $k log incomplete"
  grep -qx "task $k: COMPLETED, exit 0" "$work/probe1.txt" || fail "task $k not reported completed"
done
[ -s "$weird/slurm/job-id" ] || fail "no job-id file"
echo "3-task array: submit to all done in $(awk -v a="$t2" -v b="$t3" 'BEGIN {printf "%.1f", b - a}') s"

# 2. Task 2 fails.
status=0
# shellcheck disable=SC2016
"$probe" --slurm-dir "$work/jobs/fail/slurm" --work-dir "$work/jobs" --shards 3 --poll-ms 250 \
  --timeout-s 120 -- /bin/sh -c 'test "$SLURM_ARRAY_TASK_ID" != 2 || exit 3' sh |
  tee "$work/probe2.txt" || status=$?
[ "$status" -eq 1 ] || fail "a failing task: probe exit $status, expected 1"
grep -q "^task 2: FAILED, exit 3" "$work/probe2.txt" || fail "task 2 not reported FAILED, exit 3"
grep -qx "task 1: COMPLETED, exit 0" "$work/probe2.txt" || fail "task 1 not reported completed"
grep -qx "task 3: COMPLETED, exit 0" "$work/probe2.txt" || fail "task 3 not reported completed"

# 3. sbatch refuses.
status=0
"$probe" --slurm-dir "$work/jobs/refused/slurm" --work-dir "$work/jobs" --shards 2 \
  --partition no-such-partition -- /bin/true 2>"$work/probe3.txt" || status=$?
cat "$work/probe3.txt"
[ "$status" -eq 2 ] || fail "unknown partition: probe exit $status, expected 2"
grep -q "Invalid partition" "$work/probe3.txt" || fail "sbatch's message not in the error"

echo "PASS"
