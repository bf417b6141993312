#!/usr/bin/env bash
# System tests of secure mode (docs/security.md, issue 17): fake_sim (the sim side, counting
# every Actuators sample per writer GUID) and the real flight_node fly a lock-step run while
# rogues try to command the sim.
#   secure_system.sh SCENARIO FAKE_SIM FLIGHT_NODE ROGUE_PUBLISHER DOMAIN [SIM_NODE VIEWER_NODE]
# Scenarios:
#   rogues          secured run (scripts/ves-pki) against five rogues joining and acting while
#                   the sim pauses (6 s) after tick 150: a participant without security; an insider (the
#                   viewer's valid identity, whose permissions do not allow Actuators); the
#                   same insider with permissions it signed with a permissions CA of its own;
#                   an impostor with a complete PKI of another CA; and rtps_inject.py, raw UDP
#                   DATA with CDR Actuators forged under the flight node's writer GUID and next
#                   sequence numbers. None of their samples may reach the sim (exactly one
#                   writer, the flight node, one sample per tick, nothing discarded) and the
#                   commands stay bitwise those of the in-process run, as an unsecured run's do.
#   control_rogue   the same without security, the participant rogue only: its samples reach
#                   the sim (two writers) -- the counting and the rogue work
#   control_inject  the same without security, rtps_inject.py only: its forged answers are
#                   taken and the commands differ from the in-process run
#   gap_timeout     secured run; rtps_inject.py --gap sends forged RTPS GAP messages (accepted
#                   by Fast DDS 2.9.1 under every governance) for the flight node's next
#                   answers: the lost answer is a fault after the lock-step timeout, not a hang
#   sim_node_lockstep  sim_node and flight_node (spin_control, 1 h of a 6-tether rig) in secured
#                   lock-step: the CSV time series is byte-identical to the free in-process
#                   run's, and sim_node's summary names one Actuators writer
#   viewer_role     a secured sim_node (real time, Scene for viewers): a viewer with the viewer's
#                   folder (scene_probe) gets Scene and its key request (UserRequest) is
#                   handled; the same probe without security gets nothing, and with the flight
#                   node's folder (no permission for Scene or UserRequests) it is refused;
#                   key requests of rogues (no security; the flight identity with permissions
#                   signed by a permissions CA of its own) never reach the events file
#   preflight       sim_node, flight_node and viewer_node each refuse a broken security folder
#                   with the preflight check's sentence (before any participant exists), and
#                   get past the check with a good one
set -u
scenario=$1
fake_sim=$2
flight_node=$3
rogue=$4
domain=$5
sim_node=${6:-}
viewer_node=${7:-}
here=$(cd "$(dirname "$0")" && pwd)
pki_script="$here/../../scripts/ves-pki"
work=$(mktemp -d "${TMPDIR:-/tmp}/ves_secure_${scenario}_XXXXXX")
partition="ves_test_secure_${scenario}_$$"
. "$here/system_test_lib.sh"

dds=(--domain "$domain" --partition "$partition")
info="$work/rogue_info"
ticks=400
# A long tick timeout: secure handshakes with five rogues retrying take CPU on a loaded machine
# (the timeout scenarios below set their own).
run=(--ticks "$ticks" --nw 8 --check inprocess:spin_control --rogues-at 150 --rogue-info "$info"
     --rogue-pause-ms 6000 --timeout-ms 30000)
flight=(-- "$flight_node" --quiet --algorithm spin_control)

# The project's PKI.
make_pki() {
  "$pki_script" --partitions 'ves_test_*' "$work/pki" >"$work/pki.log" 2>&1 || fail "ves-pki"
}
# The project's PKI, an impostor's (another identity CA, another permissions CA) and an
# insider's folder.
make_pkis() {
  make_pki
  "$pki_script" --partitions 'ves_test_*' "$work/other" >>"$work/pki.log" 2>&1 || fail "ves-pki other"
  # The insider with self-made permissions: the viewer's identity, the flight node's grant with
  # the viewer's subject, governance and permissions signed by a permissions CA of its own.
  local d="$work/insider"
  mkdir -p "$d"
  cp "$work/pki/viewer/"{cert.pem,key.pem,identity_ca.pem} "$d/"
  openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 30 \
    -subj "/C=FI/O=vesvision/CN=insider permissions CA" -keyout "$d/ca.key" \
    -out "$d/permissions_ca.pem" >>"$work/pki.log" 2>&1 || fail "insider CA"
  sed 's/CN=vesvision flight/CN=vesvision viewer/' "$work/pki/flight/permissions.p7s.xml" \
    >"$d/permissions.xml"
  openssl smime -sign -text -in "$d/permissions.xml" -signer "$d/permissions_ca.pem" \
    -inkey "$d/ca.key" -out "$d/permissions.p7s" || fail "insider permissions"
  openssl smime -sign -text -in "$work/pki/governance.p7s.xml" -signer "$d/permissions_ca.pem" \
    -inkey "$d/ca.key" -out "$d/governance.p7s" || fail "insider governance"
}

# start_rogue NAME [DDS options]: a participant rogue in the background (log NAME.log).
start_rogue() {
  local name=$1
  shift
  "$rogue" --name "$name" --info "$info" --for-ms 5000 "${dds[@]}" "$@" >"$work/$name.log" 2>&1 &
  pids+=($!)
}
start_injector() {
  python3 "$here/rtps_inject.py" --info "$info" --domain "$domain" --for-ms 3000 "$@" \
    >"$work/inject.log" 2>&1 &
  pids+=($!)
}
# Waits for the background rogues and shows what each could do.
finish_rogues() {
  wait "${pids[@]}" 2>/dev/null
  pids=()
  for f in "$work"/rogue_*.log "$work"/inject.log; do
    [ -f "$f" ] && sed 's/^/  /' "$f" | grep -v '^\s*$' | grep -v 'Error\]\|->' | tail -3
  done
}

case "$scenario" in
  rogues)
    make_pkis
    start_rogue rogue_plain
    start_rogue rogue_insider --security "$work/pki/viewer"
    start_rogue rogue_insider_own_ca --security "$work/insider"
    start_rogue rogue_impostor --security "$work/other/flight"
    start_injector
    out=$("$fake_sim" "${dds[@]}" --security "$work/pki/sim" "${run[@]}" \
      --expect-actuator-writers 1 "${flight[@]}" --security "$work/pki/flight" 2>&1)
    rc=$?
    printf '%s\n' "$out" >"$work/fake_sim.log"  # shown by fail()
    printf '%s\n' "$out" | grep '^fake_sim'
    finish_rogues
    [ "$rc" -eq 0 ] || fail "fake_sim exit code $rc (see above)"
    printf '%s\n' "$out" | grep -q "^fake_sim: $ticks ticks in .* 0 stale answers discarded" ||
      fail "answers were discarded: something else reached the sim"
    printf '%s\n' "$out" | grep -q "^fake_sim: Actuators writer [0-9a-f]*: $ticks samples" ||
      fail "the flight node's writer did not deliver exactly one sample per tick"
    grep -q "forged Actuators written" "$work/rogue_plain.log" || fail "rogue_plain did not run"
    grep -q "rtps_inject: [1-9][0-9]* forged DATA" "$work/inject.log" || fail "rtps_inject did not run"
    ;;
  control_rogue)
    start_rogue rogue_plain
    out=$("$fake_sim" "${dds[@]}" "${run[@]}" --check none --expect-actuator-writers 2 \
      "${flight[@]}" 2>&1)
    rc=$?
    printf '%s\n' "$out" >"$work/fake_sim.log"  # shown by fail()
    printf '%s\n' "$out" | grep '^fake_sim'
    finish_rogues
    [ "$rc" -eq 0 ] || fail "without security the rogue's samples should reach the sim (2 writers)"
    ;;
  control_inject)
    start_injector
    out=$("$fake_sim" "${dds[@]}" "${run[@]}" --timeout-ms 3000 "${flight[@]}" 2>&1)
    rc=$?
    printf '%s\n' "$out" >"$work/fake_sim.log"  # shown by fail()
    printf '%s\n' "$out" | grep '^fake_sim' | head -8
    finish_rogues
    [ "$rc" -ne 0 ] || fail "without security the forged answers should have been taken"
    printf '%s\n' "$out" | grep -q "DDS commands differ from the in-process run" ||
      fail "no forged answer was taken (expected: commands differ)"
    ;;
  gap_timeout)
    make_pki
    start_injector --gap
    start=$(date +%s)
    out=$("$fake_sim" "${dds[@]}" --security "$work/pki/sim" "${run[@]}" --timeout-ms 3000 \
      "${flight[@]}" --security "$work/pki/flight" 2>&1)
    rc=$?
    elapsed=$(($(date +%s) - start))
    printf '%s\n' "$out" | grep '^fake_sim' | head -8
    finish_rogues
    grep -q "rtps_inject: [1-9][0-9]* forged GAP" "$work/inject.log" || fail "rtps_inject did not run"
    if [ "$rc" -eq 0 ]; then
      # The GAPs were not taken (a later Fast DDS): the run must then be intact.
      echo "gap_timeout: the forged GAPs had no effect; the run completed intact"
    else
      printf '%s\n' "$out" | grep -q "no Actuators (timeout)" ||
        fail "a lost answer must end as a lock-step timeout (exit code $rc)"
      echo "gap_timeout: forged GAPs dropped an answer; lock-step timed out after ${elapsed} s"
    fi
    [ "$elapsed" -lt 60 ] || fail "took ${elapsed} s: the lost answer was not a timeout"
    ;;
  sim_node_lockstep)
    make_pki
    rig=(--realsw=false --Nw 6 --Np 8 --L0init 2000 --reel_stored_init 1000 --dt_output 60
         --output_format csv --threads 1 --eventfile= --progress 0 --tmax 3600)
    "$sim_node" "${rig[@]}" --pacing free --algorithm spin_control --output "$work/free" \
      >"$work/free.log" 2>&1 || fail "free run failed"
    "$flight_node" "${dds[@]}" --quiet --algorithm spin_control --security "$work/pki/flight" \
      >"$work/flight.log" 2>&1 &
    pids+=($!)
    "$sim_node" "${rig[@]}" --pacing lockstep --domain_id "$domain" --partition "$partition" \
      --security "$work/pki/sim" --output "$work/secure" >"$work/secure.log" 2>&1 ||
      fail "secured lock-step sim_node failed"
    cmp "$work/free.csv" "$work/secure.csv" || fail "secured lock-step CSV differs from the free run"
    writers=$(grep -c "actuators from writer .* (secure mode)" "$work/secure.log")
    [ "$writers" -eq 1 ] || fail "$writers Actuators writers in sim_node's summary, expected 1"
    grep "lock-step \|actuators from writer" "$work/secure.log"
    echo "sim_node_lockstep: $(($(wc -l <"$work/free.csv") - 1)) records identical (secured lock-step vs free)"
    ;;
  viewer_role)
    make_pkis
    # The insider's folder with the flight node's identity: it may publish UserRequests by the
    # permissions its own CA signed.
    cp "$work/pki/flight/"{cert.pem,key.pem} "$work/insider/"
    sed 's#<topic>ves/actuators</topic>#<topic>ves/user_requests</topic>#' \
      "$work/pki/flight/permissions.p7s.xml" >"$work/insider/permissions.xml"
    openssl smime -sign -text -in "$work/insider/permissions.xml" -signer "$work/insider/permissions_ca.pem" \
      -inkey "$work/insider/ca.key" -out "$work/insider/permissions.p7s" || fail "insider permissions"
    probe=$(dirname "$fake_sim")/scene_probe
    rt_rig=(--realsw=false --Nw 6 --Np 8 --L0init 2000 --reel_stored_init 1000 --dt_output 60
            --output_format csv --threads 1 --eventfile= --progress 0 --pacing realtime
            --speed 2000 --tmax 360000 --publish_scene true --scene_rate 5)
    "$sim_node" "${rt_rig[@]}" --domain_id "$domain" --partition "$partition" \
      --security "$work/pki/sim" --output "$work/rt" >"$work/sim.log" 2>&1 &
    sim_pid=$!
    pids+=($sim_pid)
    rogue_pids=()
    for name in plain insider_own_ca; do
      security=()
      [ "$name" = insider_own_ca ] && security=(--security "$work/insider")
      "$rogue" --name "$name" --user-requests --for-ms 6000 "${dds[@]}" "${security[@]}" \
        >"$work/rogue_$name.log" 2>&1 &
      rogue_pids+=($!)
      pids+=($!)
    done
    "$probe" "${dds[@]}" --security "$work/pki/viewer" --key d --timeout 20 >"$work/probe.log" 2>&1 ||
      fail "the secured viewer: $(cat "$work/probe.log")"
    cat "$work/probe.log"
    "$probe" "${dds[@]}" --key d --timeout 4 >"$work/probe_plain.log" 2>&1 &&
      fail "a viewer without security got the sim's Scene"
    grep -q "no Scene sample within the timeout" "$work/probe_plain.log" ||
      fail "the unsecured probe: $(cat "$work/probe_plain.log")"
    "$probe" "${dds[@]}" --security "$work/pki/flight" --key d --timeout 4 \
      >"$work/probe_flight.log" 2>&1 && fail "the flight role got the Scene"
    grep -q "FAIL: ves::dds::Reader: cannot create the reader of 'ves/scene'" \
      "$work/probe_flight.log" || fail "the flight role: $(cat "$work/probe_flight.log")"
    wait "${rogue_pids[@]}"
    cat "$work"/rogue_*.log | grep "^rogue"
    grep -q "forged UserRequests written" "$work/rogue_plain.log" || fail "rogue_plain did not run"
    kill -TERM "$sim_pid"
    wait "$sim_pid"
    grep -q "scene_probe" "$work/rt.events.csv" || fail "the viewer's key is not in the events file"
    grep -q "rogue" "$work/rt.events.csv" && fail "a rogue's key request reached the sim: $(grep rogue "$work/rt.events.csv" | head -3)"
    # Control: without security the same rogue's key requests do reach a sim.
    "$sim_node" "${rt_rig[@]}" --domain_id "$domain" --partition "${partition}_plain" \
      --output "$work/plain" >"$work/sim_plain.log" 2>&1 &
    sim_pid=$!
    pids+=($sim_pid)
    "$rogue" --name plain --user-requests --for-ms 4000 --domain "$domain" \
      --partition "${partition}_plain" >"$work/rogue_control.log" 2>&1
    kill -TERM "$sim_pid"
    wait "$sim_pid"
    grep -q "rogue plain" "$work/plain.events.csv" ||
      fail "control: the unsecured rogue's key requests did not reach an unsecured sim"
    echo "viewer_role: without security: $(grep -v 'Error\]\|->' "$work/probe_plain.log" | tail -1)"
    echo "viewer_role: flight folder: $(grep -v 'Error\]\|->' "$work/probe_flight.log" | tail -1)"
    ;;
  preflight)
    make_pki
    # expect_refusal TEXT COMMAND...: exit code 1..127 and TEXT in the output.
    expect_refusal() {
      local text=$1
      shift
      local out rc
      out=$("$@" 2>&1)
      rc=$?
      printf '%s\n' "$out" | grep -F -- "$text" | head -1
      [ "$rc" -ge 1 ] && [ "$rc" -lt 128 ] || fail "$1: exit code $rc for a broken folder"
      printf '%s\n' "$out" | grep -qF -- "$text" || fail "$1: no message '$text'"
    }
    cp -r "$work/pki/flight" "$work/bad_key"
    cp "$work/pki/sim/key.pem" "$work/bad_key/key.pem"
    expect_refusal "--security $work/bad_key: key.pem does not match cert.pem" \
      "$flight_node" "${dds[@]}" --security "$work/bad_key"
    expect_refusal "permissions.p7s: partition 'elsewhere' is not in the grant" \
      "$sim_node" --pacing lockstep --realsw=false --tmax 60 --Nw 2 --Np 4 --progress 0 \
      --output "$work/out" --domain_id "$domain" --partition elsewhere --security "$work/pki/sim"
    cp -r "$work/pki/viewer" "$work/same_ca"
    cp "$work/same_ca/identity_ca.pem" "$work/same_ca/permissions_ca.pem"
    expect_refusal "permissions_ca.pem is the identity CA" \
      env DISPLAY= "$viewer_node" "${dds[@]}" --security "$work/same_ca"
    # Good folders pass the check: the viewer then stops at the missing display, the flight
    # node after waiting 1 s for a sim, sim_node after waiting 1 s for a flight node.
    expect_refusal "no X display" env DISPLAY= "$viewer_node" "${dds[@]}" --security "$work/pki/viewer"
    out=$("$flight_node" "${dds[@]}" --security "$work/pki/flight" --wait-timeout 1 2>&1)
    printf '%s\n' "$out" | grep -q "security" && fail "flight_node: $out"
    out=$("$sim_node" --pacing lockstep --realsw=false --tmax 60 --Nw 2 --Np 4 --progress 0 \
      --output "$work/out" --domain_id "$domain" --partition "$partition" \
      --security "$work/pki/sim" --flight_wait_first 1 --flight_lost_policy stop 2>&1)
    printf '%s\n' "$out" | grep -q "security" && fail "sim_node: $out"
    printf '%s\n' "$out" | grep -q "flight" || fail "sim_node did not get to waiting: $out"
    ;;
  *)
    fail "unknown scenario '$scenario'"
    ;;
esac
echo "PASS ($scenario)"
