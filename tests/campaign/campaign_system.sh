#!/usr/bin/env bash
# Whole campaigns through vescampaign and the real sim_node (ctest campaign_system_*):
#   campaign_system.sh SCENARIO VESCAMPAIGN SLURM_LOCAL OMNI_DIR WORK_DIR FIRST_DOMAIN LAST_DOMAIN
# scenarios:
#   local16   16 runs (4 weekly solar wind start dates of January 2020 x 2 fault scripts x 2
#             seeds) with 2 workers: every run done, summary.csv / summary.nc / plots, status;
#             one run's command repeated on its own gives the same output bytes. Leaves the
#             campaign in WORK_DIR/c16 for slurm16 (ctest fixture campaign16).
#   slurm16   the same campaign file through a single-host Slurm cluster (scripts/slurm-local,
#             started and stopped here, also on failure): the same summary.csv bytes; a
#             second `run --slurm` after Ctrl-C follows the job instead of submitting again.
#   resume    a run's sim_node killed (SIGKILL) after a checkpoint, then vescampaign itself:
#             the same command continues it from its checkpoint to the same bytes.
#   failures  a run refused at plan time (bad option value) and one failing in sim_node (no
#             solar wind data): both listed with their messages, the others finish; rerun.
#   lockstep  2 runs side by side, each a sim_node + flight_node pair in lock-step on its own
#             domain id and partition: the same time series as the in-process runs.
#   lua       a campaign of a Lua bodies-engine model (tests/system/lua_keys_model.lua), tmax as
#             the axis: both runs done with their own time series, final_time = tmax.
#   cli       --help, command and option typos, campaign file errors (FILE:LINE, nearest
#             name), the plan of the 16-run campaign.
# Real solar wind: OMNI_DIR/2020/OMNI_HIGH_RES_1min_202001.csv (the shared data the tests use)
# when present, else a generated January 2020 file in the same format (so CI needs no data).
set -euo pipefail
scenario=$1 vc=$2 slurm_local=$3 omni_src=$4 work=$5 d0=$6 d1=$7
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
work=$(cd "$work" && pwd)

fail() { echo "FAIL: $*" >&2; exit 1; }
# contains PATTERN COMMAND...: whether the command's output has the pattern (the whole output is
# read first: grep -q would end a pipe early, and pipefail would take the writer's SIGPIPE).
contains() {
  local pattern=$1 out
  shift
  out=$("$@") || true
  grep -q -- "$pattern" <<< "$out"
}

# A one-month OMNI folder (one file keeps each run's wind loading short).
omni=$work/omni
mkdir -p "$omni"
if [ -f "$omni_src/2020/OMNI_HIGH_RES_1min_202001.csv" ]; then
  ln -sf "$omni_src/2020/OMNI_HIGH_RES_1min_202001.csv" "$omni/"
elif [ ! -f "$omni/OMNI_HIGH_RES_1min_202001.csv" ]; then
  echo "no shared OMNI data at $omni_src: generating January 2020 in its format"
  awk 'BEGIN { print "timestamp,bavg,bx_gsm,by_gsm,bz_gsm,speed,proton_density,temperature,pdyn,sym-h";
    for (d = 1; d <= 31; d++) for (m = 0; m < 1440; m++)
      printf "2020-01-%02d %02d:%02d:00,5.0,-3.0,3.0,-0.5,%.1f,%.2f,60000.0,1.5,-5\n",
        d, m / 60, m % 60, 400 + 80 * sin((d * 1440 + m) / 3000.0), 5 + 2 * cos((d * 1440 + m) / 2100.0) }' \
    > "$omni/OMNI_HIGH_RES_1min_202001.csv"
fi
printf 't=900  cut_tether 0   # fault early\n' > "$work/cut_early.ves"
printf 't=1500 cut_tether 1   # fault late\n' > "$work/cut_late.ves"

# write_campaign FILE NAME TMAX [VARY LINES...]: a campaign of short string-engine runs.
write_campaign() {
  local file=$1 name=$2 tmax=$3
  shift 3
  cat > "$file" <<CAMPAIGN
# Written by tests/campaign/campaign_system.sh
[campaign]
name = $name
output_dir = out_$name
domain_ids = $d0-$d1
partition = test_campaign_${name}_$$
algorithm = spin_control
keep = csv, events, log
summary = final_delta_v, min_root_tension, max_root_tension, final_spin_period, spin_period_drift, slack_events, tether_cuts, fault_recovery_time

[base]
Nw = 4
tmax = $tmax
dt_output = 10
realsw = true
omni_dir = $omni
checkpoint_every = 600
sensor_noise = 0.01

[vary]
CAMPAIGN
  printf '%s\n' "$@" >> "$file"
}
vary16=("yyyymmdd = dates 20200101 20200122 7" "eventfile = $work/cut_early.ves, $work/cut_late.ves"
        "seed = 1, 2")

# field CSV ROW COLUMN_NAME: one field of summary.csv (RFC 4180).
field() {
  python3 - "$1" "$2" "$3" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print(rows[int(sys.argv[2])][sys.argv[3]])
PY
}

case $scenario in
  local16)
    rm -rf "$work/c16" && mkdir -p "$work/c16" && cd "$work/c16"
    write_campaign c16.campaign c16 2100 "${vary16[@]}"
    "$vc" run c16.campaign --workers 2 | tee run.log
    grep -q "done 16/16, running 0, failed 0" run.log || fail "not every run done"
    grep -q "ETA" run.log || fail "no progress line with an ETA"
    table=out_c16/summary.csv
    [ "$(grep -c ',done,' "$table")" = 16 ] || fail "summary.csv has not 16 done rows"
    contains '^id,status,yyyymmdd,eventfile,seed,final_delta_v \[m/s\]' head -1 "$table" ||
      fail "summary.csv header: $(head -1 "$table")"
    contains 'run = 16' ncdump -h out_c16/summary.nc || fail "summary.nc has not 16 runs"
    contains 'final_delta_v = [0-9]' ncdump -v final_delta_v out_c16/summary.nc || fail "summary.nc values"
    # The fault scripts and the seeds change the outcome; a week of solar wind too.
    [ "$(cut -d, -f6 "$table" | sort -u | wc -l)" -ge 16 ] || fail "runs with equal delta-v"
    [ "$(field "$table" 0 'tether_cuts [1]')" = 1 ] || fail "run 0 has not one tether cut"
    if command -v gnuplot > /dev/null; then
      [ -s out_c16/plots/hist_final_delta_v.png ] || fail "no histogram"
      [ -s out_c16/plots/scatter_final_delta_v_vs_yyyymmdd.png ] || fail "no scatter plot"
    fi
    contains "done 16/16" "$vc" status c16.campaign || fail "status"
    # Run 5 alone, by the command of its row: bitwise the same files.
    cp out_c16/runs/0005/run.csv run5.csv
    cp out_c16/runs/0005/run.events.csv run5.events.csv
    bash -c "$(field "$table" 5 command)" > /dev/null
    cmp out_c16/runs/0005/run.csv run5.csv || fail "run 5 repeated: other time series"
    cmp out_c16/runs/0005/run.events.csv run5.events.csv || fail "run 5 repeated: other events"
    cp "$table" reference_summary.csv
    echo "PASS: 16 runs, summary table, plots, run 5 repeated bitwise"
    ;;

  slurm16)
    command -v slurmctld > /dev/null || { echo "SKIP: Slurm not installed (scripts/install-deps)"; exit 0; }
    # A root without /sys (e.g. a bare chroot) has no CPU topology for slurmd's hwloc.
    [ -d /sys/devices/system/cpu ] || { echo "SKIP: no /sys/devices/system/cpu: slurmd cannot run here"; exit 0; }
    cd "$work/c16" 2>/dev/null || fail "no $work/c16: run campaign_system_local16 first (fixture)"
    [ -f reference_summary.csv ] || fail "no local summary from campaign_system_local16"
    cluster=$work/slurm_$$
    trap '"$slurm_local" stop "$cluster" > /dev/null 2>&1 || true' EXIT
    "$slurm_local" start "$cluster"
    export SLURM_CONF=$cluster/slurm.conf
    rm -rf out_c16
    # Stop waiting for the job (Ctrl-C) once it is submitted; the same command follows the job
    # instead of submitting it twice.
    "$vc" run c16.campaign --slurm > slurm_first.log 2>&1 &
    vc_pid=$!
    for _ in $(seq 300); do
      grep -q "submitted Slurm job" slurm_first.log && break
      sleep 0.1
    done
    kill -INT "$vc_pid"
    rc=0
    wait "$vc_pid" || rc=$?
    [ "$rc" = 130 ] || { cat slurm_first.log; fail "interrupted wait: exit status $rc, expected 130"; }
    grep -q "keeps running" slurm_first.log || fail "no word that the job keeps running"
    "$vc" run c16.campaign --slurm | tee slurm.log
    grep -q "following Slurm job" slurm.log || fail "the second run did not follow the job"
    [ "$(ls out_c16/slurm/task_*_*.out | wc -l)" = 16 ] || fail "not 16 Slurm array tasks"
    cmp out_c16/summary.csv reference_summary.csv || fail "Slurm summary.csv differs from the local one"
    echo "PASS: the Slurm campaign's summary.csv is the local one, byte for byte"
    ;;

  resume)
    rm -rf "$work/resume" && mkdir -p "$work/resume" && cd "$work/resume"
    write_campaign r.campaign resume 6000 "yyyymmdd = 20200110" "seed = 1, 2"
    "$vc" run r.campaign --workers 1 > run1.log 2>&1 &
    vc_pid=$!
    for _ in $(seq 600); do
      [ -f out_resume/runs/0000/run.checkpoint.1.nc ] && break
      sleep 0.1
    done
    [ -f out_resume/runs/0000/run.checkpoint.1.nc ] || fail "no checkpoint of run 0 within 60 s"
    sim_pid=$(pgrep -P "$vc_pid" -f "partition=test_campaign_resume_$$_0" || true)
    [ -n "$sim_pid" ] || fail "run 0's sim_node not found"
    kill -KILL "$sim_pid"   # node lost: no goodbye, no final checkpoint
    sleep 0.3
    kill -KILL "$vc_pid"    # and the campaign process with it
    wait "$vc_pid" 2>/dev/null || true
    sleep 1
    "$vc" status r.campaign | tee status.log
    grep -q "0: partial, continues from its checkpoint" status.log || fail "run 0 not partial"
    "$vc" run r.campaign --workers 1 > run2.log 2>&1 || { cat run2.log; fail "second run"; }
    grep -q "done 2/2" run2.log || fail "not both runs done after resuming"
    grep -q "continuing from run.checkpoint.nc" out_resume/runs/0000/sim_node.log ||
      fail "run 0 did not continue from its checkpoint"
    cp out_resume/runs/0000/run.csv resumed.csv
    cp out_resume/runs/0000/run.events.csv resumed.events.csv
    bash -c "$(field out_resume/summary.csv 0 command)" > /dev/null
    cmp out_resume/runs/0000/run.csv resumed.csv || fail "resumed run 0 differs from an uninterrupted one"
    cmp out_resume/runs/0000/run.events.csv resumed.events.csv || fail "resumed events differ"
    echo "PASS: killed run continued from its checkpoint, bitwise an uninterrupted run"
    ;;

  failures)
    rm -rf "$work/failures" && mkdir -p "$work/failures" && cd "$work/failures"
    write_campaign f.campaign failures 600 "dt_output = 10, -5" "yyyymmdd = 20200105, 20210105"
    sed -i '/^dt_output = 10$/d' f.campaign
    "$vc" plan f.campaign > plan.log
    [ "$(grep -c 'REFUSED: .*dt_output' plan.log)" = 2 ] || { cat plan.log; fail "plan does not refuse the 2 bad runs"; }
    rc=0
    "$vc" run f.campaign --workers 2 > run.log 2>&1 || rc=$?
    [ "$rc" = 3 ] || { cat run.log; fail "exit status $rc, expected 3 (some runs failed)"; }
    table=out_failures/summary.csv
    [ "$(field "$table" 0 status)" = done ] || fail "run 0 not done"
    [ "$(field "$table" 1 status)" = failed ] || fail "run 1 not failed"
    contains "2021" field "$table" 1 error || fail "run 1's error does not name the missing year"
    contains "dt_output" field "$table" 2 error || fail "run 2's error does not name dt_output"
    grep -q "^  1: sim_node: .*2021" run.log || fail "run 1 not listed with its error"
    rc=0
    "$vc" status f.campaign > status.log || rc=$?
    [ "$rc" = 3 ] && grep -q "failed 3" status.log || fail "status"
    rc=0
    "$vc" rerun f.campaign 1 > rerun.log 2>&1 || rc=$?
    [ "$rc" = 3 ] && [ "$(field "$table" 1 status)" = failed ] || fail "rerun of a failing run"
    [ "$(field "$table" 0 status)" = done ] || fail "run 0 lost by a rerun"
    echo "PASS: bad runs failed with their messages, the others finished"
    ;;

  lockstep)
    rm -rf "$work/lockstep" && mkdir -p "$work/lockstep" && cd "$work/lockstep"
    write_campaign free.campaign free 900 "seed = 1, 2" "yyyymmdd = 20200112"
    write_campaign lockstep.campaign lockstep 900 "seed = 1, 2" "yyyymmdd = 20200112"
    sed -i 's/^\[campaign\]/[campaign]\nflight = lockstep/' lockstep.campaign
    "$vc" run free.campaign --workers 2 > free.log 2>&1 || { cat free.log; fail "in-process runs"; }
    "$vc" run lockstep.campaign --workers 2 > lockstep.log 2>&1 || { cat lockstep.log; fail "lock-step runs"; }
    for id in 0000 0001; do
      grep -q "pacing lockstep" out_lockstep/runs/$id/sim_node.log || fail "run $id not in lock-step"
      cmp out_free/runs/$id/run.csv out_lockstep/runs/$id/run.csv || fail "run $id: lock-step differs"
    done
    # A changed campaign file does not take over the runs of another one.
    sed -i 's/^tmax = 900/tmax = 901/' free.campaign
    rc=0
    "$vc" run free.campaign > changed.log 2>&1 || rc=$?
    [ "$rc" = 2 ] && grep -q "holds a run with other options" changed.log || { cat changed.log; fail "changed campaign"; }
    contains "flight_node --algorithm spin_control --domain_id $((d0 + 1)) --partition test_campaign_lockstep_$$_1" \
      field out_lockstep/summary.csv 1 command || fail "run 1's command has not its own flight_node"
    echo "PASS: lock-step pairs on their own domains and partitions, bitwise the in-process runs"
    ;;

  lua)
    rm -rf "$work/lua" && mkdir -p "$work/lua" && cd "$work/lua"
    cat > lua.campaign <<CAMPAIGN
# Written by tests/campaign/campaign_system.sh
[campaign]
name = lua
output_dir = out_lua
domain_ids = $d0-$d1
partition = test_campaign_lua_$$
algorithm = none
keep = csv, events, log
summary = final_time

[base]
model = $here/../system/lua_keys_model.lua
dt_output = 1

[vary]
tmax = 20, 40
CAMPAIGN
    "$vc" run lua.campaign --workers 2 > run.log 2>&1 || { cat run.log; fail "the Lua campaign failed"; }
    table=out_lua/summary.csv
    [ "$(grep -c ',done,' "$table")" = 2 ] || { cat "$table"; fail "summary.csv has not 2 done rows"; }
    for row in "0 20" "1 40"; do  # the model's clock sums dt = 0.1 s steps: equal to 1e-9
      set -- $row
      t=$(field "$table" "$1" 'final_time [s]')
      python3 -c "import sys; sys.exit(abs(float('$t') - $2) > 1e-9)" ||
        fail "run $1: final_time $t, expected $2"
    done
    contains 'body1_r' head -1 out_lua/runs/0001/run.csv || fail "run 1 has no body output"
    echo "PASS: a Lua model campaign, 2 runs"
    ;;

  cli)
    rm -rf "$work/cli" && mkdir -p "$work/cli" && cd "$work/cli"
    contains "plan FILE" "$vc" --help || fail "--help"
    expect() {  # expect STATUS PATTERN COMMAND...: the status and a line of stderr
      local status=$1 pattern=$2 rc=0
      shift 2
      "$@" > out.log 2> err.log || rc=$?
      [ "$rc" = "$status" ] || fail "$*: exit status $rc, expected $status ($(cat err.log))"
      grep -q -- "$pattern" err.log || fail "$*: no '$pattern' in: $(cat err.log)"
    }
    write_campaign c16.campaign c16 600 "${vary16[@]}"
    expect 2 "did you mean 'plan'" "$vc" plna c16.campaign
    expect 2 "did you mean '--workers'" "$vc" run c16.campaign --wokers 2
    expect 2 "cannot be opened" "$vc" plan missing.campaign
    expect 2 "rerun: no run 16" "$vc" rerun c16.campaign 16
    sed 's/^Nw = 4/Nww = 4/' c16.campaign > typo.campaign
    line=$(grep -n '^Nww' typo.campaign | cut -d: -f1)
    expect 2 "typo.campaign:$line: unknown sim_node option 'Nww'; did you mean 'Nw'?" "$vc" plan typo.campaign
    sed 's/^\[vary\]/[vray]/' c16.campaign > section.campaign
    expect 2 "unknown section \[vray\]; did you mean 'vary'?" "$vc" plan section.campaign
    "$vc" plan c16.campaign > plan.log
    grep -q "campaign c16: 16 runs" plan.log || fail "plan header"
    [ "$(grep -cE '^  00(0[0-9]|1[0-5])  ' plan.log)" = 16 ] || fail "plan does not list 16 runs"
    grep -q "^  0015  .*  20200122  $work/cut_late.ves  2$" plan.log || fail "plan's last run"
    grep -q "run 0000 alone:" plan.log || fail "plan gives no command"
    [ ! -d out_c16 ] || fail "plan ran something"
    echo "PASS: help, errors, plan"
    ;;

  *) fail "unknown scenario $scenario" ;;
esac
