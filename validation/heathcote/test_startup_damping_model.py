#!/usr/bin/python3
"""Test of startup_damping_model.py against answers it did not produce.

From rest (q = q' = 0) the free part of the model is exactly -x_p(0), -x_p'(0) propagated by the damped free
vibration, whose (q, q'/w1) norm decays as e^(-zeta w1 t) times a factor within sqrt((1 + zeta)/(1 - zeta)) of 1
(the free vibration's energy-norm ripple); so the free part / |X| at whole periods lies within that factor of
e^(-zeta w1 t), and the periods to 1 % within a period's ripple of ln(100) r / (2 pi zeta). A schedule with
zeta_a = 0 is the start from rest to round-off.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import startup_damping_model as m  # noqa: E402

errors = []
r, zeta = 1.79, 0.04
w1 = 2 * math.pi / r
t, e = m.free_part_history(r, zeta, periods=6.0)
ripple = math.sqrt((1 + zeta) / (1 - zeta))
for k in range(1, 7):
    i = k * m.STEPS_PER_PERIOD - 1
    exact = math.exp(-zeta * w1 * t[i])
    if not (exact / ripple * 0.999 <= e[i] <= exact * ripple * 1.001):  # 0.1 %: RK4 at 400 steps per period
        errors.append(f"from rest, t = {t[i]}: free part {e[i]}, expected {exact} within x{ripple}")
formula = math.log(100) * r / (2 * math.pi * zeta)
got = m.periods_to(0.01, r, zeta)
if abs(got - formula) > 1.0:  # the ripple's effect on the crossing: under one free period (r/1 forcing periods)
    errors.append(f"periods to 1 %: {got}, expected {formula} within 1")
t0, e0 = m.free_part_history(r, zeta, 0.0, 1.0, 3.0, periods=4.0)
if max(abs(a - b) for a, b in zip(e0, e[: len(e0)])) > 1e-14:
    errors.append("zeta_a = 0 differs from the start from rest")
if errors:
    sys.exit("\n".join(errors))
print("startup_damping_model.py: from-rest decay, 1 % crossing and the zero schedule as expected")
