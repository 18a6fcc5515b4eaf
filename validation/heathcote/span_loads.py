#!/usr/bin/python3
"""Spanwise section loads of a coupled Heathcote run, and where they reverse (Cho et al. 2019, section 5).

Usage:
    /usr/bin/python3 validation/heathcote/span_loads.py RUN_FOLDER [--chord 0.1]

RUN_FOLDER is one run of fsi_plunge (e.g. validation/heathcote/fsi_sweep.sh's OUTDIR/<wing>/kG<kG>): its case
<name>.toml (where [output] cp_stations, default 0.25 0.5 0.75 0.9, gives y/s of each station and [time]
steps_per_period the period) and the chordwise C_p files <name>_cp_<step>.csv (fluid/surface_pressure.hpp:
one row per wall face of each station with x, z, patch, C_p), written at the quarters t/T = 0, 0.25, 0.5, 0.75
of the last period. This writes RUN_FOLDER/<name>_span_loads.csv with one row per span row of faces and quarter of
that last period: t_over_T (the phase in the period), y_over_s (of the faces' centres), c_n, and prints the
reversal positions.

Section normal force (the load the seed's Figs 12-13 show reversing between root and tip):
    c_n(y, t) = (1/c) * integral over the chord of (C_p,lower - C_p,upper) dx,
the thin-section projection of the pressure force on the plate normal (the section is 12 % thick and its
slope small except at the leading edge, where both surfaces' contributions are kept by integrating in x). At
each station the upper surface is the patch of larger mean z; the faces are sorted by x and each weighted by
the chord interval between the midpoints to its neighbours (the end faces: their neighbour's half interval
mirrored), the midpoint rule on the face centres: exact for C_p linear in x on uniform faces, second order in
the face size otherwise.

Reversal: a sign change of c_n between neighbouring stations, placed by linear interpolation of c_n in y/s
(resolution: the spacing of the span rows the stations pick; on the coarse wing's grid those of fsi_sweep.sh's
ten stations sit at y/s 0.19, 0.49, 0.68, 0.80, 0.87, 0.94).
"""
import argparse
import csv
import glob
import os
import re
import sys
from collections import defaultdict

DEFAULT_STATIONS = [0.25, 0.5, 0.75, 0.9]  # src/coupling/plunge_case.cpp output.cp_stations


def toml_value(text, section, key):
    """The raw value text of `key = ...` in [section] (no TOML parser in Debian's python3 < 3.11), or None."""
    m = re.search(rf"^\[{re.escape(section)}\]\s*$(.*?)(?=^\[|\Z)", text, re.M | re.S)
    if not m:
        return None
    k = re.search(rf"^{key}\s*=\s*(\[[^\]]*\]|[^#\n]+)", m.group(1), re.M)
    return k.group(1).strip() if k else None


def read_faces(path):
    """({station: y_station}, {station: mean face-centre y}, {station: {patch: [(x, z, C_p), ...]}}) of one
    C_p file."""
    y, yf, out = {}, defaultdict(list), defaultdict(lambda: defaultdict(list))
    with open(path, newline="") as fh:
        for r in csv.DictReader(fh):
            s = int(float(r["station"]))
            y[s] = float(r["y_station"])
            yf[s].append(float(r["y"]))
            out[s][int(float(r["patch"]))].append((float(r["x"]), float(r["z"]), float(r["C_p"])))
    if not out:
        raise SystemExit(f"{path}: no rows")
    return y, {s: sum(v) / len(v) for s, v in yf.items()}, out


def chord_integral(faces):
    """Integral of C_p dx over one surface's faces [(x, z, C_p)] by the midpoint rule on the face centres."""
    f = sorted(faces)
    if len(f) < 2:
        raise SystemExit("a surface with fewer than two faces at a station")
    x = [p[0] for p in f]
    edges = [x[0] - 0.5 * (x[1] - x[0])] + [0.5 * (a + b) for a, b in zip(x, x[1:])] + [x[-1] + 0.5 * (x[-1] - x[-2])]
    return sum(p[2] * (edges[i + 1] - edges[i]) for i, p in enumerate(f))


def section_normal_force(patches, chord):
    """c_n of one station from its {patch: faces}: (1/c) * integral of (C_p,lower - C_p,upper) dx."""
    if len(patches) != 2:
        raise SystemExit(f"a station with {len(patches)} surface patches (expected upper and lower)")
    (_, a), (_, b) = sorted(patches.items())
    za, zb = (sum(p[1] for p in s) / len(s) for s in (a, b))
    upper, lower = (a, b) if za > zb else (b, a)
    return (chord_integral(lower) - chord_integral(upper)) / chord


def section_loads(path, stations, chord):
    """[(y/s, c_n)] of one C_p file, sorted by y/s; `stations` the case's cp_stations (y/s per station index).

    y/s is that of the faces' centres (their mean y over the semi-span), not the nominal station: each station
    takes the row of faces nearest to it (fluid/surface_pressure.hpp), and where the grid's span rows are wider
    than the station spacing (the coarse wing has two rows over the inner 60 % of the span) several stations
    take the same row; it is kept once."""
    y, yf, faces = read_faces(path)
    if sorted(faces) != list(range(len(stations))):
        raise SystemExit(f"{path}: stations {sorted(faces)} but the case lists {len(stations)} cp_stations "
                         "(a file of an earlier case?)")
    # Each file row carries y_station = (y/s) * s: one semi-span s for all stations, or the file is not of
    # this case's station list (relative 1e-9: the list's decimal values times s, rounded once).
    spans = [y[i] / stations[i] for i in range(len(stations)) if stations[i] != 0.0]
    if spans and max(spans) - min(spans) > 1e-9 * max(abs(v) for v in spans):
        raise SystemExit(f"{path}: y_station / cp_stations not one semi-span ({min(spans)} to {max(spans)}): "
                         "a file of an earlier case?")
    span = spans[0] if spans else 1.0
    rows = {}
    for st, p in faces.items():
        rows.setdefault(round(yf[st] / span, 12), section_normal_force(p, chord))
    return sorted(rows.items())


def reversals(loads):
    """y/s of each sign change of c_n along the stations [(y/s, c_n)] sorted by y/s: linearly interpolated
    between neighbours of opposite sign; where stations of c_n exactly 0 lie between the two, at their mean y/s
    (a zero without a change of sign across it is not a reversal)."""
    out = []
    nonzero = [i for i, (_, c) in enumerate(loads) if c != 0.0]
    for i, j in zip(nonzero, nonzero[1:]):
        (ya, ca), (yb, cb) = loads[i], loads[j]
        if ca * cb < 0.0:
            zeros = [loads[k][0] for k in range(i + 1, j)]
            out.append(sum(zeros) / len(zeros) if zeros else ya + (yb - ya) * ca / (ca - cb))
    return out


def run_files(folder):
    """(name, case text, {step: path}) of the run in `folder` (its one <name>.toml with <name>_cp_*.csv)."""
    for toml in sorted(glob.glob(os.path.join(folder, "*.toml"))):
        name = os.path.basename(toml)[: -len(".toml")]
        files = {}
        for p in glob.glob(os.path.join(folder, f"{glob.escape(name)}_cp_*.csv")):
            m = re.fullmatch(rf"{re.escape(name)}_cp_([0-9]+)\.csv", os.path.basename(p))
            if m:
                files[int(m.group(1))] = p
        if files:
            with open(toml) as fh:
                return name, fh.read(), files
    raise SystemExit(f"{folder}: no <name>.toml with <name>_cp_<step>.csv files")


def last_period(folder, chord):
    """(name, [(t_over_T, [(y/s, c_n)])]) for the C_p files of the run's last period, in time order."""
    name, text, files = run_files(folder)
    spp = toml_value(text, "time", "steps_per_period")
    if spp is None or not re.fullmatch(r"[0-9]+", spp) or int(spp) < 1:
        raise SystemExit(f"{folder}/{name}.toml: no [time] steps_per_period = <positive integer>")
    spp = int(spp)
    st = toml_value(text, "output", "cp_stations")
    try:
        stations = DEFAULT_STATIONS if st is None else [float(v) for v in st.strip("[]").split(",") if v.strip()]
    except ValueError:
        raise SystemExit(f"{folder}/{name}.toml: [output] cp_stations = {st} is not a list of numbers")
    last = max(files)
    steps = sorted(s for s in files if s > last - spp)
    return name, [((s % spp) / spp, section_loads(files[s], stations, chord)) for s in steps]


def write_csv(path, quarters):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["t_over_T", "y_over_s", "c_n"])
        for t, loads in quarters:
            for y, c in loads:
                w.writerow([repr(t), repr(y), repr(c)])


def read_csv(path):
    """[(t_over_T, [(y/s, c_n)])] of a <name>_span_loads.csv, in the file's order."""
    out = {}
    with open(path, newline="") as fh:
        for r in csv.DictReader(fh):
            out.setdefault(float(r["t_over_T"]), []).append((float(r["y_over_s"]), float(r["c_n"])))
    return [(t, sorted(v)) for t, v in out.items()]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folder")
    ap.add_argument("--chord", type=float, default=0.1, help="chord in the files' length unit (default 0.1 m)")
    a = ap.parse_args()
    if not os.path.isdir(a.folder):
        raise SystemExit(f"{a.folder}: no such folder")
    if not a.chord > 0.0:
        raise SystemExit(f"--chord must be positive, got {a.chord}")
    name, quarters = last_period(a.folder, a.chord)
    out = os.path.join(a.folder, f"{name}_span_loads.csv")
    write_csv(out, quarters)
    for t, loads in quarters:
        rev = reversals(loads)
        print(f"t/T {t:.3f}: c_n " + " ".join(f"{y:.2f}:{c:+.3f}" for y, c in loads)
              + f"  reversal at y/s {', '.join(f'{y:.3f}' for y in rev) if rev else 'none'}")
    print(f"wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
