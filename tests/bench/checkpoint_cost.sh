#!/usr/bin/env bash
# Checkpoint cost benchmark: the main job's scenario (default 70-tether rig, 6 h, spin_control
# in-process, dt_output 60 s, constant solar wind) run without checkpoints and with
# checkpoint_every = 3600, alternated REPS times in one run so both see the same machine load.
# Prints each pair, the median ratio of the sims' run times, the checkpoint size and write time
# sim_node reports, the machine's load, and checks that both runs wrote the same time series.
#   tests/bench/checkpoint_cost.sh [BUILD_DIR] [REPS] [extra sim_node options ...]
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
reps=${2:-3}
shift 2 || shift $# || true
sim="$build/sim_node/app/sim_node"
[ -x "$sim" ] || { echo "checkpoint_cost: build $build first" >&2; exit 2; }
work=$(mktemp -d /tmp/ves_checkpoint_bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
scenario=(--tmax 21600 --dt_output 60 --realsw=false --algorithm spin_control --eventfile=
          --progress 0 "$@")

wall_of() { sed -n 's/.* ticks of .* in \([0-9.]*\) s wall.*/\1/p' "$1"; }
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
ratios=()
for ((i = 1; i <= reps; ++i)); do
  "$sim" --output "$work/plain" "${scenario[@]}" >"$work/plain.log" 2>&1
  "$sim" --output "$work/cp" --checkpoint_every 3600 "${scenario[@]}" >"$work/cp.log" 2>&1
  cmp -s "$work/plain.csv" "$work/cp.csv" || { echo "time series differ" >&2; exit 1; }
  plain=$(wall_of "$work/plain.log")
  cp=$(wall_of "$work/cp.log")
  ratio=$(awk -v a="$cp" -v b="$plain" 'BEGIN { printf "%.4f", a / b }')
  ratios+=("$ratio")
  echo "pair $i: without ${plain} s, with checkpoint_every 3600 ${cp} s, ratio ${ratio}"
  grep "checkpoints " "$work/cp.log"
done
sizes=$(grep -o "checkpoint at t = [0-9.e+]* s (tick [0-9]*) -> .* ([0-9.]* kB, [0-9.]* ms)" \
  "$work/cp.log" | sed 's/.*(\([0-9.]* kB\), \([0-9.]* ms\))/\1 \2/' | tr '\n' ';')
echo "checkpoints of the last run (size, write time): $sizes"
median=$(printf '%s\n' "${ratios[@]}" | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
echo "median ratio with/without checkpoints: $median (target < 1.01)"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
