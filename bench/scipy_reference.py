#!/usr/bin/python3
"""The paper crossing as a plain SciPy script would solve it, for comparison
with bench_solver: MODEL.md's equations for the paper vehicle at v0 = 20 m/s,
a = 0, 3 modes, solve_ivp's RK45 at rtol 1e-8, atol 1e-10, split at the axle
events, sampled every 5 ms. Prints its wall time and peak mid-span deflection
(which should match `vbi run cases/paper.ini` to about 1e-6).

    /usr/bin/python3 bench/scipy_reference.py      (Debian's python3-scipy)
"""
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

L, m, EI, N = 100.0, 15.3e3, 1.72e11, 3
mb, I, lam = 32025.0, 82615.67, 3.624
ma = np.array([945.0, 480.0])            # rear, front
kt = np.array([1.9e6, 9.5e5])
ct = np.array([0.0, 0.0])
ks = np.array([4.8e5, 1.7e5])
cs = np.array([1.4e4, 1.7e5])
g, v0, acc, xf0 = 9.81, 20.0, 0.0, 0.0
d = np.array([lam / 2, lam / 2])         # d_r, d_f
W = np.array([(ma[0] + mb * d[1] / lam) * g, (ma[1] + mb * d[0] / lam) * g])
n = np.arange(1, N + 1)
omega = (n * math.pi / L) ** 2 * math.sqrt(EI / m)


def rhs(t, y, on):
    u, ud = y[0:4], y[4:8]
    q, qd = y[8:8 + N], y[8 + N:]
    xf = xf0 + v0 * t + 0.5 * acc * t * t
    v = v0 + acc * t
    x = np.array([xf - lam, xf])
    z = np.array([u[2] - d[0] * u[3], u[2] + d[1] * u[3]])
    zd = np.array([ud[2] - d[0] * ud[3], ud[2] + d[1] * ud[3]])
    ydot = np.empty_like(y)
    ydot[0:8] = np.concatenate([ud, np.zeros(4)])
    load = np.zeros(N)
    for i in range(2):
        r = rd = slope = 0.0
        if on[i]:
            phi = np.sin(n * math.pi * x[i] / L)
            dphi = n * math.pi / L * np.cos(n * math.pi * x[i] / L)
            r, slope = phi @ q, dphi @ q
            rd = phi @ qd + v * slope
        S = ks[i] * (z[i] - u[i]) + cs[i] * (zd[i] - ud[i])
        T = kt[i] * (u[i] - r) + ct[i] * (ud[i] - rd)
        F = W[i] / g * acc
        ydot[4 + i] = (S - T + F * slope) / ma[i]
        if on[i]:
            load += 2.0 / (m * L) * (W[i] + T - F * slope) * phi
        if i == 0:
            S_r = S
        else:
            S_f = S
    ydot[6] = (-S_r - S_f) / mb
    ydot[7] = (d[0] * S_r - d[1] * S_f) / I
    ydot[8:8 + N] = qd
    ydot[8 + N:] = load - omega ** 2 * q
    return ydot


def crossing():
    events = [lam / v0, L / v0]            # rear entry, front exit
    t_end = (L + lam) / v0
    bounds = [0.0] + events + [t_end]
    y = np.zeros(8 + 2 * N)
    peak = 0.0
    mid = np.sin(n * math.pi / 2)
    for k in range(len(bounds) - 1):
        t0, t1 = bounds[k], bounds[k + 1]
        tm = 0.5 * (t0 + t1)
        xf = xf0 + v0 * tm
        on = [0 <= xf - lam <= L, 0 <= xf <= L]
        grid = 0.005 * np.arange(math.ceil(t0 / 0.005), math.floor(t1 / 0.005) + 1)
        grid = np.append(grid[(grid >= t0) & (grid < t1)], t1)
        sol = solve_ivp(rhs, (t0, t1), y, method='RK45', rtol=1e-8, atol=1e-10,
                        t_eval=grid, args=(on,))
        y = sol.y[:, -1]
        peak = max(peak, float((mid @ sol.y[8:8 + N]).max()))
    return peak


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        peak = crossing()
        times.append(time.perf_counter() - t0)
    times.sort()
    print(f"scipy solve_ivp RK45, paper crossing: median {1e3 * times[len(times) // 2]:.1f} ms "
          f"over {repeats} runs, peak w_mid on the 5 ms grid {1e3 * peak:.6f} mm")


if __name__ == '__main__':
    main()
