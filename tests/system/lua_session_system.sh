#!/usr/bin/env bash
# System tests of bodies-engine Lua models under sim_node's pacing (sim_node/app/lua_session.hpp)
#   lua_session_system.sh SCENARIO SIM_NODE LUA_SCENE_PROBE DOMAIN
# Scenarios:
#   scene_keys   realtime run of tests/system/lua_keys_model.lua; a late-joining probe checks the
#                Scene (bodies, window title, rcamera), sends keys: 'x' is used by the script's
#                vesKeypressHandler (key_handled; the info string shows it and the key table's
#                default "turning +x" is NOT applied), 'd' by the key table's default (damping,
#                key_handled, logged as recorded), '+' (a viewer key) and 'z' (unbound) are
#                key_unhandled; SIGTERM then ends the run with status 143
#   realtime     --pacing realtime --speed 40 --tmax 20 takes at least 0.5 s wall and reports
#                its lateness; its final state dump is byte-identical to the free run's
#                (pacing never changes the physics)
#   free_scene   --pacing free --publish_scene true: Scene and key answers also without pacing
#   lockstep     --pacing lockstep is a usage error (exit 2) naming the reason
# Each scenario uses its own domain id and a partition made of the scenario and this pid.
set -u
scenario=$1
sim=$2
probe=$3
domain=$4
here=$(cd "$(dirname "$0")" && pwd)
model="$here/lua_keys_model.lua"
work=$(mktemp -d "${TMPDIR:-/tmp}/ves_lua_${scenario}_XXXXXX")
partition="ves_lua_${scenario}_$$"
. "$(cd "$(dirname "$0")" && pwd)/system_test_lib.sh"
dds=(--domain_id "$domain" --partition "$partition")
cd "$work" || exit 1

case "$scenario" in
  scene_keys)
    "$sim" --model "$model" --tmax 600 --pacing realtime --speed 5 "${dds[@]}" \
      >sim.log 2>sim_err.log &
    simpid=$!
    pids+=("$simpid")
    sleep 1  # the probe joins late
    "$probe" --domain "$domain" --partition "$partition" --title "Lua keys test model" \
      --bodies 2 --rcamera 250 --key x=handled --key d=handled --key +=unhandled \
      --key z=unhandled --info-contains "key x pressed 1 times" --timeout 30 >probe.log 2>&1 ||
      fail "lua_scene_probe failed"
    cat probe.log
    kill -TERM "$simpid"
    wait "$simpid"
    rc=$?
    [ "$rc" = 143 ] || fail "sim_node exit status $rc after SIGTERM, expected 143"
    grep -q "toggle the potential damping mode request" sim_err.log ||
      fail "the default meaning of 'd' was not applied"
    if grep -q "turning" sim_err.log; then
      fail "the default meaning of 'x' was applied although vesKeypressHandler used it"
    fi
    grep -q "keys from viewers 4 (handled 2)" sim.log || fail "summary of the keys is wrong"
    ;;
  realtime)
    start=$(date +%s.%N)
    "$sim" --model "$model" --tmax 20 --pacing realtime --speed 40 --publish_scene false \
      --dump paced.nc "${dds[@]}" >sim.log 2>sim_err.log || fail "realtime run failed"
    end=$(date +%s.%N)
    cat sim.log
    awk -v a="$start" -v b="$end" 'BEGIN { exit !(b - a >= 0.5) }' ||
      fail "20 s at speed 40 took less than 0.5 s wall"
    grep -q "realtime pacing: lateness median" sim.log || fail "no pacing summary"
    "$sim" --model "$model" --tmax 20 --dump free.nc >free.log 2>&1 || fail "free run failed"
    cmp paced.nc free.nc || fail "the realtime and free runs' final states differ"
    ;;
  free_scene)
    "$sim" --model "$model" --tmax 1e9 --pacing free --publish_scene true "${dds[@]}" \
      >sim.log 2>sim_err.log &
    simpid=$!
    pids+=("$simpid")
    "$probe" --domain "$domain" --partition "$partition" --title "Lua keys test model" \
      --bodies 2 --key x=handled --info-contains "key x pressed 1 times" --timeout 30 \
      >probe.log 2>&1 || fail "lua_scene_probe failed"
    cat probe.log
    kill -INT "$simpid"
    wait "$simpid"
    rc=$?
    [ "$rc" = 130 ] || fail "sim_node exit status $rc after SIGINT, expected 130"
    ;;
  lockstep)
    "$sim" --model "$model" --tmax 1 --pacing lockstep "${dds[@]}" >sim.log 2>&1
    rc=$?
    [ "$rc" = 2 ] || fail "exit status $rc for --pacing lockstep, expected 2"
    grep -q "no flight interface" sim.log || fail "the message does not give the reason"
    cat sim.log
    ;;
  *)
    fail "unknown scenario"
    ;;
esac
echo "PASS ($scenario)"
