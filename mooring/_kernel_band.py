"""Compiled band LU of the Kim FEM line's tangent (split out of mooring/_kernel.py, which imports these
names back): 6 sub- and 6 super-diagonals in the LAPACK band layout, entry (i, j) of the matrix at
ab[j, KV + i - j] (ab: (n, LDAB), C-contiguous), and the layout of a warm state, which keeps the
factorisation (state_size). Written for numba; runs as plain Python with NUMBA_DISABLE_JIT=1.
"""
from __future__ import annotations

import numpy as np
from numba import njit

KL = 6
KU = 6
KV = KL + KU
LDAB = 2 * KL + KU + 1


@njit(cache=True)
def band_lu(ab, ipiv):
    """In-place banded LU with partial pivoting (the LAPACK dgbtf2 algorithm). False if singular.

    ``ab`` (n, LDAB) must be C-contiguous (it is worked on flat: entry (i, j) of the matrix is
    ab[j, KV + i - j], flat index j (LDAB - 1) + KV + i). The update of the trailing columns skips the
    zero multipliers of column j (about 60 % of them: the band is sparse), which changes no
    result (a - 0 t = a)."""
    n = ab.shape[0]
    a = ab.reshape(n * LDAB)
    stride = LDAB - 1
    rows = np.empty(KL, dtype=np.int64)
    mult = np.empty(KL)
    ju = 0
    for j in range(n):
        km = min(KL, n - 1 - j)
        jd = j * LDAB + KV                      # the diagonal of column j
        jp = 0
        best = abs(a[jd])
        for rr in range(1, km + 1):
            v = abs(a[jd + rr])
            if v > best:
                best = v
                jp = rr
        ipiv[j] = j + jp
        if best == 0.0:
            return False
        ju = max(ju, min(j + KU + jp, n - 1))
        if jp != 0:
            for c in range(j, ju + 1):
                o = c * stride + KV + j         # entry (j, c)
                t = a[o + jp]
                a[o + jp] = a[o]
                a[o] = t
        piv = a[jd]
        nz = 0
        for rr in range(1, km + 1):
            v = a[jd + rr] / piv
            a[jd + rr] = v
            if v != 0.0:
                rows[nz] = rr
                mult[nz] = v
                nz += 1
        if nz == 0:
            continue
        for c in range(j + 1, ju + 1):
            o = c * stride + KV + j
            t = a[o]
            if t != 0.0:
                for q in range(nz):
                    a[o + rows[q]] -= mult[q] * t
    return True


@njit(cache=True)
def band_solve(ab, ipiv, b):
    """Solve A x = b in place with the factors from band_lu (``ab`` C-contiguous, as there)."""
    band_solve_flat(ab.reshape(ab.shape[0] * LDAB), ipiv, b)


@njit(cache=True)
def band_solve_flat(a, ipiv, b):
    """band_solve on the flat factors ``a`` (n LDAB,) and pivots ``ipiv`` (integers, possibly stored as
    floats: a warm state keeps its factorisation, see state_size)."""
    n = b.shape[0]
    for j in range(n - 1):
        lm = min(KL, n - 1 - j)
        p = int(ipiv[j])
        if p != j:
            t = b[p]
            b[p] = b[j]
            b[j] = t
        t = b[j]
        if t != 0.0:
            jd = j * LDAB + KV
            for rr in range(1, lm + 1):
                b[j + rr] -= a[jd + rr] * t
    for j in range(n - 1, -1, -1):
        jd = j * LDAB + KV
        b[j] /= a[jd]
        t = b[j]
        if t != 0.0:
            for i in range(max(0, j - KV), j):
                b[i] -= a[jd + i - j] * t


@njit(cache=True)
def band_solve3(ab, ipiv, s):
    """band_solve of the three columns of ``s`` (n, 3) at once (the same operations per column)."""
    n = s.shape[0]
    a = ab.reshape(n * LDAB)
    for j in range(n - 1):
        lm = min(KL, n - 1 - j)
        p = ipiv[j]
        jd = j * LDAB + KV
        for m in range(3):
            if p != j:
                t = s[p, m]
                s[p, m] = s[j, m]
                s[j, m] = t
            t = s[j, m]
            if t != 0.0:
                for rr in range(1, lm + 1):
                    s[j + rr, m] -= a[jd + rr] * t
    for j in range(n - 1, -1, -1):
        jd = j * LDAB + KV
        lo = max(0, j - KV)
        for m in range(3):
            s[j, m] /= a[jd]
            t = s[j, m]
            if t != 0.0:
                for i in range(lo, j):
                    s[i, m] -= a[jd + i - j] * t


@njit(cache=True)
def state_size(n):
    """Length of a warm state for n unknowns: [flip, lo (3), hi (3), u (n), du/dx_moving (n x 3), the band
    factorisation of the tangent at u (n x LDAB) and its pivots (n)] (see solve_loaded, predict)."""
    return 7 + (4 + LDAB + 1) * n
