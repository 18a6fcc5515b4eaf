#!/usr/bin/python3
"""Single-mode model of a start-up damping schedule (structure/startup_damping.hpp): how much of the start-up
transient a schedule leaves, to choose one before a coupled run (validation/heathcote/fsi_plunge.md, "The high-kG
points from a damped start").

Usage:
    /usr/bin/python3 validation/heathcote/startup_damping_model.py R ZETA [ZETA_A HOLD RAMP ...]

The wet first mode, base-excited at r = f/f1 (forcing period 1), from rest:
    q'' + 2 (zeta + zeta_a s(t)) w1 q' + w1^2 q = W^2 cos(W t),   W = 2 pi,  w1 = W / r,
s(t) = 1 until HOLD, 1/2 (1 + cos(pi (t - HOLD) / RAMP)) until HOLD + RAMP, 0 after (the schedule's shape; HOLD
and RAMP in forcing periods). RK4, 400 steps per period. The free part is the distance from the analytic periodic
solution x_p = Re(X e^{iWt}), X = W^2 / (w1^2 - W^2 + 2i zeta w1 W), in (q, q'/w1), relative to |X|. Printed: the
periods a start from rest needs until the free part is below 1 % (exactly ln(100) r / (2 pi zeta)), and for each
schedule (ZETA_A HOLD RAMP triples) the free part left at its end and one and two periods later.
"""
import math
import sys

import numpy as np

STEPS_PER_PERIOD = 400


def free_part_history(r, zeta, zeta_a=0.0, hold=0.0, ramp=0.0, periods=10.0):
    """(t, free part / |X|) after every RK4 step."""
    w = 2.0 * math.pi
    w1 = w / r

    def damping(t):
        if t <= hold:
            s = 1.0
        elif t >= hold + ramp:
            s = 0.0
        else:
            s = 0.5 * (1.0 + math.cos(math.pi * (t - hold) / ramp))
        return 2.0 * (zeta + zeta_a * s) * w1

    def rhs(t, y):
        return np.array([y[1], w * w * math.cos(w * t) - damping(t) * y[1] - w1 * w1 * y[0]])

    x_amp = w * w / complex(w1 * w1 - w * w, 2.0 * zeta * w1 * w)
    h = 1.0 / STEPS_PER_PERIOD
    y = np.zeros(2)
    ts, free = [], []
    for i in range(int(round(periods * STEPS_PER_PERIOD))):
        t = i * h
        k1 = rhs(t, y)
        k2 = rhs(t + h / 2, y + h / 2 * k1)
        k3 = rhs(t + h / 2, y + h / 2 * k2)
        k4 = rhs(t + h, y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t += h
        e = x_amp * complex(math.cos(w * t), math.sin(w * t))
        xp, vp = e.real, (1j * w * e).real
        ts.append(t)
        free.append(math.hypot(y[0] - xp, (y[1] - vp) / w1) / abs(x_amp))
    return np.array(ts), np.array(free)


def periods_to(level, r, zeta, limit=200.0):
    """Periods from rest until the free part stays below `level`."""
    t, e = free_part_history(r, zeta, periods=limit)
    above = np.nonzero(e >= level)[0]
    return float(t[above[-1] + 1]) if above.size and above[-1] + 1 < t.size else float("nan")


def main(argv):
    if len(argv) < 2 or (len(argv) - 2) % 3:
        sys.exit(__doc__)
    r, zeta = float(argv[0]), float(argv[1])
    if not (r > 0 and zeta > 0):
        sys.exit("R and ZETA must be > 0")
    print(f"r = {r}, zeta = {zeta}: from rest {periods_to(0.01, r, zeta):.1f} periods to 1 % "
          f"(ln(100) r / (2 pi zeta) = {math.log(100) * r / (2 * math.pi * zeta):.1f})")
    for i in range(2, len(argv), 3):
        za, hold, ramp = (float(a) for a in argv[i:i + 3])
        end = hold + ramp
        t, e = free_part_history(r, zeta, za, hold, ramp, end + 2.0)
        left = [e[min(np.searchsorted(t, end + k - 1e-9), t.size - 1)] for k in (0, 1, 2)]
        print(f"  zeta_a {za}, held {hold}, removed over {ramp}: free part left at t/T {end:g}, +1, +2: "
              + ", ".join(f"{100 * v:.1f} %" for v in left))


if __name__ == "__main__":
    main(sys.argv[1:])
