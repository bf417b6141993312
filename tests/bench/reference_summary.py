#!/usr/bin/env python3
"""Summary of a reference-algorithm run from its time series (docs/flight_algorithms.md).

  reference_summary.py RUN.csv [--from T_S] [--target DEG]

Prints, over t >= T_S: the sail angle (mean, standard deviation, mean error against DEG if
given, min/max), the thrust angle to the wind (mean), the thrust and its part transverse to
the wind (mean [N]), the spin period (mean, min, max of the completed revolutions) and the
fraction of gun power the tethers' potentiometers dissipate (sum of potdrop * tether current
over gun voltage * gun current: the power spent on voltage control rather than on thrust).
"""
import argparse
import csv
import math
import statistics
import sys


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("csv")
    p.add_argument("--from", dest="t0", type=float, default=0.0, help="start of the window [s]")
    p.add_argument("--target", type=float, help="commanded sail angle [deg]")
    a = p.parse_args()
    try:
        f = open(a.csv, newline="")
    except OSError as e:
        sys.exit(f"reference_summary.py: {e}")
    rows = csv.reader(f)
    header = next(rows)
    col = {h.split(" ")[0]: i for i, h in enumerate(header)}
    for need in ("time", "sail_angle", "thrust_angle", "spin_period", "thrust_x", "sw_vx"):
        if need not in col:
            sys.exit(f"reference_summary.py: {a.csv}: no column '{need}' (not a string-engine run?)")
    pot = sorted(i for h, i in col.items() if h.startswith("potdrop["))
    cur = sorted(i for h, i in col.items() if h.startswith("tether_current["))
    sail, thrust_angle, thrust, transverse, period, power = [], [], [], [], [], []
    for r in rows:
        t = float(r[col["time"]])
        if t < a.t0:
            continue
        v = lambda n: float(r[col[n]])
        sail.append(v("sail_angle"))
        thrust_angle.append(v("thrust_angle"))
        F = [v("thrust_x"), v("thrust_y"), v("thrust_z")]
        w = [v("sw_vx"), v("sw_vy"), v("sw_vz")]
        wn = math.sqrt(sum(x * x for x in w))
        Fn = math.sqrt(sum(x * x for x in F))
        along = sum(x * y for x, y in zip(F, w)) / wn
        thrust.append(Fn)
        transverse.append(math.sqrt(max(0.0, Fn * Fn - along * along)))
        if v("spin_period") > 0:
            period.append(v("spin_period"))
        gun = v("gun_voltage") * v("gun_current")
        if gun > 0 and pot and cur:
            power.append(sum(float(r[i]) * float(r[j]) for i, j in zip(pot, cur)) / gun)
    if not sail:
        sys.exit(f"reference_summary.py: {a.csv}: no records at t >= {a.t0} s")
    print(f"window            {a.t0:.0f} s .. end, {len(sail)} records")
    line = (f"sail angle        mean {statistics.fmean(sail):.2f} deg, sd {statistics.pstdev(sail):.2f},"
            f" min {min(sail):.2f}, max {max(sail):.2f}")
    if a.target is not None:
        line += f", mean error {statistics.fmean(sail) - a.target:+.2f} deg"
    print(line)
    print(f"thrust angle      mean {statistics.fmean(thrust_angle):.2f} deg to the wind")
    print(f"thrust            mean {statistics.fmean(thrust):.4f} N, transverse {statistics.fmean(transverse):.4f} N")
    if period:
        print(f"spin period       mean {statistics.fmean(period):.1f} s, min {min(period):.1f}, max {max(period):.1f}")
    if power:
        print(f"potentiometers    {100 * statistics.fmean(power):.1f} % of the gun power")


if __name__ == "__main__":
    main()
