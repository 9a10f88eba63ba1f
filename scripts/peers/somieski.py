"""Somieski's shimmy model (models/ShimmySomieski.mo) as the 3-state ODE, for the peer
comparison of scripts/bench-peers.  Usage:

  python somieski.py casadi|bdf|radau STOP INTERVAL RTOL ATOL OUT.csv [chain N]

Prints `setup SECONDS` and `solve SECONDS` (in-process) and `steps N` where known, and
writes time plus the state columns (psi, omega, y; for the chain mass[i].s, mass[i].v).
The chain is N masses (m = 1) and N spring-dampers (c = 1e4, d = 2) from a wall, every
spring stretched by 1 mm at t = 0 (scripts/bench-scaling's `chain` family).
"""
import sys
import time

t_import = time.perf_counter()
import numpy as np

kind, stop, interval, rtol, atol, out = sys.argv[1], *map(float, sys.argv[2:6]), sys.argv[6]
chain = len(sys.argv) > 8 and sys.argv[7] == "chain"
n_chain = int(sys.argv[8]) if chain else 0
n_out = int(np.floor(stop / interval + 1e-9))
grid = np.array([k * interval for k in range(n_out + 1)])
grid[-1] = min(grid[-1], stop)

pi = np.pi
a, e, I_z, F_z, c, k = 0.1, 0.1, 1.0, 9000.0, -1e4, -40.0
c_Fa, c_Ma = 20.0, -2.0
kappa = -0.15 * a**2 * c_Fa * F_z
sigma, alpha_g, zeta, V, u = 0.3, 10 * pi / 180, 5 * pi / 180, 100.0, 0.0


def somieski_np(x):
    psi, omega, y = x
    alpha = y / sigma
    F_y = c_Fa * F_z * min(max(alpha, -zeta), zeta)
    M_z = c_Ma * F_z * alpha_g / pi * (np.sin(pi * alpha / alpha_g) if abs(alpha) < alpha_g else 0.0)
    M = c * psi + k * omega + (M_z - e * F_y) + kappa / V * omega + u
    return np.array([omega, M / I_z, V * psi + (e - a) * omega - V / sigma * y])


def somieski_jac(x):
    psi, omega, y = x
    alpha = y / sigma
    dF = c_Fa * F_z if abs(alpha) <= zeta else 0.0
    dM = c_Ma * F_z * alpha_g / pi * (pi / alpha_g) * np.cos(pi * alpha / alpha_g) if abs(alpha) < alpha_g else 0.0
    return np.array([[0, 1, 0], [c / I_z, (k + kappa / V) / I_z, (dM - e * dF) / (sigma * I_z)],
                     [V, e - a, -V / sigma]])


# The chain: x = (s_1..s_N, v_1..v_N), s measured from the wall.
cc, dd, mm = 1e4, 2.0, 1.0


def chain_np(x):
    n = n_chain
    s, v = x[:n], x[n:]
    ds = np.diff(np.concatenate(([0.0], s)))
    dv = np.diff(np.concatenate(([0.0], v)))
    f = cc * ds + dd * dv  # spring i pulls mass i-1 forward, mass i back
    acc = (np.concatenate((f[1:], [0.0])) - f) / mm
    return np.concatenate((v, acc))


def chain_jac(x):
    n = n_chain
    K = np.zeros((n, n))
    for i in range(n):
        K[i, i] = -2.0 if i < n - 1 else -1.0
        if i > 0:
            K[i, i - 1] = 1.0
        if i < n - 1:
            K[i, i + 1] = 1.0
    J = np.zeros((2 * n, 2 * n))
    J[:n, n:] = np.eye(n)
    J[n:, :n] = cc / mm * K
    J[n:, n:] = dd / mm * K
    return J


if chain:
    x0 = np.concatenate((1e-3 * np.arange(1, n_chain + 1), np.zeros(n_chain)))
    f_np, jac_np = chain_np, chain_jac
    names = [f"mass[{i + 1}].s" for i in range(n_chain)] + [f"mass[{i + 1}].v" for i in range(n_chain)]
    # oleo's atol: 0.01 rtol nominal; positions ~ s_rel (nominal 1e-4), velocities 1.
    atol_v = np.concatenate((np.full(n_chain, atol * 1e-4), np.full(n_chain, atol)))
else:
    x0 = np.array([0.0, 0.0, 1e-3])
    f_np, jac_np = somieski_np, somieski_jac
    names = ["psi", "omega", "y"]
    atol_v = atol
steps = None
t0 = time.perf_counter()
if kind == "casadi":
    import casadi as ca

    nx = len(x0)
    x = ca.SX.sym("x", nx)
    if chain:
        n = n_chain
        s, v = x[:n], x[n:]
        f = [cc * (s[i] - (s[i - 1] if i else 0)) + dd * (v[i] - (v[i - 1] if i else 0)) for i in range(n)]
        acc = [((f[i + 1] if i + 1 < n else 0) - f[i]) / mm for i in range(n)]
        ode = ca.vertcat(v, *acc)
    else:
        psi, omega, y = x[0], x[1], x[2]
        alpha = y / sigma
        F_y = c_Fa * F_z * ca.fmin(ca.fmax(alpha, -zeta), zeta)
        M_z = c_Ma * F_z * alpha_g / pi * ca.if_else(ca.fabs(alpha) < alpha_g, ca.sin(pi * alpha / alpha_g), 0)
        M = c * psi + k * omega + (M_z - e * F_y) + kappa / V * omega + u
        ode = ca.vertcat(omega, M / I_z, V * psi + (e - a) * omega - V / sigma * y)
    opts = {"reltol": rtol, "abstol": float(np.min(atol_v)), "max_num_steps": 200000}
    F = ca.integrator("F", "idas", {"x": x, "ode": ode}, 0.0, list(grid[1:]), opts)
    t1 = time.perf_counter()
    res = F(x0=x0)
    xs = np.hstack((np.array(x0).reshape(-1, 1), np.array(res["xf"])))
    t2 = time.perf_counter()
    try:
        steps = int(F.stats()["nsteps"])
    except Exception:
        steps = None
else:
    from scipy.integrate import solve_ivp

    t1 = time.perf_counter()
    sol = solve_ivp(lambda t, x: f_np(x), (0.0, stop), x0, method=kind.upper() if kind == "bdf" else "Radau",
                    t_eval=grid, rtol=rtol, atol=atol_v, jac=lambda t, x: jac_np(x))
    t2 = time.perf_counter()
    if sol.status != 0:
        sys.exit(f"solve_ivp failed: {sol.message}")
    xs = sol.y
    steps = None
    print(f"nfev {sol.nfev}")
with open(out, "w") as fo:
    fo.write("time," + ",".join(names) + "\n")
    for j, t in enumerate(grid):
        fo.write(repr(float(t)) + "," + ",".join(repr(float(v)) for v in xs[:, j]) + "\n")
print(f"import {t0 - t_import:.6f}")
print(f"setup {t1 - t0:.6f}")
print(f"solve {t2 - t1:.6f}")
if steps is not None:
    print(f"steps {steps}")
