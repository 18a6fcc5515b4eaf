#!/usr/bin/python3
"""Test of fsi_periods.py on a synthetic coupled history with known period statistics.

f = 2 Hz, 40 steps per period, 3.75 periods (150 steps):
  root_z = z0 cos(w t), tip_z = 2 z0 cos(w t - 0.5): amplitude ratio 2, tip lag 0.5 rad = 28.648 deg;
  C_T = 0.2 + 0.1 sin(2 w t) + 0.01 for t/T > 2.75; C_P = 1 + 0.2 cos(2 w t); C_P_root = 0.9;
  subiterations 5 and 6 alternating.
Expected: without --phase, periods ending at t/T 1, 2, 3 (the last 0.75 left out as incomplete), mean C_T
0.2, 0.2, 0.2025 (a quarter of the third period raised);
with --phase 0.75 periods ending at 1.75, 2.75, 3.75 (steps before t/T 0.75 left out), mean C_T 0.2, 0.2, 0.21.
Means over whole periods of harmonics and least squares of an exact harmonic are exact up to round-off; the
CSV keeps Python's repr, so the comparison is at 1e-9 (relative to 1). --phase outside [0, 1) is refused.
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
F = 2.0
W = 2.0 * math.pi * F


def write_history(path):
    with open(path, "w", newline="") as fh:
        out = csv.writer(fh)
        out.writerow(["step", "time", "root_z", "tip_z", "C_T", "C_P", "C_P_root", "subiterations"])
        for k in range(1, 151):
            t = k / (40 * F)
            ct = 0.2 + 0.1 * math.sin(2 * W * t) + (0.01 if k > 110 else 0.0)
            out.writerow([k, repr(t), repr(0.0175 * math.cos(W * t)), repr(0.035 * math.cos(W * t - 0.5)),
                          repr(ct), repr(1.0 + 0.2 * math.cos(2 * W * t)), "0.9", 5 + k % 2])


def run(history, *extra):
    return subprocess.run([sys.executable, os.path.join(here, "fsi_periods.py"), history, "--frequency",
                           repr(F), *extra], capture_output=True, text=True)


def table(history, *extra):
    csv_path = history + f".{len(extra)}.csv"
    r = run(history, *extra, "--csv", csv_path)
    if r.returncode != 0:
        sys.exit(f"fsi_periods.py {' '.join(extra)} failed:\n{r.stdout}\n{r.stderr}")
    with open(csv_path, newline="") as fh:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(fh)]


def main():
    errors = []

    def expect(what, got, want, tol=1e-9):
        if not abs(got - want) <= tol * max(1.0, abs(want)):
            errors.append(f"{what}: {got!r}, expected {want!r}")

    with tempfile.TemporaryDirectory() as root:
        h = os.path.join(root, "synthetic_history.csv")
        write_history(h)
        for extra, ends, cts in (((), [1, 2, 3], [0.2, 0.2, 0.2025]),
                                 (("--phase", "0.75"), [1.75, 2.75, 3.75], [0.2, 0.2, 0.21])):
            rows = table(h, *extra)
            name = " ".join(extra) or "no phase"
            if [r["end_t_over_T"] for r in rows] != ends:
                errors.append(f"{name}: windows end at {[r['end_t_over_T'] for r in rows]}, expected {ends}")
                continue
            for r, ct in zip(rows, cts):
                tag = f"{name}, window ending {r['end_t_over_T']}"
                expect(f"{tag} steps", r["steps"], 40)
                expect(f"{tag} mean C_T", r["mean_C_T"], ct)
                expect(f"{tag} mean C_P", r["mean_C_P"], 1.0)
                expect(f"{tag} mean C_P_root", r["mean_C_P_root"], 0.9)
                expect(f"{tag} tip amplitude ratio", r["tip_amplitude_ratio"], 2.0)
                expect(f"{tag} tip lag", r["tip_phase_lag_deg"], math.degrees(0.5))
                expect(f"{tag} mean sub-iterations", r["mean_subiterations"], 5.5)
        bad = run(h, "--phase", "1.5")
        if bad.returncode == 0 or "--phase" not in bad.stderr:
            errors.append(f"--phase 1.5 accepted or not named (rc {bad.returncode}): {bad.stderr!r}")
    if errors:
        sys.exit("\n".join(errors))
    print("fsi_periods.py: windows, means, amplitude ratio and lag exact on the synthetic history")


if __name__ == "__main__":
    main()
