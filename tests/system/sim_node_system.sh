#!/usr/bin/env bash
# System tests of sim_node with real processes (issue 6): sim_node + flight_node over DDS.
#   sim_node_system.sh SCENARIO SIM_NODE FLIGHT_NODE DOMAIN SCENE_PROBE REQUEST_ECHO_ALGORITHM
# Scenarios:
#   determinism      lock-step over DDS (flight_node a separate process) gives time-series CSV
#                    files byte-identical to a free run with the algorithm in-process
#   flight_first     flight_node started 1.5 s before sim_node: both wait, then run to the end
#   sim_first        sim_node started 1.5 s before flight_node: same
#   flight_killed_continue  flight_node SIGKILLed mid-run, policy continue: sim_node holds the
#                    last commands, a new flight_node takes over (resume), the run finishes
#   flight_killed_stop      same with policy stop: exit code 3, outputs complete and readable
#   sim_killed       sim_node (CSV and netCDF output) SIGKILLed: flight_node --on-sim-lost exit
#                    says so and exits 3; the killed run's CSV has whole lines only, its netCDF
#                    file opens (ncdump -h) and its events file is readable
#   sim_killed_wait  --on-sim-lost wait: flight_node survives a killed sim_node and runs the next
#   cut_tether       event script: tether 0 cut at 1200 s, requests, a key and commands, each run
#                    lock-step over DDS and free in-process with the same algorithm (CSV files
#                    byte-identical): spin_control (the rig's response, the events file, the
#                    algorithm leaves the cut tether alone) and REQUEST_ECHO_ALGORITHM
#                    (request_echo_algorithm.c: what it saw of tether0_cut and the requests)
#   reference_modes  the reference algorithm with algorithm parameters, its modes switched by an
#                    event script and by scripted keys: lock-step over DDS (flight_node --param)
#                    and free in-process (algorithm_param) give byte-identical CSV files, and the
#                    algorithm's messages show each mode change
#   udp_profile      both nodes on UDP only (the other-host setup of docs/cosimulation.md) from a
#                    user's QoS file (--qos_file / --qos-file) whose profile exists nowhere else;
#                    the lock-step run equals the free one
# Each scenario uses its own domain id and a partition made of the scenario and this pid.
set -u
scenario=$1
sim=$2
flight=$3
domain=$4
work=$(mktemp -d "${TMPDIR:-/tmp}/ves_system_${scenario}_XXXXXX")
partition="ves_${scenario}_$$"
. "$(cd "$(dirname "$0")" && pwd)/system_test_lib.sh"

# A small rig: 6 tethers of 2 km, 8 points; constant solar wind; CSV output every 60 s.
rig=(--realsw=false --Nw 6 --Np 8 --L0init 2000 --reel_stored_init 1000 --dt_output 60
     --output_format csv --threads 1 --eventfile= --progress 0)
dds_sim=(--domain_id "$domain" --partition "$partition")
dds_flight=(--domain "$domain" --partition "$partition" --quiet)

# csv_ok FILE: a header and complete records only (every line has the header's field count,
# and the file ends with a newline: no partial last line).
csv_ok() {
  python3 - "$1" <<'EOF' || fail "$1 is not a complete CSV file"
import csv, sys
text = open(sys.argv[1], newline="").read()
assert text.endswith("\n"), "the last line is incomplete: " + repr(text[-80:])
rows = list(csv.reader(text.splitlines()))
assert len(rows) >= 2, "no records"
n = len(rows[0])
bad = [i for i, r in enumerate(rows) if len(r) != n]
assert not bad, f"incomplete lines {bad[:5]}"
EOF
}
# wait_exit PID TIMEOUT_S: the exit code of PID, or 124 after the timeout (then it is killed).
wait_exit() {
  local pid=$1 t=$2 i
  for ((i = 0; i < t * 10; ++i)); do
    if ! kill -0 "$pid" 2>/dev/null; then
      wait "$pid"
      return $?
    fi
    sleep 0.1
  done
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  return 124
}
# wait_for_line FILE PATTERN TIMEOUT_S
wait_for_line() {
  local i
  for ((i = 0; i < $3 * 10; ++i)); do
    grep -q -- "$2" "$1" 2>/dev/null && return 0
    sleep 0.1
  done
  return 1
}
start_flight() {  # start_flight LOG [extra options, e.g. --algorithm A]: sets $flight_pid
  local log=$1
  shift
  "$flight" "${dds_flight[@]}" --algorithm spin_control "$@" >"$log" 2>&1 &
  flight_pid=$!
  pids+=("$flight_pid")
}
start_sim() {  # start_sim LOG [extra options]: sets $sim_pid
  local log=$1
  shift
  "$sim" "${rig[@]}" "${dds_sim[@]}" --pacing lockstep "$@" >"$log" 2>&1 &
  sim_pid=$!
  pids+=("$sim_pid")
}

case "$scenario" in
  determinism)
    # 3 simulated hours, 2160 ticks: the algorithm's commands change the run (thrusters on
    # after the target capture), so an error in any sensor or command would show.
    "$sim" "${rig[@]}" --tmax 10800 --pacing free --algorithm spin_control \
      --output "$work/free" >"$work/free.log" 2>&1 || fail "free run failed"
    start_flight "$work/flight.log"
    start_sim "$work/lockstep.log" --tmax 10800 --output "$work/lockstep"
    wait_exit "$sim_pid" 60 || fail "lock-step sim_node exited $?"
    wait_exit "$flight_pid" 10 || fail "flight_node exited $?"
    csv_ok "$work/free.csv"
    cmp "$work/free.csv" "$work/lockstep.csv" || fail "lock-step CSV differs from the free run"
    records=$(($(wc -l <"$work/free.csv") - 1))
    [ "$records" -eq 181 ] || fail "expected 181 records, got $records"
    # The commands really acted: the thrusters changed the spin rate against an uncontrolled run.
    "$sim" "${rig[@]}" --tmax 10800 --pacing free --output "$work/none" >"$work/none.log" 2>&1
    cmp -s "$work/none.csv" "$work/free.csv" && fail "the algorithm had no effect on the run"
    echo "determinism: $records records identical (lock-step over DDS vs free in-process)"
    ;;
  reference_modes)
    cat >"$work/modes.ves" <<'EOF'
t=0 request turning +1
t=2400 request inclined_thrust on
t=3000 request damping on
t=3600 request turning 0
EOF
    modes=(--eventfile "$work/modes.ves" --key 4200:Y --tmax 5400 --Nw 12 --L0init 20000)
    "$sim" "${rig[@]}" "${modes[@]}" --pacing free --algorithm reference \
      --algorithm_param spin_period_s=2500 --output "$work/free" >"$work/free.log" 2>&1 ||
      fail "free run failed"
    start_flight "$work/flight.log" --algorithm reference --param spin_period_s=2500
    start_sim "$work/lockstep.log" "${modes[@]}" --output "$work/lockstep"
    wait_exit "$sim_pid" 120 || fail "lock-step sim_node exited $?"
    wait_exit "$flight_pid" 10 || fail "flight_node exited $?"
    csv_ok "$work/free.csv"
    cmp "$work/free.csv" "$work/lockstep.csv" || fail "lock-step CSV differs from the free run"
    cmp "$work/free.events.csv" "$work/lockstep.events.csv" ||
      fail "lock-step events differ from the free run"
    for said in "turning +1" "inclined thrust on" "damping on" "holding the attitude" \
                "turning -2"; do
      grep -q "reference: .*$said" "$work/free.events.csv" || fail "no message '$said'"
    done
    echo "reference_modes: lock-step equals free, every mode change reported"
    ;;
  udp_profile)
    # The user's copy of the QoS file with the UDP profile renamed: only that file has it.
    qos_src="$(cd "$(dirname "$0")/../.." && pwd)/idl/vesvision_qos.xml"
    sed 's/profile_name="ves_udp"/profile_name="my_udp"/' "$qos_src" >"$work/my_qos.xml"
    grep -q 'profile_name="my_udp"' "$work/my_qos.xml" || fail "no ves_udp profile in $qos_src"
    "$sim" "${rig[@]}" --tmax 1800 --pacing free --algorithm spin_control \
      --output "$work/free" >"$work/free.log" 2>&1 || fail "free run failed"
    start_flight "$work/flight.log" --profile my_udp --qos-file "$work/my_qos.xml"
    start_sim "$work/lockstep.log" --tmax 1800 --output "$work/lockstep" --dds_profile my_udp \
      --qos_file "$work/my_qos.xml"
    wait_exit "$sim_pid" 60 || fail "lock-step sim_node (UDP profile) exited $?"
    wait_exit "$flight_pid" 10 || fail "flight_node (UDP profile) exited $?"
    cmp "$work/free.csv" "$work/lockstep.csv" || fail "the UDP lock-step CSV differs from the free run"
    # Without the file the profile is unknown: a clear error naming it, no crash.
    "$sim" "${rig[@]}" "${dds_sim[@]}" --pacing lockstep --tmax 60 --dds_profile my_udp \
      --output "$work/bad" >"$work/bad.log" 2>&1
    code=$?
    [ "$code" -ne 0 ] && [ "$code" -lt 128 ] || fail "unknown profile: exit code $code"
    grep -q "my_udp" "$work/bad.log" || fail "the error does not name the profile: $(cat "$work/bad.log")"
    echo "udp_profile: lock-step over UDP from the user's QoS file equals the free run"
    ;;
  realtime)
    # Both nodes on their own clocks at speed 400: 3600 simulated s in ~9 wall s. The flight
    # node runs spin_control every dt_flightalgo / speed on the newest Sensors; its commands
    # apply at the next tick boundary (here: the potentiometers it sets at init).
    start_flight "$work/flight.log" --pacing realtime --speed 400
    "$sim" "${rig[@]}" "${dds_sim[@]}" --pacing realtime --speed 400 --tmax 3600 \
      --output "$work/run" >"$work/sim.log" 2>&1 &
    sim_pid=$!
    pids+=("$sim_pid")
    wait_exit "$sim_pid" 60 || fail "realtime sim_node exited $?"
    wait_exit "$flight_pid" 15 || fail "realtime flight_node exited $? (expected 0: sim finished)"
    csv_ok "$work/run.csv"
    grep -q "realtime pacing: lateness median" "$work/sim.log" || fail "no pacing report"
    python3 - "$work/run.csv" <<'PY' || fail "the realtime flight node's commands were not applied"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
key = [k for k in rows[0] if k.startswith("potentiometer[0]")][0]
late = [float(r[key]) for r in rows if float(r["time [s]"]) >= 600]
assert late and all(v > 0 for v in late), late[:5]
t_end = float(rows[-1]["time [s]"])
assert t_end == 3600, t_end
PY
    echo "realtime: flight_node commands applied on its own clock; $(grep 'realtime pacing' "$work/sim.log")"
    ;;
  flight_first | sim_first)
    if [ "$scenario" = flight_first ]; then
      start_flight "$work/flight.log"
      sleep 1.5
      kill -0 "$flight_pid" || fail "flight_node did not wait for sim_node"
      start_sim "$work/sim.log" --tmax 3600 --output "$work/run"
    else
      start_sim "$work/sim.log" --tmax 3600 --output "$work/run"
      sleep 1.5
      kill -0 "$sim_pid" || fail "sim_node did not wait for flight_node"
      grep -q "waiting for flight_node" "$work/sim.log" || fail "sim_node said nothing while waiting"
      start_flight "$work/flight.log"
    fi
    wait_exit "$sim_pid" 60 || fail "sim_node exited $?"
    wait_exit "$flight_pid" 10 || fail "flight_node exited $?"
    csv_ok "$work/run.csv"
    grep -q "ticks without flight commands" "$work/sim.log" && fail "ticks went unanswered"
    grep -q "720 ticks" "$work/sim.log" || fail "expected 720 ticks"
    echo "$scenario: run completed with every tick answered"
    ;;
  flight_killed_continue | flight_killed_stop)
    policy=${scenario#flight_killed_}
    start_flight "$work/flight1.log"
    # 10 h at 1 s ticks: long enough to kill the flight node mid-run.
    start_sim "$work/sim.log" --tmax 36000 --dt_flightalgo 1 --flight_lost_policy "$policy" \
      --flight_timeout 2 --output "$work/run" --progress 1
    sleep 2.5
    kill -0 "$sim_pid" 2>/dev/null || fail "the run ended before the kill"
    kill -9 "$flight_pid"
    if [ "$policy" = stop ]; then
      wait_exit "$sim_pid" 30
      rc=$?
      [ "$rc" -eq 3 ] || fail "sim_node exit code $rc, expected 3 (flight lost, policy stop)"
      grep -q "no commands from the flight node" "$work/sim.log" || fail "no flight-lost message"
      csv_ok "$work/run.csv"
      grep -q "flight_lost" "$work/run.events.csv" || fail "flight_lost not in the events file"
      echo "flight_killed_stop: exit 3, $(($(wc -l <"$work/run.csv") - 1)) records readable"
    else
      wait_for_line "$work/sim.log" "no commands from the flight node" 20 ||
        fail "sim_node did not notice the lost flight node"
      kill -0 "$sim_pid" || fail "sim_node stopped although the policy is continue"
      start_flight "$work/flight2.log"
      wait_for_line "$work/sim.log" "flight node answered again" 20 || fail "no resume"
      # Finish early: a stop request ends the run cleanly (outputs closed, exit 128 + SIGTERM).
      kill -TERM "$sim_pid"
      wait_exit "$sim_pid" 30
      rc=$?
      [ "$rc" -eq 143 ] || fail "sim_node exit code $rc after SIGTERM, expected 143"
      wait_exit "$flight_pid" 10
      csv_ok "$work/run.csv"
      grep -q "flight_back" "$work/run.events.csv" || fail "flight_back not in the events file"
      echo "flight_killed_continue: held the commands, resumed with a new flight node"
    fi
    ;;
  sim_killed)
    command -v ncdump >/dev/null || fail "ncdump not found (package netcdf-bin, scripts/install-deps)"
    start_flight "$work/flight_exit.log" --on-sim-lost exit
    start_sim "$work/sim1.log" --tmax 36000 --dt_flightalgo 1 --output "$work/killed" \
      --output_format both
    sleep 2.5
    kill -0 "$sim_pid" 2>/dev/null || fail "the run ended before the kill"
    kill -9 "$sim_pid"
    wait "$sim_pid" 2>/dev/null
    wait_exit "$flight_pid" 20
    rc=$?
    [ "$rc" -eq 3 ] || fail "flight_node --on-sim-lost exit: code $rc, expected 3"
    grep -q "disappeared" "$work/flight_exit.log" || fail "flight_node did not say sim_node left"
    csv_ok "$work/killed.csv"
    python3 -c "import csv,sys; r=list(csv.reader(open(sys.argv[1]))); assert r[0]==['time_s','kind','text','source']" \
      "$work/killed.events.csv" || fail "events file unreadable after the kill"
    # The netCDF file (nc_sync after every record) opens after the kill and has records.
    ncdump -h "$work/killed.nc" >"$work/ncdump.txt" 2>&1 ||
      fail "ncdump -h cannot open the killed run's netCDF file: $(head -5 "$work/ncdump.txt")"
    grep -Eq "time = UNLIMITED ; // \(([1-9][0-9]*) currently\)" "$work/ncdump.txt" ||
      fail "no records in the killed run's netCDF file: $(grep UNLIMITED "$work/ncdump.txt")"
    nc_records=$(sed -nE 's/.*time = UNLIMITED ; \/\/ \(([0-9]+) currently\).*/\1/p' "$work/ncdump.txt")
    csv_records=$(($(wc -l <"$work/killed.csv") - 1))
    echo "sim_killed: flight_node said so and exited 3; CSV $csv_records whole records," \
      "netCDF $nc_records records (ncdump -h opens it), events readable"
    ;;
  sim_killed_wait)
    # --on-sim-lost wait: survives the kill and runs the next sim_node to its end, answering its
    # first tick (the waiting flight node meets the new sim with a fresh participant; with the
    # old one the new sim's Sensors{0} was sometimes never delivered, issue 6).
    start_flight "$work/flight_wait.log" --on-sim-lost wait
    start_sim "$work/sim2.log" --tmax 36000 --dt_flightalgo 1 --output "$work/killed2"
    sleep 2.5
    kill -9 "$sim_pid"
    wait "$sim_pid" 2>/dev/null
    # The next sim_node starts once the flight node has noticed the loss (a sim that appears
    # while the loss is being detected is a different race; see the report of issue 6).
    wait_for_line "$work/flight_wait.log" "disappeared" 20 || fail "flight_node did not notice"
    sleep 0.5
    kill -0 "$flight_pid" || fail "flight_node --on-sim-lost wait exited"
    start_sim "$work/sim3.log" --tmax 600 --output "$work/after"
    wait_exit "$sim_pid" 60 || fail "second sim_node exited $?"
    wait_exit "$flight_pid" 20
    rc=$?
    # The waiting flight node ran the new sim to its end (exit 0 when the sim finished).
    [ "$rc" -eq 0 ] || fail "flight_node exit code $rc after the second sim finished"
    grep -q "ticks without flight commands" "$work/sim3.log" && fail "second sim unanswered"
    grep -q "no commands from the flight node" "$work/sim3.log" && fail "a tick went unanswered"
    echo "sim_killed_wait: flight_node waited and ran the next sim_node"
    ;;
  cut_tether)
    cat >"$work/cut.ves" <<'EOF'
t=1200 cut_tether 0
t=1300 request damping on
t=1400 reel_speed 3 5.0 10
t=1500 key x
t=1600 message "after the cut"
t=1700 request inclined_thrust on
EOF
    echo_algorithm=${6:-}
    [ -f "$echo_algorithm" ] || fail "argument 6: no request echo algorithm '$echo_algorithm'"
    # The same event script lock-step (flight_node over DDS) and free (algorithm in-process):
    # the time series must be byte-identical, so the cut and the requests reached the flight
    # node over DDS exactly as the in-process algorithm saw them.
    for run in spin echo; do
      algorithm=spin_control
      [ "$run" = echo ] && algorithm=$echo_algorithm
      start_flight "$work/flight_$run.log" --algorithm "$algorithm"
      start_sim "$work/sim_$run.log" --tmax 3600 --output "$work/cut_$run" \
        --eventfile "$work/cut.ves"
      wait_exit "$sim_pid" 60 || fail "$run: sim_node exited $?"
      wait_exit "$flight_pid" 10 || fail "$run: flight_node exited $?"
      "$sim" "${rig[@]}" --tmax 3600 --pacing free --algorithm "$algorithm" \
        --output "$work/free_$run" --eventfile "$work/cut.ves" >"$work/free_$run.log" 2>&1 ||
        fail "$run: free run failed"
      csv_ok "$work/cut_$run.csv"
      csv_ok "$work/cut_$run.events.csv"
      cmp "$work/free_$run.csv" "$work/cut_$run.csv" ||
        fail "$run: the lock-step CSV differs from the free run with the same events"
    done
    python3 - "$work/cut_spin.csv" "$work/cut_spin.events.csv" "$work/cut.ves" <<'EOF' ||
import csv, math, sys
# Column names without their units: "tip_x[0] [m]" -> "tip_x[0]", "time [s]" -> "time".
rows = [{k.split(" [")[0]: v for k, v in r.items()} for r in csv.DictReader(open(sys.argv[1]))]
events = list(csv.DictReader(open(sys.argv[2])))
script = sys.argv[3]
def ev(kind, text_part=""):
    return [e for e in events if e["kind"] == kind and text_part in e["text"]]
cut = ev("tether_cut", "tether 0")
assert len(cut) == 1 and float(cut[0]["time_s"]) == 1200.0, cut
assert cut[0]["source"] == script + ":1", cut[0]["source"]
assert len(ev("script")) == 6, ev("script")
assert [e["source"] for e in ev("script")] == [f"{script}:{i}" for i in range(1, 7)]
# The reel speed beyond reel_maxspeed (0.1 m/s) was clamped and the event says so.
assert ev("clamped", "reel_speed 3"), events
# 'x' is bound (sim_node/io/key_bindings.cpp): handled, and it sets the turning request +1.
key = [e for e in ev("key_handled") if e["text"] == "x"]
assert len(key) == 1 and float(key[0]["time_s"]) == 1500.0, events
assert key[0]["source"] == script + ":4", key[0]
assert not ev("key_unhandled"), events
req = ev("request", "turning mode +1")
assert len(req) == 1 and float(req[0]["time_s"]) == 1500.0, events
assert req[0]["source"] == script + ":4", req[0]
# Tether 0 flew off with its Remote Unit: its distance from the spacecraft grows after the cut
# while the other Remote Units stay near their radius (plus what their reels let out: tether 3).
def dist(r, w):
    return math.sqrt(sum(float(r[f"tip_{a}[{w}]"]) ** 2 for a in "xyz"))
before = [r for r in rows if float(r["time"]) == 1200.0][0]
end = rows[-1]
assert dist(end, 0) > dist(before, 0) + 500.0, (dist(before, 0), dist(end, 0))
for w in range(1, 6):
    reeled = float(end[f"reel_outlet[{w}]"]) - float(before[f"reel_outlet[{w}]"])
    assert abs(dist(end, w) - dist(before, w) - reeled) < 200.0, (w, dist(before, w), dist(end, w), reeled)
# Reel 3 reeled out at the clamped speed, never faster than 0.1 m/s.
assert max(float(r["reel_speed[3]"]) for r in rows) <= 0.1 + 1e-12
assert float(end["reel_outlet[3]"]) > float(before["reel_outlet[3]"]) + 100.0
# spin_control leaves a cut tether alone (tether0_cut(), or the root its camera lost): the
# potentiometer of tether 0 changed before the cut and never after; that of tether 1 goes on.
def pot(w, t0, t1):
    return {r[f"potentiometer[{w}]"] for r in rows if t0 <= float(r["time"]) <= t1}
assert len(pot(0, 600, 1200)) > 1, pot(0, 600, 1200)
assert len(pot(0, 1260, 3600)) == 1, pot(0, 1260, 3600)
assert len(pot(1, 1260, 3600)) > 1, pot(1, 1260, 3600)
print("cut_tether: events", len(events), "tether 0 at", round(dist(end, 0)), "m")
EOF
      fail "cut-tether checks (spin_control)"
    # request_echo_algorithm.c sets potentiometer[1] = 1 MOhm * (1 + damping + 2 inclined
    # + 4 tether0_cut + 8 (turning + 2)): what the flight node saw, record by record.
    python3 - "$work/cut_echo.csv" <<'EOF' || fail "cut-tether checks (the requests over DDS)"
import csv, sys
rows = [{k.split(" [")[0]: v for k, v in r.items()} for r in csv.DictReader(open(sys.argv[1]))]
code = {float(r["time"]): round(float(r["potentiometer[1]"]) / 1e6) - 1 for r in rows}
# time [s] -> expected code: turning 0 (16), + cut (20), + damping (21), turning +1 (29),
# + inclined thrust (31).
expected = [(600, 16), (1140, 16), (1260, 20), (1380, 21), (1440, 21), (1560, 29), (1680, 29),
            (1800, 31), (3600, 31)]
for t, c in expected:
    assert code[t] == c, (t, code[t], c)
# Each change shows in the first record after its event, never before it.
changes = [t for t in sorted(code) if t - 60 in code and code[t] != code[t - 60]]
assert changes == [1260, 1320, 1560, 1740], changes
print("cut_tether: the flight node saw tether0_cut and the requests", sorted(set(code.values())))
EOF
    ;;
  scene)
    # A viewer joining late gets, in its first Scene sample, the rig and the history; its key
    # requests become key handling (an Event answers). Real time at speed 2000, then a free run
    # with publish_scene=true; both are stopped with SIGTERM (exit 143, outputs closed).
    probe=$(dirname "$sim")/../../tests/system/scene_probe
    [ -x "$probe" ] || probe=$5
    for pacing in realtime free; do
      "$sim" "${rig[@]}" "${dds_sim[@]}" --pacing "$pacing" --speed 2000 --tmax 360000 \
        --publish_scene true --scene_rate 5 --output "$work/$pacing" >"$work/$pacing.log" 2>&1 &
      sim_pid=$!
      pids+=("$sim_pid")
      sleep 2
      kill -0 "$sim_pid" || fail "$pacing sim_node ended early"
      "$probe" --domain "$domain" --partition "$partition" --key d --timeout 15 \
        >"$work/probe_$pacing.log" 2>&1 || fail "$pacing: $(cat "$work/probe_$pacing.log")"
      cat "$work/probe_$pacing.log"
      kill -TERM "$sim_pid"
      wait_exit "$sim_pid" 20
      rc=$?
      [ "$rc" -eq 143 ] || fail "$pacing sim_node exit code $rc after SIGTERM, expected 143"
      csv_ok "$work/$pacing.csv"
      grep -q "scene_probe" "$work/$pacing.events.csv" || fail "the key is not in the events file"
    done
    ;;
  *)
    fail "unknown scenario"
    ;;
esac
exit 0
