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
J0, J1, J2 = J


def rhs(t, y):
    """The Lagrange equations in scalar Python: for a 3 x 3 system plain
    floats are several times faster than numpy's small-array calls, which is
    what a SciPy user tuning the peer would write (the numpy form of kin()
    above is the same model and serves the output)."""
    global nrhs
    nrhs += 1
    phi, delta, twist, p1, d1, w1 = y[0], y[1] + delta0, y[2], y[3], y[4], y[5]
    s, c = math.sin(delta), math.cos(delta)
    om = 2 * math.sin(0.5 * delta) ** 2
    sp, cp = math.sin(phi), math.cos(phi)
    s2 = s * s
    Dn = 1 - s2 * cp * cp
    Dn2 = Dn * Dn
    G_ = phi + math.atan2(om * sp * cp, c * cp * cp + sp * sp)
    Gp, Gd = c / Dn, s * sp * cp / Dn
    Gpp = -c * s2 * 2 * sp * cp / Dn2
    Gpd = (-s * Dn + 2 * s * c * c * cp * cp) / Dn2
    Gdd = c * sp * cp * (1 + s2 * cp * cp) / Dn2
    v = G_ + twist
    sv, cv = math.sin(v), math.cos(v)
    E = 1 - s2 * sv * sv
    E2 = E * E
    Fv, Fd = c / E, -s * sv * cv / E
    Fvv = c * s2 * 2 * sv * cv / E2
    Fvd = (-s * E + 2 * s * c * c * sv * sv) / E2
    Fdd = -c * sv * cv * (1 + s2 * sv * sv) / E2
    # rows of g: g0 = (1, 0, 0), g1 = (Gp, Gd, 0), g2 = (Fv Gp, Fv Gd + Fd, Fv)
    a0, a1, a2 = Fv * Gp, Fv * Gd + Fd, Fv
    b1 = Gpp * p1 * p1 + 2 * Gpd * p1 * d1 + Gdd * d1 * d1
    wv = Gp * p1 + Gd * d1 + w1
    b2 = Fvv * wv * wv + 2 * Fvd * wv * d1 + Fdd * d1 * d1 + Fv * b1
    thdL = a0 * p1 + a1 * d1 + a2 * w1
    TL = -Dg * thdL
    cd = math.cos(delta)
    f0 = -Tm - TL * a0
    f1 = kL * L2 * (s - math.sin(delta0)) * cd + cL * L2 * cd * cd * d1 - TL * a1
    f2 = kt * twist + xi * kt * w1 - TL * a2
    r0 = -f0 - (J0 * 0 + J1 * Gp * b1 + J2 * a0 * b2)
    r1 = -f1 - (J1 * Gd * b1 + J2 * a1 * b2)
    r2 = -f2 - J2 * a2 * b2
    m00 = J0 + J1 * Gp * Gp + J2 * a0 * a0
    m01 = J1 * Gp * Gd + J2 * a0 * a1
    m02 = J2 * a0 * a2
    m11 = J1 * Gd * Gd + J2 * a1 * a1 + mdelta
    m12 = J2 * a1 * a2
    m22 = J2 * a2 * a2
    # M symmetric positive definite: Cramer's rule on the 3 x 3
    c00 = m11 * m22 - m12 * m12
    c01 = m02 * m12 - m01 * m22
    c02 = m01 * m12 - m02 * m11
    det = m00 * c00 + m01 * c01 + m02 * c02
    c11 = m00 * m22 - m02 * m02
    c12 = m01 * m02 - m00 * m12
    c22 = m00 * m11 - m01 * m01
    return [p1, d1, w1,
            (c00 * r0 + c01 * r1 + c02 * r2) / det,
            (c01 * r0 + c11 * r1 + c12 * r2) / det,
            (c02 * r0 + c12 * r1 + c22 * r2) / det]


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
