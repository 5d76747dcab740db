#!/usr/bin/python3
"""stft_peer.py N NPERSEG NOVERLAP REPS TEXTFILE: scipy.signal.spectrogram, the peer.

Prints two times in seconds, best of REPS:
  compute      spectrogram() on the in-memory signal (same formula as
               bench/fftw_loop.c), hann, detrend constant, density, psd
  end_to_end   np.loadtxt of TEXTFILE (the stream stft reads), spectrogram,
               and the t f value rows written with np.savetxt (%.17g) to
               /dev/null: the same job as `stft FILE > /dev/null`
"""
import sys
import time

import numpy as np
from scipy import signal

n, nperseg, noverlap, reps = (int(a) for a in sys.argv[1:5])
path = sys.argv[5]
t = np.arange(n) / 1000.0
x = np.sin(2 * np.pi * (40.3 * t + 30 * t * t)) + 0.3 * np.cos(2 * np.pi * 123.4 * t) + 0.7


def compute(sig):
    return signal.spectrogram(sig, fs=1000.0, window="hann", nperseg=nperseg, noverlap=noverlap,
                              detrend="constant", scaling="density", mode="psd")


best = float("inf")
for _ in range(reps):
    t0 = time.perf_counter()
    compute(x)
    best = min(best, time.perf_counter() - t0)

t0 = time.perf_counter()
data = np.loadtxt(path)
f, tt, S = compute(data[:, 1])
rows = np.column_stack([np.repeat(tt + data[0, 0], len(f)), np.tile(f, len(tt)), S.T.ravel()])
with open("/dev/null", "w") as out:
    np.savetxt(out, rows, fmt="%.17g")
e2e = time.perf_counter() - t0
print("%.6f %.6f" % (best, e2e))
