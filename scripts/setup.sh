#!/usr/bin/env bash
# Installs every Debian 12 package VertiSim++ needs to build, test and benchmark.
# Idempotent: packages already present are skipped, so a second run costs a dpkg query.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ninja-build
  libboost-dev libboost-filesystem-dev
  libyaml-cpp-dev libeigen3-dev
  coinor-libcbc-dev coinor-libclp-dev
  libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev
  libsqlite3-dev sqlite3
  libeccodes-dev
  python3-matplotlib python3-numpy
  # The Slurm backend of `vertisim sweep` and its integration test (tests/sweep/slurm_cluster.sh
  # brings up a single-node cluster with its own config, munge key and daemons under a folder).
  slurmctld slurmd slurm-client munge iproute2
  # The fuzz targets (scripts/fuzz.sh): clang 14 with its libFuzzer and sanitizer runtimes, and
  # llvm-symbolizer for readable reports. (The sanitizer suite, scripts/test-sanitizers.sh,
  # builds with g++ and its libasan/libubsan, which build-essential brings.)
  clang-14 libclang-rt-14-dev llvm-14
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "setup: must run as root to install packages (try: sudo $0)" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
# Installing munge/slurmd/slurmctld must not start the machine's own daemons (on a machine with
# no init they would run with /etc's config, outside any test's control): unless the machine
# already has a policy, forbid service starts (policy-rc.d exit 101) for the install only.
policy=/usr/sbin/policy-rc.d
own_policy=0
if [ ! -e "$policy" ]; then
  printf '#!/bin/sh\n# scripts/setup.sh: no service starts during the install\nexit 101\n' >"$policy"
  chmod 755 "$policy"
  # shellcheck disable=SC2034  # read by the EXIT trap
  own_policy=1
fi
trap 'if ((own_policy)); then rm -f "$policy"; fi' EXIT
apt-get install -y -qq --no-install-recommends "${missing[@]}"
