#!/usr/bin/env python3
"""References for the planar pendulum: the index-3 Cartesian model's positions and velocities.

Model (angle coordinates, one degree of freedom; independent of any Cartesian DAE):
    theta'' = -(g/L) sin(theta)
    x  =  L sin(theta),            y  = -L cos(theta)          (pivot at the origin, y up)
    vx =  L cos(theta) theta',     vy =  L sin(theta) theta'
    tension = m (g cos(theta) + L theta'^2)   [N], the rod force; in the Cartesian form
        m x'' = -lambda x, m y'' = -lambda y - m g, x^2 + y^2 = L^2
    it is lambda L (lambda = tension / L); with a multiplier on the constraint
    x^2 + y^2 - L^2 = 0 written as m x'' = -2 mu x, mu = tension / (2 L).
Parameters: L = 1 m, m = 1 kg, g = 9.81 m/s^2.
Initial conditions, one file each:
    pendulum.csv             theta(0) = 30 deg = pi/6 from the downward vertical, theta'(0) = 0
                             (x(0) = 0.5, y(0) = -cos(pi/6), at rest)
    pendulum_horizontal.csv  theta(0) = 90 deg, theta'(0) = 0: released from the horizontal
                             (x(0) = L, y(0) = 0, at rest; tests/sim/PendulumHorizontal.mo)
    pendulum_bottom.csv      theta(0) = 0, theta'(0) = 1 rad/s: pushed at the bottom
                             (x(0) = 0, y(0) = -L, vx(0) = 1 m/s; tests/sim/PendulumBottom.mo)
Solver: scipy.integrate.solve_ivp, method Radau, rtol = 1e-10, atol = 1e-12; every output
    instant is an integration end point (no dense-output interpolation).
Output grid: t = 0, 0.01, ..., 5 s (501 rows). Columns: time, x, y, vx, vy, tension;
    13 significant digits.
Cross-checks (printed, asserted): the closed-form solution with w = sqrt(g/L) and the
    Jacobi elliptic functions of parameter k^2 (scipy.special.ellipj),
        from rest at theta0:         theta(t) = 2 asin(k cd(w t)),  k = sin(theta0/2)
        from the bottom at omega0:   theta(t) = 2 asin(k sn(w t)),  k = omega0 / (2 w)
    (cd = cn/dn), and energy conservation.

Run:  python3 make_pendulum.py   (numpy, scipy; writes the CSVs beside this script)
"""
import math
import os

import numpy as np
from scipy.integrate import solve_ivp
from scipy.special import ellipj, ellipk

HERE = os.path.dirname(os.path.abspath(__file__))
L, M, G = 1.0, 1.0, 9.81
THETA0 = math.pi / 6


def f(t, s):
    return [s[1], -(G / L) * math.sin(s[0])]


def jac(t, s):
    return [[0.0, 1.0], [-(G / L) * math.cos(s[0]), 0.0]]


def reference(name, theta0, omega0):
    grid = np.linspace(0.0, 5.0, 501)
    s = np.array([theta0, omega0])
    states = [s]
    for t0, t1 in zip(grid[:-1], grid[1:]):
        sol = solve_ivp(f, (t0, t1), s, method="Radau", rtol=1e-10, atol=1e-12, jac=jac)
        assert sol.success, sol.message
        s = sol.y[:, -1]
        states.append(s)
    th, om = np.array(states).T

    # Closed form.
    w = math.sqrt(G / L)
    if omega0 == 0.0:
        k = math.sin(theta0 / 2)
        sn, cn, dn, _ = ellipj(w * grid, k * k)
        th_exact = 2 * np.arcsin(k * cn / dn)
    else:
        assert theta0 == 0.0
        k = omega0 / (2 * w)
        sn, cn, dn, _ = ellipj(w * grid, k * k)
        th_exact = 2 * np.arcsin(k * sn)
    err = np.abs(th - th_exact).max()
    period = 4 * math.sqrt(L / G) * ellipk(k * k)
    energy = 0.5 * M * (L * om) ** 2 - M * G * L * np.cos(th)
    drift = np.abs(energy - energy[0]).max()
    print(f"{name}: max |theta - closed form| = {err:.2e} rad; energy drift {drift:.2e} J; "
          f"period {period:.12g} s")
    assert err < 1e-8 and drift < 1e-8

    x, y = L * np.sin(th), -L * np.cos(th)
    vx, vy = L * np.cos(th) * om, L * np.sin(th) * om
    tension = M * (G * np.cos(th) + L * om ** 2)
    with open(os.path.join(HERE, name), "w") as out:
        out.write("time,x,y,vx,vy,tension\n")
        for row in zip(grid, x, y, vx, vy, tension):
            out.write(",".join(f"{v:.13g}" for v in row) + "\n")


def main():
    reference("pendulum.csv", THETA0, 0.0)
    reference("pendulum_horizontal.csv", math.pi / 2, 0.0)
    reference("pendulum_bottom.csv", 0.0, 1.0)


if __name__ == "__main__":
    main()
