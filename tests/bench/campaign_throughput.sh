#!/usr/bin/env bash
# Campaign throughput benchmark (docs/campaigns.md): the same campaign of RUNS short runs
# (Nw 4, 2100 s, real solar wind of January 2020, cut-tether fault, in-process spin_control,
# checkpoints every 600 s) executed with 1 worker, with 2 workers, and through a single-host
# Slurm cluster (scripts/slurm-local, started and stopped here). Prints runs per hour of each,
# the 2-worker / 1-worker ratio, Slurm's submission-to-first-task latency and its overhead per
# task against the local 2-worker run, and the machine load before and after. Checks that the
# three summary tables are the same bytes.
#   tests/bench/campaign_throughput.sh [BUILD_DIR] [RUNS] [OMNI_DIR]
# OMNI_DIR defaults to ../shared/data/omni (a generated January 2020 file is used without it).
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
runs=${2:-8}
src=$(cd "$(dirname "$0")/../.." && pwd)
omni_src=${3:-$src/../shared/data/omni}
vc=$build/campaign/vescampaign
[ -x "$vc" ] || { echo "campaign_throughput: build $build first (target vescampaign)" >&2; exit 2; }
work=$(mktemp -d /tmp/ves_campaign_bench.XXXXXX)
cluster=$work/slurm
trap '"$src/scripts/slurm-local" stop "$cluster" > /dev/null 2>&1 || true; rm -rf "$work"' EXIT

# The OMNI folder and fault script the campaign tests use (campaign_system.sh cli writes them).
"$src/tests/campaign/campaign_system.sh" cli "$vc" "$src/scripts/slurm-local" "$omni_src" "$work/setup" 159 160 > /dev/null
cat > "$work/bench.campaign" <<CAMPAIGN
[campaign]
name = bench
domain_ids = 159-160
partition = campaign_bench_$$
keep = events
[base]
Nw = 4
tmax = 2100
dt_output = 10
realsw = true
omni_dir = $work/setup/omni
checkpoint_every = 600
sensor_noise = 0.01
eventfile = $work/setup/cut_early.ves
yyyymmdd = 20200108
[vary]
seed = grid 1 $runs $runs
CAMPAIGN

seconds() { date +%s.%N; }
rate() { awk -v n="$runs" -v s="$1" 'BEGIN { printf "%.0f", n / s * 3600 }'; }
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg) ($(nproc) cores)"
declare -A wall
for workers in 1 2; do
  rm -rf "$work/bench"
  t0=$(seconds)
  "$vc" run "$work/bench.campaign" --workers "$workers" > "$work/run_$workers.log"
  wall[$workers]=$(awk -v a="$t0" -v b="$(seconds)" 'BEGIN { print b - a }')
  cp "$work/bench/summary.csv" "$work/summary_$workers.csv"
  printf '%d worker(s): %d runs in %.1f s = %s runs/hour\n' "$workers" "$runs" "${wall[$workers]}" "$(rate "${wall[$workers]}")"
done
cmp "$work/summary_1.csv" "$work/summary_2.csv" || { echo "1 and 2 workers: other tables" >&2; exit 1; }
awk -v a="${wall[1]}" -v b="${wall[2]}" 'BEGIN { printf "2 workers / 1 worker throughput ratio: %.2f\n", a / b }'

if command -v slurmctld > /dev/null; then
  "$src/scripts/slurm-local" start "$cluster" > /dev/null
  export SLURM_CONF=$cluster/slurm.conf
  rm -rf "$work/bench"
  t0=$(seconds)
  "$vc" run "$work/bench.campaign" --slurm > "$work/run_slurm.log"
  slurm_wall=$(awk -v a="$t0" -v b="$(seconds)" 'BEGIN { print b - a }')
  cmp "$work/summary_1.csv" "$work/bench/summary.csv" || { echo "Slurm: another table" >&2; exit 1; }
  printf 'Slurm (%d CPUs): %d runs in %.1f s = %s runs/hour; %s\n' "$(nproc)" "$runs" "$slurm_wall" \
    "$(rate "$slurm_wall")" "$(grep -o 'first task started [0-9.]* s after submission' "$work/run_slurm.log")"
  # Per task: a task of the first wave waits from the submission; a later one from the end of
  # the run whose CPU it takes (the k-th start against the (k - CPUs)-th end; a run's end is its
  # status file's time).
  python3 - "$work/bench" "$(nproc)" "$(cat "$work"/bench/slurm/job_*.submitted_unix)" <<'PY'
import glob, os, sys
folder, cpus, submitted = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
starts = sorted(float(open(f).read()) for f in glob.glob(folder + "/runs/*/started_unix"))
ends = sorted(os.stat(f).st_mtime for f in glob.glob(folder + "/runs/*/status"))
first = [s - submitted for s in starts[:cpus]]
later = [starts[k] - ends[k - cpus] for k in range(cpus, len(starts))]
print("Slurm submission to start, first %d tasks: %s s" % (len(first), ", ".join("%.2f" % g for g in first)))
if later:
    print("Slurm gap from a run's end to the next task's start on its CPU: mean %.2f s, max %.2f s over %d tasks"
          % (sum(later) / len(later), max(later), len(later)))
PY
else
  echo "Slurm: not installed (scripts/install-deps), skipped"
fi
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "summary tables identical (1 worker, 2 workers, Slurm)"
