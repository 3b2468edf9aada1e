"""Prints the coefficient table of src/core/grid/half_erfc.cpp.

On each interval [k/4, (k+1)/4), k = 0..25, 1/2*erfc is interpolated at the 12 Chebyshev nodes
(degree 11) in 50-digit arithmetic (mpmath) and the interpolant is rewritten as a polynomial in
u = 8x - (2k + 1), which spans [-1, 1); each coefficient is printed as the nearest double, in
hexadecimal so it reads back exactly. Run: python3 half_erfc_table.py
"""
import mpmath as mp
mp.mp.dps = 50
W = mp.mpf(1) / 4
DEG = 11
INTERVALS = 26
def cheb_power(f, a, b, d):
    """Chebyshev interpolant of f on [a, b] at d + 1 nodes, as power-basis coefficients in u."""
    N = d + 1
    nodes = [mp.cos(mp.pi * (k + mp.mpf(1) / 2) / N) for k in range(N)]
    vals = [f((b - a) / 2 * u + (a + b) / 2) for u in nodes]
    c = [2 * sum(vals[k] * mp.cos(mp.pi * j * (k + mp.mpf(1) / 2) / N) for k in range(N)) / N
         for j in range(N)]
    c[0] /= 2
    T = [[mp.mpf(1)], [mp.mpf(0), mp.mpf(1)]]
    for j in range(2, N):
        t = [mp.mpf(0)] * (j + 1)
        for i, v in enumerate(T[j - 1]): t[i + 1] += 2 * v
        for i, v in enumerate(T[j - 2]): t[i] -= v
        T.append(t)
    p = [mp.mpf(0)] * N
    for j in range(N):
        for i, v in enumerate(T[j]): p[i] += c[j] * v
    return p


def half_erfc(x):
    return mp.erfc(x) / 2


for k in range(INTERVALS):
    cs = cheb_power(half_erfc, k * W, (k + 1) * W, DEG)
    print("    {" + ", ".join(float(x).hex() for x in cs) + "},")
