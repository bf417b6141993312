#!/usr/bin/env bash
# Secure mode's cost per lock-step tick: fake_sim --bench (the round trip publish Sensors{k} ->
# Actuators{k} taken, against the real flight_node) without and with DDS Security
# (scripts/ves-pki: authentication, access control, every topic encrypted, RTPS messages
# signed), alternated PAIRS times in one invocation so both see the same machine load.
#   tests/bench/secure_roundtrip.sh [BUILD_DIR] [PAIRS] [extra fake_sim options ...]
# Default: 70 tethers, 1000 ticks, 4 ms of busy work per tick standing in for the physics, the
# sim polling 2 ms before blocking (sim_node's default), as in docs/cosimulation.md.
# Prints each run's median / p99 round trip, the median of the per-pair ratios secure/plain,
# and the load average before and after.
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
pairs=${2:-3}
shift 2 || shift $# || true
fake_sim="$build/tests/system/fake_sim"
flight="$build/flight_node/flight_node"
[ -x "$fake_sim" ] && [ -x "$flight" ] || { echo "secure_roundtrip: build fake_sim and flight_node in $build first" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d /tmp/ves_secure_bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
"$here/../../scripts/ves-pki" --partitions 'ves_bench_*' "$work/pki" >/dev/null
domain=132  # secure mode's block of domain ids (125..134), above its system tests (125..131)
bench=(--bench --nw 70 --ticks 1000 --work-us 4000 --poll-us 2000 --check none "$@")

# run_one plain|secure: prints "median p99" [ms] of one run.
run_one() {
  local security=()
  local flight_security=()
  if [ "$1" = secure ]; then
    security=(--security "$work/pki/sim")
    flight_security=(--security "$work/pki/flight")
  fi
  "$fake_sim" --domain "$domain" --partition "ves_bench_$$" "${security[@]}" "${bench[@]}" -- \
    "$flight" --quiet --algorithm spin_control "${flight_security[@]}" >"$work/$1.log" 2>&1 ||
    { cat "$work/$1.log" >&2; exit 1; }
  sed -n 's/.*round trip per tick: median \([0-9.]*\) ms, p99 \([0-9.]*\) ms.*/\1 \2/p' "$work/$1.log"
}

echo "secure_roundtrip: load before: $(uptime | sed 's/.*load average/load average/')"
ratios=()
for ((i = 1; i <= pairs; ++i)); do
  read -r plain_median plain_p99 < <(run_one plain)
  read -r secure_median secure_p99 < <(run_one secure)
  ratio=$(awk -v s="$secure_median" -v p="$plain_median" 'BEGIN { printf "%.3f", s / p }')
  ratios+=("$ratio")
  echo "pair $i: plain median $plain_median ms p99 $plain_p99 ms | secure median $secure_median ms p99 $secure_p99 ms | secure/plain $ratio"
done
median=$(printf '%s\n' "${ratios[@]}" | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
echo "secure_roundtrip: median ratio secure/plain of the round trip: $median ($pairs pairs)"
echo "secure_roundtrip: load after: $(uptime | sed 's/.*load average/load average/')"
