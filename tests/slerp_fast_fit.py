#!/usr/bin/env python3
"""Fits the last-term factor (1 + mu_N) of orient::slerp_fast's truncated series (Eberly 2011).

sin(tA)/sin(A) = sum_{i>=0} c_i(t) y^i, y = 1 - cos A, c_0 = t, c_i = c_{i-1} (i^2 - t^2) / (i (2i+1)).
orient uses the half-angle split, so A <= pi/4 and y <= 1 - cos(pi/4). Eberly's published factors are
fitted for A <= pi/2; here mu_N minimises the maximum coefficient error over t in [0, 1] and the reduced
y range (our own fit, by ternary search on the convex max-error function, 40-digit mpmath arithmetic).
Run: python3 tests/slerp_fast_fit.py  (prints N, 1 + mu_N, max coefficient error)
"""
import mpmath as mp

mp.mp.dps = 40
YMAX = 1 - mp.cos(mp.pi / 4)
TS = [mp.mpf(k) / 40 for k in range(41)]
YS = [YMAX * (1 - (mp.mpf(k) / 24) ** 2) for k in range(25)]  # dense near YMAX, where errors peak


def table(n):
    rows = []
    for t in TS:
        for y in YS:
            a = mp.acos(1 - y)
            exact = t if y == 0 else mp.sin(t * a) / mp.sin(a)
            c, f, cn = t, t, t
            for i in range(1, n + 1):
                c = c * (i * i - t * t) / (i * (2 * i + 1))
                term = c * y ** i
                f += term
                cn = term
            rows.append((exact - f, cn))  # residual R and last term g; error(mu) = mu*g - R
    return rows


def max_err(rows, mu):
    return max(abs(mu * g - r) for r, g in rows)


def fit(n):
    rows = table(n)
    lo, hi = mp.mpf(0), mp.mpf(2)
    for _ in range(120):
        m1, m2 = lo + (hi - lo) / 3, hi - (hi - lo) / 3
        if max_err(rows, m1) < max_err(rows, m2):
            hi = m2
        else:
            lo = m1
    mu = (lo + hi) / 2
    return mu, max_err(rows, mu)


if __name__ == "__main__":
    for n in range(1, 25):
        mu, e = fit(n)
        print(n, mp.nstr(1 + mu, 21), mp.nstr(e, 3))
