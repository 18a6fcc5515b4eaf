#!/usr/bin/python3
"""Plot a dry kG sweep of the Heathcote plates (fsi-independent).

Usage:
    python3 validation/heathcote/plot_sweep.py OUTDIR/NAME_sweep.csv [more sweeps ...] [-o sweep.png]

Each sweep CSV (written by a shell_dynamic case with motion.kG_list) has the columns
kG, frequency_hz, root_amplitude_m, tip_amplitude_ratio, tip_phase_lag_deg.
Definitions (src/structure/dynamic_case.hpp): first-harmonic least-squares fit
z = C + a sin(wt + phi) over the last `response.periods` periods; amplitude ratio
a_tip / a_root; phase lag phi_root - phi_tip in degrees (positive: the tip lags).
Also plots, for each sweep, the tip history of every run next to it
(NAME_kG<i>_history.csv: time, root_uz, tip_uz) as tip/z0 against t/T.
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweeps", nargs="+")
    ap.add_argument("-o", "--output", default=None, help="PNG (default: next to the first sweep)")
    args = ap.parse_args()
    fig, (ax1, ax2, ax3) = plt.subplots(1, 3, figsize=(15, 4.2))
    for path in args.sweeps:
        d = read(path)
        label = os.path.basename(path).replace("_sweep.csv", "")
        ax1.plot(d["kG"], d["tip_amplitude_ratio"], "o-", label=label)
        ax2.plot(d["kG"], d["tip_phase_lag_deg"], "o-", label=label)
        base = path[: -len("_sweep.csv")]
        for i, (kg, f) in enumerate(zip(d["kG"], d["frequency_hz"]), start=1):
            hist = base + f"_kG{i}_history.csv"
            if not os.path.exists(hist):
                continue
            h = read(hist)
            z0 = d["root_amplitude_m"][i - 1]
            ax3.plot([t * f for t in h["time"]], [z / z0 for z in h["tip_uz"]], lw=0.8,
                     label=f"{label} kG={kg:g}")
    ax1.set_xlabel("kG = pi f c / U")
    ax1.set_ylabel("tip amplitude / root amplitude")
    ax2.set_xlabel("kG")
    ax2.set_ylabel("tip phase lag behind root [deg]")
    ax3.set_xlabel("t / T")
    ax3.set_ylabel("z_tip / z0")
    for a in (ax1, ax2):
        a.grid(True)
        a.legend()
    ax3.legend(fontsize=6, ncol=2)
    ax3.grid(True)
    fig.suptitle("Heathcote plates, dry plunge (in vacuo), first harmonic over the last periods")
    fig.tight_layout()
    out = args.output or args.sweeps[0].replace("_sweep.csv", "_sweep.png")
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
