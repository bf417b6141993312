#!/usr/bin/env bash
# Scripted faults (docs/faults.md) through sim_node as a user runs it, with spin_control flying:
#   fault_system.sh SCENARIO SIM_NODE FLIGHT_NODE DOMAIN
# Scenarios:
#   lockstep    flight_node over DDS in lock-step gives byte-identical CSV and events files to
#               the in-process run, with faults of every hardware kind starting and clearing
#   checkpoint  a restore from a checkpoint written while faults are active (one with a
#               captured setting, a cut, a slip) gives byte-identical outputs
set -u
scenario=$1 sim=$2 flight=$3 domain=$4
work=$(mktemp -d)
source "$(dirname "$0")/system_test_lib.sh"
cd "$work" || exit 1
export HDF5_USE_FILE_LOCKING=FALSE

cat >faults.ves <<'VES'
t=600  fault reel_jam 3 for 600
t=600  fault gun_degraded 0.5 0.5 0.5 for 1200
t=900  fault potentiometer_open 4 for 1200
t=900  fault thruster_stuck_on 5 0.0005 for 1500
t=1000 fault reel_slip 6 0.001
t=1200 fault tether_cut 7 5000
t=1500 fault gun_stuck for 600
t=1700 fault remote_unit_lost 8
t=1790 fault reel_stuck 9 0.01 for 900
t=2000 fault tether_strand_break 10 0.5 1e3
VES
common=(--realsw=false --Nw 12 --tmax 3600 --eventfile faults.ves --progress 0
        --output_format csv --algorithm spin_control)

"$sim" "${common[@]}" --output free >free.log 2>&1 || fail "in-process run failed"
for kind in fault_start fault_clear tether_cut; do
  grep -q ",$kind," free.events.csv || fail "no $kind in the events file"
done

case "$scenario" in
  lockstep)
    dds=(--domain_id "$domain" --partition "ves_faults_$$")
    fdds=(--domain "$domain" --partition "ves_faults_$$")
    "$flight" --algorithm spin_control "${fdds[@]}" >flight.log 2>&1 &
    pids+=("$!")
    "$sim" "${common[@]}" --pacing lockstep --output lock "${dds[@]}" >lock.log 2>&1 ||
      fail "lock-step run failed"
    cmp free.csv lock.csv || fail "lock-step with faults differs from the in-process run"
    cmp free.events.csv lock.events.csv || fail "events differ from the in-process run"
    ;;
  checkpoint)
    # Checkpoints at 1800 s (mid-fault) and 3600 s; restore the one of 1800 s.
    "$sim" "${common[@]}" --output part --checkpoint_every 1800 --checkpoint_keep 2 >part.log 2>&1 ||
      fail "checkpointed run failed"
    grep -q "checkpoint at t = 1800 s" part.log || fail "no checkpoint at 1800 s"
    "$sim" --restore part.checkpoint.1.nc --progress 0 >rest.log 2>&1 ||
      fail "restore failed: $(tail -3 rest.log)"
    cmp free.csv part.csv || fail "restored mid-fault run differs from the uninterrupted one"
    cmp free.events.csv part.events.csv || fail "events differ after the restore"
    ;;
  *)
    echo "unknown scenario $scenario" >&2
    exit 2
    ;;
esac
echo "PASS ($scenario)"
