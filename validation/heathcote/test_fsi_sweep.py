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
                 4.8: (1.1, 150.0, 1.50, 16.0)},
    "highly_flexible": {1.0: (1.8, 40.0, 0.04, 0.25), 1.82: (2.3, 92.0, 0.22, 1.44), 4.8: (1.2, 200.0, 1.20, 12.0)},
}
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
                            os.path.join(root, "t.png"), "--trends"], capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"fsi_sweep.py failed:\n{r.stdout}\n{r.stderr}")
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
            bad = 1 if (row["wing"], float(row["kG"])) == ("flexible", 1.0) else 0
            expect(f"{tag} unconverged coupling steps", float(row["unconverged_coupling_steps"]), bad)
        # Verdicts these runs must give (each criterion is printed by fsi_sweep.py).
        verdicts = {
            "1. kG 1.82": "reproduced",  # 0.2754 > 0.2244
            "3. the tip lags more": "reproduced",  # 40 > 10, 92 > 28, 200 > 150 (2.3: no pair)
            "4a. highly flexible: tip amplitude": "reproduced",  # 2.3 > 1.2 over kG 1.82, 4.8
            "4b. highly flexible: tip lag > 180": "reproduced",  # 200 at 4.8, 40 and 92 below 3.8
            "5a. flexible: tip amplitude": "undecided",  # only one point at kG >= 2.8
            "5b. flexible: the lag rises sharply": "reproduced",  # 129 deg per kG on 1.82-2.3, 24 on 2.3-4.8
            "6. the flexible wing needs more power": "reproduced",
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
