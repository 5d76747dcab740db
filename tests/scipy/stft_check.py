#!/usr/bin/python3
"""stft_check.py STFT_BINARY [WORKDIR]: our stft against scipy.signal.spectrogram.

Runs the stft tool on test signals for each option combination of interest and
compares every number with scipy.signal.spectrogram on the same samples.
Prints one '# ...' line per combination and exits 0 when all agree, 1 when one
does not, 77 when scipy is missing (tests/cli/stft.sh turns that into a TAP
skip).

Tolerances, and why:
  psd, magnitude, complex: max |ours - scipy| <= 1e-10 * max |scipy|.  Both
    sides do the same arithmetic in double precision with different FFTs
    (FFTW, pocketfft): differences of a few 1e-16 relative to the largest
    bin, times log2(nfft); the text stream round-trips (%.17g).  1e-10 leaves
    room for that and still catches any convention error (a factor 2, a
    window off by one sample, a wrong scale) by many orders of magnitude.
  angle: compared where |X| > 1e-6 max |X| (elsewhere the phase of a
    rounding-level number is noise), modulo 2 pi, to 1e-7 rad (the absolute
    error 1e-16 max|X| over |X| >= 1e-6 max|X| gives 1e-10 rad).
  dB: compared where the linear value > 1e-8 of the maximum, to 1e-5 dB
    (a relative error of 1e-16/1e-8 is 4e-8 dB).
  times, frequencies: 1e-12 relative.
"""
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np
    from scipy import signal
except ImportError as exc:  # pragma: no cover
    print("# scipy absent (%s): install Debian's python3-scipy" % exc)
    sys.exit(77)

STFT = sys.argv[1]
WORK = sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="stft_check.")

FS = 1000.0
T0 = 2.5


def make_signal(n, seed):
    """Chirp + tone + trend + offset + noise: every convention shows."""
    rng = np.random.default_rng(seed)
    j = np.arange(n)
    t = T0 + j / FS
    tt = j / FS
    x = (np.sin(2 * np.pi * (40.3 * tt + 30 * tt * tt)) + 0.3 * np.cos(2 * np.pi * 123.4 * tt)
         + 0.002 * j + 0.7 + 0.05 * rng.standard_normal(n))
    return t, x


def write_stream(path, t, x):
    with open(path, "w") as f:
        f.write("# tool = stft_check\n# columns: t[s] x[rad/s] y[rad]\n")
        for a, b in zip(t, x):
            f.write("%.17g %.17g 0\n" % (a, b))


def scipy_window(w):
    if w.startswith("kaiser:"):
        return ("kaiser", float(w.split(":")[1]))
    return w


def scipy_detrend(opt):
    d = opt.get("detrend", "constant")
    return False if d == "none" else d


def run(path, args):
    cmd = [STFT, "-c", "x"] + args + [path]
    out = subprocess.run(cmd, check=True, stdout=subprocess.PIPE).stdout.decode()
    rows = np.array([[float(v) for v in ln.split()] for ln in out.splitlines()
                     if ln and not ln.startswith("#")])
    head = dict(ln[2:].split(" = ", 1) for ln in out.splitlines() if ln.startswith("# ") and " = " in ln)
    return rows, head


def check(path, x, opt):
    """opt: dict of our option -> value; returns (ok, message)."""
    win = opt.get("window", "hann")
    nperseg = opt.get("nperseg", 2048)
    noverlap = opt.get("noverlap")
    nfft = opt.get("nfft")
    mode = opt.get("mode", "psd")
    db = opt.get("db", False)
    args = []
    for k, v in opt.items():
        if k == "db":
            args.append("--db")
        else:
            args += ["--" + k, str(v)]
    rows, head = run(path, args)
    f, t, S = signal.spectrogram(x, fs=FS, window=scipy_window(win), nperseg=nperseg,
                                 noverlap=noverlap, nfft=nfft,
                                 detrend=scipy_detrend(opt), scaling=opt.get("scaling", "density"),
                                 mode=mode)
    nf, nt = S.shape
    width = 4 if mode == "complex" else 3
    if rows.shape != (nf * nt, width):
        return False, "shape %s, scipy %d frames x %d bins" % (rows.shape, nt, nf)
    r = rows.reshape(nt, nf, width)
    err_t = np.max(np.abs(r[:, 0, 0] - (T0 + t))) / (T0 + t[-1])
    err_f = np.max(np.abs(r[0, :, 1] - f)) / max(f[-1], 1.0)
    if mode == "complex":
        ours = r[:, :, 2] + 1j * r[:, :, 3]
    else:
        ours = r[:, :, 2]
    ref = S.T
    if mode == "angle":
        _, _, C = signal.spectrogram(x, fs=FS, window=scipy_window(win), nperseg=nperseg,
                                     noverlap=noverlap, nfft=nfft,
                                     detrend=scipy_detrend(opt),
                                     scaling=opt.get("scaling", "density"), mode="complex")
        mag = np.abs(C.T)
        sel = mag > 1e-6 * mag.max()
        d = np.angle(np.exp(1j * (ours - ref)))[sel]
        err, tol = np.max(np.abs(d)), 1e-7
    elif db:
        lin = ref
        ref = (10 if mode == "psd" else 20) * np.log10(lin)
        sel = lin > 1e-8 * lin.max()
        err, tol = np.max(np.abs(ours - ref)[sel]), 1e-5
    else:
        err, tol = np.max(np.abs(ours - ref)) / np.max(np.abs(ref)), 1e-10
    good = err <= tol and err_t <= 1e-12 and err_f <= 1e-12
    # the header's window numbers against scipy's window
    w = signal.get_window(scipy_window(win), nperseg)
    cg, enbw = w.sum() / nperseg, nperseg * (w * w).sum() / w.sum() ** 2
    err_w = max(abs(float(head["coherent_gain"]) - cg) / cg, abs(float(head["enbw_bins"]) - enbw) / enbw)
    good = good and err_w <= 1e-12
    return good, "%-70s err %.2e (tol %.0e), t %.1e, f %.1e, cg/enbw %.1e" % (
        " ".join(args), err, tol, err_t, err_f, err_w)


def check_binary(path, x):
    """--binary carries the same numbers as the text form."""
    args = ["--nperseg", "256", "--mode", "complex"]
    rows, head = run(path, args)
    out = os.path.join(WORK, "b.bin")
    subprocess.run([STFT, "-c", "x", "--binary", "-o", out] + args + [path], check=True)
    with open(out, "rb") as fb:
        text = fb.read(4096).decode("ascii", "replace")
    skip = int([ln for ln in text.splitlines() if ln.startswith("# binary_skip = ")][0].split(" = ")[1])
    b = np.fromfile(out, dtype=np.float64, offset=skip).reshape(-1, 4)
    good = b.shape == rows.shape and np.array_equal(b, rows)
    return good, "--binary %s: %s records, identical to the text form: %s" % (
        " ".join(args), b.shape, good)


def main():
    os.makedirs(WORK, exist_ok=True)
    t, x = make_signal(3000, 1)
    path = os.path.join(WORK, "sig.txt")
    write_stream(path, t, x)
    base = {"nperseg": 256}
    combos = []
    for w in ["hann", "hamming", "blackman", "boxcar", "kaiser:8.6", "kaiser:0.5"]:
        for d in ["none", "constant", "linear"]:
            combos.append(dict(base, window=w, detrend=d))
    for m in ["psd", "magnitude", "angle", "complex"]:
        for s in ["density", "spectrum"]:
            for nfft in [256, 400, 401]:
                combos.append(dict(base, mode=m, scaling=s, nfft=nfft))
    combos += [
        {"nperseg": 200, "noverlap": 150},
        {"nperseg": 255, "noverlap": 0, "window": "blackman"},
        {"nperseg": 255, "nfft": 301, "detrend": "linear", "window": "kaiser:14"},
        {"nperseg": 1, "noverlap": 0, "detrend": "none"},
        {"nperseg": 3000, "noverlap": 10},
        {"nperseg": 2048},
        dict(base, db=True),
        dict(base, mode="magnitude", db=True, scaling="spectrum"),
    ]
    nbad = 0
    for c in combos:
        good, msg = check(path, x, c)
        nbad += not good
        print("# %s %s" % ("ok  " if good else "FAIL", msg))
    good, msg = check_binary(path, x)
    nbad += not good
    print("# %s %s" % ("ok  " if good else "FAIL", msg))
    print("# %d of %d combinations agree with scipy %s" % (len(combos) + 1 - nbad, len(combos) + 1,
                                                        signal.__name__ and __import__("scipy").__version__))
    sys.exit(1 if nbad else 0)


main()
