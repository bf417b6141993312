#!/usr/bin/env bash
# Lock-step overhead benchmark: the same scenario run free (flight algorithm in-process) and in
# lock-step (flight_node as a separate process over DDS), alternated REPS times in one run so
# both see the same machine load. Prints each pair, the median ratio lockstep/free of the
# sims' own run times (start-up excluded), the round-trip figures sim_node reports, and checks
# that every lock-step time series is byte-identical to the free one.
#   tests/bench/lockstep_overhead.sh [BUILD_DIR] [REPS] [extra sim_node options ...]
# Default scenario: the default 70-tether rig, 1 h, spin_control, constant solar wind.
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
reps=${2:-5}
shift 2 || shift $# || true
sim="$build/sim_node/app/sim_node"
flight="$build/flight_node/flight_node"
[ -x "$sim" ] && [ -x "$flight" ] || { echo "lockstep_overhead: build $build first" >&2; exit 2; }
work=$(mktemp -d /tmp/ves_lockstep_bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
scenario=(--tmax 3600 --realsw=false --algorithm spin_control --progress 0 "$@")
domain=$(( (RANDOM % 6) + 225 ))  # 225..230: above the test suite's domain ids

wall_of() { sed -n 's/.* ticks of .* in \([0-9.]*\) s wall.*/\1/p' "$1"; }
# The lock-step run's wall time without the one-off wait for the first answer (discovery).
first_of() { sed -n 's/.*first answer after \([0-9.]*\) s.*/\1/p' "$1"; }
ratios=()
for ((i = 1; i <= reps; ++i)); do
  "$sim" --pacing free --output "$work/free" "${scenario[@]}" >"$work/free.log" 2>&1
  "$flight" --domain "$domain" --partition "bench$$" --algorithm spin_control --quiet &
  fpid=$!
  "$sim" --pacing lockstep --domain_id "$domain" --partition "bench$$" --output "$work/lock" \
    "${scenario[@]}" >"$work/lock.log" 2>&1
  wait "$fpid" || true
  cmp -s "$work/free.csv" "$work/lock.csv" ||
    { echo "lockstep_overhead: lock-step output differs from the free run" >&2; exit 1; }
  f=$(wall_of "$work/free.log")
  l=$(python3 -c "print(f'{$(wall_of "$work/lock.log") - $(first_of "$work/lock.log"):.3f}')")
  r=$(python3 -c "print(f'{$l / $f:.4f}')")
  ratios+=("$r")
  rt=$(sed -n 's/.*round trip per tick \(.*\)/\1/p' "$work/lock.log")
  echo "pair $i: free $f s, lock-step $l s (after the first answer), ratio $r; round trip $rt"
done
python3 - "${ratios[@]}" <<'PY'
import statistics, sys
r = sorted(float(x) for x in sys.argv[1:])
print(f"lock-step / free: median {statistics.median(r):.4f} (overhead "
      f"{100 * (statistics.median(r) - 1):.1f}%), min {r[0]:.4f}, max {r[-1]:.4f}, {len(r)} pairs")
PY
