#!/usr/bin/python3
"""Plot chordwise surface pressure of a Heathcote run (the seed's Figs 6-7 and 12-13).

Usage:
    /usr/bin/python3 validation/heathcote/plot_cp.py [--label NAME] OUTDIR/NAME_cp_000120.csv ... \
        [--label OTHER OTHERDIR/OTHER_cp_000120.csv ...] [--chord 0.1] [-o cp.png]

Each file (fluid/surface_pressure.hpp, written by fsi_plunge and fluid_unsteady with every flow
output: in fsi_plunge at the quarters t/T = 0, 0.25, 0.5, 0.75 of the last period) has one row per
wall face at each span station: station, y_station, x, y, z, patch, C_p. The panels are a grid of
span stations (rows) by files (columns, in the order given, e.g. the four quarter periods); in each
panel -C_p against x/c, one line per surface patch (upper/lower). Several runs (e.g. the two wings)
are overlaid when their file lists are given after --label options of equal length.
"""
import argparse
import csv
import os
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    """{station: (y_station, {patch: [(x, C_p), ...]})} of one file."""
    out = {}
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no rows")
    for r in rows:
        s = int(float(r["station"]))
        y, patches = out.setdefault(s, (float(r["y_station"]), defaultdict(list)))
        patches[int(float(r["patch"]))].append((float(r["x"]), float(r["C_p"])))
    return out


def groups(argv_files, labels):
    """Split the file list into one group per --label (all in one group without labels)."""
    if not labels:
        return [("", argv_files)]
    if len(argv_files) % len(labels):
        raise SystemExit(f"{len(argv_files)} files do not split evenly over {len(labels)} labels")
    n = len(argv_files) // len(labels)
    return [(lab, argv_files[i * n : (i + 1) * n]) for i, lab in enumerate(labels)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="+")
    ap.add_argument("--label", action="append", default=[], help="name of the next group of files")
    ap.add_argument("--chord", type=float, default=0.1, help="chord in the files' length unit (default 0.1)")
    ap.add_argument("--span", type=float, default=0.3, help="semi-span for the y/s titles (default 0.3)")
    ap.add_argument("-o", "--output", default="cp.png")
    a = ap.parse_args()
    runs = [(lab, [read(p) for p in files], files) for lab, files in groups(a.files, a.label)]
    columns = len(runs[0][1])
    stations = sorted(runs[0][1][0].keys())
    fig, ax = plt.subplots(len(stations), columns, figsize=(3.2 * columns, 2.4 * len(stations)), squeeze=False,
                           sharex=True)
    styles = ["-", "--", ":", "-."]
    for g, (lab, data, files) in enumerate(runs):
        for col, d in enumerate(data):
            for row, s in enumerate(stations):
                if s not in d:
                    continue
                y, patches = d[s]
                for k, (patch, pts) in enumerate(sorted(patches.items())):
                    pts.sort()
                    ax[row][col].plot([p[0] / a.chord for p in pts], [-p[1] for p in pts],
                                      styles[g % len(styles)], color=f"C{k}", lw=1.0,
                                      label=f"{lab} patch {patch}".strip() if row == 0 and col == 0 else None)
                ax[row][col].set_title(f"{os.path.basename(files[col])}, y/s = {y / a.span:.2f}", fontsize=7)
    for row in range(len(stations)):
        ax[row][0].set_ylabel("-C_p")
        for col in range(columns):
            ax[row][col].grid(True, lw=0.3)
    for col in range(columns):
        ax[-1][col].set_xlabel("x / c")
    ax[0][0].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)
    print(f"wrote {a.output}")


if __name__ == "__main__":
    main()
