#!/usr/bin/python3
"""sim_peer.py: the 3-DOF driveline of docs/model.md written with SciPy's
solve_ivp, the peer of bench/sim_bench.sh.  Same kinematics (closed forms),
same Lagrange equations, same parameters (supercritical defaults), same
state (phi, delta_h, twist and their rates), same tolerances.

usage: sim_peer.py METHOD RTOL ATOL T_END DELTA0_DEG [RATE]
prints: wall seconds of the integration alone, RHS evaluations, and the
output speed dthetaL at t = 1, 2, ..., T_END (one per line); with RATE, the
input speed dphi at t = k / RATE, k = 0 .. T_END * RATE, instead (solve_ivp's
t_eval: the method's own dense output, as a user of the peer would sample)."""
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

method, rtol, atol, t_end, d0deg = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
rate = float(sys.argv[6]) if len(sys.argv) > 6 else None

# parameters (datasets/params/supercritical.par)
L, D, rho, G = 3.335, 0.1443, 2800.0, 27e9
dd, dt = 0.65024, 0.0254
Dg, kL, xi = 1.81e-2, 1e7, 2e-4
cL = xi * kL
m = rho * math.pi * D * D / 4 * L
mL = rho * math.pi * dd * dd / 4 * dt
Js = rho * math.pi * D ** 4 / 32 * L
JL = 0.5 * mL * (dd / 2) ** 2
Is = m * (D / 2) ** 2 / 4
kt = G * math.pi * D ** 4 / 32 / L
J = (Js, Js, Js + JL)
mdelta = (m / 4 + m + mL) * L * L + Is
delta0 = math.radians(d0deg)
Tm = 31.168
L2 = L * L


def kin(phi, delta, twist):
    s, c = math.sin(delta), math.cos(delta)
    om = 2 * math.sin(0.5 * delta) ** 2
    sp, cp = math.sin(phi), math.cos(phi)
    s2 = s * s
    Dn = 1 - s2 * cp * cp
    G_ = phi + math.atan2(om * sp * cp, c * cp * cp + sp * sp)
    Gp, Gd = c / Dn, s * sp * cp / Dn
    Gpp = -c * s2 * 2 * sp * cp / Dn ** 2
    Gpd = (-s * Dn + 2 * s * c * c * cp * cp) / Dn ** 2
    Gdd = c * sp * cp * (1 + s2 * cp * cp) / Dn ** 2
    v = G_ + twist
    sv, cv = math.sin(v), math.cos(v)
    E = 1 - s2 * sv * sv
    Fv, Fd = c / E, -s * sv * cv / E
    Fvv = c * s2 * 2 * sv * cv / E ** 2
    Fvd = (-s * E + 2 * s * c * c * sv * sv) / E ** 2
    Fdd = -c * sv * cv * (1 + s2 * sv * sv) / E ** 2
    g = np.zeros((3, 3))
    H = np.zeros((3, 3, 3))
    g[0, 0] = 1
    g[1, 0], g[1, 1] = Gp, Gd
    H[1, 0, 0], H[1, 0, 1], H[1, 1, 0], H[1, 1, 1] = Gpp, Gpd, Gpd, Gdd
    u = (Gp, Gd, 1.0)
    for i in range(3):
        g[2, i] = Fv * u[i] + (Fd if i == 1 else 0)
        for k in range(3):
            h = Fvv * u[i] * u[k] + Fvd * (u[i] * (k == 1) + (i == 1) * u[k]) + (Fdd if i == 1 and k == 1 else 0)
            if i < 2 and k < 2:
                h += Fv * H[1, i, k]
            H[2, i, k] = h
    return g, H


nrhs = 0


def rhs(t, y):
    global nrhs
    nrhs += 1
    z = np.array([y[0], y[1] + delta0, y[2]])
    zd = y[3:6]
    g, H = kin(*z)
    b = np.einsum('a,kac,c->k', zd, H, zd)
    thdL = g[2] @ zd
    TL = -Dg * thdL
    f = np.array([-Tm,
                  kL * L2 * (math.sin(z[1]) - math.sin(delta0)) * math.cos(z[1]) + cL * L2 * math.cos(z[1]) ** 2 * zd[1],
                  kt * z[2] + xi * kt * zd[2]]) - TL * g[2]
    Jv = np.array(J)
    M = (g.T * Jv) @ g
    M[1, 1] += mdelta
    rhsv = -f - g.T @ (Jv * b)
    qdd = np.linalg.solve(M, rhsv)
    return np.concatenate([zd, qdd])


def out_speed(y):
    z = (y[0], y[1] + delta0, y[2])
    g, _ = kin(*z)
    return g[2] @ y[3:6]


if rate is None:
    times = np.arange(1, int(t_end) + 1, dtype=float)
else:
    times = np.arange(0, int(round(t_end * rate)) + 1) / rate
t0 = time.perf_counter()
sol = solve_ivp(rhs, (0, t_end), np.zeros(6), method=method, rtol=rtol, atol=atol, t_eval=times)
wall = time.perf_counter() - t0
if not sol.success:
    sys.exit("sim_peer: " + sol.message)
print(f"{wall:.6f} {nrhs}")
for k in range(len(times)):
    print(f"{out_speed(sol.y[:, k]) if rate is None else sol.y[3, k]:.17g}")
