#!/usr/bin/env bash
# The flight SDK (docs/flight_api.md, "Build your own algorithm"): `cmake --install` into a
# temporary prefix, then algorithms built out of tree against the installed SDK only, twice:
# plain cc with `pkg-config --cflags --libs vesflight`, and CMake with find_package(vesflight)
# (the installed template's CMakeLists.txt). Flown:
#   - spin_control.c built out of tree, in-process in sim_node (--algorithm libspin.so): the
#     time series equals the built-in spin_control's byte for byte, for both builds;
#   - the same library in the installed flight_node, lock-step over DDS: equal again;
#   - the installed template algorithm (both builds): loads, runs and sets the gun;
#   - the installed flight_node's errors for a missing library.
#   sdk_install_system.sh BUILD_DIR SIM_NODE SOURCE_DIR DOMAIN
set -u
scenario=sdk
build=$1
sim=$2
src=$3
domain=$4
work=$(mktemp -d "${TMPDIR:-/tmp}/ves_sdk_XXXXXX")
. "$src/tests/system/system_test_lib.sh"
prefix="$work/prefix"

cmake --install "$build" --prefix "$prefix" >"$work/install.log" 2>&1 ||
  fail "cmake --install failed"
for f in bin/flight_node include/vesflight.h share/vesflight/template_algorithm/CMakeLists.txt; do
  [ -e "$prefix/$f" ] || fail "the install has no $f"
done
pcdir=$(dirname "$(find "$prefix" -name vesflight.pc | head -1)")
[ -f "$pcdir/vesflight.pc" ] || fail "the install has no vesflight.pc"
cfg=$(find "$prefix" -name vesflightConfig.cmake | head -1)
[ -f "$cfg" ] || fail "the install has no vesflightConfig.cmake"

# The algorithm sources the user has: copies outside the source tree.
mkdir -p "$work/user/spin" || fail "mkdir"
cp "$src/flight_node/algorithms/spin_control.c" "$work/user/spin/" || fail "copy spin_control.c"
cp -r "$prefix/share/vesflight/template_algorithm" "$work/user/template" || fail "copy template"

# 1. plain cc + pkg-config (only the installed prefix: PKG_CONFIG_PATH, no source tree path).
export PKG_CONFIG_PATH="$pcdir"
flags=$(pkg-config --cflags --libs vesflight) || fail "pkg-config --cflags --libs vesflight failed"
case "$flags" in *"$src"*) fail "pkg-config flags point into the source tree: $flags" ;; esac
cc -shared -fPIC -Wall -Wextra -Werror "$work/user/spin/spin_control.c" $flags \
  -o "$work/libspin_pc.so" >"$work/cc.log" 2>&1 || fail "cc with pkg-config failed"
cc -shared -fPIC -Wall -Wextra -Werror "$work/user/template/template_algorithm.c" $flags \
  -o "$work/libtemplate_pc.so" >"$work/cc_template.log" 2>&1 || fail "cc of the template failed"

# 2. CMake + find_package: the installed template project, and spin_control in the same way.
cmake -S "$work/user/template" -B "$work/user/template/build" -DCMAKE_PREFIX_PATH="$prefix" \
  >"$work/cmake_template.log" 2>&1 || fail "configuring the template against the SDK failed"
cmake --build "$work/user/template/build" >>"$work/cmake_template.log" 2>&1 ||
  fail "building the template failed"
sed 's/template_algorithm/spin_control/g' "$work/user/template/CMakeLists.txt" \
  >"$work/user/spin/CMakeLists.txt"
cmake -S "$work/user/spin" -B "$work/user/spin/build" -DCMAKE_PREFIX_PATH="$prefix" \
  >"$work/cmake_spin.log" 2>&1 || fail "configuring spin_control against the SDK failed"
cmake --build "$work/user/spin/build" >>"$work/cmake_spin.log" 2>&1 ||
  fail "building spin_control failed"
lib_cmake="$work/user/spin/build/libspin_control.so"
[ -f "$lib_cmake" ] || fail "no $lib_cmake"

# Fly: the built-in spin_control in-process is the reference.
rig=(--realsw=false --Nw 6 --Np 8 --L0init 2000 --reel_stored_init 1000 --dt_output 60
     --output_format csv --threads 1 --eventfile= --progress 0 --tmax 3600)
"$sim" "${rig[@]}" --pacing free --algorithm spin_control --output "$work/builtin" \
  >"$work/builtin.log" 2>&1 || fail "built-in run failed"
for lib in "$work/libspin_pc.so" "$lib_cmake"; do
  "$sim" "${rig[@]}" --pacing free --algorithm "$lib" --output "$work/user_run" \
    >"$work/user_run.log" 2>&1 || fail "in-process run with $lib failed"
  cmp "$work/builtin.csv" "$work/user_run.csv" || fail "$lib in-process differs from the built-in"
done
"$sim" "${rig[@]}" --pacing free --output "$work/none" >"$work/none.log" 2>&1
cmp -s "$work/none.csv" "$work/builtin.csv" && fail "spin_control had no effect on the run"

# The installed flight_node flies the CMake-built library in lock-step.
partition="ves_sdk_$$"
"$prefix/bin/flight_node" --quiet --domain "$domain" --partition "$partition" \
  --algorithm "$lib_cmake" >"$work/flight.log" 2>&1 &
flight_pid=$!
pids+=("$flight_pid")
timeout 90 "$sim" "${rig[@]}" --pacing lockstep --domain_id "$domain" --partition "$partition" \
  --output "$work/lockstep" >"$work/lockstep.log" 2>&1 || fail "lock-step sim_node exited $?"
wait "$flight_pid" || fail "the installed flight_node exited $?"
cmp "$work/builtin.csv" "$work/lockstep.csv" ||
  fail "lock-step with the installed flight_node differs"

# The template (both builds) runs and sets the gun to the most the hardware allows: 40 kV
# (gun_maxvoltage) and 0.01 A (gun_maxpower 400 W / 40 kV).
for lib in "$work/libtemplate_pc.so" "$work/user/template/build/libtemplate_algorithm.so"; do
  "$sim" "${rig[@]}" --pacing free --algorithm "$lib" --output "$work/template" \
    >"$work/template.log" 2>&1 || fail "template run ($lib) failed"
  python3 - "$work/template.csv" <<'PY' || fail "the template ($lib) did not set the gun"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
last = rows[-1]
assert float(last["gun_voltage [V]"]) == 40000, last["gun_voltage [V]"]
assert float(last["gun_current [A]"]) == 0.01, last["gun_current [A]"]
PY
done

# A missing library: a clear error naming it, exit code 1, no crash.
"$prefix/bin/flight_node" --algorithm "$work/libmissing.so" >"$work/missing.log" 2>&1
code=$?
[ "$code" -eq 1 ] || fail "missing library: exit code $code, expected 1"
grep -q "'$work/libmissing.so' does not exist" "$work/missing.log" ||
  fail "the error does not name the missing library: $(cat "$work/missing.log")"
echo "sdk: installed SDK builds spin_control (pkg-config, CMake) bitwise equal to the built-in," \
  "in-process and lock-step; the template runs"
