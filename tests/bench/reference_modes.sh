#!/usr/bin/env bash
# Measurements of the reference flight algorithm (docs/flight_algorithms.md), too long for the
# test suite:
#   tests/bench/reference_modes.sh [BUILD_DIR] [OUT_DIR]
# 1. the turn rate of the default 70-tether rig (turning +1 from 6000 s, 6 h, constant wind);
# 2. holding 30 and 45 deg (SWangle) for 24 h in real OMNI wind from 2020-01-10 with gap filling,
#    continuous and on-off (inclined thrust) modulation, 12 tethers of 20 km;
# 3. the spin rate over 10 days of real wind from 2020-01-01 (12 tethers, 15 points).
# Needs the shared OMNI data (../shared/data/omni/2020, or VES_OMNI_2020). Prints each run's
# summary (tests/bench/reference_summary.py).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
out=${2:-$(mktemp -d "${TMPDIR:-/tmp}/ves_reference_modes_XXXXXX")}
omni=${VES_OMNI_2020:-$root/../shared/data/omni/2020}
sim="$build/sim_node/app/sim_node"
[ -x "$sim" ] || { echo "reference_modes.sh: no sim_node at $sim (build first)" >&2; exit 2; }
[ -f "$omni/OMNI_HIGH_RES_1min_202001.csv" ] ||
  { echo "reference_modes.sh: no OMNI 2020 data in $omni" >&2; exit 2; }
mkdir -p "$out"
echo "reference_modes.sh: outputs in $out; machine load: $(uptime)"
common=(--pacing free --algorithm reference --output_format csv --progress 0 --threads 1)
real=(--realsw=true --omni_dir "$omni")
small=(--Nw 12 --Np 15)
run() {  # run NAME OPTIONS...: one run, its summary
  local name=$1
  shift
  "$sim" "${common[@]}" --output "$out/$name" "$@" >"$out/$name.log" 2>&1 ||
    { echo "$name: sim_node failed, see $out/$name.log" >&2; return 1; }
}
echo "t=6000 request turning +1" >"$out/turn.ves"
echo "t=0 request inclined_thrust on" >"$out/inclined.ves"
run turn_default --realsw=false --tmax 21600 --dt_output 60 --eventfile "$out/turn.ves" &
run hold30 "${real[@]}" "${small[@]}" --yyyymmdd 20200110 --SWangle 30 --tmax 86400 \
  --dt_output 60 --eventfile= &
wait
run on_off30 "${real[@]}" "${small[@]}" --yyyymmdd 20200110 --SWangle 30 --tmax 86400 \
  --dt_output 60 --eventfile "$out/inclined.ves" &
run hold45 "${real[@]}" "${small[@]}" --yyyymmdd 20200110 --SWangle 45 --tmax 86400 \
  --dt_output 60 --eventfile= &
wait
run on_off45 "${real[@]}" "${small[@]}" --yyyymmdd 20200110 --SWangle 45 --tmax 86400 \
  --dt_output 60 --eventfile "$out/inclined.ves" &
run spin10d "${real[@]}" "${small[@]}" --yyyymmdd 20200101 --tmax 864000 --dt_output 600 \
  --eventfile= &
wait
summary="$here/reference_summary.py"
echo "== turn rate, default rig (turning +1 from 6000 s)"
python3 - "$out/turn_default.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
col = {h.split(" ")[0]: i for i, h in enumerate(rows[0])}
pts = [(float(r[col["time"]]), float(r[col["sail_angle"]])) for r in rows[1:]]
a = [p for p in pts if 9000 <= p[0] <= 21600]
rate = (a[-1][1] - a[0][1]) / (a[-1][0] - a[0][0]) * 3600
print(f"turn rate {rate:.2f} deg/h between {a[0][0]:.0f} and {a[-1][0]:.0f} s")
PY
for name in hold30 on_off30; do echo "== $name"; python3 "$summary" "$out/$name.csv" --from 7200 --target 30; done
for name in hold45 on_off45; do echo "== $name"; python3 "$summary" "$out/$name.csv" --from 7200 --target 45; done
echo "== spin10d"; python3 "$summary" "$out/spin10d.csv" --from 7200
