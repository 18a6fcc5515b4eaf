#!/usr/bin/python3
"""Test of fsi_sweep.py on synthetic coupled runs with known statistics.

Both wings at kG 1.0, 1.82, 4.8 and the flexible one at 2.3 (frequency f = kG / (pi 0.1) as for U = 1, c = 0.1), 40 steps per period,
2.75 periods (110 steps), windows t/T 0.75-1.75 and 1.75-2.75:
  root_z = z0 cos(w t), tip_z = A z0 cos(w t - lag) with per-run (A, lag) below; the highly flexible wing's
  kG 4.8 lag is 200 deg, which fsi_periods.py wraps to -160 and the sweep must unwrap back to 200;
  C_T = c0 + 0.1 sin(2 w t), raised by 2 % of c0 after t/T = 1.75 (so dCT_pct = +2); C_P = p0 + 0.2 cos(2 w t);
  one step with coupling_converged = 0 in the flexible kG 1.0 run.
Means over whole periods of harmonics and least squares of exact harmonics are exact to round-off; the CSV
keeps Python's repr and the comparison is at 1e-9 relative. The trends the table decides are checked for the
verdicts these numbers must give.
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
# wing -> kG -> (tip/root A, lag deg, mean C_T c0, mean C_P p0)
RUNS = {
    "flexible": {1.0: (1.2, 10.0, 0.05, 0.30), 1.82: (1.7, 28.0, 0.27, 1.47), 2.3: (1.6, 90.0, 0.40, 3.0),
                 3.8: (1.3, 130.0, 0.45, 8.0), 4.8: (1.1, 150.0, 1.50, 16.0)},
    "highly_flexible": {0.4: (1.1, 5.0, 0.01, 0.05), 1.0: (1.8, 40.0, 0.04, 0.25), 1.82: (2.3, 92.0, 0.22, 1.44),
                        3.8: (1.25, 170.0, 0.60, 5.0), 4.8: (1.2, 200.0, 1.20, 12.0)},
}
# Section loads (span_loads.py's file) of some runs: wing -> kG -> {t/T: [(y/s, c_n)]}. Reversal positions
# (first sign change from the root, linear interpolation): flexible 1.82 none; flexible 3.8 0.5 at t/T 0 and
# 0.5 (mean 0.5); highly flexible 1.82 0.45 and 0.55 (mean 0.5); highly flexible 4.8 0.7 at all four quarters,
# with a second change at 0.9 at t/T 0.25 that must not count.
Y = [0.1, 0.3, 0.5, 0.7, 0.85, 0.95]


def lin(y0, sign=1.0):
    return [(y, sign * (y - y0)) for y in Y]


SPAN = {
    "flexible": {1.82: {0.0: lin(-1.0), 0.25: lin(-1.0), 0.5: lin(-1.0, -1), 0.75: lin(-1.0, -1)},
                 3.8: {0.0: lin(0.5), 0.25: lin(-1.0), 0.5: lin(0.5, -1), 0.75: lin(-1.0, -1)}},
    "highly_flexible": {1.82: {0.0: lin(0.45), 0.25: lin(-1.0), 0.5: lin(0.55, -1), 0.75: lin(2.0)},
                        4.8: {0.0: lin(0.7), 0.25: [(y, (y - 0.7) * (0.9 - y)) for y in Y], 0.5: lin(0.7, -1),
                              0.75: lin(0.7)}},
}
REVERSAL = {("flexible", 1.82): (float("nan"), 0), ("flexible", 3.8): (0.5, 2), ("highly_flexible", 1.82): (0.5, 2),
            ("highly_flexible", 4.8): (0.7, 4)}
# The one run with a start-up damping (its ramp at the schema's default, 6 periods: end t/T 6.25, into the
# last window, which must be warned about).
DAMPED = ("highly_flexible", 3.8)
CASE = """[case]
type = "fsi_plunge"
[flow]
mach = {mach}
[time]
steps_per_period = 40
periods = 2.75
[response]
periods = 1
"""


def write_run(folder, wing, kg, spec):
    a, lag, c0, p0 = spec
    f = kg / (math.pi * 0.1)
    w = 2.0 * math.pi * f
    os.makedirs(folder)
    name = os.path.join(folder, f"{wing}_fsi")
    with open(name + ".toml", "w") as fh:
        fh.write(CASE.format(mach=min(0.05, 0.091 / kg)))
        if (wing, kg) == DAMPED:
            fh.write("[shell]\nalpha = -0.05\nstartup_damping_ratio = 1.0\nstartup_damping_periods = 0.25\n")
    with open(name + "_summary.csv", "w") as fh:
        fh.write(f"kG,frequency_hz\n{kg!r},{f!r}\n")
    with open(name + "_history.csv", "w", newline="") as fh:
        out = csv.writer(fh)
        out.writerow(["step", "time", "root_z", "tip_z", "C_T", "C_P", "C_P_root", "subiterations",
                      "coupling_converged", "fluid_converged"])
        for k in range(1, 111):
            t = k / (40 * f)
            ct = c0 * (1.02 if k > 70 else 1.0) + 0.1 * math.sin(2 * w * t)
            bad = wing == "flexible" and kg == 1.0 and k == 5
            out.writerow([k, repr(t), repr(0.0175 * math.cos(w * t)),
                          repr(a * 0.0175 * math.cos(w * t - math.radians(lag))), repr(ct),
                          repr(p0 + 0.2 * math.cos(2 * w * t)), "0.9", 4 + k % 2, 0 if bad else 1, 1])
    if kg in SPAN.get(wing, {}):
        with open(name + "_span_loads.csv", "w") as fh:
            fh.write("t_over_T,y_over_s,c_n\n")
            for t, loads in SPAN[wing][kg].items():
                fh.writelines(f"{t!r},{y!r},{c!r}\n" for y, c in loads)


def main():
    errors = []

    def expect(what, got, want, tol=1e-9):
        if not abs(got - want) <= tol * max(1.0, abs(want)):
            errors.append(f"{what}: {got!r}, expected {want!r}")

    with tempfile.TemporaryDirectory() as root:
        for wing, runs in RUNS.items():
            for kg, spec in runs.items():
                write_run(os.path.join(root, wing, f"kG{kg}"), wing, kg, spec)
        os.makedirs(os.path.join(root, "flexible", "kG9.9"))  # a run that has not written its history yet
        table = os.path.join(root, "table.csv")
        r = subprocess.run([sys.executable, os.path.join(here, "fsi_sweep.py"), root, "--csv", table, "--png",
                            os.path.join(root, "t.png"), "--span-csv", os.path.join(root, "span.csv"),
                            "--span-png", os.path.join(root, "span.png"), "--trends"], capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"fsi_sweep.py failed:\n{r.stdout}\n{r.stderr}")
        if "highly_flexible/kG3.8: the start-up damping lasts until t/T = 6.25" not in r.stderr:
            errors.append(f"no warning for the start-up damping in the last window: {r.stderr!r}")
        with open(table, newline="") as fh:
            rows = list(csv.DictReader(fh))
        got = [(row["wing"], float(row["kG"])) for row in rows]
        want = [(w, k) for w in RUNS for k in sorted(RUNS[w])]
        if got != want:
            errors.append(f"rows {got}, expected {want}")
        for row in rows:
            a, lag, c0, p0 = RUNS[row["wing"]][float(row["kG"])]
            tag = f"{row['wing']} kG {row['kG']}"
            expect(f"{tag} window end", float(row["window_end_t_over_T"]), 2.75)
            expect(f"{tag} steps", float(row["steps"]), 40)
            expect(f"{tag} mach", float(row["mach"]), min(0.05, 0.091 / float(row["kG"])))
            expect(f"{tag} mean C_T", float(row["mean_C_T"]), 1.02 * c0)
            expect(f"{tag} mean C_P", float(row["mean_C_P"]), p0)
            expect(f"{tag} efficiency", float(row["efficiency"]), 1.02 * c0 / p0)
            expect(f"{tag} tip ratio", float(row["tip_amplitude_ratio"]), a)
            expect(f"{tag} tip lag (unwrapped)", float(row["tip_phase_lag_deg"]), lag)
            expect(f"{tag} dCT_pct", float(row["dCT_pct"]), 2.0)
            expect(f"{tag} dtip_pct", float(row["dtip_pct"]), 0.0)
            expect(f"{tag} dlag_deg", float(row["dlag_deg"]), 0.0)
            expect(f"{tag} sub-iterations", float(row["mean_subiterations"]), 4.5)
            damped = (row["wing"], float(row["kG"])) == DAMPED
            expect(f"{tag} start-up damping end", float(row["startup_damping_end_t_over_T"]), 6.25 if damped else 0.0)
            # the 1 % decay of the wet mode: e^(-2 pi zeta f1 N / f) = 0.01 with the row's own estimate
            f, f1, zeta = float(row["kG"]) / (math.pi * 0.1), float(row["wet_frequency_hz"]), float(row["wet_damping_ratio"])
            if f1 > 0 and zeta > 0:
                expect(f"{tag} decay periods", math.exp(-2 * math.pi * zeta * f1 * float(row["decay_periods"]) / f), 0.01)
            elif not math.isnan(float(row["decay_periods"])):
                errors.append(f"{tag} decay_periods {row['decay_periods']} without a positive wet estimate")
            bad = 1 if (row["wing"], float(row["kG"])) == ("flexible", 1.0) else 0
            expect(f"{tag} unconverged coupling steps", float(row["unconverged_coupling_steps"]), bad)
            rev, quarters = REVERSAL.get((row["wing"], float(row["kG"])), (float("nan"), float("nan")))
            if math.isnan(rev) != math.isnan(float(row["reversal_y_over_s"])):
                errors.append(f"{tag} reversal_y_over_s {row['reversal_y_over_s']}, expected {rev}")
            elif not math.isnan(rev):
                expect(f"{tag} reversal_y_over_s", float(row["reversal_y_over_s"]), rev)
            if math.isnan(quarters) != math.isnan(float(row["reversal_quarters"])):
                errors.append(f"{tag} reversal_quarters {row['reversal_quarters']}, expected {quarters}")
            elif not math.isnan(quarters):
                expect(f"{tag} reversal_quarters", float(row["reversal_quarters"]), quarters)
        with open(os.path.join(root, "span.csv"), newline="") as fh:
            span_rows = list(csv.DictReader(fh))
        want_rows = sum(len(loads) for runs in SPAN.values() for q in runs.values() for loads in q.values())
        if len(span_rows) != want_rows:
            errors.append(f"{len(span_rows)} rows in the span table, expected {want_rows}")
        # Verdicts these runs must give (each criterion is printed by fsi_sweep.py).
        verdicts = {
            "1. kG 1.82": "reproduced",  # 0.2754 > 0.2244
            "2. kG 1.82": "reproduced",  # no reversal on the flexible wing, two quarters on the highly flexible
            "3. the tip lags more": "reproduced",  # 40 > 10, 92 > 28, 170 > 130, 200 > 150 (2.3: no pair)
            "4a. highly flexible: tip amplitude": "reproduced",  # 2.3 > 1.25 > 1.2
            "4d. highly flexible: the tip amplitude levels": "reproduced",  # 1.2 / 1.25 within 10 %, 1.2 at 1.2
            "4b. highly flexible: tip lag > 180": "reproduced",  # 200 at 4.8, 5, 40 and 92 below 3.8
            # C_T 0.0102, 0.0408, 0.2244, 0.612, 1.224: slopes 0.051, 0.224, 0.194, 0.612: into 1.82 rises
            "4c. highly flexible: C_T growth": "not reproduced",
            "5a. flexible: tip amplitude": "reproduced",  # 1.3 > 1.1 over kG 3.8, 4.8
            # lags 10, 28, 90, 130, 150: 22, 129, 27, 20 deg per kG
            "5b. flexible: the lag rises sharply": "reproduced",
            # C_T 0.051, 0.2754, 0.408, 0.459, 1.53: slopes into 2.3 0.276, beyond 0.034 and 1.071
            "5c. flexible: C_T growth slows": "not reproduced",
            "6. the flexible wing needs more power": "reproduced",
            "7. pressure reversal": "reproduced",  # 0.5 (flexible 3.8), 0.5 (1.82), 0.7 (4.8) > 0.5
        }
        lines = r.stdout.splitlines()
        for start, v in verdicts.items():
            idx = [i for i, line in enumerate(lines) if line.startswith(start)]
            if not idx or idx[0] + 3 >= len(lines) or lines[idx[0] + 3].strip() != f"-> {v}":
                errors.append(f"trend '{start}': expected '-> {v}' in\n{r.stdout}")
        bad = subprocess.run([sys.executable, os.path.join(here, "fsi_sweep.py"), os.path.join(root, "none")],
                             capture_output=True, text=True)
        if bad.returncode == 0 or "none" not in bad.stderr:
            errors.append(f"a missing OUTDIR accepted or not named (rc {bad.returncode}): {bad.stderr!r}")
    if errors:
        sys.exit("\n".join(errors))
    print("fsi_sweep.py: table, unwrapped lags, window changes and trend verdicts exact on the synthetic runs")


if __name__ == "__main__":
    main()
