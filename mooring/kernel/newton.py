"""Compiled Newton kernel of the Kim FEM line (assembly, banded LU, Newton with line search).

Unknowns, interleaved so the system is banded with 6 sub- and 6 super-diagonals:
    u = [lam_0, x_1, y_1, z_1, lam_1, x_2, ..., z_{N-1}, lam_{N-1}],  n = 4N - 3
lam_e is the axial tension of element e (between nodes e and e+1); node 0 (anchor) and
node N (fairlead) are prescribed. Rows follow the same layout: three force-balance rows per
free node and one constraint row per element,

    node i:    sum_e lam_e e_hat_e - w (s0_{i-1} + s0_i) / 2 z_hat + contact + friction = 0
    element e: |x_{e+1} - x_e| - s0_e (1 + lam_e / EA) = 0    (taut), or lam_e = 0 (slack):
               max(gap, -lam_e / w) = 0, the complementarity form of a tension-only element

The tangent is the consistent one: the geometric block of an element is
lam / l (I - e e^T) (= 2 lam C of the paper's Eq. 14 with l = l0 (J+1)/2, docs/architecture.md, section 4).

A warm solve (issue 13) predicts the unknowns from the previous solution's sensitivity, then takes chord
steps with the previous solution's factorised tangent, which its warm state keeps (state_size), before
any Newton step; the tangent is assembled and factorised once, at the solution, for the stiffness and
the next prediction (newton_chord).

The band LU and the layouts are in mooring/_kernel_band.py, the end forces and stiffness in
mooring/_kernel_ends.py, the seabed's weight transfer in mooring/_kernel_seabed.py and the distributed
loads in mooring/_kernel_current.py (their names imported back here).

Written for numba; runs as plain Python with NUMBA_DISABLE_JIT=1.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .band import (KL, KU, KV, LDAB, _col, band_lu, band_lu_nopivot, band_solve, band_solve3, band_solve_flat,
                   nodes_from, nodes_into, state_size)
from .current import add_loads   # numba's cache follows this file only: a change in the files imported here must
#                                  come with one here (and in batch.py), or a machine that ran the old code keeps
#                                  stale machine code (issue 26: the grounded drag held by friction)
from .ends import _end_loads, end_force, postprocess  # noqa: F401
from .seabed import RESTING_BAND, SLACK_BLEND, resting_share, weight_transfer  # noqa: F401
from .touchdown import touchdown_transfer

MAX_ITERATIONS = 100
"""Newton iterations of one line solve before it is given up (the warm batch's too)."""


# Status codes returned by newton()
CONVERGED = 0
MAX_ITER = 1
SINGULAR = 2
LINE_SEARCH = 3


@njit(cache=True)
def _add(ab, i, j, val):
    ab[j, KV + i - j] += val


@njit(cache=True)
def workspace_size(n):
    """Length of the scratch array assemble_ws needs for n unknowns."""
    return 7 * ((n + 3) // 4) + 28


@njit(cache=True)
def _apply_transfer(e, n_el, t, gt, with_lam, r, ab, acol, bcol, jacobian):
    """Move the weight ``t`` (N) from node e to node e + 1 of element e in the residual and, if ``jacobian``,
    its derivatives ``gt`` (d/d node e (3), d/d node e + 1 (3), and, if ``with_lam``, d/d lam_e) in the tangent."""
    for node, sgn in ((e, 1.0), (e + 1, -1.0)):
        if node < 1 or node > n_el - 1:
            continue
        row = _col(node) + 2
        r[row] += sgn * t
        if not jacobian:
            continue
        for side in range(2):
            other = e + side
            for m in range(3):
                v = sgn * gt[3 * side + m]
                if v == 0.0:
                    continue
                if other == 0:
                    acol[row, m] += v
                elif other == n_el:
                    bcol[row, m] += v
                else:
                    _add(ab, row, _col(other) + m, v)
        if with_lam and gt[6] != 0.0:
            _add(ab, row, 4 * e, sgn * gt[6])


@njit(cache=True)
def assemble(u, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, r, ab, acol, bcol, jacobian):
    """Residual r (n,) and, if ``jacobian``, the band ab and the end columns acol, bcol (n, 3):
    the derivatives of r with respect to the anchor and fairlead positions.

    zc = -inf disables the seabed. kc (N+1,) is the contact stiffness of each node,
    contact_onset the penetration over which it ramps up quadratically, mu the friction coefficient
    acting along the unit horizontal direction ex from anchor to fairlead (horizontal span xf), ks the
    tangent-only sideways stiffness of slack grounded nodes.
    """
    assemble_ws(u, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, np.empty(0), r, ab, acol, bcol,
                jacobian, np.empty(workspace_size(u.shape[0])))


@njit(cache=True)
def assemble_ws(u, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, load, r, ab, acol, bcol, jacobian,
                ws):
    """assemble with the distributed loads ``load`` (mooring.kernel.current.add_loads; none where empty) and
    its scratch arrays (the nodes, the elements' unit vectors and lengths) in ``ws`` (workspace_size(n);
    Newton's iterations share one)."""
    n = u.shape[0]
    n_el = (n + 3) // 4
    x = nodes_into(u, xa, xb, ws[:3 * (n_el + 1)].reshape((n_el + 1, 3)))
    r[:] = 0.0
    if jacobian:
        ab[:, :] = 0.0
        acol[:, :] = 0.0
        bcol[:, :] = 0.0
    o = 3 * (n_el + 1)
    ehat = ws[o:o + 3 * n_el].reshape((n_el, 3))
    length = ws[o + 3 * n_el:o + 4 * n_el]
    abf = ab.reshape(ab.shape[0] * ab.shape[1])
    st = LDAB - 1
    for e in range(n_el):
        a = e
        b = e + 1
        dx = x[b, 0] - x[a, 0]
        dy = x[b, 1] - x[a, 1]
        dz = x[b, 2] - x[a, 2]
        le = math.sqrt(dx * dx + dy * dy + dz * dz)
        if le < 1e-300:
            le = 1e-300
        length[e] = le
        ehat[e, 0] = dx / le
        ehat[e, 1] = dy / le
        ehat[e, 2] = dz / le
        lam = u[4 * e]
        g = lam / le
        ce = 4 * e
        # Tension-only element: lam >= 0, gap = l - s0 (1 + lam/EA) <= 0, lam * gap = 0, written as
        # the complementarity function r = max(gap, -lam / w) (semi-smooth Newton). A taut element
        # obeys its constraint; a slack one (shorter than its stretched length) carries nothing.
        gap = le - s0[e] * (1.0 + lam * ea_inv)
        slack = -lam / w > gap
        r[ce] = -lam / w if slack else gap
        if a >= 1:
            ca = _col(a)
            for k in range(3):
                r[ca + k] += lam * ehat[e, k]
        if b <= n_el - 1:
            cb = _col(b)
            for k in range(3):
                r[cb + k] -= lam * ehat[e, k]
        if not jacobian:
            continue
        # the element's blocks, on the flat band (entry (i, j) at j (LDAB - 1) + KV + i); each entry is
        # touched once per element, so the order of the sums over the elements is that of _add's
        abf[ce * st + KV + ce] += -1.0 / w if slack else -s0[e] * ea_inv
        inner_a = a >= 1
        inner_b = b <= n_el - 1
        ca = _col(a)
        cb = _col(b)
        for k in range(3):
            ek = ehat[e, k]
            for m in range(3):
                gkm = g * ((1.0 if k == m else 0.0) - ek * ehat[e, m])
                if inner_a:
                    abf[(ca + m) * st + KV + ca + k] += -gkm
                    if inner_b:
                        abf[(cb + m) * st + KV + ca + k] += gkm
                    else:
                        bcol[ca + k, m] += gkm
                if inner_b:
                    abf[(cb + m) * st + KV + cb + k] += -gkm
                    if inner_a:
                        abf[(ca + m) * st + KV + cb + k] += gkm
                    else:
                        acol[cb + k, m] += gkm
            if inner_a:
                abf[ce * st + KV + ca + k] += ek
            if inner_b:
                abf[ce * st + KV + cb + k] += -ek
            if slack:
                continue
            if inner_a:
                abf[(ca + k) * st + KV + ce] += -ek
            else:
                acol[ce, k] -= ek
            if inner_b:
                abf[(cb + k) * st + KV + ce] += ek
            else:
                bcol[ce, k] += ek
    if zc > -np.inf:
        gt = ws[o + 4 * n_el:o + 4 * n_el + 6]
        work = ws[o + 4 * n_el + 6:o + 4 * n_el + 18]
        for e in range(n_el):
            za = x[e, 2]
            zb = x[e + 1, 2]
            band = RESTING_BAND * s0[e]
            if (za <= zc and zb <= zc) or (za >= zc + band and zb >= zc + band):
                continue                      # both in contact or both clear: exactly no transfer
            t, gt = weight_transfer(x[e], x[e + 1], s0[e], w, zc, contact_onset, jacobian, gt, work)
            if t == 0.0:
                continue
            _apply_transfer(e, n_el, t, gt, False, r, ab, acol, bcol, jacobian)   # node e's share drops by t
        if x[0, 2] <= zc:
            # the line rests on the seabed from node 0: the touchdown moves continuously inside its element
            # (mooring.kernel.touchdown; issue 26)
            gd = ws[o + 4 * n_el + 18:o + 4 * n_el + 25]
            for e in range(n_el):
                if x[e, 2] >= zc + RESTING_BAND * s0[e]:
                    continue                  # node e clear of the seabed: nothing to move
                t = touchdown_transfer(x, e, u[4 * e], s0[e], w, zc, jacobian, gd)
                if t == 0.0:
                    continue
                _apply_transfer(e, n_el, t, gd, True, r, ab, acol, bcol, jacobian)
    for i in range(1, n_el):
        c = _col(i)
        r[c + 2] -= w * (s0[i - 1] + s0[i]) / 2.0
        pen = zc - x[i, 2]
        if pen <= 0.0:
            continue
        # one-sided penalty contact, Eq. 19, with a quadratic onset over the first eps of
        # penetration so that the residual is C1 and Newton does not cycle at touchdown
        eps = contact_onset
        if pen < eps:
            fc = kc[i] * pen * pen / (2.0 * eps)
            dfc = kc[i] * pen / eps
        else:
            fc = kc[i] * (pen - eps / 2.0)
            dfc = kc[i]
        r[c + 2] += fc
        if jacobian:
            _add(ab, c + 2, c + 2, -dfc)
            # sideways stiffness of a grounded node: (lam_{i-1} + lam_i)/l without friction,
            # down to 2 lam_{i-1}/l with friction mobilised; regularise it where it vanishes
            if 2.0 * max(u[4 * (i - 1)], 0.0) / length[i - 1] < ks:
                _add(ab, c, c, -ks)
                _add(ab, c + 1, c + 1, -ks)
        if mu <= 0.0:
            continue
        # Coulomb friction (quasi-static, as MAP++/MoorPy): along the horizontal anchor-to-fairlead
        # direction ex, mobilised toward the anchor, capped so that the anchor-side element's
        # tension does not go below zero: f = -min(mu N, P) ex with P = lam_i (e_i . ex) the pull of
        # the fairlead-side element i on node i. ex depends on the end positions (xf = horizontal
        # span): those derivatives go into acol/bcol.
        lam = u[4 * i]
        ep = ehat[i, 0] * ex[0] + ehat[i, 1] * ex[1]
        fn = mu * fc
        if -fn <= lam * ep <= fn:
            f = lam * ep                    # sticking: friction takes the whole pull
            r[c] -= f * ex[0]
            r[c + 1] -= f * ex[1]
            if jacobian:
                g = lam / length[i]
                for k in range(2):
                    _add(ab, c + k, 4 * i, -ep * ex[k])
                    for m in range(3):
                        # d(e . ex)/dx_{i+1} = ex^T (I - e e^T) / l
                        gm = g * (ex[m] - ep * ehat[i, m])
                        _add(ab, c + k, c + m, ex[k] * gm)
                        if i + 1 <= n_el - 1:
                            _add(ab, c + k, _col(i + 1) + m, -ex[k] * gm)
                        else:
                            bcol[c + k, m] -= ex[k] * gm
                    # through ex: d f_k / d ex_j = lam (e_j ex_k + ep delta_kj)
                    for m in range(2):
                        dsum = 0.0
                        for jj in range(2):
                            dfe = lam * (ehat[i, jj] * ex[k] + (ep if jj == k else 0.0))
                            dsum += dfe * ((1.0 if jj == m else 0.0) - ex[jj] * ex[m]) / xf
                        bcol[c + k, m] -= dsum
                        acol[c + k, m] += dsum
        else:
            # fully mobilised, capped at mu N: against the pull, toward the anchor when the
            # fairlead-side element pulls toward the fairlead, toward the fairlead when it points
            # back toward the anchor (issue 8: the cap held only in the first case)
            sg = 1.0 if lam * ep > 0.0 else -1.0
            r[c] -= sg * fn * ex[0]
            r[c + 1] -= sg * fn * ex[1]
            if jacobian:
                _add(ab, c, c + 2, sg * mu * dfc * ex[0])
                _add(ab, c + 1, c + 2, sg * mu * dfc * ex[1])
                for k in range(2):
                    for m in range(2):
                        q = sg * fn * ((1.0 if k == m else 0.0) - ex[k] * ex[m]) / xf
                        bcol[c + k, m] -= q
                        acol[c + k, m] += q
    if load.shape[0] > 0:
        add_loads(u, xa, xb, s0, load, zc, r, ab, acol, bcol, jacobian, w, mu)


@njit(cache=True)
def scaled_norm(r, f_scale, l_scale):
    """Max-norm of the residual with force rows / f_scale and constraint rows / l_scale (the largest of
    each kind divided once: a correctly rounded division by a positive scale keeps the order)."""
    ml = 0.0
    mf = 0.0
    for i in range(r.shape[0]):
        v = abs(r[i])
        if i % 4 == 0:
            if v > ml:
                ml = v
        elif v > mf:
            mf = v
    return max(ml / l_scale, mf / f_scale)


@njit(cache=True)
def _merit(r, f_scale, l_scale):
    m = 0.0
    for i in range(r.shape[0]):
        s = l_scale if i % 4 == 0 else f_scale
        m += (r[i] / s) ** 2
    return m


@njit(cache=True)
def newton(u, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, f_scale, l_scale, tol, max_iter, max_step):
    """newton_loaded without distributed loads."""
    return newton_loaded(u, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, f_scale, l_scale, tol,
                         max_iter, max_step, np.empty(0))


@njit(cache=True)
def newton_loaded(u, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, f_scale, l_scale, tol, max_iter,
                  max_step, load):
    """newton_chord without a stored factorisation."""
    return newton_chord(u, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, f_scale, l_scale, tol,
                        max_iter, max_step, load, np.empty(0), np.empty((u.shape[0], LDAB)))


@njit(cache=True)
def _force_scale(u, f_scale):
    # forces are measured against the weight or the largest tension, whichever is larger, so
    # the tolerance never falls below the round-off of a very taut line's force balance
    fs = f_scale
    for e in range(0, u.shape[0], 4):
        if abs(u[e]) > fs:
            fs = abs(u[e])
    return fs


@njit(cache=True)
def _step_limit(u, du, alpha, zc, contact_onset):
    """Contact-aware step limit: a node that is not yet pressing on the seabed may land on it
    but not plunge through it (the penalty force there would swamp the merit function)."""
    n_el = (u.shape[0] + 3) // 4
    rest = zc - 5.0 * contact_onset
    for i in range(1, n_el):
        cz = _col(i) + 2
        if u[cz] > zc - contact_onset and u[cz] + alpha * du[cz] < rest:
            alpha = max((zc - 2.5 * contact_onset - u[cz]) / du[cz], 1e-3 * alpha)
    return alpha


@njit(cache=True, inline="always")
def _largest_move(du):
    """The largest node coordinate change of a step ``du`` (the tensions, every fourth entry, left out), m."""
    big = 0.0
    for i in range(du.shape[0]):
        if i % 4 != 0 and abs(du[i]) > big:
            big = abs(du[i])
    return big


POLISH = 1e-3
"""A converged solve whose scaled residual is above POLISH * tol takes one more Newton step with the tangent
just factorised at it (issue 26). The test ``norm < tol`` alone left the warm path's chord steps, which
converge linearly, just under the tolerance: a length residual of tol * L per element is a tension error of
about tol EA N (4 N, 2e-6 of the forces on a bridle's free point at 100 elements), above mooring.System's
1e-9 equilibrium tolerance, where a cold solve's last quadratic step lands far below it."""


@njit(cache=True)
def _polish(u, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, load, ab, ipiv, r, du, trial, rt, ws,
            f_scale, l_scale, norm):
    """One Newton step from the converged ``u`` with its factorised tangent (ab, ipiv) and residual ``r``,
    kept (``u`` updated in place) where it lowers the scaled residual; returns the scaled residual at ``u``.
    The tangent stays the one at the unpolished point (a step of the size of the tolerance away)."""
    n = u.shape[0]
    for i in range(n):
        du[i] = -r[i]
    band_solve(ab, ipiv, du)
    for i in range(n):
        trial[i] = u[i] + du[i]
    assemble_ws(trial, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, load, rt, np.empty((1, 1)),
                rt[:1].reshape((1, 1)), rt[:1].reshape((1, 1)), False, ws)
    fs = _force_scale(trial, f_scale)
    new = scaled_norm(rt, fs, l_scale)
    if new < norm:
        for i in range(n):
            u[i] = trial[i]
        return new
    return norm


@njit(cache=True)
def newton_chord(u, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, f_scale, l_scale, tol, max_iter,
                 max_step, load, prev, ab):
    """Safeguarded Newton-Raphson on u (modified in place); ``load``: the distributed loads
    (mooring.kernel.current; empty for none).

    Backtracking line search on the scaled residual, node moves limited to ``max_step`` (m)
    per iteration. Returns (status, iterations, scaled residual norm, ab, ipiv, acol, bcol) with
    the factorised tangent at the converged point and the end columns, for the sensitivity solves.

    ``prev``: a previous warm state (state_size; empty for none): its factorised tangent first serves as
    a chord matrix, a full chord step taken where it lowers the merit function as a Newton step must (a
    second one where the first one's contraction predicts convergence); then Newton as usual. Over a
    time step's motion one chord step converges, saving a tangent assembly and factorisation at the
    prediction; the convergence test is the same (the true residual below ``tol``, tangent factorised).

    ``ab`` (n, LDAB), C-contiguous: where the tangent is assembled and factorised (the caller's: a new warm
    state's slot for it, so that the factorisation need not be copied there; it must not overlap ``prev``).
    """
    n = u.shape[0]
    vec = np.empty(4 * n)                   # one allocation for the work vectors (views of it)
    r = vec[:n]
    du = vec[n:2 * n]
    trial = vec[2 * n:3 * n]
    rt = vec[3 * n:]
    cols = np.empty((2, n, 3))
    acol = cols[0]
    bcol = cols[1]
    ipiv = np.empty(n, dtype=np.int64)
    dummy_ab = np.empty((1, 1))
    dummy_c = cols[0, :1]
    ws = np.empty(workspace_size(n))
    it = 0
    tangent_at_u = False            # ab, acol, bcol hold the tangent at u (a chord step's trial, accepted)
    if prev.shape[0] == state_size(n) and max_iter > 0:
        lu = prev[7 + 4 * n:7 + (4 + LDAB) * n]
        piv = prev[7 + (4 + LDAB) * n:]
        assemble_ws(u, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, load, r, dummy_ab, dummy_c,
                    dummy_c, False, ws)
        fs = _force_scale(u, f_scale)
        norm = scaled_norm(r, fs, l_scale)
        for _chord in range(2):
            if norm < tol or it >= max_iter:
                break
            for i in range(n):
                du[i] = -r[i]
            band_solve_flat(lu, piv, du)
            big = _largest_move(du)
            if not big <= max_step or _step_limit(u, du, 1.0, zc, contact_onset) < 1.0:
                break                             # a step Newton would shorten: leave it to Newton
            for i in range(n):
                trial[i] = u[i] + du[i]
            # the trial's tangent too: where the step is accepted and converges (the rule over a time step's
            # motion) it is the tangent at the solution, which is then not assembled again
            assemble_ws(trial, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, load, rt, ab, acol,
                        bcol, True, ws)
            tangent_at_u = False
            if not (_merit(rt, fs, l_scale) <= (1.0 - 1e-4) * _merit(r, fs, l_scale)
                    or scaled_norm(rt, fs, l_scale) < tol):
                break                             # not a descent: back to Newton from u
            for i in range(n):
                u[i] = trial[i]
                r[i] = rt[i]
            tangent_at_u = True
            it += 1
            fs = _force_scale(u, f_scale)
            last = norm
            norm = scaled_norm(r, fs, l_scale)
            if not norm * (norm / last) < tol:
                break                             # a second chord step would not converge: Newton
    while True:
        if not tangent_at_u:
            assemble_ws(u, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, load, r, ab, acol, bcol,
                        True, ws)
        tangent_at_u = False
        fs = _force_scale(u, f_scale)
        norm = scaled_norm(r, fs, l_scale)
        if not band_lu_nopivot(ab, ipiv):
            # a pivot too small for the factorisation without exchanges: the tangent again, with pivoting
            assemble_ws(u, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, load, r, ab, acol, bcol,
                        True, ws)
            if not band_lu(ab, ipiv):
                return SINGULAR, it, norm, ab, ipiv, acol, bcol
        if norm < tol:
            if norm > POLISH * tol:
                norm = _polish(u, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, load, ab, ipiv, r, du,
                               trial, rt, ws, f_scale, l_scale, norm)
            return CONVERGED, it, norm, ab, ipiv, acol, bcol
        if it >= max_iter:
            return MAX_ITER, it, norm, ab, ipiv, acol, bcol
        it += 1
        for i in range(n):
            du[i] = -r[i]
        band_solve(ab, ipiv, du)
        big = _largest_move(du)
        alpha = 1.0
        if big > max_step:
            alpha = max_step / big
        alpha = _step_limit(u, du, alpha, zc, contact_onset)
        merit0 = _merit(r, fs, l_scale)
        accepted = False
        for _ls in range(30):
            for i in range(n):
                trial[i] = u[i] + alpha * du[i]
            assemble_ws(trial, xa, xb, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, load, rt, dummy_ab,
                        dummy_c, dummy_c, False, ws)
            m = _merit(rt, fs, l_scale)
            if m <= (1.0 - 1e-4 * alpha) * merit0 or scaled_norm(rt, fs, l_scale) < tol:
                accepted = True
                break
            alpha *= 0.5
        if not accepted:
            return LINE_SEARCH, it, norm, ab, ipiv, acol, bcol
        for i in range(n):
            u[i] = trial[i]


@njit(cache=True)
def sensitivity(ab, ipiv, bcol):
    """du/d(end position), shape (n, 3): solves A S = -bcol with the factorised tangent
    (bcol: the end's columns from assemble, acol for the anchor or bcol for the fairlead)."""
    s = -bcol
    band_solve3(ab, ipiv, s)
    return s


@njit(cache=True)
def predict(state, lo, hi, flip):
    """Warm-start prediction from a previous solution's state (see fem._warm_start for the rules).

    state = [flip, lo_prev (3), hi_prev (3), u_prev (n), du/dx_moving (n x 3), ...] (state_size).
    """
    n = (state.shape[0] - 7) // (4 + LDAB + 1)
    n_el = (n + 3) // 4
    lo_prev = state[1:4]
    hi_prev = state[4:7]
    u_prev = state[7:7 + n]
    sens = state[7 + n:7 + 4 * n].reshape(n, 3)
    if flip:
        dm = lo - lo_prev
        df = hi - hi_prev
    else:
        dm = hi - hi_prev
        df = lo - lo_prev
    u = np.empty(n)
    for i in range(n):
        u[i] = u_prev[i] + sens[i, 0] * dm[0] + sens[i, 1] * dm[1] + sens[i, 2] * dm[2]
    min_new = np.inf
    min_prev = np.inf
    for e in range(0, n, 4):
        min_new = min(min_new, u[e])
        min_prev = min(min_prev, u_prev[e])
    if min_new < 0.0 <= min_prev:
        # the linear predictor overshot into compression (a step large against the touchdown's
        # reach): the previous shape, shifted linearly with the moving end, instead
        u[:] = u_prev
        for i in range(1, n_el):
            t = i / n_el
            wgt = 1.0 - t if flip else t
            for k in range(3):
                u[4 * i - 3 + k] += wgt * dm[k]
    if df[0] != 0.0 or df[1] != 0.0 or df[2] != 0.0:
        # the fixed end moved too (a new anchor): shift the interior nodes linearly along the line
        for i in range(1, n_el):
            t = i / n_el
            wgt = t if flip else 1.0 - t
            for k in range(3):
                u[4 * i - 3 + k] += wgt * df[k]
    # the interior coordinates are relative to node 0 (lo): move them with it
    d0 = dm if flip else df
    if d0[0] != 0.0 or d0[1] != 0.0 or d0[2] != 0.0:
        for i in range(1, n_el):
            for k in range(3):
                u[4 * i - 3 + k] -= d0[k]
    return u


@njit(cache=True)
def solve(u, lo, hi, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, f_scale, l_scale, tol, max_iter,
          max_step, flip, lower_grounded, upper_grounded, lo_abs, hi_abs, prev, state):
    """solve_loaded without distributed loads."""
    return solve_loaded(u, lo, hi, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, f_scale, l_scale, tol,
                        max_iter, max_step, flip, lower_grounded, upper_grounded, lo_abs, hi_abs, np.empty(0), prev,
                        state)


@njit(cache=True)
def solve_loaded(u, lo, hi, s0, w, ea_inv, zc, kc, contact_onset, mu, ex, xf, ks, f_scale, l_scale, tol, max_iter,
                 max_step, flip, lower_grounded, upper_grounded, lo_abs, hi_abs, load, prev, state):
    """Newton from u (in place), then everything a LineSolution needs, in one compiled call.

    ``prev``: the warm state u was predicted from (its stored tangent factorisation serves for chord
    steps, see newton_chord), or empty. ``state``: the array to write the new warm state into (of length
    state_size(n); it may be ``prev`` itself), or empty for a new one.

    ``load``: the distributed loads (mooring.kernel.current; empty for none); the end nodes'
    shares go into the end forces and their derivatives into the stiffness.

    ``lower_grounded``: the lower end (node 0) rests on the seabed; where the line lies on the seabed
    there too (node 1 in contact) the seabed carries node 0's lumped weight and friction share.
    ``upper_grounded``: the same for node N (its lumped weight only). lo and hi are relative to
    node 0 (lo = 0); ``lo_abs``, ``hi_abs`` are the ends in the global frame, for the returned nodes
    and the warm-start state.
    Returns (status, iterations, residual, nodes, f_hi, f_lo, stiffness, state, grounded_length).
    """
    n = u.shape[0]
    n_el = (n + 3) // 4
    # the tangent is factorised, and the sensitivity solved, right in the new state's slots for them, unless
    # that state is ``prev`` (the batch's in-place update: its factorisation serves the chord steps, and a
    # failed solve must leave it intact) or must be made
    size = state_size(n)
    in_place = state.shape[0] == size and not (prev.shape[0] == size and state.ctypes.data == prev.ctypes.data)
    if in_place:
        ab_store = state[7 + 4 * n:7 + (4 + LDAB) * n].reshape((n, LDAB))
        sens = state[7 + n:7 + 4 * n].reshape((n, 3))
    else:
        ab_store = np.empty((n, LDAB))
        sens = np.empty((n, 3))
    status, it, norm, ab, ipiv, acol, bcol = newton_chord(u, lo, hi, s0, w, ea_inv, zc, kc, contact_onset, mu, ex,
                                                          xf, ks, f_scale, l_scale, tol, max_iter, max_step, load, prev,
                                                          ab_store)
    if status != CONVERGED:
        return status, it, norm, np.empty((0, 3)), np.empty(3), np.empty(3), np.empty((3, 3)), np.empty(0), 0.0
    on_bed = lower_grounded and n_el > 1 and u[3] < zc
    share = 0.0 if on_bed else w * s0[0] / 2.0
    cap = mu * w * s0[0] / 2.0 if on_bed else 0.0
    hi_on_bed = upper_grounded and n_el > 1 and u[4 * (n_el - 1) - 1] < zc
    hi_share = 0.0 if hi_on_bed else w * s0[n_el - 1] / 2.0
    nodes, f_hi, f_lo, k = postprocess(u, lo, hi, s0, w, ab, ipiv, acol, bcol, flip, share, cap, ex, xf, zc,
                                       contact_onset, hi_share, sens, mu)
    if load.shape[0] > 0:
        _end_loads(nodes, s0, load, flip, sens, f_hi, f_lo, k)
    for i in range(3):
        for j in range(3):
            if not math.isfinite(k[i, j]):
                return SINGULAR, it, norm, np.empty((0, 3)), np.empty(3), np.empty(3), np.empty((3, 3)), \
                    np.empty(0), 0.0
    grounded = 0.0
    if zc > -np.inf:
        # elements with both ends on the seabed (resolution: one element)
        prev = on_bed or nodes[0, 2] < zc
        for e in range(n_el):
            cur = nodes[e + 1, 2] < zc
            if prev and cur:
                grounded += s0[e]
            prev = cur
    if state.shape[0] != size:
        state = np.empty(size)
    state[0] = 1.0 if flip else 0.0
    state[1:4] = lo_abs
    state[4:7] = hi_abs
    for i in range(n_el + 1):
        for m in range(3):
            nodes[i, m] += lo_abs[m]
    state[7:7 + n] = u
    if not in_place:
        state[7 + n:7 + 4 * n] = sens.reshape(3 * n)
        state[7 + 4 * n:7 + (4 + LDAB) * n] = ab.reshape(LDAB * n)
    o = 7 + (4 + LDAB) * n
    for i in range(n):
        state[o + i] = ipiv[i]
    return status, it, norm, nodes, f_hi, f_lo, k, state, grounded
