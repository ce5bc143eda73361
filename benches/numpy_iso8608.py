"""numpy's rfft-based equivalent of wheelroad's ISO 8608 generator
(src/road/iso8608.rs), timed for `cargo bench --bench road`'s comparison.

The same harmonic sum on the same grid: N samples at dx, harmonics
i = 1 ... N/2 - 1, A_i = sqrt(2 S(Omega_i) dOmega), S = S0 (Omega/1)^-w,
half spectra X_i = A_i/2 e^{i phi_i}, two tracks (independent phases,
z_right = R z_left + sqrt(1 - R^2) z_indep applied to the spectra), one
inverse real FFT per track (numpy.fft.irfft, pocketfft), scaled by N.
Phases from numpy's default generator (PCG64): the values differ from
ours (ChaCha20), the work is the same.

Usage: python benches/numpy_iso8608.py [N] [repeats]   (default 10**7, 5)
Prints the best and median wall time and samples per second (both tracks).
"""

import sys
import time

import numpy as np


def generate(n, dx, s0, w, r, seed):
    rng = np.random.default_rng(seed)
    m = n // 2 - 1
    d_omega = 2 * np.pi / (n * dx)
    omega = np.arange(1, m + 1) * d_omega
    amp = np.sqrt(2.0 * s0 * omega ** (-w) * d_omega)
    phl = rng.uniform(0.0, 2 * np.pi, m)
    phi = rng.uniform(0.0, 2 * np.pi, m)
    xl = np.zeros(n // 2 + 1, dtype=np.complex128)
    xl[1:m + 1] = 0.5 * amp * np.exp(1j * phl)
    xr = np.zeros_like(xl)
    xr[1:m + 1] = r * xl[1:m + 1] + np.sqrt(1 - r * r) * 0.5 * amp * np.exp(1j * phi)
    left = np.fft.irfft(xl, n) * n
    right = np.fft.irfft(xr, n) * n
    return left, right


def main():
    n = int(float(sys.argv[1])) if len(sys.argv) > 1 else 10 ** 7
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    times = []
    for k in range(reps):
        t0 = time.perf_counter()
        left, right = generate(n, 0.01, 16e-6, 2.0, 0.0, k)
        times.append(time.perf_counter() - t0)
    # Check: the left track's variance is sum(A_i^2/2) exactly (docs/roads.md, "Statistics of a generated profile").
    m = n // 2 - 1
    d_omega = 2 * np.pi / (n * 0.01)
    want = np.sum(16e-6 * (np.arange(1, m + 1) * d_omega) ** -2.0 * d_omega)
    got = np.mean(left ** 2)
    assert abs(got / want - 1) < 1e-9, (got, want)
    times.sort()
    best, med = times[0], times[len(times) // 2]
    print(f"numpy {np.__version__} rfft ISO 8608, N = {n}, two tracks: best {best:.3f} s, median {med:.3f} s, "
          f"{2 * n / med / 1e6:.1f} M samples/s (median)")


if __name__ == "__main__":
    main()
