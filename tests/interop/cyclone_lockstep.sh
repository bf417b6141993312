#!/usr/bin/env bash
# A flight node on Eclipse Cyclone DDS (cyclone_flight_node.c: spin_control.c on the Table 2 API
# of cyclone_flight_api.c) flies sim_node in lock-step; the time-series CSV must be
# byte-identical to the free run with the built-in spin_control in-process
# (docs/cosimulation.md, "Another DDS implementation").
#   cyclone_lockstep.sh PROFILE SIM_NODE CYCLONE_FLIGHT_NODE DOMAIN
# PROFILE: sim_node's Fast DDS profile, ves_local or ves_udp; the Cyclone node gets the matching
# configuration tests/interop/cyclonedds_PROFILE.xml through CYCLONEDDS_URI.
set -u
scenario=$1
sim=$2
cyclone=$3
domain=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/ves_cyclone_${scenario}_XXXXXX")
partition="ves_cyclone_${scenario}_$$"
. "$here/../system/system_test_lib.sh"
config="$here/cyclonedds_${scenario}.xml"
[ -f "$config" ] || fail "no Cyclone configuration $config for profile $scenario"

# A small rig, 1 simulated hour (720 ticks). spin_control reads the camera directions, tensions,
# potdrops and the wind every tick and commands the gun, potentiometers and thrusters, so every
# field of Sensors and Actuators is exercised; tether 0 is cut at 1800 s (a zero root
# direction, tether0_cut and the algorithm's message).
printf 't=1800 cut_tether 0\n' >"$work/cut.ves"
rig=(--realsw=false --Nw 6 --Np 8 --L0init 2000 --reel_stored_init 1000 --dt_output 60
     --output_format csv --threads 1 --eventfile "$work/cut.ves" --progress 0 --tmax 3600)

"$sim" "${rig[@]}" --pacing free --algorithm spin_control --output "$work/free" \
  >"$work/free.log" 2>&1 || fail "free run failed"
CYCLONEDDS_URI="file://$config" "$cyclone" --domain "$domain" --partition "$partition" \
  --idle_timeout_s 60 >"$work/cyclone.log" 2>&1 &
cyclone_pid=$!
pids+=("$cyclone_pid")
timeout 90 "$sim" "${rig[@]}" --pacing lockstep --dds_profile "$scenario" --domain_id "$domain" \
  --partition "$partition" --output "$work/lockstep" >"$work/lockstep.log" 2>&1 ||
  fail "lock-step sim_node exited $?"
wait "$cyclone_pid" || fail "cyclone_flight_node exited $?"
grep -q "sim_node finished after 720 ticks" "$work/cyclone.log" ||
  fail "the Cyclone node did not answer the 720 ticks"
cmp "$work/free.csv" "$work/lockstep.csv" ||
  fail "the lock-step CSV with the Cyclone flight node differs from the in-process run"
records=$(($(wc -l <"$work/free.csv") - 1))
[ "$records" -eq 61 ] || fail "expected 61 records, got $records"
# The commands acted: without an algorithm the run is another one.
"$sim" "${rig[@]}" --pacing free --output "$work/none" >"$work/none.log" 2>&1 ||
  fail "run without algorithm failed"
cmp -s "$work/none.csv" "$work/free.csv" && fail "the algorithm had no effect on the run"
cmp "$work/free.events.csv" "$work/lockstep.events.csv" ||
  fail "the events file with the Cyclone flight node differs from the in-process run"
echo "cyclone ($scenario): $records records and the events identical (spin_control on Cyclone" \
  "DDS in lock-step vs in-process)"
