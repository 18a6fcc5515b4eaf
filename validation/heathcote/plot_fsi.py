#!/usr/bin/python3
"""Plot the history of a coupled Heathcote run (fsi_plunge).

Usage:
    /usr/bin/python3 validation/heathcote/plot_fsi.py OUTDIR/NAME_history.csv [more ...] [-o fsi.png]

Each history (src/coupling/plunge_case.hpp) has, per coupled step, the columns time,
root_z, tip_z (m), C_T, C_L, C_P, C_P_root and subiterations. Four panels against t/T
(f from NAME_summary.csv next to the history, or --frequency): root and tip z / z0, C_T, C_L, and
the sub-iterations per step. One line per file (several wings or grids side by side).
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no rows")
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def frequency_of(history):
    """f [Hz] from the summary the same run wrote (NAME_history.csv or NAME_kG<i>_history.csv)."""
    base = history[: -len("_history.csv")]
    stem, _, tag = base.rpartition("_kG")
    index = 0
    if stem and tag.isdigit():
        base, index = stem, int(tag) - 1
    summary = base + "_summary.csv"
    if not os.path.exists(summary):
        raise SystemExit(f"{history}: no {summary} to take the frequency from; give --frequency")
    return read(summary)["frequency_hz"][index]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("histories", nargs="+")
    ap.add_argument("--frequency", type=float, help="plunge frequency f [Hz] (default: from NAME_summary.csv)")
    ap.add_argument("-o", "--output", default="fsi_history.png")
    a = ap.parse_args()
    fig, ax = plt.subplots(4, 1, figsize=(8, 11), sharex=True)
    for path in a.histories:
        h = read(path)
        f = a.frequency if a.frequency else frequency_of(path)
        z0 = max(abs(z) for z in h["root_z"]) or 1.0
        t = [x * f for x in h["time"]]
        label = os.path.basename(path).replace("_history.csv", "")
        ax[0].plot(t, [z / z0 for z in h["root_z"]], "k--", lw=0.8)
        ax[0].plot(t, [z / z0 for z in h["tip_z"]], label=f"{label} tip")
        ax[1].plot(t, h["C_T"], label=label)
        ax[2].plot(t, h["C_L"], label=label)
        ax[3].plot(t, h["subiterations"], "o-", ms=3, label=label)
    ax[0].set_ylabel("z / z0 (root dashed)")
    ax[1].set_ylabel("C_T = -F_x / (q c s)")
    ax[2].set_ylabel("C_L = F_z / (q c s)")
    ax[3].set_ylabel("sub-iterations")
    ax[3].set_xlabel("t / T")
    for x in ax:
        x.grid(True, lw=0.3)
    ax[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.output, dpi=120)
    print(f"wrote {a.output}")


if __name__ == "__main__":
    main()
