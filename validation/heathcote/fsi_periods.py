#!/usr/bin/python3
"""Period-by-period statistics of a coupled Heathcote run: has it reached a periodic state?

Usage:
    /usr/bin/python3 validation/heathcote/fsi_periods.py OUTDIR/NAME_history.csv [--frequency F] \
        [--participation 1.566] [--phase 0.75] [--csv out.csv]

For every complete plunge period of the history (src/coupling/plunge_case.hpp; f from NAME_summary.csv
next to it, or --frequency): mean C_T, mean C_P (wall velocity) and C_P_root, the tip amplitude ratio and
phase lag behind the root from least-squares first-harmonic fits (the same definitions as the case's
summary, structure/harmonic_fit.hpp), the wet first-bending frequency and damping ratio of the single-mode
base-excitation model for that response (structure/base_excitation.hpp), mean sub-iterations, and the
change of each figure from the previous period. Steps are assigned to period floor(t f − phase) (a step at
the end of a period belongs to it): with --phase P the periods are the windows t/T in (P + k, P + k + 1],
e.g. --phase 0.75 for the last whole period of a run of 3.75 periods; steps before t/T = P are left out.
"""
import argparse
import cmath
import csv
import math
import os

import numpy as np


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no rows")
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def first_harmonic(t, z, omega):
    """z ≈ c + a sin(ωt + φ): (a, φ)."""
    m = np.column_stack([np.ones_like(t), np.cos(omega * t), np.sin(omega * t)])
    c, a_cos, b_sin = np.linalg.lstsq(m, z, rcond=None)[0]
    return math.hypot(a_cos, b_sin), math.atan2(a_cos, b_sin)


def wet_mode(ratio, lag_deg, participation):
    """(f_n/f, ζ) of H = 1 + Γ r²/(1 − r² + 2iζr); None where the model has no solution."""
    g = (cmath.rect(ratio, -math.radians(lag_deg)) - 1.0) / participation
    if g.real == 0.0:
        return None
    m = abs(g) ** 2 / g.real
    if not (m > 0.0 or m < -1.0):
        return None
    r2 = m / (1.0 + m)
    r = math.sqrt(r2)
    zeta = -g.imag * (1.0 - r2) / (2.0 * r * g.real)
    return (1.0 / r, zeta) if zeta >= 0.0 else None


COLUMNS = ["period", "end_t_over_T", "steps", "mean_C_T", "mean_C_P", "mean_C_P_root", "tip_amplitude_ratio",
           "tip_phase_lag_deg", "wet_frequency_hz", "wet_damping_ratio", "mean_subiterations"]


def period_table(h, f, phase=0.0, participation=1.566):
    """Rows (lists in COLUMNS order) of the complete windows t/T in (phase + k, phase + k + 1] of history h."""
    omega = 2.0 * math.pi * f
    t = h["time"]
    period = np.floor((t * f - phase) * (1.0 - 1e-9) - 1e-9).astype(int)
    table = []
    if period.max() < 0:
        return table
    full = max(int(np.round(sel.sum())) for sel in (period == p for p in range(period.max() + 1)))
    for p in range(period.max() + 1):
        sel = period == p
        n = int(sel.sum())
        if n < 3 or n < 0.99 * full:  # an incomplete last period
            continue
        ar, pr = first_harmonic(t[sel], h["root_z"][sel], omega)
        at, pt = first_harmonic(t[sel], h["tip_z"][sel], omega)
        lag = (math.degrees(pr - pt) + 180.0) % 360.0 - 180.0
        wet = wet_mode(at / ar, lag, participation)
        table.append([p + 1, p + 1 + phase, n, h["C_T"][sel].mean(), h["C_P"][sel].mean(), h["C_P_root"][sel].mean(),
                      at / ar, lag, f * wet[0] if wet else float("nan"), wet[1] if wet else float("nan"),
                      h["subiterations"][sel].mean()])
    return table


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("history")
    ap.add_argument("--frequency", type=float)
    ap.add_argument("--participation", type=float, default=1.566)
    ap.add_argument("--phase", type=float, default=0.0, help="periods start at t/T = phase + k (0 <= phase < 1)")
    ap.add_argument("--csv", help="also write the table as CSV")
    a = ap.parse_args()
    if not 0.0 <= a.phase < 1.0:
        raise SystemExit(f"--phase {a.phase}: must be in [0, 1)")
    h = read(a.history)
    f = a.frequency
    if not f:
        summary = a.history[: -len("_history.csv")] + "_summary.csv"
        if not os.path.exists(summary):
            raise SystemExit(f"no {summary}: give --frequency")
        f = float(read(summary)["frequency_hz"][0])
    table = period_table(h, f, a.phase, a.participation)
    cols = COLUMNS
    print(" ".join(f"{c:>18s}" for c in cols))
    for i, row in enumerate(table):
        print(" ".join(f"{v:18.5g}" for v in row))
        if i > 0:
            prev = table[i - 1]
            print(" ".join(f"{'':>18s}" if j < 3 else f"{row[j] - prev[j]:+18.3g}" for j in range(len(row))))
    if a.csv:
        with open(a.csv, "w", newline="") as out:
            w = csv.writer(out)
            w.writerow(cols)
            w.writerows(table)


if __name__ == "__main__":
    main()
