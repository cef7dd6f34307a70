"""Many catenary lines solved warm in one compiled call (the time loop's hot path; issue 13).

:class:`LineBatch` packs the constant data of a set of :class:`mooring.CatenaryLine` lines (element
lengths, contact parameters, ...) into flat arrays once; :meth:`LineBatch.solve` then takes every
line's warm state, predicts and solves it with the kernel's own compiled functions
(``_kernel.predict``, ``_kernel.solve``) and applies the closed-form touchdown tangent, all in one
numba call, without building a :class:`mooring.LineSolution` per line. It does exactly what
``CatenaryLine.solve(anchor, fairlead, initial=previous)`` does on its first attempt (the warm
start with a full Newton step); a line without a usable warm state, with a flipped friction
direction, with an input the public method would reject, or whose warm Newton fails is marked
``FALLBACK`` and left to the public method (which retries cold, with a limited step, and raises the
proper error). :meth:`LineBatch.solution` builds the LineSolution of a line on demand (records).

A line type with fields this module does not know (a later extension of CatenaryLine) and set to
non-default values is not batched (``batchable``): it always takes the public path.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np
from numba import njit

from . import newton as _kernel   # numba's cache keys this file's compiled functions on this file alone: a
#                                   change to mooring/kernel/newton.py (which _solve_line inlines) must come with
#                                   one here, or a machine that ran the old code keeps its stale machine code
#                                   (kernel: issue 26's polish step, the grounded drag held by friction, the moving touchdown,
#                                   no friction between two raised ends)
from .newton import MAX_ITERATIONS
from ..catenary import grounded_span_jacobian
from ..types import STRAIN_WARNING, LineSolution

__all__ = ["LineBatch", "batchable", "OK", "SKIPPED", "FALLBACK"]

_new, _set = object.__new__, object.__setattr__

OK, SKIPPED, FALLBACK = 0, 1, 2
"""Per-line status of :meth:`LineBatch.solve`: solved, not re-solved (moved less than the
tolerance), to be solved by the public ``CatenaryLine.solve``."""

_KNOWN_FIELDS = {"line_type", "length", "n_elements", "seabed", "water_density", "touchdown_tangent"}


def batchable(line) -> bool:
    """Whether ``line`` is a CatenaryLine whose every field this module handles.

    The class itself says so (``CatenaryLine.batch_kernel``, in its own namespace: a subclass, which may solve
    otherwise, is declined); this module sits below :mod:`mooring.fem` and does not import it."""
    if type(line).__dict__.get("batch_kernel") is not True:
        return False
    for f in dataclasses.fields(line):
        if f.name in _KNOWN_FIELDS:
            continue
        default = f.default if f.default is not dataclasses.MISSING else (
            f.default_factory() if f.default_factory is not dataclasses.MISSING else dataclasses.MISSING)
        value = getattr(line, f.name)
        if default is dataclasses.MISSING or (value is not default and (default is None or value is None
                                                                       or not bool(np.all(value == default)))):
            return False
    return True


@njit(cache=True)
def _touchdown(force, ex, xf, length, ea_inv, w, friction, k):
    """mooring.fem.touchdown_stiffness, compiled; overwrites ``k`` (3x3) unless the closed form does not apply."""
    h = math.hypot(force[0], force[1])
    v = -force[2]
    if not (h > 1e-12 * w * length and 0.0 < v < w * length):
        return
    (a, b), (c, d) = grounded_span_jacobian(h, v, length, ea_inv, w, friction)
    det = a * d - b * c
    if not (det > 0.0 and math.isfinite(det)):
        return
    k_hx, k_hz, k_vx, k_vz = d / det, -b / det, -c / det, a / det
    e0, e1 = ex[0], ex[1]
    kp = h / xf
    k[0, 0] = -(k_hx * e0 * e0 + kp * e1 * e1)
    k[0, 1] = -((k_hx - kp) * e0 * e1)
    k[0, 2] = -(k_hz * e0)
    k[1, 0] = -((k_hx - kp) * e0 * e1)
    k[1, 1] = -(k_hx * e1 * e1 + kp * e0 * e0)
    k[1, 2] = -(k_hz * e1)
    k[2, 0] = -(k_vx * e0)
    k[2, 1] = -(k_vx * e1)
    k[2, 2] = -k_vz


# columns of LineBatch.out (one row per line)
_FF, _FA, _K, _G, _IT, _STRAIN, _STATUS, _NOUT = 0, 3, 6, 15, 16, 17, 18, 19
_NPARAM = 13          # columns of LineBatch.params


@njit(cache=True)
def _solve_line(a, b, st, s0, kc, prm, state_out, nodes_out, tens_out, res):
    """Warm solve of one line (``prm``: its row of LineBatch.params, ``st``: its warm state) into
    ``state_out`` (the new warm state; may be ``st`` itself), ``nodes_out`` (N+1, 3), ``tens_out`` (N,)
    and ``res`` (_NOUT,: forces, stiffness, grounded length, iterations, strain flag). Returns False
    where the line is left to the public solver (nothing written then)."""
    n_el = s0.shape[0]
    if st.shape[0] != _kernel.state_size(4 * n_el - 3) or st[0] < 0.0:
        return False                                   # no warm state yet (or not this line's)
    if not (math.isfinite(b[0]) and math.isfinite(b[1]) and math.isfinite(b[2])
            and math.isfinite(a[0]) and math.isfinite(a[1]) and math.isfinite(a[2])):
        return False                                   # a bad end: the public solver names it
    w, ea_inv, zc, onset, mu, ks, L, tol, floor, rest = (prm[0], prm[1], prm[2], prm[3], prm[4], prm[5], prm[6],
                                                         prm[7], prm[8], prm[9])
    has_seabed, friction_flag, closed_form = prm[10] != 0.0, prm[11] != 0.0, prm[12] != 0.0
    dx, dy, dz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    chord = math.sqrt(dx * dx + dy * dy + dz * dz)
    if chord == 0.0 or (ea_inv == 0.0 and chord >= L):
        return False
    if has_seabed and (a[2] < floor or b[2] < floor):
        return False
    flip = has_seabed and friction_flag and b[2] < a[2]
    if (st[0] != 0.0) != flip:
        return False
    lo = b if flip else a
    hi = a if flip else b
    u = _kernel.predict(st, lo, hi, flip)
    small = np.zeros(9)                                # rel_hi, ex and the kernel's origin (lo = 0)
    rel_hi = small[:3]
    for m in range(3):
        rel_hi[m] = hi[m] - lo[m]
    xf = math.hypot(rel_hi[0], rel_hi[1])
    ex = small[3:6]
    if xf > 0.0:
        ex[0] = rel_hi[0] / xf
        ex[1] = rel_hi[1] / xf
    else:
        ex[0] = 1.0
    lower_grounded = has_seabed and lo[2] <= rest
    upper_grounded = has_seabed and hi[2] <= rest
    mu_j = mu if xf != 0.0 and (lower_grounded or upper_grounded) else 0.0   # as mooring.fem: no friction between raised ends
    result = _kernel.solve(u, small[6:], rel_hi, s0, w, ea_inv, zc - lo[2], kc, onset, mu_j, ex, max(xf, 1e-300),
                           ks, w * L, L, tol, MAX_ITERATIONS, np.inf, flip, lower_grounded, upper_grounded, lo, hi, st,
                           state_out)
    st_status, it, nodes_j, f_hi, f_lo, k, g = (result[0], result[1], result[3], result[4], result[5], result[6],
                                                result[8])
    if st_status != _kernel.CONVERGED:
        return False
    if g > 0.0 and lower_grounded and not upper_grounded and not flip and xf > 0.0 and closed_form:
        _touchdown(f_hi, ex, xf, L, ea_inv, w, mu_j, k)
    tmax = -np.inf
    for e in range(n_el):
        lam = u[4 * e]
        tmax = max(tmax, lam)
        tens_out[n_el - 1 - e if flip else e] = lam
    for i in range(n_el + 1):
        src = n_el - i if flip else i
        for m in range(3):
            nodes_out[i, m] = nodes_j[src, m]
    for m in range(3):
        res[_FF + m] = f_lo[m] if flip else f_hi[m]
        res[_FA + m] = f_hi[m] if flip else f_lo[m]
        for m2 in range(3):
            res[_K + 3 * m + m2] = k[m, m2]
    res[_G] = g
    res[_IT] = it
    res[_STRAIN] = 1.0 if tmax * ea_inv > STRAIN_WARNING else 0.0
    res[_STATUS] = OK
    return True


@njit(cache=True)
def _solve_all(anchors, fairleads, active, states, offs, geom, params, out, nodes, tens):
    """Warm solve of every line j with ``active[j]`` (see LineBatch for the packed arrays); returns the
    number of active lines left to the public solver (FALLBACK)."""
    n_lines = anchors.shape[0]
    n_total = offs[0, n_lines]
    fallbacks = 0
    for j in range(n_lines):
        if not active[j]:
            continue
        e0, e1 = offs[0, j], offs[0, j + 1]
        st = states[offs[1, j]:offs[1, j + 1]]
        if _solve_line(anchors[j], fairleads[j], st, geom[e0:e1], geom[n_total + e0 + j:n_total + e1 + j + 1],
                       params[j], st, nodes[e0 + j:e1 + j + 1], tens[e0:e1], out[j]):
            continue
        out[j, _STATUS] = FALLBACK
        fallbacks += 1
    return fallbacks


@njit(cache=True)
def _solve_one(a, b, st, consts, buf):
    """CatenaryLine.solve's warm path for a one-line batch: the solution from the warm state ``st`` at
    the ends ``a``, ``b`` into ``buf`` (layout: LineBatch.solve_one); ``consts``: the line's row of
    LineBatch.params, then its geom. False for the public path (also for a strained line, whose
    warning the public path gives)."""
    n_el = (consts.shape[0] - _NPARAM - 1) // 2
    n_st = _kernel.state_size(4 * n_el - 3)
    o_t = 3 * (n_el + 1)
    o_r = o_t + n_el
    o_s = o_r + _NOUT
    return _solve_line(a, b, st, consts[_NPARAM:_NPARAM + n_el], consts[_NPARAM + n_el:], consts[:_NPARAM],
                       buf[o_s:o_s + n_st], buf[:o_t].reshape((n_el + 1, 3)), buf[o_t:o_r],
                       buf[o_r:o_s]) and buf[o_r + _STRAIN] == 0.0


class LineBatch:
    """The warm solves of several CatenaryLine lines in one compiled call (module docstring).

    ``lines``: the CatenaryLine objects (each must be :func:`batchable`). After :meth:`solve`,
    ``fairlead_force`` (n, 3), ``anchor_force`` (n, 3), ``stiffness`` (n, 3, 3), ``status`` (n,)
    hold the results (global frame, N and N/m, the conventions of LineSolution).
    """

    def __init__(self, lines):
        self.lines = list(lines)
        for ln in self.lines:
            if not batchable(ln):
                raise TypeError(f"{ln!r} cannot be batched")
        n = len(self.lines)
        n_el = np.array([int(ln.n_elements) for ln in self.lines], dtype=np.int64)
        el_off = np.concatenate([[0], np.cumsum(n_el)]).astype(np.int64)
        st_off = np.concatenate([[0], np.cumsum(_kernel.state_size(4 * n_el - 3))]).astype(np.int64)
        # packed (few arrays: a numba call costs per argument): offs = (element, state) offsets;
        # geom = every line's element lengths, then every line's contact stiffness per node
        self.offs = np.stack([el_off, st_off])
        self.el_off, self.st_off = self.offs[0], self.offs[1]
        self.geom = np.concatenate([ln._s0 for ln in self.lines] + [ln._contact_parameters[1] for ln in self.lines]) \
            if n else np.zeros(0)
        self.params = np.zeros((n, _NPARAM))
        for j, ln in enumerate(self.lines):
            zc, _, onset, mu, ks, tol = ln._contact_parameters
            floor, rest = ln._seabed_limits if ln.seabed is not None else (-np.inf, -np.inf)
            self.params[j] = (ln._weight, ln._ea_inv, zc, onset, mu, ks, float(ln.length), tol, floor, rest,
                              ln.seabed is not None, ln.seabed is not None and ln.seabed.friction > 0.0,
                              ln.touchdown_tangent == "closed_form")
        self.states = np.full(int(st_off[-1]), -1.0)
        self.nodes = np.zeros((int(el_off[-1]) + n, 3))
        self.tensions = np.zeros(int(el_off[-1]))
        self.out = np.zeros((n, _NOUT))
        self.out[:, _STATUS] = FALLBACK
        self.fairlead_force = self.out[:, _FF:_FF + 3]
        self.anchor_force = self.out[:, _FA:_FA + 3]
        self.stiffness = self.out[:, _K:_K + 9].reshape(n, 3, 3)     # a view
        self.grounded = self.out[:, _G]
        self.iterations = self.out[:, _IT]
        self.strained = self.out[:, _STRAIN]
        self.status = self.out[:, _STATUS]
        if n == 1:                 # solve_one's constants, its buffer's size and the LineSolution's slices in it
            self._consts = np.concatenate([self.params[0], self.geom])
            m = int(n_el[0])
            o_t, o_r = 3 * (m + 1), 4 * m + 3
            self._one_size = o_r + _NOUT + int(st_off[1])
            self._views = (slice(o_r + _FF, o_r + _FF + 3), slice(o_r + _K, o_r + _K + 9), slice(o_t, o_r), o_r + _G,
                           o_r + _IT, slice(o_r + _NOUT, None),
                           {"nodes": (slice(0, o_t), (m + 1, 3)),
                            "anchor_force": (slice(o_r + _FA, o_r + _FA + 3), None)})

    def forget(self):
        """Drop every warm state (the next solve of each line goes the public way)."""
        self.states[:] = -1.0

    def has_state(self, j) -> bool:
        return bool(self.states[self.st_off[j]] >= 0.0)

    def solve(self, anchors, fairleads, active) -> int:
        """Warm-solve line j at ``anchors[j]``, ``fairleads[j]`` ((n, 3), m) where ``active[j]``.

        ``status[j]`` becomes OK or FALLBACK for the active lines (unchanged for the others).
        Returns the number of FALLBACK lines among the active ones.
        """
        return _solve_all(anchors, fairleads, active, self.states, self.offs, self.geom, self.params, self.out,
                          self.nodes, self.tensions)

    def solve_one(self, state, anchor, fairlead):
        """CatenaryLine.solve's warm path for a one-line batch: the LineSolution from ``state`` (a previous
        solution's) at the new ends, or None where the public path must do it (a fallback, or a
        strained line, whose warning the public path gives). ``anchor``, ``fairlead``: (3,) float arrays.

        The solution's arrays are read-only views of one new buffer that the compiled call fills: its
        fairlead force, stiffness, tensions and state made here, its nodes and anchor force on first use
        (``_deferred``, LineSolution.__getattr__). Like LineSolution._own, without the per-array flag calls;
        its fields go into a new dict (a frozen dataclass: its __setattr__ bypassed)."""
        buf = np.empty(self._one_size)
        if not _solve_one(anchor, fairlead, state, self._consts, buf):
            return None
        buf.setflags(write=False)
        ff, k, tens, g, it, st, deferred = self._views
        sol = _new(LineSolution)
        _set(sol, "__dict__", {"fairlead_force": buf[ff], "stiffness": buf[k].reshape(3, 3), "tensions": buf[tens],
                               "grounded_length": buf.item(g), "iterations": int(buf.item(it)), "state": buf[st],
                               "_deferred": (buf, deferred)})
        return sol

    def store(self, j, sol: LineSolution):
        """Take line j's solution from the public solver (its forces and warm state)."""
        st = sol.state
        if st.shape[0] != self.st_off[j + 1] - self.st_off[j]:
            self.states[self.st_off[j]:self.st_off[j + 1]] = -1.0
        else:
            self.states[self.st_off[j]:self.st_off[j + 1]] = st
        self.fairlead_force[j] = sol.fairlead_force
        self.anchor_force[j] = sol.anchor_force
        self.stiffness[j] = sol.stiffness
        a, b = int(self.el_off[j]), int(self.el_off[j + 1])
        self.nodes[a + j:b + j + 1] = sol.nodes
        self.tensions[a:b] = sol.tensions
        self.grounded[j] = sol.grounded_length
        self.iterations[j] = sol.iterations
        self.status[j] = OK

    def solution(self, j) -> LineSolution:
        """Line j's last solution as a LineSolution (copies)."""
        a, b = int(self.el_off[j]), int(self.el_off[j + 1])
        return LineSolution._own(nodes=self.nodes[a + j:b + j + 1].copy(), tensions=self.tensions[a:b].copy(),
                                 fairlead_force=self.fairlead_force[j].copy(),
                                 anchor_force=self.anchor_force[j].copy(), stiffness=self.stiffness[j].copy(),
                                 grounded_length=float(self.grounded[j]), iterations=int(self.iterations[j]),
                                 state=self.states[self.st_off[j]:self.st_off[j + 1]].copy())
