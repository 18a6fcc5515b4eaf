#!/usr/bin/python3
"""Shedding statistics of a fluid_unsteady loads CSV (C_D, C_L per step).

Over the last `periods` full lift periods: Strouhal number St = f D / U from the mean
interval between upward zero crossings of C_L - mean(C_L) (linear interpolation), mean
C_D over exactly those periods, C_L amplitude (max - min)/2 and the period-to-period
change of mean C_D. Time is in D/U_inf units (grid length D = 1, |u_inf| = 1), so
St = 1 / period. Same definitions as validation/fluid/test_cylinder_re100.cpp.

usage: shedding_stats.py LOADS_CSV [periods]
"""
import csv
import sys


def stats(path, periods):
    t, cd, cl = [], [], []
    with open(path) as f:
        for row in csv.DictReader(f):
            t.append(float(row["time"]))
            cd.append(float(row["C_D"]))
            cl.append(float(row["C_L"]))
    n = len(t)
    half = n // 2  # mean of C_L over the second half, to centre the crossings
    mean_cl = sum(cl[half:]) / (n - half)
    ups = []
    for i in range(1, n):
        a, b = cl[i - 1] - mean_cl, cl[i] - mean_cl
        if a < 0.0 <= b:
            ups.append(t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a))
    if len(ups) < periods + 1:
        return None
    window = ups[-(periods + 1):]
    period = (window[-1] - window[0]) / periods
    sel = [i for i in range(n) if window[0] <= t[i] < window[-1]]
    mean_cd = sum(cd[i] for i in sel) / len(sel)
    amp = (max(cl[i] for i in sel) - min(cl[i] for i in sel)) / 2
    per_period = []
    for k in range(periods):
        s = [cd[i] for i in range(n) if window[k] <= t[i] < window[k + 1]]
        per_period.append(sum(s) / len(s))
    return {"St": 1.0 / period, "mean_CD": mean_cd, "CL_amplitude": amp,
            "CD_change": abs(per_period[-1] - per_period[-2]) if periods > 1 else 0.0,
            "t_end": t[-1], "crossings": len(ups)}


if __name__ == "__main__":
    p = int(sys.argv[2]) if len(sys.argv) > 2 else 4
    r = stats(sys.argv[1], p)
    print(r if r else "fewer than %d lift periods: no shedding statistics" % p)
