#!/usr/bin/python3
"""Sweep table of the rigid Heathcote wing over kG (written by validation/heathcote/rigid_sweep.sh).

Usage:
    /usr/bin/python3 validation/heathcote/rigid_sweep.py OUTDIR [--csv table.csv] [--png table.png]

OUTDIR holds one folder kG<kG>/ per run with rigid_wing.toml (its [motion] frequency and [flow] mach are
read back) and rigid_wing_loads.csv (src/fluid/unsteady_case.cpp: step, time, ..., C_L, C_T, C_P, ...).
Per run and per complete plunge period (steps assigned to period floor(t f - 1e-9), so a step at the end
of a period belongs to it): mean C_T, mean C_P, eta = mean C_T / mean C_P, C_T peak-to-peak, and the first
harmonic of C_L (least squares C_L = a0 + |C_L1| sin(2 pi f t + phi)) with its phase against the plunge
displacement z = z0 sin(2 pi f t + phase), phi - phase in (-180, 180] degrees (as plunge_section.md). The table row is the last period;
dCT_pct and dCL1_pct are its change from the period before, the measure of how periodic the run is.
Steps the dual-time solver reported as not converged are counted from rigid_wing_steps.csv (its converged
column), or from the warnings in log.txt where there is no steps file (empty in the CSV where neither exists).
Normalisation: C_T = -F_x / (1/2 rho U^2 c s), C_P = -integral (traction . wall velocity) / (1/2 rho U^3 c s),
with the planform c s of the 3D wing (heathcote.md: the 2D rig used c alone).
"""
import argparse
import csv
import math
import os
import re

import numpy as np


def toml_value(text, key, default=None):
    m = re.search(rf"^{key}\s*=\s*([-+0-9.eE]+)", text, re.M)
    if not m:
        if default is not None:
            return default
        raise SystemExit(f"no '{key} = <number>' line in the case file")
    return float(m.group(1))


def read_loads(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no rows")
    return {k: np.array([float(r[k]) for r in rows]) for k in ("time", "C_L", "C_T", "C_P")}


def period_stats(d, f):
    t = d["time"]
    per = np.floor(t * f - 1e-9).astype(int)
    out = []
    for p in range(per.max() + 1):
        sel = per == p
        n_per = round(1.0 / (f * (t[1] - t[0])))
        if sel.sum() < n_per:
            continue  # incomplete period
        ts, cl = t[sel], d["C_L"][sel]
        w = 2.0 * math.pi * f
        m = np.column_stack([np.ones_like(ts), np.cos(w * ts), np.sin(w * ts)])
        _, a_cos, b_sin = np.linalg.lstsq(m, cl, rcond=None)[0]
        ct, cp = d["C_T"][sel], d["C_P"][sel]
        out.append(dict(period=p + 1, CT=ct.mean(), CP=cp.mean(), eta=ct.mean() / cp.mean(),
                        CT_p2p=ct.max() - ct.min(), CL1=math.hypot(a_cos, b_sin),
                        CL1_phase_deg=math.degrees(math.atan2(a_cos, b_sin))))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--csv", help="table CSV (default OUTDIR/rigid_wing_sweep.csv)")
    ap.add_argument("--png", help="plot (default OUTDIR/rigid_wing_sweep.png)")
    a = ap.parse_args()
    runs = []
    for name in os.listdir(a.outdir):
        m = re.fullmatch(r"kG([0-9.]+)", name)
        loads = os.path.join(a.outdir, name, "rigid_wing_loads.csv")
        if not m or not os.path.isfile(loads):
            continue
        with open(os.path.join(a.outdir, name, "rigid_wing.toml")) as f:
            text = f.read()
        freq, mach = toml_value(text, "frequency"), toml_value(text, "mach")
        motion_phase = toml_value(text, "phase", 0.0)  # z = z0 sin(2 pi f t + phase)
        stats = period_stats(read_loads(loads), freq)
        for s in stats:  # the lift's phase against the plunge displacement z(t)
            s["CL1_phase_deg"] = (s["CL1_phase_deg"] - motion_phase + 180.0) % 360.0 - 180.0
        if not stats:
            print(f"{name}: no complete period yet")
            continue
        unconverged = None  # unknown without a steps history or a log
        steps = os.path.join(a.outdir, name, "rigid_wing_steps.csv")
        log = os.path.join(a.outdir, name, "log.txt")
        if os.path.isfile(steps):  # the whole history, also across restarts
            with open(steps, newline="") as f:
                unconverged = sum(1 for r in csv.DictReader(f) if float(r["converged"]) == 0.0)
        elif os.path.isfile(log):
            with open(log) as f:
                unconverged = sum(1 for line in f if "not converged after" in line)
        last, prev = stats[-1], (stats[-2] if len(stats) > 1 else None)
        row = dict(kG=float(m.group(1)), frequency=freq, mach=mach, periods=last["period"],
                   unconverged_steps=unconverged, **{k: last[k] for k in ("CT", "CP", "eta", "CT_p2p", "CL1",
                                                                          "CL1_phase_deg")})
        row["dCT_pct"] = 100.0 * (last["CT"] - prev["CT"]) / abs(prev["CT"]) if prev else float("nan")
        row["dCL1_pct"] = 100.0 * (last["CL1"] - prev["CL1"]) / prev["CL1"] if prev else float("nan")
        runs.append(row)
    if not runs:
        raise SystemExit(f"{a.outdir}: no kG<kG>/rigid_wing_loads.csv with a complete period")
    runs.sort(key=lambda r: r["kG"])
    keys = list(runs[0].keys())
    path = a.csv or os.path.join(a.outdir, "rigid_wing_sweep.csv")
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(keys)
        for r in runs:
            w.writerow([f"{r[k]:.6g}" if isinstance(r[k], float) else ("" if r[k] is None else r[k]) for k in keys])
    print("| kG | M | periods | mean C_T | mean C_P | eta | C_T p2p | abs(C_L1) | phase vs z [deg] | dC_T last [%] | "
          "dC_L1 last [%] | unconverged steps |")
    print("|" + "---|" * 12)
    for r in runs:
        print(f"| {r['kG']:g} | {r['mach']:.4f} | {r['periods']} | {r['CT']:.4f} | {r['CP']:.4f} | {r['eta']:.3f} | "
              f"{r['CT_p2p']:.3f} | {r['CL1']:.3f} | {r['CL1_phase_deg']:.2f} | {r['dCT_pct']:+.2f} | "
              f"{r['dCL1_pct']:+.2f} | {'?' if r['unconverged_steps'] is None else r['unconverged_steps']} |")
    print(f"wrote {path}")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    kg = [r["kG"] for r in runs]
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    for ax, key, label in ((axes[0], "CT", "mean $C_T$"), (axes[1], "CP", "mean $C_P$"), (axes[2], "eta", r"$\eta$")):
        ax.plot(kg, [r[key] for r in runs], "o-", label="rigid wing, coarse grid")
        ax.set_xlabel("$k_G = \\pi f c / U$")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].axhline(0.0, color="k", lw=0.5)
    axes[0].legend()
    fig.suptitle("Rigid Heathcote wing in plunge, $z_0/c$ = 0.175, Re 3e4 (last period of each run)")
    fig.tight_layout()
    png = a.png or os.path.join(a.outdir, "rigid_wing_sweep.png")
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
