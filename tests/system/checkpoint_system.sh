#!/usr/bin/env bash
# Checkpoint/restart of sim_node runs (docs/checkpoints.md), as a user does it: a run is
# checkpointed, killed with SIGKILL at a random moment after a checkpoint, restored with
# --restore, and its outputs must end up exactly as an uninterrupted run's: CSV and events
# files byte-identical, netCDF equal in the values of every variable (ncdump, all digits).
#   checkpoint_system.sh SCENARIO SIM_NODE FLIGHT_NODE DOMAIN OMNI_DIR
# Scenarios:
#   string     2 h of the default rig, spin_control in-process, checkpoint at 1 h, SIGKILL
#   lua        the esail12 Lua model, checkpoint every 20 s of 150 s, SIGKILL
#   omni       real OMNI wind of January 2020 with gap filling (skipped without the data)
#   lockstep   flight_node in lock-step: checkpointed, both processes killed, restored with a
#              new flight_node whose algorithm restores its state: equal to the in-process run
#   signal     SIGTERM writes a checkpoint at the tick in progress (exit 143); restored: equal
#   errors     corrupted, truncated and foreign checkpoints and a changed option: clear errors
#   config     a Lua model chosen by `model = FILE` in a configuration file, an event script and
#              the key option on it; restored from a checkpoint
set -u
scenario=$1 sim=$2 flight=$3 domain=$4 omni_dir=${5:-}
work=$(mktemp -d)
source "$(dirname "$0")/system_test_lib.sh"
cd "$work" || exit 1
export HDF5_USE_FILE_LOCKING=FALSE

# Same outputs: CSV and events bytes, netCDF values (the header holds no run-specific text).
same_outputs() {  # BASE_A BASE_B
  cmp "$1.csv" "$2.csv" || fail "CSV files differ ($1 vs $2)"
  cmp "$1.events.csv" "$2.events.csv" || fail "events files differ ($1 vs $2)"
  if [ -f "$1.nc" ]; then
    diff <(ncdump -p 17,17 "$1.nc" | sed 1d) <(ncdump -p 17,17 "$2.nc" | sed 1d) >nc.diff ||
      fail "netCDF values differ ($1 vs $2): $(head -5 nc.diff)"
  fi
}

# Runs "$@" in the background until the line "checkpoint at t = T" appears in LOG, then waits a
# random 0..90 ms more and kills it with SIGKILL; the run must still have been running then
# (exit status 137), so the restore really continues a killed run.
run_and_kill_after_checkpoint() {  # LOG T ARGS...
  local log=$1 t=$2
  shift 2
  "$@" >"$log" 2>&1 &
  local pid=$!
  pids+=("$pid")
  for _ in $(seq 1 3000); do
    grep -q "checkpoint at t = $t s" "$log" && break
    kill -0 "$pid" 2>/dev/null || fail "the run ended before its checkpoint at t = $t s"
    sleep 0.02
  done
  grep -q "checkpoint at t = $t s" "$log" || fail "no checkpoint at t = $t s"
  sleep "0.0$((RANDOM % 10))"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  local rc=$?
  [ "$rc" = 137 ] || fail "the run was not killed (exit status $rc): it ended too soon"
  grep -q "summary at t" "$log" && fail "the run had finished before the kill"
}

# Restores from the newest checkpoint (generation 0, which exists at every moment).
restore() {  # BASE LOG [EXTRA ARGS...]
  local base=$1 log=$2
  shift 2
  local cp=$base.checkpoint.nc
  [ -f "$cp" ] || fail "no checkpoint file $cp after the kill"
  "$sim" --restore "$cp" --progress 0 "$@" >"$log" 2>&1 || fail "restore failed: $(tail -3 "$log")"
  grep -q "restored from $cp" "$log" || fail "the restored run does not say where it came from"
}

case "$scenario" in
  string)
    common=(--realsw=false --tmax 7200 --algorithm spin_control --eventfile= --progress 0)
    "$sim" "${common[@]}" --output full >full.log 2>&1 || fail "uninterrupted run failed"
    run_and_kill_after_checkpoint part.log 3600 \
      "$sim" "${common[@]}" --output part --checkpoint_every 3600
    restore part rest.log
    grep -q "flight algorithm state restored" rest.log || fail "spin_control's state not restored"
    same_outputs full part
    ;;
  lua)
    model=$(dirname "$0")/../../lua/examples/esail12.lua
    common=(--model "$model" --tmax 150 --progress 0)
    "$sim" "${common[@]}" --output full >full.log 2>&1 || fail "uninterrupted run failed"
    run_and_kill_after_checkpoint part.log 20 "$sim" "${common[@]}" --output part --checkpoint_every 20
    restore part rest.log
    same_outputs full part
    ;;
  omni)
    if [ ! -f "$omni_dir/2020/OMNI_HIGH_RES_1min_202001.csv" ]; then
      echo "SKIP: no OMNI data at $omni_dir/2020"
      exit 0
    fi
    common=(--realsw=true --omni_dir "$omni_dir/2020" --yyyymmdd 20200110 --Nw 12 --tmax 7200
            --algorithm spin_control --eventfile= --progress 0 --sensor_noise 0.01)
    "$sim" "${common[@]}" --output full >full.log 2>&1 || fail "uninterrupted run failed"
    grep -qi "fill" full.log || fail "the run does not report its gap filling"
    run_and_kill_after_checkpoint part.log 3600 \
      "$sim" "${common[@]}" --output part --checkpoint_every 3600
    restore part rest.log
    same_outputs full part
    ;;
  lockstep)
    dds=(--domain_id "$domain" --partition "ves_checkpoint_$$")
    fdds=(--domain "$domain" --partition "ves_checkpoint_$$")
    common=(--realsw=false --Nw 12 --tmax 3600 --eventfile= --progress 0 --output_format csv)
    "$sim" "${common[@]}" --algorithm spin_control --output free >free.log 2>&1 ||
      fail "in-process run failed"
    "$flight" --algorithm spin_control "${fdds[@]}" >flight1.log 2>&1 &
    fpid=$!
    pids+=("$fpid")
    run_and_kill_after_checkpoint part.log 1800 \
      "$sim" "${common[@]}" --pacing lockstep --output part --checkpoint_every 1800 "${dds[@]}"
    kill -9 "$fpid" 2>/dev/null
    "$flight" --algorithm spin_control "${fdds[@]}" >flight2.log 2>&1 &
    pids+=("$!")
    restore part rest.log
    grep -q "restored" flight2.log || fail "the new flight node did not restore its algorithm"
    cmp free.csv part.csv || fail "lock-step across a restore differs from the in-process run"
    cmp free.events.csv part.events.csv || fail "events differ from the in-process run"
    ;;
  signal)
    common=(--realsw=false --Nw 12 --tmax 7200 --algorithm spin_control --eventfile= --progress 0
            --sensor_noise 0.02)
    "$sim" "${common[@]}" --output full >full.log 2>&1 || fail "uninterrupted run failed"
    "$sim" "${common[@]}" --output part --checkpoint_every 1e9 --progress 0.2 >part.log 2>&1 &
    pid=$!
    pids+=("$pid")
    for _ in $(seq 1 300); do
      [ -s part.csv ] && [ "$(wc -l <part.csv)" -gt 100 ] && break
      sleep 0.05
    done
    kill -TERM "$pid"
    wait "$pid"
    rc=$?
    [ "$rc" = 143 ] || fail "exit status $rc after SIGTERM, expected 143"
    grep -q "checkpoint at t = " part.log || fail "no checkpoint was written on SIGTERM"
    grep -q "checkpoint at t = 7200 s" part.log && fail "the run ended before the signal"
    restore part rest.log
    same_outputs full part
    ;;
  errors)
    common=(--realsw=false --Nw 6 --Np 10 --tmax 600 --eventfile= --progress 0)
    "$sim" "${common[@]}" --output run --checkpoint_every 100 --checkpoint_keep 3 >run.log 2>&1 ||
      fail "run failed"
    # checkpoint_keep 3: the newest (600 s, the end) and the two before it, no more.
    [ -f run.checkpoint.nc ] && [ -f run.checkpoint.1.nc ] && [ -f run.checkpoint.2.nc ] ||
      fail "checkpoint_keep 3 did not keep three files"
    [ -f run.checkpoint.3.nc ] && fail "checkpoint_keep 3 kept a fourth file"
    ls ./*.part 2>/dev/null && fail "a temporary .part file was left behind"
    cp run.checkpoint.2.nc good.nc  # t = 400 s
    expect_error() {  # WHAT PATTERN ARGS...
      local what=$1 pattern=$2
      shift 2
      "$sim" "$@" >err.log 2>&1
      local rc=$?
      [ "$rc" -ne 0 ] || fail "$what: exit 0"
      grep -q "$pattern" err.log || fail "$what: no message matching '$pattern': $(cat err.log)"
      grep -qi "segmentation\|core dumped\|terminate called" err.log && fail "$what: crashed"
    }
    head -c 20000 good.nc >truncated.nc
    expect_error truncated "truncated.nc.*truncated, corrupt" --restore truncated.nc
    # One flipped byte inside the data: the content checksum refuses it.
    model=$(cd "$(dirname "$0")" && pwd)/lua_keys_model.lua
    "$sim" --model "$model" --tmax 1 --dump lua_dump.nc --progress 0 >lua.log 2>&1 ||
      fail "Lua dump run failed"
    cp good.nc flipped.nc
    size=$(stat -c %s flipped.nc)
    python3 - flipped.nc "$size" <<'EOF' || fail "could not corrupt the file"
import sys
p, n = sys.argv[1], int(sys.argv[2])
b = bytearray(open(p, 'rb').read())
# Flip a bit in every 4096th byte of the second half (inside the data chunks, not the header).
for i in range(n // 2, n - 64, 4096):
    b[i] ^= 0x10
open(p, 'wb').write(bytes(b))
EOF
    expect_error corrupted "flipped.nc.*corrupt" --restore flipped.nc
    printf 'not a netCDF file\n' >foreign.nc
    expect_error foreign "foreign.nc.*not netCDF" --restore foreign.nc
    expect_error missing "nothing_here.nc" --restore nothing_here.nc
    expect_error "changed option" "Np = 12 (command line), the checkpointed run had 10" \
      --restore good.nc --Np 12
    expect_error "not a checkpoint" "run.csv" --restore run.csv
    # A Lua model's vesDumpState file is no run checkpoint of the string engine.
    expect_error "Lua dump" "not a run checkpoint" --restore lua_dump.nc
    # A change that is allowed: a longer tmax continues the run.
    "$sim" --restore good.nc --tmax 900 --progress 0 >long.log 2>&1 || fail "tmax change refused"
    grep -q "summary at t = 900 s" long.log || fail "the restored run did not go on to tmax 900"
    ;;
  config)
    model=$(cd "$(dirname "$0")" && pwd)/lua_keys_model.lua
    cat >run.conf <<EOF
# A Lua model from the configuration file.
model = $model
tmax = 30
output = lrun
eventfile = keys.ves
key = 12:x
EOF
    printf 't=5 key x\nt=7 message "hello"\nt=25 stop\n' >keys.ves
    "$sim" --config run.conf --progress 0 >conf.log 2>&1 || fail "the config-file Lua run failed"
    grep -q "bodies engine, Lua model" conf.log || fail "model = FILE did not choose the bodies engine"
    grep -q "key_handled,x" lrun.events.csv || fail "the scripted key did not reach the model"
    grep -q "summary at t = 2[45]" conf.log || fail "the stop event did not end the run at 25 s"
    [ "$(grep -c ',key_handled,x,' lrun.events.csv)" = 2 ] ||
      fail "the script's key and the key option's key were not both handled"
    # A rig option given to a Lua model run is said to be ignored.
    "$sim" --config run.conf --Np 12 --tmax 1 --output ign >ign.log 2>&1 || fail "Np refused"
    grep -q "option Np (command line) describes the string engine's rig" ign.log ||
      fail "no warning that Np does not apply to a Lua model"
    # A string-engine-only event is refused with its file and line.
    printf 't=5 cut_tether 0\n' >cut.ves
    "$sim" --config run.conf --eventfile cut.ves >cut.log 2>&1 && fail "cut_tether accepted"
    grep -q "cut.ves:1" cut.log || fail "the refusal does not name cut.ves:1: $(cat cut.log)"
    # Checkpoint, kill, restore.
    "$sim" --config run.conf --output full --progress 0 >full.log 2>&1 || fail "full run failed"
    # Paced to 20x real time so that the kill falls inside the run (the model is fast).
    run_and_kill_after_checkpoint part.log 10 \
      "$sim" --config run.conf --output part --checkpoint_every 10 --progress 0 \
      --pacing realtime --speed 20 --publish_scene false --domain_id "$domain" \
      --partition "ves_checkpoint_config_$$"
    restore part rest.log --config run.conf --output part --pacing free
    same_outputs full part
    ;;
  *)
    echo "unknown scenario $scenario" >&2
    exit 2
    ;;
esac
echo "PASS ($scenario)"
