"""End forces and the moving end's stiffness of the Kim FEM line, from a converged solution (split out of
mooring/_kernel.py, which imports these names back): the end elements' pull, weight shares and friction,
the chain rule through the interior unknowns with one 3-column solve of the factorised tangent, and the
distributed loads' end shares. Written for numba; runs as plain Python with NUMBA_DISABLE_JIT=1.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .band import _col, band_solve3, nodes_from
from .current import end_loads
from .seabed import weight_transfer
from .touchdown import touchdown_transfer


@njit(cache=True)
def end_force(lam, x_end, x_next, weight_share, friction_cap, ex):
    """Force of the line on an end node and its partials.

    F = lam e - weight_share z_hat - min(friction_cap, lam e.ex) ex, with e the unit vector from
    the end node toward its neighbour and ex the friction direction. Returns F (3,),
    dF/dx_next (3, 3) (dF/dx_end is its negative), dF/dlam (3,) and dF/dex (3, 3).
    """
    d0 = x_next[0] - x_end[0]
    d1 = x_next[1] - x_end[1]
    d2 = x_next[2] - x_end[2]
    length = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
    block = np.empty(24)                      # the four results, views of one allocation
    d_lam = block[:3]                         # = e, the unit vector (one array for e and its copies)
    d_lam[0] = d0 / length
    d_lam[1] = d1 / length
    d_lam[2] = d2 / length
    d_next = block[3:12].reshape((3, 3))      # = g, the geometric stiffness lam / l (I - e e^T)
    force = block[12:15]
    for k in range(3):
        for m in range(3):
            d_next[k, m] = lam / length * ((1.0 if k == m else 0.0) - d_lam[k] * d_lam[m])
        force[k] = lam * d_lam[k]
    force[2] -= weight_share
    d_ex = block[15:].reshape((3, 3))
    d_ex[:, :] = 0.0
    if friction_cap > 0.0:
        e = d_lam.copy()
        g = d_next.copy()
        ep = e[0] * ex[0] + e[1] * ex[1] + e[2] * ex[2]
        if -friction_cap <= lam * ep <= friction_cap:     # friction takes the whole pull along ex
            for k in range(3):
                force[k] -= lam * ep * ex[k]
                d_lam[k] -= ep * ex[k]
                for m in range(3):
                    exg = ex[0] * g[0, m] + ex[1] * g[1, m] + ex[2] * g[2, m]
                    d_next[k, m] -= ex[k] * exg
                    d_ex[k, m] = -(lam * ex[k] * e[m] + (lam * ep if k == m else 0.0))
        else:                                 # friction fully mobilised: mu N against the pull
            sg = 1.0 if lam * ep > 0.0 else -1.0
            for k in range(3):
                force[k] -= sg * friction_cap * ex[k]
                d_ex[k, k] = -sg * friction_cap
    return force, d_next, d_lam, d_ex


@njit(cache=True)
def postprocess(u, lo, hi, s0, w, ab, ipiv, acol, bcol, flip, lo_share, lo_cap, ex, xf, zc, onset, hi_share, sens,
                mu=0.0):
    """End forces of both ends and the stiffness of the moving end (hi, or lo if ``flip``).

    Where the line rests on the seabed from a fixed node 0 (the moving touchdown of mooring.kernel.touchdown
    applies, not ``flip``), the seabed carries what of node 0's weight share its element does not lift, R0
    (w s0 of a first element lying flat, the grounded part w g of one the line leaves the seabed in), and
    friction holds up to ``mu`` R0 there: ``lo_share`` and ``lo_cap`` are then replaced.

    The stiffness is the explicit partial of the end force plus the chain rule through the
    interior unknowns, whose sensitivity to the moving end comes from one 3-column solve with
    the factorised tangent, written into ``sens`` (n, 3). Returns nodes, f_hi, f_lo, stiffness.
    """
    n = u.shape[0]
    n_el = (n + 3) // 4
    nodes = nodes_from(u, lo, hi)
    # the end elements' weight transfer (see weight_transfer) changes the ends' weight shares
    scratch = np.empty(24)
    work = scratch[:12]
    t_hi, g_hi = weight_transfer(nodes[n_el - 1], nodes[n_el], s0[n_el - 1], w, zc, onset, not flip, scratch[12:18],
                                 work)
    t_lo, g_lo = weight_transfer(nodes[0], nodes[1], s0[0], w, zc, onset, flip, scratch[18:], work)
    # the moving touchdown's transfer in the end elements (mooring.kernel.touchdown), lam's part in gd_*[6]
    gd = np.zeros(14)
    gd_hi = gd[:7]
    gd_lo = gd[7:]
    if zc > -np.inf and nodes[0, 2] <= zc:
        t_hi += touchdown_transfer(nodes, n_el - 1, u[4 * (n_el - 1)], s0[n_el - 1], w, zc, True, gd_hi)
        t_lo += touchdown_transfer(nodes, 0, u[0], s0[0], w, zc, True, gd_lo)
    if zc > -np.inf and nodes[0, 2] <= zc and not flip:
        d0 = nodes[1, 0] - nodes[0, 0]
        d1 = nodes[1, 1] - nodes[0, 1]
        d2 = nodes[1, 2] - nodes[0, 2]
        share0 = w * s0[0] / 2.0 - t_lo
        rest0 = max(share0 - u[0] * d2 / math.sqrt(d0 * d0 + d1 * d1 + d2 * d2), 0.0)
        lo_share = share0 - rest0   # the fixed end: no stiffness term needed
        lo_cap = mu * rest0
        t_lo = 0.0
        g_lo[:] = 0.0
        gd_lo[:] = 0.0
    elif lo_share == 0.0:
        t_lo = 0.0                  # the seabed carries the anchor's share, whatever it is
        g_lo[:] = 0.0
        gd_lo[:] = 0.0
    if hi_share == 0.0:
        t_hi = 0.0
        g_hi[:] = 0.0
        gd_hi[:] = 0.0
    f_hi, dhi_next, dhi_lam, _ = end_force(u[4 * (n_el - 1)], nodes[n_el], nodes[n_el - 1],
                                           hi_share + t_hi, 0.0, ex)
    f_lo, dlo_next, dlo_lam, dlo_ex = end_force(u[0], nodes[0], nodes[1], lo_share - t_lo, lo_cap, ex)
    k = np.empty((3, 3))
    end_col = acol if flip else bcol
    for i in range(n):
        for m in range(3):
            sens[i, m] = -end_col[i, m]
    band_solve3(ab, ipiv, sens)
    if flip:
        # d ex / d lo = -(I_h - ex ex^T) / xf
        for i in range(3):
            for j in range(3):
                v = -dlo_next[i, j] + dlo_lam[i] * sens[0, j]
                for m in range(2):
                    dex = -((1.0 if m == j else 0.0) - ex[m] * ex[j]) / xf if j < 2 else 0.0
                    v += dlo_ex[i, m] * dex
                if n_el > 1:
                    for m in range(3):
                        v += dlo_next[i, m] * sens[1 + m, j]
                if i == 2:
                    v += g_lo[j] + gd_lo[j] + gd_lo[6] * sens[0, j]
                    if n_el > 1:
                        for m in range(3):
                            v += (g_lo[3 + m] + gd_lo[3 + m]) * sens[1 + m, j]
                k[i, j] = v
    else:
        c = 4 * (n_el - 1) - 3
        for i in range(3):
            for j in range(3):
                v = -dhi_next[i, j] + dhi_lam[i] * sens[4 * (n_el - 1), j]
                if n_el > 1:
                    for m in range(3):
                        v += dhi_next[i, m] * sens[c + m, j]
                if i == 2:
                    v -= g_hi[3 + j] + gd_hi[3 + j] + gd_hi[6] * sens[4 * (n_el - 1), j]
                    if n_el > 1:
                        for m in range(3):
                            v -= (g_hi[m] + gd_hi[m]) * sens[c + m, j]
                k[i, j] = v
    return nodes, f_hi, f_lo, k


@njit(cache=True)
def _end_loads(nodes, s0, load, flip, sens, f_hi, f_lo, k):
    """Add the end nodes' shares of the distributed loads to f_hi, f_lo and their derivative, through
    the moving end's neighbour (sensitivity ``sens``), to the stiffness k (all in place)."""
    n_el = nodes.shape[0] - 1
    for end in range(2):
        i_end, i_next = (n_el, n_el - 1) if end == 0 else (0, 1)
        force, d_end, d_next = end_loads(nodes[i_end], nodes[i_next], s0[min(i_end, i_next)], load)
        for m in range(3):
            if end == 0:
                f_hi[m] += force[m]
            else:
                f_lo[m] += force[m]
        if (end == 1) != flip:
            continue                         # the fixed end: no stiffness term
        c = _col(i_next)
        for i in range(3):
            for j in range(3):
                v = d_end[i, j]
                if n_el > 1:
                    for m in range(3):
                        v += d_next[i, m] * sens[c + m, j]
                k[i, j] += v
