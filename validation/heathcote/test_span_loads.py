#!/usr/bin/python3
"""Test of span_loads.py on synthetic C_p files with known section loads.

A run folder with steps_per_period 40, five span stations y/s = 0.1 0.3 0.5 0.7 0.9 (semi-span 0.3, chord 0.1)
and C_p files at steps 70, 80, 90, 100, 110 (the last period's quarters are 80-110, t/T 0, 0.25, 0.5, 0.75):
  C_p,upper = -(a + b x/c) g,  C_p,lower = +(a + b x/c) g,  g = (y/s - y0(t)) sign(t)
on uniform faces, so c_n = 2 (a + b/2) g exactly (the midpoint rule is exact for linear C_p on uniform faces;
linear interpolation of a c_n linear in y/s puts the reversal at y0 exactly; at t/T 0.75 y0 is a station, where
c_n is exactly 0 and the reversal must be put): compared at 1e-12 (round-off of
sums of ~40 terms of order 1). Step 70 carries other loads and must not be read. One station swaps the patch
numbers of the surfaces (the upper surface is told by z, not by number).
Quadrature order: C_p = exp(x/c) on cosine-clustered faces, 16/32/64 per surface; the midpoint rule on face
centres is second order, asserted as an observed order in [1.8, 2.2] (the asymptotic range of a smooth
integrand; measured 2.0).
Stations that take the same row of faces (a grid coarser along the span than the station list): each row once,
at its faces' y/s.
Bad input: a C_p file whose station count or y_station does not match the case's cp_stations stops with a
message naming the file.
"""
import math
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import span_loads  # noqa: E402

C, S = 0.1, 0.3
STATIONS = [0.1, 0.3, 0.5, 0.7, 0.9]
A, B = 0.4, 0.6
# t/T -> (y0, sign): reversal at y0 where 0 < y0 < 1; none at 0.25 (y0 < 0)
# and at 0.75 a zero exactly at the station y/s = 0.5 (the reversal is there)
QUARTERS = {0.0: (0.43, 1.0), 0.25: (-0.5, 1.0), 0.5: (0.62, -1.0), 0.75: (0.5, -1.0)}


def write_cp(path, y0, sign, n=20, scale=1.0, stations=STATIONS, rows=None):
    """rows: y/s of the face row each station takes (default: the station itself)."""
    rows = rows or stations
    with open(path, "w") as fh:
        fh.write("station,y_station,x,y,z,patch,C_p\n")
        for i, (ys, yr) in enumerate(zip(stations, rows)):
            g = scale * sign * (yr - y0)
            swap = i == 2
            for upper in (True, False):
                patch = (0 if upper else 1) ^ (1 if swap else 0)
                for j in range(n):
                    x = (j + 0.5) * C / n
                    cp = (A + B * x / C) * g * (-1.0 if upper else 1.0)
                    z = 0.01 + (0.004 if upper else -0.004)  # plunged section: both surfaces above z = 0
                    fh.write(f"{i},{ys * S!r},{x!r},{yr * S!r},{z!r},{patch},{cp!r}\n")


def quadrature_error(n):
    # Cosine-clustered faces on [0, c]; C_p,lower = exp(x/c), C_p,upper = 0: c_n = (1/c) int exp(x/c) dx = e - 1.
    e = [C * 0.5 * (1.0 - math.cos(math.pi * k / n)) for k in range(n + 1)]
    lower = [(0.5 * (e[k] + e[k + 1]), -0.004, math.exp(0.5 * (e[k] + e[k + 1]) / C)) for k in range(n)]
    upper = [(x, 0.004, 0.0) for x, _, _ in lower]
    return abs(span_loads.section_normal_force({0: upper, 1: lower}, C) - (math.e - 1.0))


def main():
    errors = []

    def expect(what, got, want, tol=1e-12):
        if not abs(got - want) <= tol:
            errors.append(f"{what}: {got!r}, expected {want!r}")

    with tempfile.TemporaryDirectory() as root:
        run = os.path.join(root, "run")
        os.makedirs(run)
        with open(os.path.join(run, "wing_fsi.toml"), "w") as fh:
            fh.write("[time]\nsteps_per_period = 40\nperiods = 2.75\n[output]\ncheckpoint_every = 8\n"
                     f"cp_stations = [{', '.join(repr(s) for s in STATIONS)}]\n")
        write_cp(os.path.join(run, "wing_fsi_cp_000070.csv"), 0.3, 1.0, scale=100.0)
        for q, (t, (y0, sign)) in enumerate(sorted(QUARTERS.items())):
            write_cp(os.path.join(run, f"wing_fsi_cp_{80 + 10 * q:06d}.csv"), y0, sign)
        r = subprocess.run([sys.executable, os.path.join(here, "span_loads.py"), run], capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"span_loads.py failed:\n{r.stdout}\n{r.stderr}")
        got = span_loads.read_csv(os.path.join(run, "wing_fsi_span_loads.csv"))
        if [t for t, _ in got] != sorted(QUARTERS):
            errors.append(f"quarters {[t for t, _ in got]}, expected {sorted(QUARTERS)}")
        for t, loads in got:
            y0, sign = QUARTERS[t]
            if [y for y, _ in loads] != STATIONS:
                errors.append(f"t/T {t}: stations {[y for y, _ in loads]}")
            for y, c in loads:
                expect(f"t/T {t} y/s {y} c_n", c, 2.0 * (A + 0.5 * B) * sign * (y - y0))
            rev = span_loads.reversals(loads)
            want = [y0] if 0.1 < y0 < 0.9 else []
            if len(rev) != len(want) or any(abs(a - b) > 1e-12 for a, b in zip(rev, want)):
                errors.append(f"t/T {t}: reversals {rev}, expected {want}")

        errs = [quadrature_error(n) for n in (16, 32, 64)]
        orders = [math.log2(a / b) for a, b in zip(errs, errs[1:])]
        if not all(1.8 <= p <= 2.2 for p in orders):
            errors.append(f"midpoint quadrature orders {orders} (errors {errs}), expected 2")

        # Stations on a grid whose face rows are wider than their spacing: stations 0 and 1 take the row at
        # y/s 0.2, stations 2 and 3 that at 0.6: the loads are at the rows' y/s, each row once.
        coarse = os.path.join(root, "coarse")
        os.makedirs(coarse)
        with open(os.path.join(coarse, "w.toml"), "w") as fh:
            fh.write(f"[time]\nsteps_per_period = 40\n[output]\ncp_stations = [{', '.join(map(repr, STATIONS))}]\n")
        write_cp(os.path.join(coarse, "w_cp_000040.csv"), 0.43, 1.0, rows=[0.2, 0.2, 0.6, 0.6, 0.9])
        _, q = span_loads.last_period(coarse, C)
        want = [(y, 2.0 * (A + 0.5 * B) * (y - 0.43)) for y in (0.2, 0.6, 0.9)]
        if len(q) != 1 or len(q[0][1]) != 3 or any(abs(a[0] - b[0]) > 1e-12 or abs(a[1] - b[1]) > 1e-12
                                                   for a, b in zip(q[0][1], want)):
            errors.append(f"shared face rows: {q}, expected {want} at t/T 0")

        # A C_p file of another station list (four stations) in a case that lists five.
        bad = os.path.join(root, "bad")
        os.makedirs(bad)
        with open(os.path.join(bad, "w.toml"), "w") as fh:
            fh.write(f"[time]\nsteps_per_period = 40\n[output]\ncp_stations = [{', '.join(map(repr, STATIONS))}]\n")
        write_cp(os.path.join(bad, "w_cp_000040.csv"), 0.5, 1.0, stations=[0.25, 0.5, 0.75, 0.9])
        r = subprocess.run([sys.executable, os.path.join(here, "span_loads.py"), bad], capture_output=True, text=True)
        if r.returncode == 0 or "w_cp_000040.csv" not in r.stderr:
            errors.append(f"a file of another station count accepted or not named (rc {r.returncode}): {r.stderr!r}")
        # Same count, other positions: y_station / cp_stations is not one semi-span.
        write_cp(os.path.join(bad, "w_cp_000040.csv"), 0.5, 1.0, stations=[0.1, 0.2, 0.5, 0.7, 0.9])
        r = subprocess.run([sys.executable, os.path.join(here, "span_loads.py"), bad], capture_output=True, text=True)
        if r.returncode == 0 or "semi-span" not in r.stderr:
            errors.append(f"a file of other station positions accepted (rc {r.returncode}): {r.stderr!r}")
    if errors:
        sys.exit("\n".join(errors))
    print(f"span_loads.py: section loads and reversals exact on linear data; quadrature orders {orders}")


if __name__ == "__main__":
    main()
