#!/usr/bin/python3
"""Sweep table of the coupled Heathcote wings over kG (runs written by validation/heathcote/fsi_sweep.sh).

Usage:
    /usr/bin/python3 validation/heathcote/fsi_sweep.py OUTDIR [--csv table.csv] [--png table.png]
        [--rigid validation/heathcote/results/rigid_wing_sweep.csv] [--trends]

OUTDIR holds <wing>/kG<kG>/ folders (wing flexible or highly_flexible) with <wing>_fsi.toml (its [flow] mach
and [time] periods are read back), <wing>_fsi_history.csv and <wing>_fsi_summary.csv (frequency_hz) from
src/coupling/plunge_case.cpp. Per run the windows are those of fsi_periods.py with the phase set so that the
last window ends at the run's end (periods 2.75: windows t/T 0.75-1.75 and 1.75-2.75). The table row is the
last window: mean C_T, mean C_P, eta = C_T/C_P, tip amplitude ratio and lag behind the root (first-harmonic
fits), the single-mode wet first-bending estimate, mean sub-iterations, the steps whose coupling or fluid solve
did not converge, and dCT_pct / dtip_pct / dlag_deg, the change from the window before (how periodic the point
is; empty where the run has one window); startup_damping_end_t_over_T, where the case's start-up damping ends
(0: none; a warning when it lasts into the last window). decay_periods = ln(100) f / (2 pi zeta f1): the forcing periods over
which the wet mode's free response (the start-up transient of a run from rest) falls to 1 % of its size, from
that single-mode estimate (f the forcing frequency; empty where zeta or f1 is not positive): how many periods
a point needs before its window is periodic.

Section loads (where the run folder has <wing>_fsi_span_loads.csv of span_loads.py: the section normal force
c_n(y/s) at the last period's quarters t/T = 0, 0.25, 0.5, 0.75): reversal_y_over_s is the mean, over the
quarters where c_n changes sign along the span, of the position of the sign change nearest the root (the seed's
"reverse region of the pressure", Figs 12-13), reversal_quarters the number of such quarters (0: one sign
along the whole span at every quarter). All runs' c_n are written to --span-csv and plotted to --span-png.

Tip lag: fsi_periods.py wraps it into (-180, 180]; along a wing's sweep it is unwrapped in increasing kG, each
value moved by a multiple of 360 deg to lie within 180 deg of the previous kG's, starting from the wrapped
value at the lowest kG. This assumes the lag changes by less than 180 deg between neighbouring kG of the list.

--trends prints the seed's observations (heathcote.md section 4: Cho et al. 2019, section 4) that the table can
decide, each with its criterion, the figures and "reproduced" or "not reproduced". Criteria are stated where
they are printed; a trend whose kG points are missing is "undecided".
"""
import argparse
import csv
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fsi_periods  # noqa: E402
import span_loads  # noqa: E402

WINGS = ("flexible", "highly_flexible")
COLUMNS = ["wing", "kG", "mach", "window_end_t_over_T", "steps", "mean_C_T", "mean_C_P", "efficiency",
           "tip_amplitude_ratio", "tip_phase_lag_deg", "wet_frequency_hz", "wet_damping_ratio", "decay_periods",
           "mean_subiterations",
           "unconverged_coupling_steps", "unconverged_fluid_steps", "dCT_pct", "dtip_pct", "dlag_deg",
           "reversal_y_over_s", "reversal_quarters", "startup_damping_end_t_over_T"]
SPAN_COLUMNS = ["wing", "kG", "t_over_T", "y_over_s", "c_n"]


def toml_number(text, section, key, default=None):
    """The number of `key = ...` inside [section] of a case file (no TOML parser in Debian's python3 < 3.11);
    `default` where the key is absent (an error without one)."""
    m = re.search(rf"^\[{re.escape(section)}\]\s*$(.*?)(?=^\[|\Z)", text, re.M | re.S)
    if m:
        k = re.search(rf"^{key}\s*=\s*([-+0-9.eE]+)", m.group(1), re.M)
        if k:
            return float(k.group(1))
    if default is not None:
        return default
    raise SystemExit(f"no '{key} = <number>' in [{section}] of the case file")


def startup_damping_end(text):
    """t/T at which the case's start-up damping ([shell] startup_damping_*, structure/startup_damping.hpp) is
    removed; 0 without one. The schema's defaults: 1 period held, 6 to remove it."""
    if toml_number(text, "shell", "startup_damping_ratio", 0.0) <= 0.0:
        return 0.0
    return (toml_number(text, "shell", "startup_damping_periods", 1.0) +
            toml_number(text, "shell", "startup_damping_ramp_periods", 6.0))


def decay_periods(f, f1, zeta):
    """Forcing periods (frequency f) for a mode of frequency f1 and damping ratio zeta to decay to 1 %:
    the envelope e^(-2 pi zeta f1 t) reaches 0.01 at t = ln(100) / (2 pi zeta f1), i.e. f t periods."""
    if not (f1 > 0.0 and zeta > 0.0 and math.isfinite(f1) and math.isfinite(zeta)):
        return float("nan")
    return math.log(100.0) * f / (2.0 * math.pi * zeta * f1)


def run_row(wing, kg, folder):
    name = f"{wing}_fsi"
    with open(os.path.join(folder, name + ".toml")) as fh:
        text = fh.read()
    mach, periods = toml_number(text, "flow", "mach"), toml_number(text, "time", "periods")
    h = fsi_periods.read(os.path.join(folder, name + "_history.csv"))
    f = float(fsi_periods.read(os.path.join(folder, name + "_summary.csv"))["frequency_hz"][0])
    phase = periods - math.floor(periods)
    table = fsi_periods.period_table(h, f, phase)
    if not table:
        return None
    last = dict(zip(fsi_periods.COLUMNS, table[-1]))
    row = dict(wing=wing, kG=kg, mach=mach, window_end_t_over_T=last["end_t_over_T"], steps=last["steps"],
               mean_C_T=last["mean_C_T"], mean_C_P=last["mean_C_P"], efficiency=last["mean_C_T"] / last["mean_C_P"],
               tip_amplitude_ratio=last["tip_amplitude_ratio"], tip_phase_lag_deg=last["tip_phase_lag_deg"],
               wet_frequency_hz=last["wet_frequency_hz"], wet_damping_ratio=last["wet_damping_ratio"],
               decay_periods=decay_periods(f, last["wet_frequency_hz"], last["wet_damping_ratio"]),
               mean_subiterations=last["mean_subiterations"],
               unconverged_coupling_steps=int((h["coupling_converged"] == 0).sum()),
               unconverged_fluid_steps=int((h["fluid_converged"] == 0).sum()),
               dCT_pct=float("nan"), dtip_pct=float("nan"), dlag_deg=float("nan"),
               reversal_y_over_s=float("nan"), reversal_quarters=float("nan"),
               startup_damping_end_t_over_T=startup_damping_end(text), span=[])
    if row["startup_damping_end_t_over_T"] > last["end_t_over_T"] - 1.0 + 1e-9:
        print(f"fsi_sweep.py: {folder}: the start-up damping lasts until t/T = "
              f"{row['startup_damping_end_t_over_T']:g}, into the last window (from t/T = "
              f"{last['end_t_over_T'] - 1.0:g}): its row is not the undamped response", file=sys.stderr)
    span_file = os.path.join(folder, name + "_span_loads.csv")
    if os.path.isfile(span_file):
        row["span"] = span_loads.read_csv(span_file)
        first = [rev[0] for rev in (span_loads.reversals(loads) for _, loads in row["span"]) if rev]
        row["reversal_quarters"] = len(first)
        row["reversal_y_over_s"] = sum(first) / len(first) if first else float("nan")
    if len(table) > 1:
        prev = dict(zip(fsi_periods.COLUMNS, table[-2]))
        row["dCT_pct"] = 100.0 * (last["mean_C_T"] / prev["mean_C_T"] - 1.0)
        row["dtip_pct"] = 100.0 * (last["tip_amplitude_ratio"] / prev["tip_amplitude_ratio"] - 1.0)
        row["dlag_deg"] = (last["tip_phase_lag_deg"] - prev["tip_phase_lag_deg"] + 180.0) % 360.0 - 180.0
    return row


def unwrap_lags(rows):
    """Unwrap the tip lag along increasing kG (rows of one wing, sorted by kG)."""
    prev = None
    for r in rows:
        lag = r["tip_phase_lag_deg"]
        if prev is not None:
            lag += 360.0 * round((prev - lag) / 360.0)
        r["tip_phase_lag_deg"] = prev = lag


def collect(outdir):
    rows = []
    for wing in WINGS:
        base = os.path.join(outdir, wing)
        if not os.path.isdir(base):
            continue
        wing_rows = []
        for name in os.listdir(base):
            m = re.fullmatch(r"kG([0-9]+(?:\.[0-9]+)?)", name)
            folder = os.path.join(base, name)
            if not m or not os.path.isfile(os.path.join(folder, f"{wing}_fsi_history.csv")):
                continue
            row = run_row(wing, float(m.group(1)), folder)
            if row:
                wing_rows.append(row)
        wing_rows.sort(key=lambda r: r["kG"])
        unwrap_lags(wing_rows)
        rows += wing_rows
    return rows


def at(rows, wing, kg):
    for r in rows:
        if r["wing"] == wing and abs(r["kG"] - kg) < 1e-9:
            return r
    return None


def trends(rows):
    """(observation, criterion, figures, verdict) for the seed's trends the table decides."""
    out = []

    def verdict(ok):
        return "undecided" if ok is None else ("reproduced" if ok else "not reproduced")

    def series(wing, key, lo=-1.0, hi=1e9):
        s = [(r["kG"], r[key]) for r in rows if r["wing"] == wing and lo <= r["kG"] <= hi]
        return s

    def fmt(s, digits=3):
        return ", ".join(f"{k:g}: {v:.{digits}g}" for k, v in s)

    f, hf = at(rows, "flexible", 1.82), at(rows, "highly_flexible", 1.82)
    ok = None if not (f and hf) else f["mean_C_T"] > hf["mean_C_T"]
    out.append(("1. kG 1.82: flexible wing thrust > highly flexible", "mean C_T(flexible) > mean C_T(highly flexible)",
                f"{f['mean_C_T']:.4f} vs {hf['mean_C_T']:.4f}" if ok is not None else "", verdict(ok)))
    pairs = [(r["kG"], r["tip_phase_lag_deg"], at(rows, "highly_flexible", r["kG"])) for r in rows
             if r["wing"] == "flexible"]
    pairs = [(k, a, b["tip_phase_lag_deg"]) for k, a, b in pairs if b]
    ok = None if not pairs else all(b > a for _, a, b in pairs)
    out.append(("3. the tip lags more on the highly flexible wing", "lag(highly flexible) > lag(flexible) at every kG",
                ", ".join(f"{k:g}: {a:.1f} vs {b:.1f} deg" for k, a, b in pairs), verdict(ok)))
    s = series("highly_flexible", "tip_amplitude_ratio", lo=1.5)
    ok = None if len(s) < 2 else all(b[1] < a[1] for a, b in zip(s, s[1:]))
    out.append(("4a. highly flexible: tip amplitude falls for kG > 1.5", "tip/root decreasing over the kG >= 1.5 points",
                fmt(s), verdict(ok)))
    # The second half of the seed's statement, "... and levels off near z_tip/z0 = 1.2": a flat tail (the last
    # two points within 10 %) at that level (within 20 %: a chosen band, the seed's 1.2 being read off a
    # figure and this plate's equivalent properties not those of the seed's refs 14 and 19).
    ok = None if len(s) < 2 else abs(s[-1][1] / s[-2][1] - 1.0) < 0.1 and abs(s[-1][1] / 1.2 - 1.0) < 0.2
    out.append(("4d. highly flexible: the tip amplitude levels off near 1.2",
                "the last two kG >= 1.5 points within 10 % of each other, the last within 20 % of 1.2",
                fmt(s[-2:]) if s else "", verdict(ok)))
    s = series("highly_flexible", "tip_phase_lag_deg")
    above = [v for k, v in s if k > 3.8]
    ok = None if not above else all(v > 180.0 for v in above) and all(v <= 180.0 for k, v in s if k < 3.8)
    out.append(("4b. highly flexible: tip lag > 180 deg for kG > 3.8", "lag > 180 deg above kG 3.8, <= 180 below",
                fmt(s, 4), verdict(ok)))
    # Cho et al. section 5: "a degradation ... in the highly flexible wing when kG is less than 1.82", "the
    # increasing rate of the thrust becomes enlarged when kG is larger than 1.82": the slope falls into 1.82
    # and every slope above 1.82 exceeds the one into it, rising with kG.
    s = series("highly_flexible", "mean_C_T")
    slopes = [(a[0], b[0], (b[1] - a[1]) / (b[0] - a[0])) for a, b in zip(s, s[1:])]
    i = [n for n, (_, hi, _) in enumerate(slopes) if abs(hi - 1.82) < 1e-9]
    above = [d for lo, _, d in slopes if lo >= 1.82 - 1e-9]
    ok = None
    if i and above:
        into = slopes[i[0]][2]
        beyond = all(d > into for d in above) and all(b > a for a, b in zip(above, above[1:]))
        if not beyond:
            ok = False  # decided by the points above 1.82 alone
        elif i[0] >= 1:
            ok = into < slopes[i[0] - 1][2]
    out.append(("4c. highly flexible: C_T growth slows up to kG 1.82 and speeds up beyond",
                "dC_T/dkG into 1.82 below the interval's before it; every slope above 1.82 above it and rising "
                "with kG", ", ".join(f"{lo:g}-{hi:g}: {d:.3f}" for lo, hi, d in slopes), verdict(ok)))
    s = series("flexible", "mean_C_T")
    slopes = [(a[0], b[0], (b[1] - a[1]) / (b[0] - a[0])) for a, b in zip(s, s[1:])]
    into = [d for _, hi, d in slopes if abs(hi - 2.3) < 1e-9]
    beyond = [d for lo, _, d in slopes if lo >= 2.3 - 1e-9]
    ok = None if not (into and beyond) else all(d < into[0] for d in beyond)
    out.append(("5c. flexible: C_T growth slows for kG > 2.3",
                "dC_T/dkG on every interval above kG 2.3 below that of the interval ending at 2.3",
                ", ".join(f"{lo:g}-{hi:g}: {d:.3f}" for lo, hi, d in slopes), verdict(ok)))
    s = series("flexible", "tip_amplitude_ratio", lo=2.8)
    ok = None if len(s) < 2 else all(b[1] < a[1] for a, b in zip(s, s[1:]))
    out.append(("5a. flexible: tip amplitude falls for kG > 2.8", "tip/root decreasing over the kG >= 2.8 points",
                fmt(s), verdict(ok)))
    s = series("flexible", "tip_phase_lag_deg")
    slopes = [(a[0], b[0], (b[1] - a[1]) / (b[0] - a[0])) for a, b in zip(s, s[1:])]
    near = [d for lo, hi, d in slopes if lo >= 1.82 - 1e-9 and hi <= 2.8 + 1e-9]
    ok = None if not near or len(slopes) < 2 else max(near) == max(d for _, _, d in slopes)
    out.append(("5b. flexible: the lag rises sharply near kG 2.3",
                "the steepest d(lag)/d(kG) between neighbouring kG is on an interval inside kG 1.82-2.8",
                ", ".join(f"{lo:g}-{hi:g}: {d:.0f} deg" for lo, hi, d in slopes), verdict(ok)))
    f, hf = (x if x and x["span"] else None for x in (f, hf))
    ok = None if not (f and hf) else f["reversal_quarters"] == 0 and hf["reversal_quarters"] > 0
    out.append(("2. kG 1.82: flexible wing's loads uniform along the span, highly flexible's reversing",
                "c_n(y/s) of one sign at every quarter on the flexible wing; a sign change at >= 1 quarter on the "
                "highly flexible wing",
                f"quarters with a reversal: {f['reversal_quarters']} vs {hf['reversal_quarters']} (at y/s "
                f"{hf['reversal_y_over_s']:.2f})" if ok is not None else "", verdict(ok)))
    f38, hf18 = at(rows, "flexible", 3.8), at(rows, "highly_flexible", 1.82)
    hfs = [r for r in rows if r["wing"] == "highly_flexible" and r["kG"] >= 3.8 - 1e-9 and r["span"]]
    hfmax = max(hfs, key=lambda r: r["kG"]) if hfs else None
    pts = [x for x in (f38, hf18, hfmax) if x and x["span"]]
    ok = None
    if len(pts) == 3:
        near = [0.35 <= x["reversal_y_over_s"] <= 0.65 for x in (f38, hf18)]  # nan compares False
        ok = all(near) and 0.6 <= hfmax["reversal_y_over_s"] <= 0.8 and \
            hfmax["reversal_y_over_s"] > hf18["reversal_y_over_s"]
    out.append(("7. pressure reversal near 50 % span (flexible kG 3.8, highly flexible from 1.82), ~70 % at higher kG",
                "reversal_y_over_s in [0.35, 0.65] for flexible kG 3.8 and highly flexible kG 1.82 (+-0.15 s: "
                "half the coarse grid's span-row spacing at mid-span, rows at y/s 0.19, 0.49, 0.68, 0.80); in "
                "[0.6, 0.8] and outboard of kG 1.82's for the highly flexible wing's highest kG >= 3.8",
                ", ".join(f"{x['wing']} {x['kG']:g}: {x['reversal_y_over_s']:.3f}" for x in pts), verdict(ok)))
    cp = [(r["kG"], r["mean_C_P"], at(rows, "highly_flexible", r["kG"])) for r in rows if r["wing"] == "flexible"]
    cp = [(k, a, b["mean_C_P"]) for k, a, b in cp if b]
    ok = None if not cp else all(a > b for _, a, b in cp)
    out.append(("6. the flexible wing needs more power", "mean C_P(flexible) > mean C_P(highly flexible) at every kG",
                ", ".join(f"{k:g}: {a:.3g} vs {b:.3g}" for k, a, b in cp), verdict(ok)))
    return sorted(out, key=lambda x: x[0])  # in the seed's numbering: "1.", "2.", ..., "4a.", ...


def plot(rows, rigid, png):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(2, 2, figsize=(10, 7.5))
    panels = [("mean_C_T", "mean C_T"), ("mean_C_P", "mean C_P"), ("tip_amplitude_ratio", "tip / root amplitude"),
              ("tip_phase_lag_deg", "tip lag behind root (deg)")]
    for a, (key, label) in zip(ax.flat, panels):
        for wing, mark in zip(WINGS, ("o-", "s-")):
            s = [(r["kG"], r[key]) for r in rows if r["wing"] == wing]
            if s:
                a.plot(*zip(*s), mark, label=wing.replace("_", " "))
        if rigid and key in ("mean_C_T", "mean_C_P"):
            a.plot(rigid["kG"], rigid[key], "k^--", label="rigid")
        if key == "tip_phase_lag_deg":
            a.axhline(180.0, color="grey", lw=0.8)
        a.set_xlabel("kG")
        a.set_ylabel(label)
        a.grid(True, lw=0.3)
        a.legend(fontsize=8)
    fig.suptitle("Heathcote wings in plunge, coupled, coarse grid (last window of each run)")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def plot_span(rows, png):
    """c_n(y/s) at the last period's quarters: one row of panels per wing, one line per kG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    quarters = sorted({t for r in rows for t, _ in r["span"]})
    if not quarters:
        return
    fig, ax = plt.subplots(len(WINGS), len(quarters), figsize=(3.2 * len(quarters), 3.0 * len(WINGS)),
                           sharex=True, squeeze=False)
    for i, wing in enumerate(WINGS):
        for j, t in enumerate(quarters):
            a = ax[i][j]
            for r in (r for r in rows if r["wing"] == wing):
                for tt, loads in r["span"]:
                    if abs(tt - t) < 1e-9:
                        a.plot(*zip(*loads), "o-", ms=3, label=f"kG {r['kG']:g}")
            a.axhline(0.0, color="grey", lw=0.8)
            a.set_title(f"{wing.replace('_', ' ')}, t/T = {t:g}", fontsize=9)
            a.grid(True, lw=0.3)
            if i == len(WINGS) - 1:
                a.set_xlabel("y/s")
            if j == 0:
                a.set_ylabel("section normal force c_n")
            if a.lines:
                a.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def read_rigid(path):
    """kG, mean C_T, mean C_P of the rigid wing's sweep table (rigid_sweep.py columns kG, CT, CP)."""
    if not path:
        return None
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    try:
        return {k: [float(r[c]) for r in rows] for k, c in (("kG", "kG"), ("mean_C_T", "CT"), ("mean_C_P", "CP"))}
    except KeyError as e:
        raise SystemExit(f"{path}: no column {e} (expected rigid_sweep.py's kG, CT, CP)")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--csv", help="table CSV (default OUTDIR/fsi_sweep.csv)")
    ap.add_argument("--png", help="plot (default OUTDIR/fsi_sweep.png)")
    ap.add_argument("--span-csv", help="section loads of all runs (default OUTDIR/fsi_sweep_span.csv)")
    ap.add_argument("--span-png", help="their plot (default OUTDIR/fsi_sweep_span.png)")
    ap.add_argument("--rigid", help="the rigid wing's sweep table (rigid_sweep.py) to plot beside")
    ap.add_argument("--trends", action="store_true", help="print the seed's trends the table decides")
    a = ap.parse_args()
    if not os.path.isdir(a.outdir):
        raise SystemExit(f"{a.outdir}: no such folder")
    rows = collect(a.outdir)
    if not rows:
        raise SystemExit(f"{a.outdir}: no <wing>/kG<kG>/<wing>_fsi_history.csv with a complete period")
    with open(a.csv or os.path.join(a.outdir, "fsi_sweep.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    with open(a.span_csv or os.path.join(a.outdir, "fsi_sweep_span.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(SPAN_COLUMNS)
        for r in rows:
            for t, loads in r["span"]:
                w.writerows([r["wing"], r["kG"], t, y, c] for y, c in loads)
    print(" ".join(f"{c[:14]:>14s}" for c in COLUMNS))
    for r in rows:
        print(" ".join(f"{r[c]:>14s}" if isinstance(r[c], str) else f"{r[c]:14.5g}" for c in COLUMNS))
    if a.trends:
        for what, criterion, figures, v in trends(rows):
            print(f"{what}\n    criterion: {criterion}\n    figures:   {figures}\n    -> {v}")
    plot(rows, read_rigid(a.rigid), a.png or os.path.join(a.outdir, "fsi_sweep.png"))
    plot_span(rows, a.span_png or os.path.join(a.outdir, "fsi_sweep_span.png"))


if __name__ == "__main__":
    main()
