#!/usr/bin/python3
"""Test of rigid_sweep.py on synthetic load histories with known period statistics.

Two runs (kG 1.0 and 2.0 folders), f = 5 and 7, 40 steps per period, 3 periods:
  C_T = 0.2 + 0.1 sin(2 w t) (+ 0.01 in the third period), C_P = 0.8 + 0.4 cos(2 w t),
  C_L = 3 sin(w t + 0.5).
Expected last-period row: mean C_T 0.21, mean C_P 0.8, eta 0.2625, C_T peak-to-peak 0.2 (the samples hit
the extrema: 2 w t = 4 pi k / 40), |C_L1| 3, phase 0.5 rad against sin(w t), so 0.5 rad - 30 deg against z = z0 sin(w t + 30 deg), dC_T +5 % (0.21 against 0.20), dC_L1 0,
and two unconverged steps counted (kG 1.0 from the log's warnings, kG 2.0 from its steps history). The statistics are exact for these samples
(means over whole periods of harmonics, least squares of an exact harmonic) up to round-off; the table
CSV keeps 6 significant digits, hence the comparison at 1e-5 relative (1e-5 absolute below 1).
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))


def write_run(root, kg, f):
    d = os.path.join(root, f"kG{kg}")
    os.makedirs(d)
    with open(os.path.join(d, "rigid_wing.toml"), "w") as fh:
        fh.write(f"[flow]\nmach = 0.05\n[motion]\nfrequency = {f}\nphase = 30.0\n")
    w = 2 * math.pi * f
    with open(os.path.join(d, "rigid_wing_loads.csv"), "w", newline="") as fh:
        out = csv.writer(fh)
        out.writerow(["step", "time", "C_L", "C_T", "C_P"])
        for k in range(1, 121):
            t = k / (40 * f)
            ct = 0.2 + 0.1 * math.sin(2 * w * t) + (0.01 if k > 80 else 0.0)
            out.writerow([k, repr(t), repr(3 * math.sin(w * t + 0.5)), repr(ct), repr(0.8 + 0.4 * math.cos(2 * w * t))])
    with open(os.path.join(d, "log.txt"), "w") as fh:
        fh.write("step 3 not converged after 10 inner iterations\nok\nstep 9 not converged after 10 inner\n")
    if kg == "2.0":  # the steps history takes precedence over the log: two unconverged of 120 there too
        with open(os.path.join(d, "rigid_wing_steps.csv"), "w", newline="") as fh:
            out = csv.writer(fh)
            out.writerow(["step", "converged"])
            for k in range(1, 121):
                out.writerow([k, "0" if k in (5, 77) else "1"])


def main():
    with tempfile.TemporaryDirectory() as root:
        write_run(root, "2.0", 7.0)
        write_run(root, "1.0", 5.0)
        r = subprocess.run([sys.executable, os.path.join(here, "rigid_sweep.py"), root], capture_output=True,
                           text=True)
        if r.returncode != 0:
            sys.exit(f"rigid_sweep.py failed:\n{r.stdout}\n{r.stderr}")
        with open(os.path.join(root, "rigid_wing_sweep.csv"), newline="") as fh:
            rows = list(csv.DictReader(fh))
        expect = dict(periods=3, CT=0.21, CP=0.8, eta=0.2625, CT_p2p=0.2, CL1=3.0,
                      CL1_phase_deg=math.degrees(0.5) - 30.0, dCT_pct=5.0, dCL1_pct=0.0, unconverged_steps=2)
        errors = []
        if [float(x["kG"]) for x in rows] != [1.0, 2.0]:
            errors.append(f"rows not sorted by kG: {[x['kG'] for x in rows]}")
        for row in rows:
            for k, v in expect.items():
                got = float(row[k])
                if abs(got - v) > 1e-5 * max(abs(v), 1.0):
                    errors.append(f"kG {row['kG']}: {k} = {got}, expected {v}")
        if not os.path.isfile(os.path.join(root, "rigid_wing_sweep.png")):
            errors.append("no plot written")
        if errors:
            sys.exit("\n".join(errors))
    print("rigid_sweep.py: all statistics as constructed")


if __name__ == "__main__":
    main()
