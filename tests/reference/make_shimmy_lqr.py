#!/usr/bin/env python3
"""LQR gains of Somieski's gear (thesis eq. 2.13, c = -1e5 N.m/rad, k = -40 N.m.s/rad,
V = 100 m/s, Table 2.1 otherwise) for Q = q I, R = 1, q = 1 .. 1e5 (thesis Fig. 5.3),
with scipy.linalg.solve_continuous_are. State order (psi, y, omega), as oleo linearises
models/ShimmyPulse.mo. Used by tests/shimmy_study.rs.

Run from this directory:  python3 make_shimmy_lqr.py   (needs numpy, scipy)
"""
import json

import numpy as np
import scipy.linalg as sla

a, e, I, Fz, c, k, cFa, cMa, sigma, V = 0.1, 0.1, 1.0, 9000.0, -1e5, -40.0, 20.0, -2.0, 0.3, 100.0
kappa = -0.15 * a * a * cFa * Fz
tyre = Fz * (cMa - e * cFa) / (sigma * I)
A = np.array([[0.0, 0.0, 1.0], [V, -V / sigma, e - a], [c / I, tyre, (k + kappa / V) / I]])
B = np.array([[0.0], [0.0], [1.0 / I]])
cases = []
for q in [1, 10, 100, 1000, 10000, 100000]:
    P = sla.solve_continuous_are(A, B, q * np.eye(3), np.eye(1))
    K = B.T @ P
    eig = np.linalg.eigvals(A - B @ K)
    cases.append({"q": q, "K": K[0].tolist(), "max_real": float(max(eig.real))})
with open("shimmy_lqr.json", "w") as f:
    json.dump({"A": A.tolist(), "B": B.tolist(), "cases": cases}, f, indent=1)
