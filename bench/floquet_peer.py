#!/usr/bin/python3
"""floquet_peer.py: the SciPy/NumPy peer of floquet and harmonic-balance.
Same monodromy (solve_ivp DOP853 on the (2n)^2 system, rtol 1e-13) and the
same Hill pencil (scipy.linalg.eig) for the damped Mathieu equation.
Prints: seconds per monodromy+eig, seconds per pencil solve of size 2(2H+1)."""
import sys, time
import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import eig

a, q, c = 4.5, 1.0, 0.1
T = np.pi

def rhs(t, y):
    P = y.reshape(2, 2, order="F")
    A = np.array([[0.0, 1.0], [-(a - 2 * q * np.cos(2 * t)), -c]])
    return (A @ P).ravel(order="F")

def monodromy():
    s = solve_ivp(rhs, (0, T), np.eye(2).ravel(order="F"), method="DOP853", rtol=1e-13, atol=1e-15)
    P = s.y[:, -1].reshape(2, 2, order="F")
    return np.linalg.eigvals(P)

def pencil(H):
    nb = 2 * H + 1
    ks = [0] + [k for k in range(1, H + 1) for _ in (0, 1)]
    sn = [0] + [s for _ in range(1, H + 1) for s in (0, 1)]
    # multiplication by cos 2t (w = 2: harmonic 1) and the derivative on the real basis
    P = np.zeros((nb, nb)); D = np.zeros((nb, nb))
    def idx(k, s):
        return 0 if k == 0 else 2 * k - 1 + s
    for b in range(nb):
        k, s = ks[b], sn[b]
        for kk in (k - 1, k + 1):
            kk2, sg = abs(kk), (1 if kk >= 0 else -1)
            if kk2 > H: continue
            if s == 0:
                w = 1.0 if kk2 == 0 or k == 0 else 0.5
                if k == 0: w = 0.5 if kk2 > 0 else 1
                P[idx(kk2, 0), b] += w if kk2 > 0 else (0.5 if k > 0 else 1)
            else:
                if kk2 > 0: P[idx(kk2, 1), b] += 0.5 * sg
        if k > 0 and s == 0:
            D[b + 1, b] = -2 * k; D[b, b + 1] = 2 * k
    I = np.eye(nb)
    ML, CL, KL = I, 2 * D + c * I, D @ D + c * D + a * I - 2 * q * P
    Z = np.zeros((nb, nb))
    A = np.block([[Z, I], [-KL, -CL]]); B = np.block([[I, Z], [Z, ML]])
    return eig(A, B)

reps = int(sys.argv[1]) if len(sys.argv) > 1 else 5
t0 = time.perf_counter()
for _ in range(reps): monodromy()
print("peer_monodromy_s %.6g" % ((time.perf_counter() - t0) / reps))
for H in (4, 16, 64):
    t0 = time.perf_counter()
    for _ in range(reps): pencil(H)
    print("peer_pencil_H%d_s %.6g" % (H, (time.perf_counter() - t0) / reps))
