"""CPython's ``math.hypot``, compiled, to the last bit.

CPython does not call the C library's ``hypot``: it scales by a power of two, squares
exactly, sums with compensation and corrects the square root. The C library's answer
differs in the last bit for about one pair in 200, and a decision that compares a distance
with a threshold would then differ from the object controller's. Exact products come from
Dekker's splitting (no fused multiply-add is assumed).
"""

from __future__ import annotations

import math

from numba import njit


@njit(cache=True, inline="always")
def _split(a: float) -> tuple[float, float]:
    t = 134217729.0 * a  # 2**27 + 1
    hi = t - (t - a)
    return hi, a - hi


@njit(cache=True, inline="always")
def _exact_mul(x: float, y: float) -> tuple[float, float]:
    z = x * y
    xh, xl = _split(x)
    yh, yl = _split(y)
    return z, ((xh * yh - z) + xh * yl + xl * yh) + xl * yl


_DBL_MIN = 2.2250738585072014e-308


@njit(cache=True)
def _norm(x0: float, x1: float, top: float) -> float:
    """CPython's ``vector_norm`` of two non-negative finite values, ``top`` the larger."""
    _, e = math.frexp(top)
    scale = math.ldexp(1.0, -e)
    csum, frac1, frac2 = 1.0, 0.0, 0.0
    for x in (x0 * scale, x1 * scale):
        hi, lo = _exact_mul(x, x)
        s = csum + hi
        frac2 += (csum - s) + hi
        csum = s
        frac1 += lo
    h = math.sqrt(csum - 1.0 + (frac1 + frac2))
    hi, lo = _exact_mul(-h, h)
    s = csum + hi
    frac2 += (csum - s) + hi
    csum = s
    frac1 += lo
    x = csum - 1.0 + (frac1 + frac2)
    h += x / (2.0 * h)
    return h / scale


@njit(cache=True)
def hypot(a: float, b: float) -> float:
    x0, x1 = abs(a), abs(b)
    top = x0 if x0 > x1 else x1
    if math.isinf(top):
        return top
    if math.isnan(a) or math.isnan(b):
        return math.nan
    if top == 0.0:
        return top
    _, e = math.frexp(top)
    if e < -1023:  # subnormal: scaled up first, as CPython does
        return _DBL_MIN * _norm(x0 / _DBL_MIN, x1 / _DBL_MIN, top / _DBL_MIN)
    return _norm(x0, x1, top)
