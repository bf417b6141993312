#!/usr/bin/env bash
# scripts/plot on a short run (2 simulated hours, spin_control, requests and a tether cut from an
# event script): six PNG files that are valid PNGs (signature, IHDR of the requested size, the
# image data inflates to more than one colour) and not trivial; the mode changes are counted;
# the sail angle against tilted rings of known angle;
# --help works; a missing run, a run without its events file and a run with no records are
# clear errors naming the file.
#   plot_system.sh PLOT_SCRIPT SIM_NODE
set -u
scenario=plot
plot=$1
sim=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/ves_plot_XXXXXX")
. "$(cd "$(dirname "$0")" && pwd)/../system/system_test_lib.sh"

mkdir -p "$work/run" "$work/bad"
printf 't=600 request damping on\nt=1800 request turning +1\nt=3600 cut_tether 0\n' \
  >"$work/modes.ves"
"$sim" --realsw=false --Nw 6 --Np 8 --L0init 2000 --reel_stored_init 1000 --dt_output 60 \
  --output_format csv --threads 1 --progress 0 --tmax 7200 --pacing free --algorithm spin_control \
  --eventfile "$work/modes.ves" --output "$work/run/flight" >"$work/sim.log" 2>&1 ||
  fail "the run failed"

"$plot" --help | grep -q "usage: scripts/plot" || fail "--help"
"$plot" "$work/run" --size 800,500 >"$work/plot.log" 2>&1 || fail "plot of the run folder failed"
grep -q "3 mode changes marked" "$work/plot.log" ||
  fail "not 3 mode changes: $(cat "$work/plot.log")"
python3 - "$work/run/flight_plots" <<'PY' || fail "bad PNG output"
import os, struct, sys, zlib
names = ["sail_angle", "spin_period", "thrust", "tensions", "gun_voltage", "potdrops"]
for n in names:
    path = os.path.join(sys.argv[1], n + ".png")
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG signature"
    assert len(data) > 10000, f"{path}: only {len(data)} bytes"
    pos, idat, size = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            size = struct.unpack(">II", body[:8])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    assert size == (800, 500), f"{path}: size {size}, expected (800, 500)"
    pixels = zlib.decompress(idat)
    assert len(set(pixels)) > 8, f"{path}: {len(set(pixels))} distinct byte values: an empty image"
print("PNG files valid:", ", ".join(names))
PY

# The sail angle's definition: six Remote Units on a circle whose plane is tilted by 30 deg
# about y (wind along +x) give 30 deg; 0 for a Sun-facing sail, 90 edge-on; a cut tether's
# Remote Unit is left out (five remain, still 30 deg).
python3 - "$plot" <<'PY' || fail "sail angle"
import importlib.machinery, importlib.util, math, sys
loader = importlib.machinery.SourceFileLoader("plot", sys.argv[1])
spec = importlib.util.spec_from_loader("plot", loader)
plot = importlib.util.module_from_spec(spec)
loader.exec_module(plot)
def ring(tilt_deg, n=6):
    c, s = math.cos(math.radians(tilt_deg)), math.sin(math.radians(tilt_deg))
    # circle in the y-z plane, turned about y by tilt: (0, y, z) -> (z s, y, z c)
    return [(1e4 * math.sin(a) * s, 1e4 * math.cos(a), 1e4 * math.sin(a) * c)
            for a in (2 * math.pi * w / n for w in range(n))]
wind = (400e3, 0.0, 0.0)
for tilt in (0.0, 30.0, 45.0, 90.0):
    got = plot.sail_angle_deg(ring(tilt), wind)
    assert abs(got - tilt) < 1e-9, f"tilt {tilt}: sail angle {got}"
assert abs(plot.sail_angle_deg(ring(30.0)[1:], wind) - 30.0) < 1e-9
assert math.isnan(plot.sail_angle_deg(ring(30.0)[:2], wind))
assert abs(plot.angle_deg((1, 1, 0), (1, 0, 0)) - 45.0) < 1e-12
print("sail angle: 0, 30, 45, 90 deg tilts recovered")
PY

# Errors: exit code 1, a message naming what is wrong.
expect_error() {  # expect_error PATTERN ARGS...
  local pattern=$1 out code
  shift
  out=$("$plot" "$@" 2>&1)
  code=$?
  [ "$code" -eq 1 ] || fail "plot $*: exit code $code, expected 1 ($out)"
  printf '%s\n' "$out" | grep -qF -- "$pattern" || fail "plot $*: no '$pattern' in: $out"
}
expect_error "$work/none.csv: no such time series" "$work/none"
expect_error "$work/bad: no time series (*.csv) in this folder" "$work/bad"
cp "$work/run/flight.csv" "$work/bad/lonely.csv"
expect_error "$work/bad/lonely.events.csv: the run's events file is missing" "$work/bad"
head -1 "$work/run/flight.csv" >"$work/bad/lonely.csv"
cp "$work/run/flight.events.csv" "$work/bad/lonely.events.csv"
expect_error "a header but no records" "$work/bad/lonely"
echo "plot: 6 valid PNG files of a 2 h run; errors name the missing or incomplete file"
