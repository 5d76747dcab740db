#!/usr/bin/python3
"""floquet_peer.py: the SciPy/NumPy peer of floquet and harmonic-balance.
Same monodromy (solve_ivp DOP853 on the (2n)^2 system, rtol 1e-13) and the
same Hill pencil (scipy.linalg.eig) for the damped Mathieu equation.
Prints: seconds per monodromy+eig (mean, and the best run: _best_s),
seconds per pencil solve of size 2(2H+1).
With an LTV samples file (floquet_peer.py REPS FILE H...): the same for
that driveline system (monodromy of the (2n)^2 system by DOP853 on the
trigonometric interpolant, and Hill pencils on the complex basis)."""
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
def timed(f, reps):
    """Mean and best wall time of reps calls of f (the last result too)."""
    ts = []
    for _ in range(reps):
        t0 = time.perf_counter(); r = f(); ts.append(time.perf_counter() - t0)
    return sum(ts) / reps, min(ts), r

mean, best, _ = timed(monodromy, reps)
print("peer_monodromy_s %.6g" % mean)
print("peer_monodromy_best_s %.6g" % best)
for H in (4, 16, 64):
    t0 = time.perf_counter()
    for _ in range(reps): pencil(H)
    print("peer_pencil_H%d_s %.6g" % (H, (time.perf_counter() - t0) / reps))

# ---- the driveline: an LTV samples stream (linearize -o FILE) ----
def read_ltv(path):
    hdr, rows, cols = {}, [], None
    for line in open(path):
        if line.startswith("# columns:"):
            cols = [c.split("[")[0] for c in line.split()[2:]]
        elif line.startswith("#"):
            k, _, v = line[1:].partition("=")
            hdr[k.strip()] = v.strip()
        elif line.strip():
            rows.append([float(x) for x in line.split()])
    X = np.array(rows)
    n, w = int(hdr["ndof"]), float(hdr["omega"])
    get = lambda b: X[:, [cols.index("%s_%d_%d" % (b, i + 1, j + 1)) for i in range(n) for j in range(n)]]
    return n, w, get("M"), get("C"), get("K")

def driveline(path, reps, Hs):
    n, w, Ms, Cs, Ks = read_ltv(path)
    ns, T = Ms.shape[0], 2 * np.pi / w
    # trigonometric interpolation, as floquet: X(t) = Re sum_k c_k e^{i k w t}
    def coef(S):
        c = np.fft.rfft(S, axis=0) / ns
        c[1:(ns + 1) // 2] *= 2
        return c
    cM, cC, cK = coef(Ms), coef(Cs), coef(Ks)
    ks = np.arange(cM.shape[0])
    def rhs(t, y):
        e = np.exp(1j * ks * w * t)
        M = (e @ cM).real.reshape(n, n); C = (e @ cC).real.reshape(n, n); K = (e @ cK).real.reshape(n, n)
        P = y.reshape(2 * n, 2 * n, order="F")
        x, v = P[:n], P[n:]
        return np.vstack([v, -np.linalg.solve(M, K @ x + C @ v)]).ravel(order="F")
    def mono():
        s = solve_ivp(rhs, (0, T), np.eye(2 * n).ravel(order="F"), method="DOP853", rtol=1e-13, atol=1e-15)
        return np.linalg.eigvals(s.y[:, -1].reshape(2 * n, 2 * n, order="F"))
    mean, best, mu = timed(mono, reps)
    print("peer_drive_monodromy_s %.6g" % mean)
    print("peer_drive_monodromy_best_s %.6g" % best)
    print("peer_drive_max_abs_mu %.12g" % max(abs(mu)))
    # Hill on the complex basis e^{i k w t}, k = -H..H (unitarily similar to
    # the real cos/sin basis of lib/hill.c: the same eigenvalues, same size)
    full = lambda c: np.concatenate([c[:1], c[1:] / 2])   # complex coefficient of e^{+ikwt}, k >= 0
    for H in Hs:
        m = 2 * H + 1
        def P(c):
            cf = full(c); out = np.zeros((n * m, n * m), complex)
            for a in range(m):
                for b in range(m):
                    d = a - b
                    if abs(d) >= len(cf): continue
                    blk = cf[d] if d >= 0 else np.conj(cf[-d])
                    out[a * n:(a + 1) * n, b * n:(b + 1) * n] = blk.reshape(n, n)
            return out
        t0 = time.perf_counter()
        for _ in range(reps):
            D = np.kron(np.diag(1j * w * np.arange(-H, H + 1)), np.eye(n))
            PM, PC, PK = P(cM), P(cC), P(cK)
            ML, CL, KL = PM, 2 * PM @ D + PC, PM @ D @ D + PC @ D + PK
            I, Z = np.eye(n * m), np.zeros((n * m, n * m))
            lam, V = eig(np.block([[Z, I], [-KL, -CL]]), np.block([[I, Z], [Z, ML]]))
        print("peer_drive_pencil_H%d_s %.6g" % (H, (time.perf_counter() - t0) / reps))

if len(sys.argv) > 2:
    driveline(sys.argv[2], reps, [int(h) for h in sys.argv[3:]] or [8])
