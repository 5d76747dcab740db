#!/usr/bin/python3
"""care_cases.py [COUNT [SEED]]: random stabilisable Riccati problems and
scipy.linalg.solve_continuous_are's solutions, for tests/unit/test_riccati.c.

Writes COUNT (default 60) cases to stdout, each as five lines after a header
line, every matrix COLUMN-major on one line with %.17g (exact round trip):

    case K n m kind
    A a11 a21 ... (n*n)
    B ...         (n*m)
    Q ...         (n*n)
    R ...         (m*m)
    P ...         (n*n, scipy's solution)

Exit 0, or 77 when numpy/scipy are missing (the C test turns that into a
TAP skip).

The cases (seeded, so every run writes the same ones): n from 1 to 8, m from
1 to n, A with entries N(0, s^2), s log-uniform in [0.3, 3] (about half its
eigenvalues unstable), B N(0, 1); Q = C'C with C r x n, r from 1 to n (rank
deficient Q is allowed: detectability holds generically), or Q = I; R = L L'
+ 0.1 I, m x m.  Kind "ctrb" is that; kind "stab" (one case in four, n >= 2)
is stabilisable but NOT controllable: A = V [[A11, A12], [0, A22]] V', B = V
[B1; 0] with A22 Hurwitz (eigenvalues in [-3, -0.2]) and V a random
orthogonal matrix, so the PBH test must pass on the unstable modes of A11
and skip the uncontrollable stable ones.

A draw is kept only if scipy's own solution is sound: relative residual
||A'P + PA - P B R^-1 B' P + Q||_F / ||P||_F < 1e-11, A - B K Hurwitz, and
||P||_F < 1e6 (a nearly uncontrollable unstable mode makes P huge and both
solvers' answers sensitive: that is a test of conditioning, not of the
solver).  Every kept draw is printed; none is edited.
"""
import sys

try:
    import numpy as np
    from scipy import linalg
except ImportError as exc:  # pragma: no cover
    print("# scipy absent (%s): install Debian's python3-scipy" % exc)
    sys.exit(77)

COUNT = int(sys.argv[1]) if len(sys.argv) > 1 else 60
SEED = int(sys.argv[2]) if len(sys.argv) > 2 else 20240909


def orth(rng, n):
    q, r = np.linalg.qr(rng.standard_normal((n, n)))
    return q * np.sign(np.diag(r))


def draw(rng):
    n = int(rng.integers(1, 9))
    m = int(rng.integers(1, n + 1))
    s = np.exp(rng.uniform(np.log(0.3), np.log(3.0)))
    kind = "ctrb"
    if n >= 2 and rng.random() < 0.25:
        kind = "stab"
        nu = int(rng.integers(1, n))          # uncontrollable (stable) part
        nc = n - nu
        m = min(m, nc)
        a11 = s * rng.standard_normal((nc, nc))
        a12 = s * rng.standard_normal((nc, nu))
        w = orth(rng, nu)
        a22 = w @ np.diag(-rng.uniform(0.2, 3.0, nu)) @ w.T
        a = np.block([[a11, a12], [np.zeros((nu, nc)), a22]])
        b = np.vstack([rng.standard_normal((nc, m)), np.zeros((nu, m))])
        v = orth(rng, n)
        a, b = v @ a @ v.T, v @ b
    else:
        a = s * rng.standard_normal((n, n))
        b = rng.standard_normal((n, m))
    if rng.random() < 0.3:
        q = np.eye(n)
    else:
        r_ = int(rng.integers(1, n + 1))
        c = rng.standard_normal((r_, n))
        q = c.T @ c
    l = rng.standard_normal((m, m))
    r = l @ l.T + 0.1 * np.eye(m)
    return kind, a, b, q, r


def sound(a, b, q, r, p):
    k = np.linalg.solve(r, b.T @ p)
    res = a.T @ p + p @ a - p @ b @ k + q
    np_ = np.linalg.norm(p)
    if not np.all(np.isfinite(p)) or np_ >= 1e6 or np.linalg.norm(res) >= 1e-11 * np_:
        return False
    return np.max(np.linalg.eigvals(a - b @ k).real) < 0


def row(tag, x):
    return tag + " " + " ".join("%.17g" % v for v in np.asarray(x).flatten(order="F"))


def main():
    rng = np.random.default_rng(SEED)
    k = 0
    while k < COUNT:
        kind, a, b, q, r = draw(rng)
        try:
            p = linalg.solve_continuous_are(a, b, q, r)
        except (np.linalg.LinAlgError, ValueError):
            continue
        if not sound(a, b, q, r, p):
            continue
        n, m = b.shape
        print("case %d %d %d %s" % (k, n, m, kind))
        for tag, x in (("A", a), ("B", b), ("Q", q), ("R", r), ("P", p)):
            print(row(tag, x))
        k += 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
